//! The end-effector marker: its model (points in the flange frame) and one frame's observation
//! (corners in both images, triangulated in the left-camera frame).

use nalgebra::{Isometry3, Matrix3, Point3, Vector3};

use super::CalibrationError;
use crate::stereo::{StereoError, StereoPixels, StereoRig};

/// Most points a marker model (and an observation) has: the corners of five square faces (a
/// marker cube on the flange shows at most five faces; the sixth is against the flange).
pub const MAX_MARKER_POINTS: usize = 20;

/// Most square faces a marker model has.
pub const MAX_MARKER_FACES: usize = MAX_MARKER_POINTS / 4;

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

    /// Square ArUco faces, each of side `side_m` at its pose `flange_T_face` (its marker frame,
    /// as in [`Self::aruco_square`]): corners `4k..4k + 4` of the model are face `k`'s, in
    /// OpenCV's order. A marker cube is five faces on a block mounted on the flange.
    ///
    /// # Errors
    /// [`CalibrationError::MarkerPointCount`] for no face or more than [`MAX_MARKER_FACES`];
    /// as [`Self::aruco_square`] for a face.
    pub fn aruco_faces(faces: &[(f64, Isometry3<f64>)]) -> Result<Self, CalibrationError> {
        if faces.is_empty() || faces.len() > MAX_MARKER_FACES {
            return Err(CalibrationError::MarkerPointCount {
                got: 4 * faces.len(),
            });
        }
        let mut points = [Vector3::zeros(); MAX_MARKER_POINTS];
        for (k, (side_m, flange_T_face)) in faces.iter().enumerate() {
            let face = Self::aruco_square(*side_m, flange_T_face)?;
            points[4 * k..4 * k + 4].copy_from_slice(face.points_flange());
        }
        Self::from_points_flange(&points[..4 * faces.len()])
    }

    /// A marker cube: a block of side `block_side_m` whose face centres sit around
    /// `flange_T_block` (the block's centre and axes in the flange frame), carrying square ArUco
    /// markers of side `marker_side_m` on its five free faces, in this order: +z (the front,
    /// along the block's z), +x, −x, +y, −y (the −z face is against the flange). Each face's
    /// marker frame has z out of the face; the front's y along the block's y, the sides' y along
    /// the block's z. Corners `4k..4k + 4` are face `k`'s, OpenCV's order.
    ///
    /// # Errors
    /// [`CalibrationError::InvalidSetting`] for a side that is not positive and finite, or a
    /// marker larger than its face; [`CalibrationError::NonFinitePose`].
    pub fn cube(
        block_side_m: f64,
        marker_side_m: f64,
        flange_T_block: &Isometry3<f64>,
    ) -> Result<Self, CalibrationError> {
        super::check_positive("marker cube block_side_m", block_side_m)?;
        super::check_positive("marker cube marker_side_m", marker_side_m)?;
        if marker_side_m > block_side_m {
            return Err(CalibrationError::InvalidSetting {
                name: "marker cube marker_side_m",
                value: marker_side_m,
                requirement: "at most block_side_m",
            });
        }
        super::check_pose("flange_T_block", flange_T_block)?;
        let h = 0.5 * block_side_m;
        // (face centre, face normal = marker z, marker y) in the block frame.
        let faces = [
            (Vector3::new(0.0, 0.0, h), Vector3::z(), Vector3::y()),
            (Vector3::new(h, 0.0, 0.0), Vector3::x(), Vector3::z()),
            (Vector3::new(-h, 0.0, 0.0), -Vector3::x(), Vector3::z()),
            (Vector3::new(0.0, h, 0.0), Vector3::y(), Vector3::z()),
            (Vector3::new(0.0, -h, 0.0), -Vector3::y(), Vector3::z()),
        ];
        let mut placed = [(marker_side_m, Isometry3::identity()); MAX_MARKER_FACES];
        for (dst, (centre, z, y)) in placed.iter_mut().zip(faces) {
            let x = y.cross(&z);
            let rotation = nalgebra::Rotation3::from_basis_unchecked(&[x, y, z]);
            let block_T_face = Isometry3::from_parts(
                nalgebra::Translation3::from(centre),
                nalgebra::UnitQuaternion::from_rotation_matrix(&rotation),
            );
            dst.1 = flange_T_block * block_T_face;
        }
        Self::aruco_faces(&placed)
    }

    /// Number of square faces (four corners each) the model has: its points divided by four,
    /// 0 for a model whose points are not whole squares.
    pub fn faces(&self) -> usize {
        if self.count % 4 == 0 {
            self.count / 4
        } else {
            0
        }
    }

    /// The outward normal of face `k` (flange frame): out of the printed side, from its corners
    /// in OpenCV's order (`(c3 − c0) × (c1 − c0)`). `None` for a face the model does not have.
    pub fn face_normal_flange(&self, k: usize) -> Option<Vector3<f64>> {
        if k >= self.faces() {
            return None;
        }
        let c = &self.points_flange[4 * k..4 * k + 4];
        (c[3] - c[0]).cross(&(c[1] - c[0])).try_normalize(1e-12)
    }

    /// Face `k` as a square marker: its pose in the flange frame (the marker frame of
    /// [`Self::aruco_square`]: origin at the centre, x right, y up the printed square, z out of
    /// it) and its side (m), from its corners. `None` for a face the model does not have or
    /// whose corners do not span a square's plane.
    pub fn face_pose_flange(&self, k: usize) -> Option<(Isometry3<f64>, f64)> {
        if k >= self.faces() {
            return None;
        }
        let c = &self.points_flange[4 * k..4 * k + 4];
        let side = (c[1] - c[0]).norm();
        let x = (c[1] - c[0]).try_normalize(1e-12)?;
        let up = c[0] - c[3];
        let y = (up - x * x.dot(&up)).try_normalize(1e-12)?;
        let z = x.cross(&y);
        let rotation = nalgebra::Rotation3::from_basis_unchecked(&[x, y, z]);
        let centre = c.iter().sum::<Vector3<f64>>() / 4.0;
        Some((
            Isometry3::from_parts(
                nalgebra::Translation3::from(centre),
                nalgebra::UnitQuaternion::from_rotation_matrix(&rotation),
            ),
            side,
        ))
    }

    /// Collision geometry of the marker's body (flange frame): the capsule along the flange's
    /// z axis that holds every point with `margin_m` to spare (for a marker cube, its block,
    /// whose edges stand `margin_m` beyond the printed squares). Loose at the ends (the caps
    /// reach a half diagonal past the block's faces), which errs on the safe side for what the
    /// block must keep away from; one capsule costs the distance queries and the physics far
    /// less than a tighter cover of several (eight spheres made the default episode run at a
    /// quarter of its speed).
    pub fn body_capsule(&self, margin_m: f64) -> crate::robot::Capsule {
        // The box around the points, `margin_m` larger, then the capsule along z through its
        // centre with the half diagonal of its cross-section as radius: every point of the box
        // lies within that radius of the axis between the box's ends.
        let points = self.points_flange();
        let (mut lo, mut hi) = (
            Vector3::repeat(f64::INFINITY),
            Vector3::repeat(f64::NEG_INFINITY),
        );
        for p in points {
            lo = lo.inf(p);
            hi = hi.sup(p);
        }
        let m = Vector3::repeat(margin_m.max(0.0));
        let (lo, hi) = (lo - m, hi + m);
        let centre = (lo + hi) / 2.0;
        crate::robot::Capsule {
            a: Vector3::new(centre.x, centre.y, lo.z),
            b: Vector3::new(centre.x, centre.y, hi.z),
            radius: ((hi - lo).xy() / 2.0).norm(),
        }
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The cube's faces: centres on the block's faces, normals out of the block, corners in
    /// OpenCV's order on each face, and the face poses give the corners back.
    #[test]
    fn a_marker_cube_has_five_outward_faces() {
        let block = Isometry3::from_parts(
            nalgebra::Translation3::new(0.01, -0.02, 0.05),
            nalgebra::UnitQuaternion::from_euler_angles(0.3, -0.2, 0.9),
        );
        let cube = MarkerModel::cube(0.07, 0.06, &block).expect("valid");
        assert_eq!((cube.len(), cube.faces()), (20, 5));
        let centre = block.translation.vector;
        let mut normals = Vec::new();
        for k in 0..5 {
            let n = cube.face_normal_flange(k).expect("a face");
            let (pose, side) = cube.face_pose_flange(k).expect("a face");
            assert!((side - 0.06).abs() < 1e-12);
            // The face centre lies 35 mm from the block's centre along the outward normal.
            let out = pose.translation.vector - centre;
            assert!((out.norm() - 0.035).abs() < 1e-12 && (out.normalize() - n).norm() < 1e-12);
            assert!((pose.rotation * Vector3::z() - n).norm() < 1e-12);
            let again = MarkerModel::aruco_square(side, &pose).expect("square");
            for (a, b) in again
                .points_flange()
                .iter()
                .zip(&cube.points_flange()[4 * k..])
            {
                assert!((a - b).norm() < 1e-12, "face {k}");
            }
            normals.push(n);
        }
        // Front (+z of the block), then ±x, ±y: no face against the flange (−z).
        let axes = [
            Vector3::z(),
            Vector3::x(),
            -Vector3::x(),
            Vector3::y(),
            -Vector3::y(),
        ];
        for (n, a) in normals.iter().zip(axes) {
            assert!((n - block.rotation * a).norm() < 1e-12);
        }
        assert!(cube.face_normal_flange(5).is_none());
        assert!(
            MarkerModel::cube(0.05, 0.06, &block).is_err(),
            "marker larger than its face"
        );
        let corners_only = MarkerModel::from_points_flange(&[Vector3::zeros(); 3]).expect("ok");
        assert_eq!(corners_only.faces(), 0);
    }
}
