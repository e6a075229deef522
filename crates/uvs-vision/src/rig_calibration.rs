//! Stereo rig calibration from views of a ChArUco board (what a user does before anything
//! else): each camera's intrinsics and distortion (OpenCV's `calibrateCamera`, k1, k2, p1, p2
//! estimated, k3 fixed at 0), then the pair's extrinsics with the intrinsics fixed
//! (`stereoCalibrate`), from the board corners both images saw.

use nalgebra::{Matrix3, Vector2, Vector3};
use opencv::calib3d;
use opencv::core::{self, Mat, Point2f, Point3f, Size, TermCriteria, Vector};
use opencv::prelude::*;
use uvs_core::camera::{Distortion, PinholeCamera};
use uvs_core::stereo::StereoRig;

use crate::VisionError;
use crate::board::Board;
use crate::rig_file::{QualitySection, RigFile};

/// Fewest board corners a view of one camera must show to count.
pub const MIN_CORNERS: usize = 8;
/// Fewest views per camera, and views with the board in both images.
pub const MIN_VIEWS: usize = 10;
/// A focal length known to worse than this fraction (1 σ) is unobservable from the views.
const MAX_FOCAL_STD_FRACTION: f64 = 0.02;
/// A principal point known to worse than this (px, 1 σ) is unobservable.
const MAX_PRINCIPAL_STD_PX: f64 = 10.0;
/// Image cells (per side) for the coverage check, and the share that must hold a corner.
const COVERAGE_CELLS: usize = 4;
const MIN_COVERAGE: f64 = 0.6;

/// The board corners of one stereo view: `(corner id, pixel)` in each image.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BoardView {
    /// Left image.
    pub left: Vec<(usize, Vector2<f64>)>,
    /// Right image.
    pub right: Vec<(usize, Vector2<f64>)>,
}

/// The outcome.
#[derive(Debug, Clone)]
pub struct RigCalibration {
    /// The rig.
    pub rig: StereoRig,
    /// Its figures.
    pub quality: QualitySection,
    /// Doubts worth a warning (poor coverage of an image).
    pub warnings: Vec<String>,
    /// Share of the 4 × 4 image cells that hold a board corner, left and right.
    pub coverage: [f64; 2],
}

impl RigCalibration {
    /// The `RIG.toml` of it.
    pub fn file(&self) -> RigFile {
        RigFile::of(&self.rig, Some(self.quality.clone()))
    }
}

fn refuse(reason: String) -> VisionError {
    VisionError::Calibration { reason }
}

type Points = (Vector<Vector<Point3f>>, Vector<Vector<Point2f>>);

/// A view's board corners in one image: `(corner id, pixel)`.
type Corners = Vec<(usize, Vector2<f64>)>;

fn points(board: &Board, views: &[&Vec<(usize, Vector2<f64>)>]) -> Points {
    let mut object = Vector::<Vector<Point3f>>::new();
    let mut image = Vector::<Vector<Point2f>>::new();
    for view in views {
        let mut o = Vector::<Point3f>::new();
        let mut i = Vector::<Point2f>::new();
        for (k, px) in view.iter() {
            if let Some(p) = board.corner(*k) {
                o.push(Point3f::new(p.x as f32, p.y as f32, p.z as f32));
                i.push(Point2f::new(px.x as f32, px.y as f32));
            }
        }
        object.push(o);
        image.push(i);
    }
    (object, image)
}

fn criteria() -> Result<TermCriteria, VisionError> {
    Ok(TermCriteria::new(
        core::TermCriteria_COUNT + core::TermCriteria_EPS,
        100,
        1e-9,
    )?)
}

