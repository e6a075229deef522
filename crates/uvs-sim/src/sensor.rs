//! The simulated sensors: the stereo rig ([`CameraSensor`]: 30 Hz frames with latency, pixel
//! noise, image bounds, marker facing, occlusion of every corner by ray casts against the human
//! and robot capsules, detection dropouts), the skeleton tracker ([`SkeletonSensor`]: Kinect-like
//! joints with noise, latency and dropouts) and the joint encoders ([`JointSensor`]). Each draws
//! from its own seeded random stream, so a scenario and a seed give the same data on the same
//! build. [`StereoSensor`] is the bare point sensor the calibration demo uses.
//!
//! Capture and delivery are separate: a sensor captures at its own rate from the true world at
//! that instant, and delivers the frame `latency` later, with its capture time, as a real driver
//! with timestamps does.

use std::collections::VecDeque;

use nalgebra::{Isometry3, Point3, Vector2, Vector3};
use rand::{Rng, SeedableRng, rngs::StdRng};
use rand_distr::{Distribution, Normal};
use rapier3d_f64::math::Vector as PVector;
use rapier3d_f64::parry::query::details::closest_points_segment_segment_with_locations_nD;
use rapier3d_f64::parry::shape::Segment;
use uvs_core::calibration::MAX_MARKER_POINTS;
use uvs_core::controller::CameraFrame;
use uvs_core::robot::Capsule;
use uvs_core::stereo::StereoRig;

use crate::scenario::KINECT_V2_JOINTS;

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

/// Why a sensor could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SensorError {
    /// A rate, latency, noise or probability outside its range.
    #[error("sensor setting `{key}` = {value}: expected {expected}")]
    BadSetting {
        /// The setting.
        key: &'static str,
        /// Its value.
        value: f64,
        /// What it must be.
        expected: &'static str,
    },
}

/// The fastest sensor (Hz): one frame per tick of the 1 kHz episode.
pub const MAX_RATE_HZ: f64 = 1000.0;
/// The longest capture-to-delivery latency (s) a sensor takes: the frames in flight are
/// preallocated, `latency · rate` of them.
pub const MAX_LATENCY_S: f64 = 10.0;

fn check(
    key: &'static str,
    value: f64,
    ok: bool,
    expected: &'static str,
) -> Result<(), SensorError> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(SensorError::BadSetting {
            key,
            value,
            expected,
        })
    }
}

/// A periodic capture clock: capture `k` happens at the first tick at or after `k / rate`.
#[derive(Debug, Clone, Copy)]
struct Clock {
    period_s: f64,
    next: u64,
}

impl Clock {
    fn due(&mut self, t_s: f64) -> bool {
        // Half a microsecond of slack so that 1 ms ticks hit 100 Hz captures exactly.
        if t_s + 5e-7 >= self.next as f64 * self.period_s {
            self.next = (t_s / self.period_s + 5e-7).floor() as u64 + 1;
            true
        } else {
            false
        }
    }
}

/// Settings of a [`CameraSensor`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CameraSettings {
    /// Frame rate (Hz, > 0).
    pub rate_hz: f64,
    /// Capture-to-delivery latency (s, ≥ 0).
    pub latency_s: f64,
    /// Corner noise, σ in each pixel axis (px, ≥ 0).
    pub pixel_noise_px: f64,
    /// Probability that a visible marker is detected in an image (in [0, 1]).
    pub detection_probability: f64,
    /// A marker is seen only when the angle between its face normal and the direction to the
    /// camera is below this (rad, in (0, π/2]): printed markers are not detected edge-on or
    /// from behind.
    pub max_view_angle_rad: f64,
    /// A ray to a corner ignores occluders within this distance of the corner (m, ≥ 0): the
    /// marker's own mounting (hand, flange) does not hide it.
    pub occlusion_margin_m: f64,
}

