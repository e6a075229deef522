//! The renderer and the detector against the projected truth: markers at known poses, drawn
//! through the camera model (distortion included), found by OpenCV's ArUco detector.
//!
//! Two truths, kept apart: the renderer's (the printed square's edges in the image lie where
//! the camera model projects them: a sub-pixel profile across each edge, independent of any
//! detector), and the detector's (its corners against the projected corners, on those images).

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector2, Vector3};
use opencv::core::Mat;
use opencv::prelude::*;
use uvs_core::camera::{Distortion, PinholeCamera};
use uvs_core::robot::Capsule;
use uvs_vision::render::{CameraRenderer, MarkerInView, Occluder, RenderSettings};
use uvs_vision::{DetectorSettings, Dictionary, MarkerDetector, VisionError};

fn camera() -> PinholeCamera {
    PinholeCamera::from_hfov(640, 480, 60f64.to_radians())
        .expect("camera")
        .with_distortion(Distortion {
            k1: -0.12,
            k2: 0.05,
            p1: 0.001,
            p2: -0.0005,
            k3: 0.0,
        })
        .expect("distortion")
}

fn renderer(settings: RenderSettings) -> CameraRenderer {
    CameraRenderer::new(
        camera(),
        Dictionary::by_name("DICT_4X4_50").expect("dict"),
        settings,
    )
    .expect("renderer")
}

fn detector() -> MarkerDetector {
    MarkerDetector::new("DICT_4X4_50", DetectorSettings::default()).expect("detector")
}

/// A marker at `(x, y, z)` in the camera frame facing the camera, turned by `yaw` about the
/// vertical and `tilt` about the horizontal (rad), rolled by `roll`.
fn facing(x: f64, y: f64, z: f64, tilt: f64, yaw: f64, roll: f64) -> Isometry3<f64> {
    let face_camera = UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.0);
    let turn = UnitQuaternion::from_euler_angles(tilt, yaw, roll);
    Isometry3::from_parts(Translation3::new(x, y, z), face_camera * turn)
}

fn still(id: i32, side_m: f64, pose: Isometry3<f64>) -> MarkerInView {
    MarkerInView {
        id,
        side_m,
        cam_T_marker_start: pose,
        cam_T_marker_end: pose,
    }
}

/// A point of the black square (marker frame, m) at `(sx, sy)` in units of the half side.
fn square_point(side: f64, pose: &Isometry3<f64>, sx: f64, sy: f64) -> Vector3<f64> {
    (pose * Point3::new(0.5 * side * sx, 0.5 * side * sy, 0.0)).coords
}

/// Bilinear sample of an 8-bit image (OpenCV's convention: pixel centres at integers).
fn sample(img: &Mat, p: &Vector2<f64>) -> f64 {
    let (x0, y0) = (p.x.floor(), p.y.floor());
    let (fx, fy) = (p.x - x0, p.y - y0);
    let at = |x: f64, y: f64| -> f64 {
        let row = img.at_row::<u8>(y as i32).expect("row");
        f64::from(row[x as usize])
    };
    (1.0 - fy) * ((1.0 - fx) * at(x0, y0) + fx * at(x0 + 1.0, y0))
        + fy * ((1.0 - fx) * at(x0, y0 + 1.0) + fx * at(x0 + 1.0, y0 + 1.0))
}

/// Sub-pixel position of the black square's edges in the image against their projection: at
/// points along each edge (away from the corners), the intensity profile across the edge's
/// image (normal from the projections of its neighbours) crosses halfway between paper and ink
/// at some offset from the projected edge point. Returns the offsets (px).
fn edge_offsets(img: &Mat, cam: &PinholeCamera, side: f64, pose: &Isometry3<f64>) -> Vec<f64> {
    let mut out = Vec::new();
    let centre = cam
        .project(&square_point(side, pose, 0.0, 0.0))
        .expect("in view");
    for edge in 0..4 {
        for k in 0..7 {
            let s = -0.6 + 1.2 * k as f64 / 6.0;
            let at = |t: f64| -> (f64, f64) {
                match edge {
                    0 => (t, 1.0),
                    1 => (1.0, t),
                    2 => (t, -1.0),
                    _ => (-1.0, t),
                }
            };
            let (a, b) = at(s);
            let p = cam
                .project(&square_point(side, pose, a, b))
                .expect("in view");
            let (a1, b1) = at(s + 0.01);
            let q = cam
                .project(&square_point(side, pose, a1, b1))
                .expect("in view");
            let d = (q - p).normalize();
            let mut n = Vector2::new(-d.y, d.x);
            if n.dot(&(centre - p)) < 0.0 {
                n = -n; // inwards, towards the ink
            }
            let ts: Vec<f64> = (0..=120)
                .map(|i| -3.0 + 6.0 * f64::from(i) / 120.0)
                .collect();
            let vals: Vec<f64> = ts.iter().map(|t| sample(img, &(p + n * *t))).collect();
            let paper = vals[..15].iter().sum::<f64>() / 15.0;
            let ink = vals[vals.len() - 15..].iter().sum::<f64>() / 15.0;
            let half = 0.5 * (paper + ink);
            let Some(i) = vals.iter().position(|v| *v < half) else {
                continue;
            };
            let t =
                ts[i - 1] + (ts[i] - ts[i - 1]) * (vals[i - 1] - half) / (vals[i - 1] - vals[i]);
            out.push(t);
        }
    }
    out
}