/// One camera's intrinsics from its views; the RMS reprojection error.
fn calibrate_camera(
    board: &Board,
    views: &[&Vec<(usize, Vector2<f64>)>],
    size: Size,
    name: &str,
) -> Result<(PinholeCamera, f64), VisionError> {
    if views.len() < MIN_VIEWS {
        return Err(refuse(format!(
            "{name} camera: the board was seen (with at least {MIN_CORNERS} corners) in {} views, \
             at least {MIN_VIEWS} are needed",
            views.len()
        )));
    }
    let (object, image) = points(board, views);
    let mut k = Mat::default();
    let mut d = Mat::default();
    let (mut rvecs, mut tvecs) = (Vector::<Mat>::new(), Vector::<Mat>::new());
    let (mut std_in, mut std_ex, mut per_view) = (Mat::default(), Mat::default(), Mat::default());
    let rms = calib3d::calibrate_camera_extended(
        &object,
        &image,
        size,
        &mut k,
        &mut d,
        &mut rvecs,
        &mut tvecs,
        &mut std_in,
        &mut std_ex,
        &mut per_view,
        calib3d::CALIB_FIX_K3,
        criteria()?,
    )?;
    let at = |m: &Mat, r: i32, c: i32| -> Result<f64, VisionError> { Ok(*m.at_2d::<f64>(r, c)?) };
    let (fx, fy, cx, cy) = (at(&k, 0, 0)?, at(&k, 1, 1)?, at(&k, 0, 2)?, at(&k, 1, 2)?);
    let std = |i: i32| -> Result<f64, VisionError> { Ok(*std_in.at_2d::<f64>(i, 0)?) };
    let (sfx, sfy, scx, scy) = (std(0)?, std(1)?, std(2)?, std(3)?);
    if !(sfx.is_finite() && sfy.is_finite() && scx.is_finite() && scy.is_finite())
        || sfx > MAX_FOCAL_STD_FRACTION * fx
        || sfy > MAX_FOCAL_STD_FRACTION * fy
        || scx > MAX_PRINCIPAL_STD_PX
        || scy > MAX_PRINCIPAL_STD_PX
    {
        return Err(refuse(format!(
            "{name} camera: the views leave the intrinsics unobservable (1 σ: fx {sfx:.1} px, \
             cx {scx:.1} px, cy {scy:.1} px); tilt the board in several directions and show \
             it at several distances"
        )));
    }
    let flat: Vec<f64> = (0..d.total() as i32)
        .map(|i| d.at::<f64>(i).copied().unwrap_or(0.0))
        .collect();
    let coeff = |i: usize| flat.get(i).copied().unwrap_or(0.0);
    let camera = PinholeCamera::new(fx, fy, cx, cy, size.width as u32, size.height as u32)
        .and_then(|c| {
            c.with_distortion(Distortion {
                k1: coeff(0),
                k2: coeff(1),
                p1: coeff(2),
                p2: coeff(3),
                k3: coeff(4),
            })
        })
        .map_err(|e| refuse(format!("{name} camera: {e}")))?;
    Ok((camera, rms))
}

fn coverage(views: &[&Vec<(usize, Vector2<f64>)>], size: (u32, u32)) -> f64 {
    let mut cells = [false; COVERAGE_CELLS * COVERAGE_CELLS];
    for view in views {
        for (_, p) in view.iter() {
            let cx = ((p.x / f64::from(size.0)) * COVERAGE_CELLS as f64) as usize;
            let cy = ((p.y / f64::from(size.1)) * COVERAGE_CELLS as f64) as usize;
            if cx < COVERAGE_CELLS && cy < COVERAGE_CELLS {
                cells[cy * COVERAGE_CELLS + cx] = true;
            }
        }
    }
    cells.iter().filter(|c| **c).count() as f64 / cells.len() as f64
}

fn to_cv(camera: &PinholeCamera) -> Result<(Mat, Mat), VisionError> {
    let k = Mat::from_slice_2d(&[
        [camera.fx(), 0.0, camera.cx()],
        [0.0, camera.fy(), camera.cy()],
        [0.0, 0.0, 1.0],
    ])?;
    let d = camera.distortion().copied().unwrap_or_default();
    let d = Mat::from_slice_2d(&[[d.k1, d.k2, d.p1, d.p2, d.k3]])?;
    Ok((k, d))
}