impl Default for CameraSettings {
    fn default() -> Self {
        Self {
            rate_hz: 30.0,
            latency_s: 1.0 / 30.0,
            pixel_noise_px: 0.3,
            detection_probability: 1.0,
            max_view_angle_rad: 80f64.to_radians(),
            occlusion_margin_m: 0.01,
        }
    }
}

impl CameraSettings {
    /// Check every setting; the error names the bad one.
    pub fn validate(&self) -> Result<(), SensorError> {
        check(
            "rate_hz",
            self.rate_hz,
            self.rate_hz > 0.0 && self.rate_hz <= MAX_RATE_HZ,
            "a rate in (0, 1000] Hz",
        )?;
        check(
            "latency_s",
            self.latency_s,
            (0.0..=MAX_LATENCY_S).contains(&self.latency_s),
            "a latency in [0, 10] s",
        )?;
        check(
            "pixel_noise_px",
            self.pixel_noise_px,
            self.pixel_noise_px >= 0.0,
            "≥ 0",
        )?;
        check(
            "detection_probability",
            self.detection_probability,
            (0.0..=1.0).contains(&self.detection_probability),
            "a probability in [0, 1]",
        )?;
        check(
            "max_view_angle_rad",
            self.max_view_angle_rad,
            self.max_view_angle_rad > 0.0 && self.max_view_angle_rad <= std::f64::consts::FRAC_PI_2,
            "an angle in (0, π/2]",
        )?;
        check(
            "occlusion_margin_m",
            self.occlusion_margin_m,
            self.occlusion_margin_m >= 0.0,
            "≥ 0",
        )
    }
}

/// One marker as the world holds it at a capture: one or more printed square faces (the target
/// has one; a marker cube five).
#[derive(Debug, Clone, Copy)]
pub struct MarkerInView<'a> {
    /// Corner positions in base (m), four per face, in the marker model's order.
    pub corners: &'a [Vector3<f64>],
    /// Each face's outward normal in base: a printed face is seen only from the front and not
    /// edge-on ([`CameraSettings::max_view_angle_rad`]), and it is detected (or missed) as a
    /// whole.
    pub normals: &'a [Vector3<f64>],
    /// Capsules that may hide it (base frame): everything except what the marker is mounted on.
    pub occluders: &'a [Capsule],
}

/// Why a corner was not seen in one image, for logs and tests.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CornerFate {
    /// Seen (and delivered with noise).
    #[default]
    Seen,
    /// The camera was blinded (a scripted occlusion).
    Blinded,
    /// Behind the camera or outside the image.
    OutOfView,
    /// The marker faces away from this camera (or is seen edge-on).
    FacingAway,
    /// A capsule lies on the ray from the camera to the corner.
    Occluded,
    /// The detector missed the marker (random dropout; in rendered mode: not detected, for
    /// whatever reason the image gives).
    Missed,
}

/// What one capture saw, corner by corner: `[left, right]` per corner, target then end-effector
/// marker. Kept for the log and tests; the controller gets only the [`CameraFrame`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CaptureReport {
    /// Capture time (s).
    pub t_capture_s: f64,
    /// Fates of the target's corners in the left and right image.
    pub target: [[CornerFate; 2]; 4],
    /// Fates of the end-effector marker's corners (its model's points; the rest unused).
    pub marker: [[CornerFate; 2]; MAX_MARKER_POINTS],
}

/// The stereo rig as a sensor: captures the two markers' corners at its rate from the true rig
/// pose, and delivers the frames after the latency. Allocation-free after construction.
#[derive(Debug, Clone)]
pub struct CameraSensor {
    rig: StereoRig,
    settings: CameraSettings,
    clock: Clock,
    noise: Normal<f64>,
    rng: StdRng,
    pending: VecDeque<CameraFrame>,
    last_report: CaptureReport,
}

