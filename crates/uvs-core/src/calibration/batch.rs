//! Batch calibration of recorded data: every pair at once, like OpenCV's hand-eye functions.
//!
//! Two entry points:
//! - [`calibrate_extrinsics`]: marker points given in the base frame (N × 3) with their pixels in
//!   the left and right images (N × 2 each). This is the shape of the Python API
//!   `uvs.calibrate_extrinsics(rig, p_base, x_left, x_right, method="ml"|"svd")
//!   -> (base_T_cam 4×4, report)`: `method` maps onto [`Method`], the 4×4 is
//!   `report.estimate.base_T_cam.to_homogeneous()`.
//! - [`calibrate_extrinsics_from_pairs`]: flange poses with the observed corners
//!   ([`CalibrationPair`]) and the marker model (points in the flange frame), which also allows
//!   the marker's offset on the flange to be estimated.
//!
//! Outcomes (too few points, degenerate geometry, not converged) are the report's
//! [`FitStatus`]; only malformed input is an error. These functions allocate their buffers
//! (they are not on the control path); the online calibrator reuses its own.

use nalgebra::{Isometry3, Vector2, Vector3};

use super::CalibrationError;
use super::marker::{CornerObservation, MarkerModel};
use super::pairs::{CalibrationPair, Conditioning, PairSetConfig, pair_conditioning, spreads};
use super::solver::{
    self, CalibrationEstimate, FitStatus, PairCorners, PointCorners, Scratch, SolverConfig,
    TimeWindow,
};
use crate::stereo::StereoRig;

use super::solver::Method;

/// Result of a batch calibration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CalibrationReport {
    /// How the estimation ended; an estimate exists for [`FitStatus::Converged`],
    /// [`FitStatus::MaxIterations`] and [`FitStatus::ClosedForm`].
    pub status: FitStatus,
    /// The estimate, if any.
    pub estimate: Option<CalibrationEstimate>,
    /// Conditioning of the input. `well_conditioned` applies the thresholds of
    /// [`PairSetConfig::default`] (for points given in base, `min_pairs` counts points and the
    /// orientation spread does not apply; for pairs, it applies only when the offset is
    /// estimated).
    pub conditioning: Conditioning,
    /// Points (corners) left out because they could not be triangulated.
    pub points_rejected: usize,
}

/// `base_T_cam` from marker points given in the base frame (`p_base`, m) and their measured
/// pixels in the left and right images (`x_left`, `x_right`, px, raw/distorted), all of the same
/// length. `method` chooses the SVD estimate alone or its maximum-likelihood refinement (see
/// [`crate::calibration::solver`]); `config.estimate_offset` does not apply (there is no flange).
///
/// # Errors
/// [`CalibrationError::LengthMismatch`], [`CalibrationError::NonFinite`] naming the first
/// non-finite coordinate, [`CalibrationError::InvalidSetting`] for a bad `config`.
pub fn calibrate_extrinsics(
    rig: &StereoRig,
    p_base: &[Vector3<f64>],
    x_left: &[Vector2<f64>],
    x_right: &[Vector2<f64>],
    method: Method,
    config: &SolverConfig,
) -> Result<CalibrationReport, CalibrationError> {
    config.validate()?;
    for (what, len) in [("x_left", x_left.len()), ("x_right", x_right.len())] {
        if len != p_base.len() {
            return Err(CalibrationError::LengthMismatch {
                what,
                got: len,
                expected: p_base.len(),
            });
        }
    }
    check_finite("p_base", p_base.iter().map(|p| p.as_slice()))?;
    check_finite("x_left", x_left.iter().map(|p| p.as_slice()))?;
    check_finite("x_right", x_right.iter().map(|p| p.as_slice()))?;

    let mut obs = Vec::with_capacity(p_base.len());
    let mut usable = Vec::with_capacity(p_base.len());
    let mut points_rejected = 0;
    for ((p, l), r) in p_base.iter().zip(x_left).zip(x_right) {
        match rig.triangulate(l, r, config.pixel_sigma_px) {
            Ok(point) => {
                obs.push(Some(CornerObservation {
                    pixels: crate::stereo::StereoPixels {
                        left: *l,
                        right: *r,
                    },
                    p_cam: point.p,
                    cov_cam: point.cov,
                }));
                usable.push(*p);
            }
            Err(_) => {
                obs.push(None);
                points_rejected += 1;
            }
        }
    }
    let defaults = PairSetConfig::default();
    let spread_m = spreads(&usable);
    let conditioning = Conditioning {
        pairs: usable.len(),
        spread_m,
        rotation_spread_rad: 0.0,
        well_conditioned: usable.len() >= defaults.min_pairs && spread_m.z >= defaults.min_spread_m,
    };
    let src = PointCorners {
        identity: Isometry3::identity(),
        p_base,
        obs: &obs,
    };
    let mut scratch = Scratch::with_capacity(p_base.len());
    Ok(report(
        solver::estimate(rig, &src, method, config, &conditioning, &mut scratch),
        conditioning,
        points_rejected,
    ))
}