/// Calibrate the rig whose images are `size` (width, height px) from `views` of `board`.
///
/// # Errors
/// [`VisionError::Calibration`] saying why: too few views of a camera, too few views with the
/// board in both images, intrinsics the views leave unobservable; OpenCV.
pub fn calibrate_rig(
    board: &Board,
    views: &[BoardView],
    size: (u32, u32),
) -> Result<RigCalibration, VisionError> {
    let cv_size = Size::new(size.0 as i32, size.1 as i32);
    let enough = |v: &&Vec<(usize, Vector2<f64>)>| v.len() >= MIN_CORNERS;
    let left_views: Vec<&Vec<_>> = views.iter().map(|v| &v.left).filter(enough).collect();
    let right_views: Vec<&Vec<_>> = views.iter().map(|v| &v.right).filter(enough).collect();
    // Views with the board in both images: the corners both saw.
    let mut both: Vec<(Corners, Corners)> = Vec::new();
    for v in views {
        let (l, r): (Vec<_>, Vec<_>) = v
            .left
            .iter()
            .filter_map(|(k, p)| {
                v.right
                    .iter()
                    .find(|(j, _)| j == k)
                    .map(|(_, q)| ((*k, *p), (*k, *q)))
            })
            .unzip();
        if l.len() >= MIN_CORNERS {
            both.push((l, r));
        }
    }
    if both.len() < MIN_VIEWS {
        return Err(refuse(format!(
            "the board was seen in both images (with at least {MIN_CORNERS} common corners) in \
             {} of {} views, at least {MIN_VIEWS} are needed",
            both.len(),
            views.len()
        )));
    }
    let (left, left_rms) = calibrate_camera(board, &left_views, cv_size, "left")?;
    let (right, right_rms) = calibrate_camera(board, &right_views, cv_size, "right")?;
    let (object, image_left) = points(board, &both.iter().map(|(l, _)| l).collect::<Vec<_>>());
    let (_, image_right) = points(board, &both.iter().map(|(_, r)| r).collect::<Vec<_>>());
    let (mut k1, mut d1) = to_cv(&left)?;
    let (mut k2, mut d2) = to_cv(&right)?;
    let (mut r, mut t, mut e, mut f) = (
        Mat::default(),
        Mat::default(),
        Mat::default(),
        Mat::default(),
    );
    let stereo_rms = calib3d::stereo_calibrate(
        &object,
        &image_left,
        &image_right,
        &mut k1,
        &mut d1,
        &mut k2,
        &mut d2,
        cv_size,
        &mut r,
        &mut t,
        &mut e,
        &mut f,
        calib3d::CALIB_FIX_INTRINSIC,
        criteria()?,
    )?;
    let rot = Matrix3::from_fn(|i, j| {
        r.at_2d::<f64>(i as i32, j as i32)
            .copied()
            .unwrap_or(f64::NAN)
    });
    let trans = Vector3::from_fn(|i, _| t.at::<f64>(i as i32).copied().unwrap_or(f64::NAN));
    let rig = StereoRig::new(left, right, rot, trans)
        .map_err(|e| refuse(format!("stereo extrinsics: {e}")))?;
    let coverage = [coverage(&left_views, size), coverage(&right_views, size)];
    let mut warnings = Vec::new();
    for (name, c) in [("left", coverage[0]), ("right", coverage[1])] {
        if c < MIN_COVERAGE {
            warnings.push(format!(
                "{name} camera: board corners in {:.0} % of the image's 4 × 4 cells; the \
                 distortion is extrapolated elsewhere (show the board near the corners too)",
                100.0 * c
            ));
        }
    }
    Ok(RigCalibration {
        rig,
        quality: QualitySection {
            left_rms_px: left_rms,
            right_rms_px: right_rms,
            stereo_rms_px: stereo_rms,
            views: both.len(),
        },
        warnings,
        coverage,
    })
}

