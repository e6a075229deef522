//! Stereo rig calibration from rendered ChArUco views of a rig with known intrinsics,
//! distortion and extrinsics: the recovered values against the truth, and the refusals.

use nalgebra::{Matrix3, Rotation3, Vector3};
use uvs_core::camera::{Distortion, PinholeCamera};
use uvs_core::stereo::StereoRig;
use uvs_vision::board::Board;
use uvs_vision::rig_calibration::{board_poses, board_view, calibrate_rig, render_board_views};
use uvs_vision::{DetectorSettings, MarkerDetector};

const BOARD: &str = r#"
kind = "charuco"
squares_x = 7
squares_y = 5
square_length_m = 0.05
marker_length_m = 0.037
dictionary = "DICT_4X4_50"
"#;

fn truth() -> StereoRig {
    let left = PinholeCamera::new(560.0, 556.0, 318.0, 243.0, 640, 480)
        .expect("camera")
        .with_distortion(Distortion {
            k1: -0.11,
            k2: 0.03,
            p1: 0.0008,
            p2: -0.0006,
            k3: 0.0,
        })
        .expect("distortion");
    let right = PinholeCamera::new(548.0, 549.0, 325.0, 236.0, 640, 480)
        .expect("camera")
        .with_distortion(Distortion {
            k1: -0.08,
            k2: 0.01,
            p1: -0.0005,
            p2: 0.0004,
            k3: 0.0,
        })
        .expect("distortion");
    let r = Rotation3::from_euler_angles(0.01, -0.03, 0.005);
    StereoRig::new(left, right, *r.matrix(), Vector3::new(-0.2, 0.004, 0.002)).expect("rig")
}

fn views(
    board: &mut Board,
    rig: &StereoRig,
    poses: &[nalgebra::Isometry3<f64>],
) -> Vec<uvs_vision::rig_calibration::BoardView> {
    let images = render_board_views(board, rig, poses, 5).expect("render");
    let mut det =
        MarkerDetector::new("DICT_4X4_50", DetectorSettings::default()).expect("detector");
    images
        .iter()
        .map(|(l, r)| board_view(board, &mut det, l, r).expect("corners"))
        .collect()
}

#[test]
fn a_known_rig_is_recovered_from_30_rendered_views() {
    let mut board = Board::from_toml_str(BOARD, "board.toml").expect("board");
    let rig = truth();
    let poses = board_poses(&rig, board.size_m(), 30, 11).expect("poses");
    let views = views(&mut board, &rig, &poses);
    let cal = calibrate_rig(&board, &views, (640, 480)).expect("calibrated");
    let (l, tl) = (cal.rig.left(), rig.left());
    let (r, tr) = (cal.rig.right(), rig.right());
    let d = |c: &PinholeCamera| c.distortion().copied().unwrap_or_default();
    eprintln!(
        "views {} (both), RMS left {:.3} / right {:.3} / stereo {:.3} px; coverage {:?}",
        cal.quality.views,
        cal.quality.left_rms_px,
        cal.quality.right_rms_px,
        cal.quality.stereo_rms_px,
        cal.coverage
    );
    for (name, c, t) in [("left", l, tl), ("right", r, tr)] {
        eprintln!(
            "{name}: fx {:.2} ({:.2}), fy {:.2} ({:.2}), cx {:.2} ({:.2}), cy {:.2} ({:.2}), k1 {:.4} ({:.4}), k2 {:.4} ({:.4})",
            c.fx(),
            t.fx(),
            c.fy(),
            t.fy(),
            c.cx(),
            t.cx(),
            c.cy(),
            t.cy(),
            d(c).k1,
            d(t).k1,
            d(c).k2,
            d(t).k2
        );
        assert!((c.fx() / t.fx() - 1.0).abs() < 0.005, "{name} fx");
        assert!((c.fy() / t.fy() - 1.0).abs() < 0.005, "{name} fy");
        // The calibration's own 1 σ here: about 2 px for the principal point, 0.35 % for f.
        assert!(
            (c.cx() - t.cx()).abs() < 3.0 && (c.cy() - t.cy()).abs() < 3.0,
            "{name} principal point"
        );
        assert!((d(c).k1 - d(t).k1).abs() < 0.02, "{name} k1");
    }
    let dt =
        (cal.rig.right_T_left().translation.vector - rig.right_T_left().translation.vector).norm();
    let dr = cal
        .rig
        .right_T_left()
        .rotation
        .angle_to(&rig.right_T_left().rotation)
        .to_degrees();
    eprintln!(
        "stereo: baseline {:.4} m (true {:.4}), translation error {:.2} mm, rotation error {:.3}°",
        cal.rig.baseline_m(),
        rig.baseline_m(),
        dt * 1e3,
        dr
    );
    assert!(dt < 0.002, "t_lr off by {dt} m");
    assert!(dr < 0.5, "R_lr off by {dr}°");
    assert!(cal.quality.left_rms_px < 0.5 && cal.quality.stereo_rms_px < 0.6);
    // The file round trip gives the same rig.
    let file = cal.file();
    let again = file.rig("rig.toml").expect("rig");
    assert_eq!(again.left().fx(), cal.rig.left().fx());
}