/// `base_T_cam` (and, with `config.estimate_offset`, the marker offset in the flange frame)
/// from calibration pairs: flange poses with the corners of `marker` observed in each. The
/// conditioning is that of the marker centres, as in [`crate::calibration::PairSet`].
///
/// # Errors
/// [`CalibrationError::CornerOutsideMarker`] if a pair has a corner the marker does not,
/// [`CalibrationError::InvalidSetting`] for a bad `config`.
pub fn calibrate_extrinsics_from_pairs(
    rig: &StereoRig,
    marker: &MarkerModel,
    pairs: &[CalibrationPair],
    method: Method,
    config: &SolverConfig,
) -> Result<CalibrationReport, CalibrationError> {
    config.validate()?;
    for pair in pairs {
        let end = pair.observation().highest_corner_end();
        if end > marker.len() {
            return Err(CalibrationError::CornerOutsideMarker {
                index: end - 1,
                count: marker.len(),
            });
        }
    }
    let centre = marker.centre_flange();
    let with_corners = || pairs.iter().filter(|p| p.observation().corner_count() > 0);
    let positions: Vec<Vector3<f64>> = with_corners()
        .map(|p| super::pairs::marker_position(p.base_T_flange(), &centre))
        .collect();
    let defaults = PairSetConfig {
        min_rotation_spread_rad: if config.estimate_offset {
            PairSetConfig::default().min_rotation_spread_rad
        } else {
            0.0
        },
        ..PairSetConfig::default()
    };
    let conditioning = pair_conditioning(
        &defaults,
        &positions,
        with_corners().map(|p| p.base_T_flange().rotation),
    );
    let src = PairCorners {
        pairs,
        marker,
        window: TimeWindow::All,
    };
    let corners: usize = pairs.iter().map(|p| p.observation().corner_count()).sum();
    let rejected: usize = pairs
        .iter()
        .map(|p| p.observation().rejected_corners())
        .sum();
    let mut scratch = Scratch::with_capacity(corners);
    Ok(report(
        solver::estimate(rig, &src, method, config, &conditioning, &mut scratch),
        conditioning,
        rejected,
    ))
}

fn report(
    result: Result<CalibrationEstimate, FitStatus>,
    conditioning: Conditioning,
    points_rejected: usize,
) -> CalibrationReport {
    match result {
        Ok(estimate) => CalibrationReport {
            status: estimate.status,
            estimate: Some(estimate),
            conditioning,
            points_rejected,
        },
        Err(status) => CalibrationReport {
            status,
            estimate: None,
            conditioning,
            points_rejected,
        },
    }
}

fn check_finite<'a>(
    what: &'static str,
    rows: impl Iterator<Item = &'a [f64]>,
) -> Result<(), CalibrationError> {
    for (index, row) in rows.enumerate() {
        if let Some(&value) = row.iter().find(|v| !v.is_finite()) {
            return Err(CalibrationError::NonFinite { what, index, value });
        }
    }
    Ok(())
}
