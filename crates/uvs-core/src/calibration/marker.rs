//! The end-effector marker: its model (points in the flange frame) and one frame's observation
//! (corners in both images, triangulated in the left-camera frame).

use nalgebra::{Isometry3, Matrix3, Point3, Vector3};

use super::CalibrationError;
use crate::stereo::{StereoError, StereoPixels, StereoRig};

/// Most points a marker model (and an observation) has: the four corners of a square marker.
pub const MAX_MARKER_POINTS: usize = 4;

/// The marker's points in the flange frame (m), at their nominal (drawing) place.
///
/// Point `k` of the model is corner `k` of every [`MarkerObservation`]. The marker is never
/// exactly where the drawing says; the calibration can estimate a translation offset of all the
/// points in the flange frame (see [`crate::calibration::SolverConfig::estimate_offset`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MarkerModel {
    points_flange: [Vector3<f64>; MAX_MARKER_POINTS],
    count: usize,
}

impl MarkerModel {
    /// A marker of the given points (m, flange frame), 1 to [`MAX_MARKER_POINTS`] of them.
    ///
    /// # Errors
    /// [`CalibrationError::MarkerPointCount`], [`CalibrationError::NonFinite`] naming the point.
    pub fn from_points_flange(points_flange: &[Vector3<f64>]) -> Result<Self, CalibrationError> {
        if points_flange.is_empty() || points_flange.len() > MAX_MARKER_POINTS {
            return Err(CalibrationError::MarkerPointCount {
                got: points_flange.len(),
            });
        }
        let mut points = [Vector3::zeros(); MAX_MARKER_POINTS];
        for (index, (dst, p)) in points.iter_mut().zip(points_flange).enumerate() {
            if let Some(&value) = p.iter().find(|v| !v.is_finite()) {
                return Err(CalibrationError::NonFinite {
                    what: "marker point (flange frame)",
                    index,
                    value,
                });
            }
            *dst = *p;
        }
        Ok(Self {
            points_flange: points,
            count: points_flange.len(),
        })
    }

    /// The four corners of a square ArUco marker of side `side_m` (m) placed at
    /// `flange_T_marker`, in OpenCV's order and marker frame (x right, y up, z out of the
    /// marker): top-left `(−s/2, s/2, 0)`, top-right `(s/2, s/2, 0)`, bottom-right
    /// `(s/2, −s/2, 0)`, bottom-left `(−s/2, −s/2, 0)`.
    ///
    /// # Errors
    /// [`CalibrationError::InvalidSetting`] unless `side_m` is positive and finite,
    /// [`CalibrationError::NonFinitePose`] for a non-finite `flange_T_marker`.
    pub fn aruco_square(
        side_m: f64,
        flange_T_marker: &Isometry3<f64>,
    ) -> Result<Self, CalibrationError> {
        super::check_positive("marker side_m", side_m)?;
        super::check_pose("flange_T_marker", flange_T_marker)?;
        let h = 0.5 * side_m;
        let corners_marker = [
            Vector3::new(-h, h, 0.0),
            Vector3::new(h, h, 0.0),
            Vector3::new(h, -h, 0.0),
            Vector3::new(-h, -h, 0.0),
        ];
        let points = corners_marker.map(|p| (flange_T_marker * Point3::from(p)).coords);
        Self::from_points_flange(&points)
    }

    /// The points (m, flange frame).
    pub fn points_flange(&self) -> &[Vector3<f64>] {
        self.points_flange.get(..self.count).unwrap_or(&[])
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.count
    }

    /// Always false (a model has at least one point); for API symmetry with [`Self::len`].
    pub fn is_empty(&self) -> bool {
        self.count == 0
    }

    /// Mean of the points (m, flange frame): the marker position used for pair spacing and
    /// conditioning.
    pub fn centre_flange(&self) -> Vector3<f64> {
        let points = self.points_flange();
        points.iter().sum::<Vector3<f64>>() / points.len().max(1) as f64
    }
}

/// One observed marker corner: its measured pixels and its triangulated point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CornerObservation {
    /// Measured (raw, distorted) pixels in the left and right images (px).
    pub pixels: StereoPixels,
    /// Triangulated point (m, left-camera frame).
    pub p_cam: Vector3<f64>,
    /// Its covariance (m², left-camera frame).
    pub cov_cam: Matrix3<f64>,
}

impl CornerObservation {
    fn is_finite(&self) -> bool {
        let px = &self.pixels;
        px.left.iter().chain(px.right.iter()).all(|v| v.is_finite())
            && self.p_cam.iter().all(|v| v.is_finite())
            && self.cov_cam.iter().all(|v| v.is_finite())
    }
}

/// The marker corners seen in one stereo frame, with the frame's capture time.
///
/// Slot `k` holds corner `k` of the [`MarkerModel`] when it was seen (in both images) and
/// triangulated, `None` otherwise. Fixed size, no allocation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MarkerObservation {
    t_capture_s: f64,
    corners: [Option<CornerObservation>; MAX_MARKER_POINTS],
    rejected_corners: usize,
}

