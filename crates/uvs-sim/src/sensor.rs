//! A synthetic stereo sensor: true rig pose, image bounds, Gaussian pixel noise, seeded.

use nalgebra::{Isometry3, Point3, Vector2, Vector3};
use rand::{SeedableRng, rngs::StdRng};
use rand_distr::{Distribution, Normal};
use uvs_core::stereo::StereoRig;

/// One noisy stereo observation of a point, in pixels (distorted, as a camera delivers them).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StereoObservation {
    /// Pixel in the left image.
    pub left: Vector2<f64>,
    /// Pixel in the right image.
    pub right: Vector2<f64>,
}

/// A stereo rig placed in the world. `base_T_cam` is the simulator's truth; the controller has
/// to estimate it.
#[derive(Debug, Clone)]
pub struct StereoSensor {
    rig: StereoRig,
    base_T_cam: Isometry3<f64>,
    noise: Normal<f64>,
    rng: StdRng,
}

impl StereoSensor {
    /// A sensor with pixel noise of standard deviation `sigma_px` in both axes of both images
    /// (`sigma_px` ≥ 0 and finite, else `None`), seeded for reproducibility.
    pub fn new(
        rig: StereoRig,
        base_T_cam: Isometry3<f64>,
        sigma_px: f64,
        seed: u64,
    ) -> Option<Self> {
        let noise = Normal::new(0.0, sigma_px).ok()?;
        Some(Self {
            rig,
            base_T_cam,
            noise,
            rng: StdRng::seed_from_u64(seed),
        })
    }

    /// The rig model (intrinsics and stereo extrinsics, known to the controller).
    pub fn rig(&self) -> &StereoRig {
        &self.rig
    }

    /// The true pose of the left camera in the base frame (the simulator's secret).
    pub fn base_T_cam(&self) -> &Isometry3<f64> {
        &self.base_T_cam
    }

    /// Move the rig (someone picked up the tripod).
    pub fn set_base_T_cam(&mut self, base_T_cam: Isometry3<f64>) {
        self.base_T_cam = base_T_cam;
    }

    /// Observe a base-frame point: `None` if it is behind either camera or outside either image
    /// (after noise). Noise is drawn only for points that project.
    pub fn observe(&mut self, p_base: &Vector3<f64>) -> Option<StereoObservation> {
        let p_cam = (self.base_T_cam.inverse() * Point3::from(*p_base)).coords;
        let ideal = self.rig.project(&p_cam)?;
        let mut jitter = || {
            Vector2::new(
                self.noise.sample(&mut self.rng),
                self.noise.sample(&mut self.rng),
            )
        };
        let left = ideal.left + jitter();
        let right = ideal.right + jitter();
        (self.rig.left().contains(&left) && self.rig.right().contains(&right))
            .then_some(StereoObservation { left, right })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix3, UnitQuaternion};
    use uvs_core::camera::PinholeCamera;

    fn sensor(sigma: f64) -> StereoSensor {
        let cam = PinholeCamera::from_hfov(640, 480, 60f64.to_radians()).expect("camera");
        let rig = StereoRig::new(cam, cam, Matrix3::identity(), Vector3::new(-0.2, 0.0, 0.0))
            .expect("rig");
        let pose = Isometry3::from_parts(
            Vector3::new(1.8, 0.0, 0.8).into(),
            UnitQuaternion::face_towards(&Vector3::new(-1.0, 0.0, 0.0), &Vector3::z()),
        );
        StereoSensor::new(rig, pose, sigma, 1).expect("valid noise")
    }

    #[test]
    fn noise_free_observation_triangulates_back_to_the_point() {
        let mut s = sensor(0.0);
        let p = Vector3::new(0.3, 0.1, 0.9);
        let obs = s.observe(&p).expect("in view");
        let tri = s
            .rig()
            .triangulate(&obs.left, &obs.right, 0.3)
            .expect("triangulates");
        let back = (s.base_T_cam() * Point3::from(tri.p)).coords;
        assert!((back - p).norm() < 1e-9, "{back} vs {p}");
    }

    #[test]
    fn points_outside_the_view_are_not_seen() {
        let mut s = sensor(0.3);
        assert!(
            s.observe(&Vector3::new(3.0, 0.0, 0.8)).is_none(),
            "behind the rig"
        );
        assert!(
            s.observe(&Vector3::new(0.3, 5.0, 0.8)).is_none(),
            "far to the side"
        );
        assert!(StereoSensor::new(*s.rig(), Isometry3::identity(), f64::NAN, 0).is_none());
    }
}