/// The renderer's truth: every edge of the printed square is where the camera model (its
/// distortion included) projects it, to a few hundredths of a pixel, over tilted and turned
/// markers across the image. Independent of any detector.
#[test]
fn rendered_edges_lie_where_the_camera_model_projects_them() {
    let cam = camera();
    let settings = RenderSettings {
        noise_sigma: 0.0,
        ..RenderSettings::default()
    };
    let mut r = renderer(settings);
    let mut all = Vec::new();
    for (x, y, z, tilt, yaw, roll) in [
        (0.0, 0.0, 0.6, 0.0, 0.0, 0.2),
        (-0.25, 0.15, 0.9, 0.3, 0.2, -0.4),
        (0.3, -0.2, 0.8, -0.4, -0.3, 1.0),
        (0.25, 0.2, 0.7, 0.6, 0.1, 2.5),
    ] {
        let pose = facing(x, y, z, tilt, yaw, roll);
        let img = r.render(&[still(3, 0.08, pose)], &[]).expect("render");
        let offsets = edge_offsets(img, &cam, 0.08, &pose);
        assert!(offsets.len() >= 24, "{offsets:?}");
        all.extend(offsets);
    }
    let mean = all.iter().sum::<f64>() / all.len() as f64;
    let worst = all.iter().map(|o| o.abs()).fold(0.0, f64::max);
    eprintln!(
        "rendered edges against the model: {} profiles, mean offset {mean:+.4} px, worst {worst:.4} px",
        all.len()
    );
    assert!(
        mean.abs() < 0.02 && worst < 0.15,
        "mean {mean}, worst {worst}"
    );
}

/// The detector's accuracy on rendered frames: 64 poses from 0.8 to 2.4 m, turned up to 60°
/// from the camera, across the image; corner error against the projected truth. Also the
/// record of how it depends on distance and angle (printed; the README quotes it).
#[test]
fn detected_corners_against_the_projected_truth() {
    let cam = camera();
    let mut r = renderer(RenderSettings::default());
    let mut det = detector();
    let side = 0.08;
    let mut rows = Vec::new();
    let mut found_count = 0;
    let mut tried = 0;
    for (i, z) in [0.8, 1.2, 1.6, 2.0].into_iter().enumerate() {
        for (j, angle_deg) in [0.0f64, 20.0, 40.0, 60.0].into_iter().enumerate() {
            for k in 0..4 {
                let x = (-0.3 + 0.2 * k as f64) * z / 1.5;
                let y = (0.15 - 0.1 * ((i + j + k) % 4) as f64) * z / 1.5;
                let a = angle_deg.to_radians();
                let pose = facing(x, y, z, a * 0.6, a * 0.8, 0.3 * k as f64);
                let id = (i * 16 + j * 4 + k) as i32 % 50;
                tried += 1;
                let img = r.render(&[still(id, side, pose)], &[]).expect("render");
                let found = det.detect(img).expect("detect");
                let Some(d) = found.iter().find(|d| d.id == id) else {
                    continue;
                };
                found_count += 1;
                assert_eq!(found.len(), 1, "a single marker: {found:?}");
                for c in 0..4 {
                    let (sx, sy) = [(-1.0, 1.0), (1.0, 1.0), (1.0, -1.0), (-1.0, -1.0)][c];
                    let truth = cam
                        .project(&square_point(side, &pose, sx, sy))
                        .expect("in front");
                    rows.push((z, angle_deg, (d.corners[c] - truth).norm()));
                }
            }
        }
    }
    let rms = |v: &[f64]| (v.iter().map(|e| e * e).sum::<f64>() / v.len().max(1) as f64).sqrt();
    let p95 = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[((v.len() as f64 * 0.95) as usize).min(v.len() - 1)]
    };
    let mut errors: Vec<f64> = rows.iter().map(|r| r.2).collect();
    eprintln!(
        "detection on rendered frames: {found_count}/{tried} markers found; corner error RMS {:.3} px, p95 {:.3} px",
        rms(&errors),
        p95(&mut errors.clone())
    );
    for z in [0.8, 1.2, 1.6, 2.0] {
        let mut v: Vec<f64> = rows.iter().filter(|r| r.0 == z).map(|r| r.2).collect();
        eprintln!(
            "  at {z:.1} m ({:.0} px side): RMS {:.3}, p95 {:.3} px",
            cam.fx() * side / z,
            rms(&v),
            p95(&mut v)
        );
    }
    for a in [0.0, 20.0, 40.0, 60.0] {
        let mut v: Vec<f64> = rows.iter().filter(|r| r.1 == a).map(|r| r.2).collect();
        eprintln!(
            "  turned {a:.0}°: RMS {:.3}, p95 {:.3} px",
            rms(&v),
            p95(&mut v)
        );
    }
    assert!(
        found_count * 10 >= tried * 9,
        "{found_count} of {tried} found"
    );
    assert!(rms(&errors) < 0.4, "RMS {}", rms(&errors));
    assert!(p95(&mut errors) < 0.7);
}