impl CameraSensor {
    /// A sensor for `rig` with `settings`, seeded.
    ///
    /// # Errors
    /// [`SensorError::BadSetting`] naming the setting.
    pub fn new(rig: StereoRig, settings: CameraSettings, seed: u64) -> Result<Self, SensorError> {
        settings.validate()?;
        let noise =
            Normal::new(0.0, settings.pixel_noise_px).map_err(|_| SensorError::BadSetting {
                key: "pixel_noise_px",
                value: settings.pixel_noise_px,
                expected: "≥ 0",
            })?;
        // Frames in flight: latency / period, plus one being delivered and one spare.
        let in_flight = (settings.latency_s * settings.rate_hz).ceil() as usize + 2;
        Ok(Self {
            rig,
            settings,
            clock: Clock {
                period_s: 1.0 / settings.rate_hz,
                next: 0,
            },
            noise,
            rng: StdRng::seed_from_u64(seed),
            pending: VecDeque::with_capacity(in_flight),
            last_report: CaptureReport::default(),
        })
    }

    /// The rig model (known to the controller).
    pub fn rig(&self) -> &StereoRig {
        &self.rig
    }

    /// The settings.
    pub fn settings(&self) -> &CameraSettings {
        &self.settings
    }

    /// Whether a frame is captured at `t_s` (advances the capture clock when it is).
    pub fn capture_due(&mut self, t_s: f64) -> bool {
        self.clock.due(t_s)
    }

    /// Capture a frame at `t_s` with the left camera at `base_T_cam` (the truth): the target
    /// marker (if there is one) and the end-effector marker, with the cameras blinded as
    /// `blind = [left, right]` says. The frame is queued for delivery at `t_s + latency`; the
    /// report of what each corner met is returned.
    pub fn capture(
        &mut self,
        t_s: f64,
        base_T_cam: &Isometry3<f64>,
        target: Option<&MarkerInView<'_>>,
        ee_marker: &MarkerInView<'_>,
        blind: [bool; 2],
    ) -> &CaptureReport {
        let mut frame = CameraFrame {
            t_capture_s: t_s,
            ..CameraFrame::default()
        };
        let mut report = CaptureReport {
            t_capture_s: t_s,
            ..CaptureReport::default()
        };
        let cam_T_base = base_T_cam.inverse();
        let right_centre_cam = self.rig.right_T_left().inverse() * Point3::origin();
        let centres = [
            base_T_cam.translation.vector,
            (base_T_cam * right_centre_cam).coords,
        ];
        match target {
            Some(m) => self.see(
                m,
                &cam_T_base,
                &centres,
                blind,
                &mut frame.target_left,
                &mut frame.target_right,
                &mut report.target,
            ),
            None => report.target = [[CornerFate::OutOfView; 2]; 4],
        }
        report.marker = [[CornerFate::OutOfView; 2]; MAX_MARKER_POINTS];
        self.see(
            ee_marker,
            &cam_T_base,
            &centres,
            blind,
            &mut frame.marker_left,
            &mut frame.marker_right,
            &mut report.marker,
        );
        if self.pending.len() == self.pending.capacity() {
            self.pending.pop_front(); // never grow: the oldest undelivered frame is lost
        }
        self.pending.push_back(frame);
        self.last_report = report;
        &self.last_report
    }

    /// The corners of `m`'s faces in both cameras: pixels with noise where seen, and each
    /// corner's fate.
    /// Queue a frame captured elsewhere (the rendered cameras' detections) for delivery at
    /// `frame.t_capture_s + latency`, with its report.
    pub fn queue(&mut self, frame: CameraFrame, report: CaptureReport) -> &CaptureReport {
        if self.pending.len() == self.pending.capacity() {
            self.pending.pop_front();
        }
        self.pending.push_back(frame);
        self.last_report = report;
        &self.last_report
    }