impl MarkerObservation {
    /// An observation from the measured pixels of each corner (`None`: not seen), triangulated
    /// with [`StereoRig::triangulate`] under isotropic pixel noise `pixel_sigma_px`. A corner
    /// that cannot be triangulated (rays nearly parallel, behind a camera, undistortion
    /// diverging) is left out and counted in [`Self::rejected_corners`]: that is an outcome of
    /// the measurement, not bad input.
    ///
    /// # Errors
    /// [`CalibrationError::NonFiniteTime`], [`CalibrationError::LengthMismatch`] for more than
    /// [`MAX_MARKER_POINTS`] corners, [`CalibrationError::NonFinite`] naming a corner with a
    /// non-finite pixel, [`CalibrationError::Stereo`] for an invalid `pixel_sigma_px`.
    pub fn from_pixels(
        rig: &StereoRig,
        t_capture_s: f64,
        pixels: &[Option<StereoPixels>],
        pixel_sigma_px: f64,
    ) -> Result<Self, CalibrationError> {
        if !t_capture_s.is_finite() {
            return Err(CalibrationError::NonFiniteTime { t_s: t_capture_s });
        }
        if pixels.len() > MAX_MARKER_POINTS {
            return Err(CalibrationError::LengthMismatch {
                what: "marker corner pixels",
                got: pixels.len(),
                expected: MAX_MARKER_POINTS,
            });
        }
        if !(pixel_sigma_px.is_finite() && pixel_sigma_px > 0.0) {
            return Err(StereoError::InvalidPixelSigma {
                sigma_px: pixel_sigma_px,
            }
            .into());
        }
        let mut corners = [None; MAX_MARKER_POINTS];
        let mut rejected_corners = 0;
        for (index, (slot, px)) in corners.iter_mut().zip(pixels).enumerate() {
            let Some(px) = px else { continue };
            if let Some(&value) = px
                .left
                .iter()
                .chain(px.right.iter())
                .find(|v| !v.is_finite())
            {
                return Err(CalibrationError::NonFinite {
                    what: "marker corner pixel",
                    index,
                    value,
                });
            }
            match rig.triangulate(&px.left, &px.right, pixel_sigma_px) {
                Ok(point) => {
                    *slot = Some(CornerObservation {
                        pixels: *px,
                        p_cam: point.p,
                        cov_cam: point.cov,
                    })
                }
                Err(_) => rejected_corners += 1,
            }
        }
        Ok(Self {
            t_capture_s,
            corners,
            rejected_corners,
        })
    }

    /// An observation from corners triangulated elsewhere.
    ///
    /// # Errors
    /// [`CalibrationError::NonFiniteTime`], [`CalibrationError::NonFinite`] naming the first
    /// corner with a non-finite pixel, point or covariance.
    pub fn from_corners(
        t_capture_s: f64,
        corners: [Option<CornerObservation>; MAX_MARKER_POINTS],
    ) -> Result<Self, CalibrationError> {
        if !t_capture_s.is_finite() {
            return Err(CalibrationError::NonFiniteTime { t_s: t_capture_s });
        }
        for (index, corner) in corners.iter().enumerate() {
            if let Some(c) = corner {
                if !c.is_finite() {
                    return Err(CalibrationError::NonFinite {
                        what: "marker corner observation",
                        index,
                        value: f64::NAN,
                    });
                }
            }
        }
        Ok(Self {
            t_capture_s,
            corners,
            rejected_corners: 0,
        })
    }

    /// The frame's capture time (s), the time the joint state is sampled at.
    pub fn t_capture_s(&self) -> f64 {
        self.t_capture_s
    }

    /// The same observation with another capture time (e.g. to correct a clock offset).
    ///
    /// # Errors
    /// [`CalibrationError::NonFiniteTime`].
    pub fn with_capture_time(mut self, t_capture_s: f64) -> Result<Self, CalibrationError> {
        if !t_capture_s.is_finite() {
            return Err(CalibrationError::NonFiniteTime { t_s: t_capture_s });
        }
        self.t_capture_s = t_capture_s;
        Ok(self)
    }

    /// Corner `k` of the marker, if observed.
    pub fn corners(&self) -> &[Option<CornerObservation>; MAX_MARKER_POINTS] {
        &self.corners
    }

    /// Number of observed corners.
    pub fn corner_count(&self) -> usize {
        self.corners.iter().flatten().count()
    }

    /// Corners given by [`Self::from_pixels`] that could not be triangulated.
    pub fn rejected_corners(&self) -> usize {
        self.rejected_corners
    }

    /// Index one past the highest observed corner (0 if none).
    pub(crate) fn highest_corner_end(&self) -> usize {
        self.corners
            .iter()
            .rposition(|c| c.is_some())
            .map_or(0, |i| i + 1)
    }
}