/// What hides a marker hides it; a marker seen from behind is not drawn; a marker moving during
/// the exposure is blurred along its motion and found near its mid-exposure pose.
#[test]
fn occluders_backs_and_motion_blur() {
    let cam = camera();
    let mut r = renderer(RenderSettings::default());
    let mut det = detector();
    let pose = facing(0.0, 0.0, 1.0, 0.2, 0.1, 0.0);
    let marker = still(5, 0.08, pose);
    assert_eq!(
        det.detect(r.render(&[marker], &[]).expect("render"))
            .expect("detect")
            .len(),
        1
    );
    // A forearm between the camera and the marker.
    let arm = Occluder {
        capsule: Capsule {
            a: Vector3::new(-0.2, 0.0, 0.6),
            b: Vector3::new(0.2, 0.0, 0.6),
            radius: 0.04,
        },
        grey: 120,
        order_depth_m: None,
    };
    assert!(
        det.detect(r.render(&[marker], &[arm]).expect("render"))
            .expect("detect")
            .is_empty()
    );
    // The same capsule behind the marker (farther away) does not hide it.
    let behind = Occluder {
        capsule: Capsule {
            a: Vector3::new(-0.2, 0.0, 1.3),
            b: Vector3::new(0.2, 0.0, 1.3),
            radius: 0.04,
        },
        ..arm
    };
    assert_eq!(
        det.detect(r.render(&[marker], &[behind]).expect("render"))
            .expect("detect")
            .len(),
        1
    );
    // Seen from behind (turned away): the paper's back.
    let away = facing(0.0, 0.0, 1.0, 0.0, std::f64::consts::PI, 0.0);
    assert!(
        det.detect(r.render(&[still(5, 0.08, away)], &[]).expect("render"))
            .expect("detect")
            .is_empty()
    );
    // 0.5 m/s sideways during an 8 ms exposure: 4 mm, about 2 px of motion blur.
    let end = Isometry3::from_parts(
        Translation3::from(pose.translation.vector + Vector3::new(0.004, 0.0, 0.0)),
        pose.rotation,
    );
    let moving = MarkerInView {
        cam_T_marker_end: end,
        ..marker
    };
    let found = det
        .detect(r.render(&[moving], &[]).expect("render"))
        .expect("detect");
    assert_eq!(found.len(), 1, "a blurred marker is still found");
    let mid = pose.lerp_slerp(&end, 0.5);
    for (c, (sx, sy)) in
        found[0]
            .corners
            .iter()
            .zip([(-1.0, 1.0), (1.0, 1.0), (1.0, -1.0), (-1.0, -1.0)])
    {
        let truth = cam
            .project(&square_point(0.08, &mid, sx, sy))
            .expect("in front");
        assert!((c - truth).norm() < 1.0, "{c:?} vs {truth:?}");
    }
    // The blur is real: the image differs from the still marker's.
    let still_img = r
        .render(&[marker], &[])
        .expect("render")
        .try_clone()
        .expect("clone");
    let blurred = r.render(&[moving], &[]).expect("render");
    let mut diff = Mat::default();
    opencv::core::absdiff(&still_img, blurred, &mut diff).expect("absdiff");
    let changed = opencv::core::count_non_zero(&diff).expect("count");
    assert!(changed > 200, "{changed} pixels changed");
}