    #[allow(clippy::too_many_arguments)]
    fn see(
        &mut self,
        m: &MarkerInView<'_>,
        cam_T_base: &Isometry3<f64>,
        centres: &[Vector3<f64>; 2],
        blind: [bool; 2],
        left: &mut [Option<Vector2<f64>>],
        right: &mut [Option<Vector2<f64>>],
        fates: &mut [[CornerFate; 2]],
    ) {
        let cos_max = self.settings.max_view_angle_rad.cos();
        let slots = left.len().min(right.len()).min(fates.len());
        for (face, (corners, n)) in m.corners.chunks_exact(4).zip(m.normals).enumerate() {
            let centre = corners.iter().sum::<Vector3<f64>>() / 4.0;
            // The detector finds a face in an image or not (one draw per face and image).
            let detected = [
                self.rng.random::<f64>() < self.settings.detection_probability,
                self.rng.random::<f64>() < self.settings.detection_probability,
            ];
            for (k, c) in corners.iter().enumerate() {
                let i = 4 * face + k;
                if i >= slots {
                    return;
                }
                let ideal = self.rig.project(&(cam_T_base * Point3::from(*c)).coords);
                for cam in 0..2 {
                    let to_cam = centres[cam] - centre;
                    let fate = if blind[cam] {
                        CornerFate::Blinded
                    } else if ideal.is_none() {
                        CornerFate::OutOfView
                    } else if n.dot(&to_cam) <= cos_max * n.norm() * to_cam.norm() {
                        CornerFate::FacingAway
                    } else if self.ray_blocked(&centres[cam], c, m.occluders) {
                        CornerFate::Occluded
                    } else if !detected[cam] {
                        CornerFate::Missed
                    } else {
                        CornerFate::Seen
                    };
                    let mut px = None;
                    if let (CornerFate::Seen, Some(ideal)) = (fate, ideal) {
                        let x = if cam == 0 { ideal.left } else { ideal.right };
                        let noisy = x + Vector2::new(
                            self.noise.sample(&mut self.rng),
                            self.noise.sample(&mut self.rng),
                        );
                        let camera = if cam == 0 {
                            self.rig.left()
                        } else {
                            self.rig.right()
                        };
                        px = camera.contains(&noisy).then_some(noisy);
                    }
                    fates[i][cam] = match (fate, px) {
                        (CornerFate::Seen, None) => CornerFate::OutOfView,
                        (f, _) => f,
                    };
                    if cam == 0 {
                        left[i] = px;
                    } else {
                        right[i] = px;
                    }
                }
            }
        }
    }

    /// Whether the segment from the camera centre to `p` (short of `p` by the occlusion margin)
    /// passes through any capsule.
    fn ray_blocked(&self, from: &Vector3<f64>, p: &Vector3<f64>, occluders: &[Capsule]) -> bool {
        let d = p - from;
        let len = d.norm();
        if len <= self.settings.occlusion_margin_m {
            return false;
        }
        let end = from + d * ((len - self.settings.occlusion_margin_m) / len);
        let ray = Segment::new(to_pvec(from), to_pvec(&end));
        occluders.iter().any(|c| {
            let axis = Segment::new(to_pvec(&c.a), to_pvec(&c.b));
            let (l1, l2) = closest_points_segment_segment_with_locations_nD(
                (&ray.a, &ray.b),
                (&axis.a, &axis.b),
            );
            (ray.point_at(&l1) - axis.point_at(&l2)).length() < c.radius
        })
    }

    /// The report of the last capture.
    pub fn last_report(&self) -> &CaptureReport {
        &self.last_report
    }

    /// The oldest queued frame whose delivery time (capture + latency) has come at `t_s`.
    pub fn deliver(&mut self, t_s: f64) -> Option<CameraFrame> {
        let due = self
            .pending
            .front()
            .is_some_and(|f| f.t_capture_s + self.settings.latency_s <= t_s + 5e-7);
        if due { self.pending.pop_front() } else { None }
    }
}

fn to_pvec(v: &Vector3<f64>) -> PVector {
    PVector::new(v.x, v.y, v.z)
}