/// Poses of a board of `board_size_m` (width, height) for synthetic views: `count` from
/// `seed`, in front of the left camera of `rig` at one to two times the distance where the
/// board spans 90 % of the image's height, spread over the image, tilted up to 34° about
/// every axis (board frame: centred, x along its width, y up its height, z out of the paper,
/// towards the camera).
///
/// # Errors
/// OpenCV (its random numbers).
pub fn board_poses(
    rig: &StereoRig,
    board_size_m: (f64, f64),
    count: usize,
    seed: u64,
) -> Result<Vec<nalgebra::Isometry3<f64>>, VisionError> {
    use nalgebra::{Isometry3, Translation3, UnitQuaternion};
    let mut rng = core::RNG::new(seed)?;
    let mut uniform = |lo: f64, hi: f64| -> Result<f64, VisionError> {
        Ok(lo + (hi - lo) * rng.uniform_f64(0.0, 1.0)?)
    };
    let (fx, cx, cy) = (rig.left().fx(), rig.left().cx(), rig.left().cy());
    let (width, height) = (
        f64::from(rig.left().width()),
        f64::from(rig.left().height()),
    );
    let half_diagonal = 0.5 * board_size_m.0.hypot(board_size_m.1);
    let mut out = Vec::with_capacity(count);
    for _ in 0..count {
        // Near enough that a square spans 20+ px, far enough that the board fits the image.
        let near = half_diagonal * fx / (0.45 * height);
        let z = uniform(near, 2.0 * near)?;
        let margin = half_diagonal * fx / z;
        let u = uniform(margin, (width - margin).max(margin))?;
        let v = uniform(
            margin.min(0.5 * height),
            (height - margin).max(0.5 * height),
        )?;
        let centre = Vector3::new((u - cx) * z / fx, (v - cy) * z / fx, z);
        let facing = UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.0);
        let tilt = UnitQuaternion::from_euler_angles(
            uniform(-0.6, 0.6)?,
            uniform(-0.6, 0.6)?,
            uniform(-0.5, 0.5)?,
        );
        out.push(Isometry3::from_parts(
            Translation3::from(centre),
            facing * tilt,
        ));
    }
    Ok(out)
}

/// Synthetic stereo views of `board` at `poses` (left-camera frame, as [`board_poses`] makes
/// them) as `rig` would see it: the renderer with the rig's own distortion, blur and sensor
/// noise, each pair of images the same instant. For trying the calibration without cameras, and
/// for testing it against a known rig.
///
/// # Errors
/// OpenCV; a bad render setting.
pub fn render_board_views(
    board: &mut Board,
    rig: &StereoRig,
    poses: &[nalgebra::Isometry3<f64>],
    seed: u64,
) -> Result<Vec<(Mat, Mat)>, VisionError> {
    use crate::render::{CameraRenderer, RenderSettings, SheetInView};
    let settings = RenderSettings {
        seed,
        exposure_s: 0.0,
        ..RenderSettings::default()
    };
    let dictionary = || crate::Dictionary::by_name(&board.spec().dictionary);
    let mut left = CameraRenderer::new(*rig.left(), dictionary()?, settings)?;
    let mut right = CameraRenderer::new(
        *rig.right(),
        dictionary()?,
        RenderSettings {
            seed: seed.wrapping_add(1),
            ..settings
        },
    )?;
    // 60 px a square: sharper than any view needs; the renderer picks smaller levels.
    let image = board.image(60)?;
    let (sheet_l, sheet_r) = (left.add_sheet(&image)?, right.add_sheet(&image)?);
    let (w, h) = board.size_m();
    let mut out = Vec::with_capacity(poses.len());
    for pose in poses {
        let sheet = |s, p| SheetInView {
            sheet: s,
            width_m: w,
            height_m: h,
            cam_T_sheet: p,
        };
        let l = left
            .render_with_sheets(&[], &[sheet(sheet_l, *pose)], &[])?
            .try_clone()?;
        let r = right
            .render_with_sheets(&[], &[sheet(sheet_r, rig.right_T_left() * pose)], &[])?
            .try_clone()?;
        out.push((l, r));
    }
    Ok(out)
}

/// The board corners of one stereo pair of images: markers detected, then the corners
/// interpolated and refined, in each image.
///
/// # Errors
/// OpenCV.
pub fn board_view(
    board: &Board,
    detector: &mut crate::MarkerDetector,
    left: &Mat,
    right: &Mat,
) -> Result<BoardView, VisionError> {
    let l = detector.detect(left)?;
    let r = detector.detect(right)?;
    Ok(BoardView {
        left: board.corners_in(left, &l)?,
        right: board.corners_in(right, &r)?,
    })
}