#[test]
fn bad_input_is_an_error_naming_it() {
    let e = MarkerDetector::new("DICT_9X9_1", DetectorSettings::default()).expect_err("unknown");
    assert!(matches!(e, VisionError::UnknownDictionary { .. }), "{e}");
    assert!(
        e.to_string().contains("DICT_9X9_1") && e.to_string().contains("DICT_4X4_50"),
        "{e}"
    );
    let e = MarkerDetector::new(
        "DICT_4X4_50",
        DetectorSettings {
            adaptive_thresh_win_size_min: 1,
            ..DetectorSettings::default()
        },
    )
    .expect_err("bad setting");
    assert!(
        e.to_string().contains("adaptive_thresh_win_size_min"),
        "{e}"
    );
    let float = Mat::new_rows_cols_with_default(
        10,
        10,
        opencv::core::CV_32FC1,
        opencv::core::Scalar::all(0.0),
    )
    .expect("mat");
    let e = detector().detect(&float).expect_err("float image");
    assert!(e.to_string().contains("8-bit"), "{e}");
    let e = detector().detect(&Mat::default()).expect_err("empty");
    assert!(e.to_string().contains("empty"), "{e}");
    let mut r = renderer(RenderSettings::default());
    let e = r
        .render(
            &[still(77, 0.08, facing(0.0, 0.0, 1.0, 0.0, 0.0, 0.0))],
            &[],
        )
        .expect_err("id outside DICT_4X4_50");
    assert!(e.to_string().contains("marker id"), "{e}");
    assert!(
        RenderSettings {
            noise_sigma: -1.0,
            ..RenderSettings::default()
        }
        .validate()
        .is_err()
    );
}

/// The tracking detector on a stream: the corners it finds around the last detections equal the
/// whole-image search's, a marker that enters is found by the next full search, and a marker
/// that goes missing sends it back to the whole image.
#[test]
fn tracking_detection_equals_full_detection_on_a_stream() {
    use uvs_vision::TrackingDetector;
    let mut r = renderer(RenderSettings::default());
    let mut full = detector();
    let mut tracking = TrackingDetector::new(detector(), 10).expect("tracking");
    let mut worst: f64 = 0.0;
    let mut first_seen_late = None;
    for k in 0..40 {
        let t = k as f64 / 30.0;
        let mut markers = vec![
            still(
                1,
                0.08,
                facing(-0.2 + 0.3 * t, 0.05, 1.4, 0.2, 0.1 * t, 0.0),
            ),
            still(2, 0.07, facing(0.25, -0.1 + 0.1 * t, 1.7, -0.3, 0.0, 0.5)),
        ];
        if k >= 13 {
            markers.push(still(3, 0.08, facing(0.0, 0.2, 1.2, 0.0, 0.0, 0.3)));
        }
        if (20..23).contains(&k) {
            markers.remove(0); // marker 1 hidden for three frames
        }
        let img = r
            .render(&markers, &[])
            .expect("render")
            .try_clone()
            .expect("clone");
        let a = full.detect(&img).expect("full");
        let b = tracking.detect(&img).expect("tracking");
        if k >= 13 && b.iter().any(|d| d.id == 3) && first_seen_late.is_none() {
            first_seen_late = Some(k - 13);
        }
        for d in &b {
            let twin = a
                .iter()
                .find(|x| x.id == d.id)
                .expect("a tracked marker is a real one");
            for (p, q) in d.corners.iter().zip(&twin.corners) {
                worst = worst.max((p - q).norm());
            }
        }
        // Everything the full search finds, tracking finds too, but a newcomer before the next
        // full search (frames 0, 10, 20, 30) and a marker back from hiding (found at once: the
        // miss triggered a full search).
        let missing: Vec<i32> = a
            .iter()
            .filter(|x| !b.iter().any(|d| d.id == x.id))
            .map(|x| x.id)
            .collect();
        if !(13..20).contains(&k) {
            assert!(missing.is_empty(), "frame {k}: {missing:?} not tracked");
        } else {
            assert!(missing.iter().all(|id| *id == 3), "frame {k}: {missing:?}");
        }
    }
    eprintln!(
        "tracking vs full detection: worst corner difference {worst:.4} px; newcomer found {first_seen_late:?} frames late"
    );
    assert!(worst < 0.05, "{worst}");
    assert_eq!(
        first_seen_late,
        Some(20 - 13),
        "found at the full search of frame 20"
    );
}