/// Settings of a [`SkeletonSensor`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SkeletonSettings {
    /// Frame rate (Hz, > 0).
    pub rate_hz: f64,
    /// Capture-to-delivery latency (s, ≥ 0).
    pub latency_s: f64,
    /// Joint position noise, σ per axis (m, ≥ 0).
    pub noise_m: f64,
    /// Probability that a frame is dropped (in [0, 1]).
    pub dropout_probability: f64,
    /// Probability that a joint of a frame is reported untracked, as NaN (in [0, 1]): real
    /// trackers lose joints all the time (Kinect: `NotTracked`).
    pub untracked_probability: f64,
}

impl Default for SkeletonSettings {
    fn default() -> Self {
        Self {
            rate_hz: 30.0,
            latency_s: 1.0 / 30.0,
            noise_m: 0.03,
            dropout_probability: 0.0,
            untracked_probability: 0.0,
        }
    }
}

/// One delivered skeleton frame: capture time and the Kinect v2 joints in base.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SkeletonReading {
    /// Capture time (s).
    pub t_capture_s: f64,
    /// Joints (m, base frame), Kinect v2 order.
    pub joints: [Vector3<f64>; KINECT_V2_JOINTS],
}

/// A Kinect-like skeleton tracker already registered to the robot base:
/// the true joints plus Gaussian noise, at its rate, after its latency. Allocation-free after
/// construction.
#[derive(Debug, Clone)]
pub struct SkeletonSensor {
    settings: SkeletonSettings,
    clock: Clock,
    noise: Normal<f64>,
    rng: StdRng,
    /// The untracked-joint draws, a stream of their own (the noise stays the same when their
    /// probability changes).
    untracked_rng: StdRng,
    pending: VecDeque<SkeletonReading>,
}

impl SkeletonSensor {
    /// A sensor with `settings`, seeded.
    ///
    /// # Errors
    /// [`SensorError::BadSetting`] naming the setting.
    pub fn new(settings: SkeletonSettings, seed: u64) -> Result<Self, SensorError> {
        let s = &settings;
        check(
            "skeleton rate_hz",
            s.rate_hz,
            s.rate_hz > 0.0 && s.rate_hz <= MAX_RATE_HZ,
            "a rate in (0, 1000] Hz",
        )?;
        check(
            "skeleton latency_s",
            s.latency_s,
            (0.0..=MAX_LATENCY_S).contains(&s.latency_s),
            "a latency in [0, 10] s",
        )?;
        check("skeleton noise_m", s.noise_m, s.noise_m >= 0.0, "≥ 0")?;
        check(
            "skeleton dropout_probability",
            s.dropout_probability,
            (0.0..=1.0).contains(&s.dropout_probability),
            "a probability in [0, 1]",
        )?;
        check(
            "skeleton untracked_probability",
            s.untracked_probability,
            (0.0..=1.0).contains(&s.untracked_probability),
            "a probability in [0, 1]",
        )?;
        let noise = Normal::new(0.0, s.noise_m).map_err(|_| SensorError::BadSetting {
            key: "skeleton noise_m",
            value: s.noise_m,
            expected: "≥ 0",
        })?;
        let in_flight = (s.latency_s * s.rate_hz).ceil() as usize + 2;
        Ok(Self {
            settings,
            clock: Clock {
                period_s: 1.0 / s.rate_hz,
                next: 0,
            },
            noise,
            rng: StdRng::seed_from_u64(seed),
            untracked_rng: StdRng::seed_from_u64(seed ^ 0x9E37_79B9_7F4A_7C15),
            pending: VecDeque::with_capacity(in_flight),
        })
    }

    /// The settings.
    pub fn settings(&self) -> &SkeletonSettings {
        &self.settings
    }