#[test]
fn too_few_views_or_unobservable_intrinsics_are_refused() {
    let mut board = Board::from_toml_str(BOARD, "board.toml").expect("board");
    let rig = truth();
    let poses = board_poses(&rig, board.size_m(), 6, 3).expect("poses");
    let few = views(&mut board, &rig, &poses);
    let e = calibrate_rig(&board, &few, (640, 480)).expect_err("6 views");
    assert!(e.to_string().contains("at least 10"), "{e}");
    // Twelve views, all facing the camera squarely at the same distance: focal length and
    // distance cannot be told apart.
    let flat: Vec<_> = (0..12)
        .map(|k| {
            let x = -0.15 + 0.3 * (k % 4) as f64 / 3.0;
            let y = -0.1 + 0.2 * (k / 4) as f64 / 2.0;
            nalgebra::Isometry3::from_parts(
                nalgebra::Translation3::new(x, y, 0.9),
                nalgebra::UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.0),
            )
        })
        .collect();
    let flat = views(&mut board, &rig, &flat);
    let e = calibrate_rig(&board, &flat, (640, 480)).expect_err("flat");
    assert!(e.to_string().contains("unobservable"), "{e}");
    let _ = Matrix3::<f64>::identity();
}

#[test]
fn bad_board_files_name_the_key() {
    for (edit, key) in [
        (("squares_y = 5", "squares_y = 6"), "squares_y"),
        (("squares_x = 7", "squares_x = 2"), "squares_x"),
        (
            ("marker_length_m = 0.037", "marker_length_m = 0.06"),
            "marker_length_m",
        ),
        (("kind = \"charuco\"", "kind = \"chessboard\""), "kind"),
        (
            ("dictionary = \"DICT_4X4_50\"", "dictionary = \"DICT_NOPE\""),
            "dictionary",
        ),
        (
            ("square_length_m = 0.05", "square_length_m = 0.05\nrows = 3"),
            "rows",
        ),
        (
            ("squares_x = 7", "squares_x = 29\nsquares_z = 1"),
            "squares_z",
        ),
    ] {
        let text = BOARD.replace(edit.0, edit.1);
        let e = Board::from_toml_str(&text, "board.toml").expect_err(key);
        assert!(
            e.to_string().contains(key) && e.to_string().starts_with("board.toml"),
            "{key}: {e}"
        );
    }
    let big = BOARD
        .replace("squares_x = 7", "squares_x = 15")
        .replace("squares_y = 5", "squares_y = 9");
    let e = Board::from_toml_str(&big, "board.toml").expect_err("too few markers");
    assert!(e.to_string().contains("needs"), "{e}");
}

/// The rendered board's corners where the rig's model puts them: detected ChArUco corners
/// against the projection of the true corners (the renderer's and the interpolation's truth,
/// before any calibration).
#[test]
fn rendered_board_corners_lie_at_their_projections() {
    let mut board = Board::from_toml_str(BOARD, "board.toml").expect("board");
    let rig = truth();
    let poses = board_poses(&rig, board.size_m(), 12, 21).expect("poses");
    let views = views(&mut board, &rig, &poses);
    let (w, h) = board.size_m();
    let (mut sq, mut n, mut radial) = (0.0, 0usize, 0.0);
    let mut mean = nalgebra::Vector2::<f64>::zeros();
    for (view, pose) in views.iter().zip(&poses) {
        let centre = rig
            .left()
            .project(&pose.translation.vector)
            .expect("in front");
        for (k, px) in &view.left {
            let c = board.corner(*k).expect("a corner");
            // OpenCV's board frame (top-left origin, y down) in the sheet's (centred, y up).
            let p_sheet = nalgebra::Point3::new(c.x - w / 2.0, h / 2.0 - c.y, 0.0);
            let truth = rig
                .left()
                .project(&(pose * p_sheet).coords)
                .expect("in front");
            sq += (px - truth).norm_squared();
            mean += px - truth;
            radial += (px - truth).dot(&(truth - centre).normalize());
            n += 1;
        }
    }
    let rms = (sq / n as f64).sqrt();
    let mean = mean / n as f64;
    eprintln!(
        "board corners: {n}, error against the projected truth RMS {rms:.3} px, mean ({:.3}, {:.3}) px, mean outward {:.3} px",
        mean.x,
        mean.y,
        radial / n as f64
    );
    // No bias (OpenCV 4.6's interpolation alone was +0.49 px in x and y: see Board::corners_in),
    // no scale error, and the scatter of a sub-pixel corner.
    assert!(mean.norm() < 0.05, "{mean:?}");
    assert!((radial / n as f64).abs() < 0.05);
    assert!(rms < 0.3, "{rms}");
}