    /// Capture the true `joints` at `t_s` if a frame is due (and not dropped).
    pub fn sample(&mut self, t_s: f64, joints: &[Vector3<f64>; KINECT_V2_JOINTS]) {
        if !self.clock.due(t_s) {
            return;
        }
        if self.rng.random::<f64>() < self.settings.dropout_probability {
            return;
        }
        let mut reading = SkeletonReading {
            t_capture_s: t_s,
            joints: *joints,
        };
        for j in &mut reading.joints {
            for x in j.iter_mut() {
                *x += self.noise.sample(&mut self.rng);
            }
            if self.settings.untracked_probability > 0.0
                && self.untracked_rng.random::<f64>() < self.settings.untracked_probability
            {
                *j = Vector3::repeat(f64::NAN);
            }
        }
        if self.pending.len() == self.pending.capacity() {
            self.pending.pop_front();
        }
        self.pending.push_back(reading);
    }

    /// The oldest queued reading whose delivery time has come at `t_s`.
    pub fn deliver(&mut self, t_s: f64) -> Option<SkeletonReading> {
        let due = self
            .pending
            .front()
            .is_some_and(|r| r.t_capture_s + self.settings.latency_s <= t_s + 5e-7);
        if due { self.pending.pop_front() } else { None }
    }
}

/// Joint encoders: the true joint angles plus Gaussian noise, every tick.
#[derive(Debug, Clone)]
pub struct JointSensor {
    noise: Normal<f64>,
    rng: StdRng,
    reading: Vec<f64>,
}

impl JointSensor {
    /// Encoders for `dof` joints with noise σ `noise_rad` (≥ 0), seeded.
    ///
    /// # Errors
    /// [`SensorError::BadSetting`] for a negative or non-finite noise.
    pub fn new(dof: usize, noise_rad: f64, seed: u64) -> Result<Self, SensorError> {
        check("joint noise_rad", noise_rad, noise_rad >= 0.0, "≥ 0")?;
        let noise = Normal::new(0.0, noise_rad).map_err(|_| SensorError::BadSetting {
            key: "joint noise_rad",
            value: noise_rad,
            expected: "≥ 0",
        })?;
        Ok(Self {
            noise,
            rng: StdRng::seed_from_u64(seed),
            reading: vec![0.0; dof],
        })
    }

    /// Read the encoders for the true angles `q` (extra entries ignored).
    pub fn read(&mut self, q: &[f64]) -> &[f64] {
        for (r, &x) in self.reading.iter_mut().zip(q) {
            *r = x + self.noise.sample(&mut self.rng);
        }
        &self.reading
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

    fn camera_sensor(rate_hz: f64, latency_s: f64) -> (CameraSensor, Isometry3<f64>) {
        let s = sensor(0.0);
        let pose = *s.base_T_cam();
        let settings = CameraSettings {
            rate_hz,
            latency_s,
            pixel_noise_px: 0.0,
            ..CameraSettings::default()
        };
        (
            CameraSensor::new(*s.rig(), settings, 3).expect("valid"),
            pose,
        )
    }

    /// A 6 cm square at `centre` facing `normal` (corners in the plane normal to it).
    fn square(centre: Vector3<f64>, normal: Vector3<f64>) -> [Vector3<f64>; 4] {
        let n = normal.normalize();
        let u = n.cross(&Vector3::z()).normalize() * 0.03;
        let v = n.cross(&u).normalize() * 0.03;
        [
            centre + u + v,
            centre - u + v,
            centre - u - v,
            centre + u - v,
        ]
    }

    #[test]
    fn frames_come_at_the_rate_and_arrive_a_latency_later() {
        let (mut cam, pose) = camera_sensor(30.0, 0.05);
        let corners = square(Vector3::new(0.3, 0.0, 0.8), Vector3::x());
        let view = MarkerInView {
            corners: &corners,
            normals: &[Vector3::x()],
            occluders: &[],
        };
        let (mut captures, mut delivered) = (Vec::new(), Vec::new());
        for k in 0..2000 {
            let t = k as f64 * 1e-3;
            if cam.capture_due(t) {
                let r = cam.capture(t, &pose, Some(&view), &view, [false; 2]);
                assert_eq!(r.target, [[CornerFate::Seen; 2]; 4]);
                captures.push(t);
            }
            if let Some(f) = cam.deliver(t) {
                assert!(f.target_left.iter().all(Option::is_some));
                delivered.push((f.t_capture_s, t));
            }
        }
        assert_eq!(captures.len(), 60, "30 Hz over 2 s");
        for w in captures.windows(2) {
            let dt = w[1] - w[0];
            assert!(
                (dt - 1.0 / 30.0).abs() <= 1e-3 + 1e-9,
                "capture spacing {dt}"
            );
        }
        for (capture, arrival) in &delivered {
            let late = arrival - capture;
            assert!((0.05 - 1e-9..0.05 + 1e-3).contains(&late), "latency {late}");
        }
        assert!(delivered.len() >= 58);
    }

    #[test]
    fn corners_behind_a_capsule_facing_away_or_blinded_are_not_seen() {
        let (mut cam, pose) = camera_sensor(30.0, 0.0);
        let centre = Vector3::new(0.3, 0.0, 0.8);
        let to_cam = (pose.translation.vector - centre).normalize();
        let corners = square(centre, to_cam);
        // A forearm-sized capsule across the line of sight, halfway to the camera.
        let mid = (pose.translation.vector + centre) * 0.5;
        let blocker = [Capsule {
            a: mid - Vector3::y() * 0.3,
            b: mid + Vector3::y() * 0.3,
            radius: 0.12,
        }];
        let fates = |cam: &mut CameraSensor, normal, occluders: &[Capsule], blind| {
            let normals = [normal];
            let view = MarkerInView {
                corners: &corners,
                normals: &normals,
                occluders,
            };
            cam.capture(0.0, &pose, Some(&view), &view, blind).target
        };
        assert_eq!(
            fates(&mut cam, to_cam, &[], [false; 2]),
            [[CornerFate::Seen; 2]; 4]
        );
        assert_eq!(
            fates(&mut cam, to_cam, &blocker, [false; 2]),
            [[CornerFate::Occluded; 2]; 4]
        );
        assert_eq!(
            fates(&mut cam, -to_cam, &[], [false; 2]),
            [[CornerFate::FacingAway; 2]; 4]
        );
        assert_eq!(
            fates(&mut cam, to_cam, &[], [false, true]),
            [[CornerFate::Seen, CornerFate::Blinded]; 4]
        );
        // The capsule just off the ray does not hide it.
        let beside = [Capsule {
            a: blocker[0].a + Vector3::z() * 0.3,
            b: blocker[0].b + Vector3::z() * 0.3,
            radius: 0.12,
        }];
        assert_eq!(
            fates(&mut cam, to_cam, &beside, [false; 2]),
            [[CornerFate::Seen; 2]; 4]
        );
    }

    #[test]
    fn skeleton_noise_has_the_set_deviation_and_latency() {
        let mut s = SkeletonSensor::new(SkeletonSettings::default(), 5).expect("valid");
        let truth = [Vector3::new(1.0, 0.5, 0.2); KINECT_V2_JOINTS];
        let (mut sum, mut sum_sq, mut n) = (0.0, 0.0, 0usize);
        for k in 0..30_000 {
            let t = k as f64 * 1e-3;
            s.sample(t, &truth);
            if let Some(r) = s.deliver(t) {
                assert!((t - r.t_capture_s - 1.0 / 30.0).abs() <= 1e-3 + 1e-9);
                for (j, tj) in r.joints.iter().zip(&truth) {
                    for e in (j - tj).iter() {
                        sum += e;
                        sum_sq += e * e;
                        n += 1;
                    }
                }
            }
        }
        let mean = sum / n as f64;
        let std = (sum_sq / n as f64 - mean * mean).sqrt();
        assert!(n > 60_000, "{n} samples");
        assert!((std - 0.03).abs() < 0.03 * 0.03, "σ {std}");
        assert!(mean.abs() < 1e-3, "mean {mean}");
        assert!(
            SkeletonSensor::new(
                SkeletonSettings {
                    rate_hz: 0.0,
                    ..SkeletonSettings::default()
                },
                0
            )
            .is_err()
        );
    }
}
