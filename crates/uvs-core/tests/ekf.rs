//! Target filter tests against simulated truth generated here (seeded): NEES consistency, error
//! against raw triangulation, latency, occlusion, outlier gating, non-finite input, orientation,
//! configuration and the chi-square quantiles.
//!
//! The simulated rig: two 640×480 cameras, HFOV 60° (f = 554 px), mild barrel distortion, 0.2 m
//! baseline; σ = 0.3 px pixel noise; frames every 33 ms (30.3 Hz), delivered after a latency;
//! the filter predicts at every 1 ms tick. Two kinds of truth:
//! - *white noise*: the filter's own model (white acceleration or white jerk), sampled exactly
//!   at 1 kHz, so that the NEES test is meaningful;
//! - *walk*: a smooth trajectory of a person carrying the target (sums of slow sinusoids,
//!   0.3–0.8 m/s, 1.5–2.5 m in front of the rig), for the behaviour the system will see.

use nalgebra::{DMatrix, DVector, Matrix3, Matrix6, Point3, UnitQuaternion, Vector2, Vector3};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use rand_distr::{Distribution, Normal, StandardNormal};
use uvs_core::camera::{Distortion, PinholeCamera};
use uvs_core::ekf::{
    EkfError, MotionModel, TargetEkf, TargetEkfConfig, TargetEstimate, TargetMeasurement,
    TrackStatus, UpdateReport, UpdateStatus, chi_square_quantile,
};
use uvs_core::registration::rigid_transform;
use uvs_core::so3;
use uvs_core::stereo::StereoRig;

const TICK_S: f64 = 1e-3;
const FRAME_TICKS: usize = 33;
const SIGMA_PX: f64 = 0.3;
const LATENCY_TICKS: usize = 33;

fn t_of(tick: usize) -> f64 {
    tick as f64 * TICK_S
}

fn rig() -> StereoRig {
    let cam = PinholeCamera::from_hfov(640, 480, 60f64.to_radians())
        .expect("valid camera")
        .with_distortion(Distortion {
            k1: -0.1,
            k2: 0.02,
            p1: 5e-4,
            p2: -3e-4,
            k3: 0.0,
        })
        .expect("finite distortion");
    StereoRig::new(cam, cam, Matrix3::identity(), Vector3::new(-0.2, 0.0, 0.0)).expect("valid rig")
}

fn config(model: MotionModel) -> TargetEkfConfig {
    TargetEkfConfig {
        motion_model: model,
        pixel_sigma_px: SIGMA_PX,
        corner_sigma_px: SIGMA_PX,
        ..TargetEkfConfig::default()
    }
}

fn noise2(rng: &mut StdRng) -> Vector2<f64> {
    let n = Normal::new(0.0, SIGMA_PX).expect("valid sigma");
    Vector2::new(n.sample(rng), n.sample(rng))
}

/// Noise-free pixels of `p_cam` in each camera, `None` where it is outside the image.
fn project(rig: &StereoRig, p_cam: &Vector3<f64>) -> (Option<Vector2<f64>>, Option<Vector2<f64>>) {
    let left = rig
        .left()
        .project(p_cam)
        .filter(|px| rig.left().contains(px));
    let p_right = rig
        .right_T_left()
        .transform_point(&Point3::from(*p_cam))
        .coords;
    let right = rig
        .right()
        .project(&p_right)
        .filter(|px| rig.right().contains(px));
    (left, right)
}

/// Noisy measured pixels of `p_cam`.
fn observe(
    rig: &StereoRig,
    p_cam: &Vector3<f64>,
    rng: &mut StdRng,
) -> (Option<Vector2<f64>>, Option<Vector2<f64>>) {
    let (left, right) = project(rig, p_cam);
    (
        left.map(|px| px + noise2(rng)),
        right.map(|px| px + noise2(rng)),
    )
}

/// Position and velocity of the truth at a tick.
trait Truth {
    fn p(&self, tick: usize) -> Vector3<f64>;
    fn v(&self, tick: usize) -> Vector3<f64>;
}

/// The filter's own model sampled exactly at 1 kHz: per axis `s ← Φ s + w`, `w ~ N(0, Q(dt))`.
struct WhiteNoiseTruth {
    states: Vec<[DVector<f64>; 3]>,
}

impl WhiteNoiseTruth {
    /// `orders` = 2 (white acceleration of density `psd`, m²/s³) or 3 (white jerk, m²/s⁵);
    /// initial derivatives drawn from `N(0, std²)` with `std` from `initial_std` (per order).
    fn generate(
        orders: usize,
        psd: f64,
        p0: Vector3<f64>,
        initial_std: &[f64],
        n_ticks: usize,
        rng: &mut StdRng,
    ) -> Self {
        let dt = TICK_S;
        let fact = |n: usize| (1..=n).map(|k| k as f64).product::<f64>();
        let phi = DMatrix::from_fn(orders, orders, |i, j| {
            if j >= i {
                dt.powi((j - i) as i32) / fact(j - i)
            } else {
                0.0
            }
        });
        // Q = D Q̃ D with D = diag(dt^(a + ½)), a the order below the driven derivative, so that
        // Q̃ = psd / (a! b! (a + b + 1)) is well conditioned for the Cholesky factor.
        let a_of = |i: usize| orders - 1 - i;
        let q_tilde = DMatrix::from_fn(orders, orders, |i, j| {
            let (a, b) = (a_of(i), a_of(j));
            psd / (fact(a) * fact(b) * (a + b + 1) as f64)
        });
        let d = DMatrix::from_diagonal(&DVector::from_fn(orders, |i, _| {
            dt.powf(a_of(i) as f64 + 0.5)
        }));
        let l = &d * q_tilde.cholesky().expect("Q̃ is positive definite").l();
        let mut s: [DVector<f64>; 3] = std::array::from_fn(|axis| {
            DVector::from_fn(orders, |i, _| {
                if i == 0 {
                    p0[axis]
                } else {
                    initial_std[i - 1] * rng.sample::<f64, _>(StandardNormal)
                }
            })
        });
        let mut states = Vec::with_capacity(n_ticks);
        for _ in 0..n_ticks {
            states.push(s.clone());
            for axis_state in &mut s {
                let n = DVector::from_fn(orders, |_, _| rng.sample::<f64, _>(StandardNormal));
                *axis_state = &phi * &*axis_state + &l * n;
            }
        }
        Self { states }
    }
}

impl Truth for WhiteNoiseTruth {
    fn p(&self, tick: usize) -> Vector3<f64> {
        let s = &self.states[tick];
        Vector3::new(s[0][0], s[1][0], s[2][0])
    }
    fn v(&self, tick: usize) -> Vector3<f64> {
        let s = &self.states[tick];
        Vector3::new(s[0][1], s[1][1], s[2][1])
    }
}

/// A person carrying the target: `p(t) = c + Σ A_k ∘ sin(ω_k t + φ_k)`.
struct Walk {
    centre: Vector3<f64>,
    amplitude_m: [Vector3<f64>; 3],
    omega_rad_s: [f64; 3],
    phase_rad: [Vector3<f64>; 3],
}

impl Walk {
    fn random(rng: &mut StdRng) -> Self {
        let mut u = |lo: f64, hi: f64| rng.random_range(lo..hi);
        let centre = Vector3::new(u(-0.1, 0.1), u(-0.05, 0.05), u(1.9, 2.1));
        let amplitude_m =
            std::array::from_fn(|_| Vector3::new(u(0.1, 0.2), u(0.02, 0.06), u(0.05, 0.13)));
        let omega_rad_s = std::array::from_fn(|_| 2.0 * std::f64::consts::PI * u(0.1, 0.4));
        let tau = 2.0 * std::f64::consts::PI;
        let phase_rad =
            std::array::from_fn(|_| Vector3::new(u(0.0, tau), u(0.0, tau), u(0.0, tau)));
        Self {
            centre,
            amplitude_m,
            omega_rad_s,
            phase_rad,
        }
    }

    fn p_at(&self, t: f64) -> Vector3<f64> {
        let mut p = self.centre;
        for k in 0..3 {
            let arg = self.phase_rad[k].add_scalar(self.omega_rad_s[k] * t);
            p += self.amplitude_m[k].component_mul(&arg.map(f64::sin));
        }
        p
    }

    fn v_at(&self, t: f64) -> Vector3<f64> {
        let mut v = Vector3::zeros();
        for k in 0..3 {
            let arg = self.phase_rad[k].add_scalar(self.omega_rad_s[k] * t);
            v += self.amplitude_m[k].component_mul(&arg.map(f64::cos)) * self.omega_rad_s[k];
        }
        v
    }

    /// Bound on the acceleration's norm, `|Σ A_k ω_k²|` componentwise (m/s²).
    fn max_acceleration_m_s2(&self) -> f64 {
        let mut a = Vector3::zeros();
        for k in 0..3 {
            a += self.amplitude_m[k] * self.omega_rad_s[k].powi(2);
        }
        a.norm()
    }
}

impl Truth for Walk {
    fn p(&self, tick: usize) -> Vector3<f64> {
        self.p_at(t_of(tick))
    }
    fn v(&self, tick: usize) -> Vector3<f64> {
        self.v_at(t_of(tick))
    }
}

/// One delivered frame, as seen by the visitor.
struct Delivered {
    frame: usize,
    capture_tick: usize,
    report: UpdateReport,
}

/// Runs `filter` over ticks `0..n_ticks`: at each tick `predict_to(t)`, then the frame captured
/// `latency_ticks` earlier (frames are captured every `FRAME_TICKS`) is made by
/// `make(frame, capture_tick, delivery_tick)` (`None`: not delivered) and applied; then
/// `visit(tick, filter, delivered)`.
fn run(
    filter: &mut TargetEkf,
    n_ticks: usize,
    latency_ticks: usize,
    mut make: impl FnMut(usize, usize, usize) -> Option<TargetMeasurement>,
    mut visit: impl FnMut(usize, &TargetEkf, Option<&Delivered>),
) {
    for tick in 0..n_ticks {
        filter.predict_to(t_of(tick)).expect("time moves forward");
        let mut delivered = None;
        if tick >= latency_ticks && (tick - latency_ticks) % FRAME_TICKS == 0 {
            let capture_tick = tick - latency_ticks;
            let frame = capture_tick / FRAME_TICKS;
            if let Some(m) = make(frame, capture_tick, tick) {
                let report = filter.update(&m);
                delivered = Some(Delivered {
                    frame,
                    capture_tick,
                    report,
                });
            }
        }
        visit(tick, filter, delivered.as_ref());
    }
}

/// A measurement of `truth` captured at `capture_tick`.
fn measure(
    rig: &StereoRig,
    truth: &dyn Truth,
    capture_tick: usize,
    rng: &mut StdRng,
) -> TargetMeasurement {
    let (left, right) = observe(rig, &truth.p(capture_tick), rng);
    TargetMeasurement {
        t_capture_s: t_of(capture_tick),
        left,
        right,
    }
}

fn estimate(filter: &TargetEkf) -> TargetEstimate {
    filter.estimate().expect("track initialised")
}

/// NEES of position (3 dof) and of position + velocity (6 dof).
fn nees(est: &TargetEstimate, p: &Vector3<f64>, v: &Vector3<f64>) -> (f64, f64) {
    let e_p = est.p_cam - p;
    let nees_p = e_p.dot(&est.cov_p_cam.cholesky().expect("SPD").solve(&e_p));
    let mut cov = Matrix6::zeros();
    cov.fixed_view_mut::<3, 3>(0, 0).copy_from(&est.cov_p_cam);
    cov.fixed_view_mut::<3, 3>(0, 3).copy_from(&est.cov_pv_cam);
    cov.fixed_view_mut::<3, 3>(3, 0)
        .copy_from(&est.cov_pv_cam.transpose());
    cov.fixed_view_mut::<3, 3>(3, 3).copy_from(&est.cov_v_cam);
    let mut e = nalgebra::Vector6::zeros();
    e.fixed_rows_mut::<3>(0).copy_from(&e_p);
    e.fixed_rows_mut::<3>(3).copy_from(&(est.v_cam - v));
    let nees_pv = e.dot(&cov.cholesky().expect("SPD").solve(&e));
    (nees_p, nees_pv)
}

fn rms(values: &[f64]) -> f64 {
    (values.iter().map(|v| v * v).sum::<f64>() / values.len() as f64).sqrt()
}

// ---------------------------------------------------------------------------------------------
// Consistency

const NEES_RUNS: usize = 50;
const NEES_TICKS: usize = 1500;

/// Per-frame NEES averaged over `NEES_RUNS` seeded runs on white-noise truth of the filter's own
/// model: `(mean position NEES per frame, mean position+velocity NEES per frame)`.
fn nees_over_runs(model: MotionModel, seed: u64) -> (Vec<f64>, Vec<f64>) {
    let rig = rig();
    let (orders, psd, initial_std) = match model {
        MotionModel::ConstantVelocity => (2, 0.05, vec![0.15]),
        MotionModel::ConstantAcceleration => (3, 0.1, vec![0.15, 0.2]),
    };
    let cfg = TargetEkfConfig {
        acceleration_psd_m2_s3: psd,
        jerk_psd_m2_s5: psd,
        initial_velocity_std_m_s: initial_std[0],
        initial_acceleration_std_m_s2: *initial_std.get(1).unwrap_or(&1.0),
        ..config(model)
    };
    let n_frames = (NEES_TICKS - LATENCY_TICKS - 1) / FRAME_TICKS + 1;
    let mut sum_p = vec![0.0; n_frames];
    let mut sum_pv = vec![0.0; n_frames];
    for run_index in 0..NEES_RUNS {
        let mut rng = StdRng::seed_from_u64(seed + run_index as u64);
        let p0 = Vector3::new(
            rng.random_range(-0.2..0.2),
            rng.random_range(-0.1..0.1),
            rng.random_range(1.8..2.2),
        );
        let truth = WhiteNoiseTruth::generate(orders, psd, p0, &initial_std, NEES_TICKS, &mut rng);
        let mut filter = TargetEkf::new(rig, cfg).expect("valid config");
        run(
            &mut filter,
            NEES_TICKS,
            LATENCY_TICKS,
            |_, capture_tick, _| Some(measure(&rig, &truth, capture_tick, &mut rng)),
            |tick, filter, delivered| {
                if let Some(d) = delivered {
                    let (n_p, n_pv) = nees(&estimate(filter), &truth.p(tick), &truth.v(tick));
                    sum_p[d.frame] += n_p;
                    sum_pv[d.frame] += n_pv;
                }
            },
        );
    }
    let mean = |s: Vec<f64>| s.into_iter().map(|x| x / NEES_RUNS as f64).collect();
    (mean(sum_p), mean(sum_pv))
}

/// Two-sided 95 % band of the NEES averaged over `runs` independent runs: `runs · ε̄` is
/// chi-square with `runs · dof` degrees of freedom when the filter is consistent (Bar-Shalom
/// §5.4.2), so `ε̄ ∈ [χ²(0.025), χ²(0.975)] / runs` with probability 0.95.
fn nees_band(runs: usize, dof: usize) -> (f64, f64) {
    let k = u32::try_from(runs * dof).expect("small");
    let n = runs as f64;
    (
        chi_square_quantile(0.025, k).expect("valid") / n,
        chi_square_quantile(0.975, k).expect("valid") / n,
    )
}

/// Checks the run-averaged NEES against its band: at each frame time ε̄ is inside the band with
/// probability 0.95 if the filter is consistent, so about 95 % of the frame times must be inside
/// (we require 85 %: consecutive frames are correlated, which widens the spread of the fraction);
/// and the time average of ε̄ must be inside the same band (a conservative check, since averaging
/// over time only narrows the spread).
fn check_nees(name: &str, per_frame: &[f64], dof: usize) {
    let (lo, hi) = nees_band(NEES_RUNS, dof);
    let inside = per_frame
        .iter()
        .filter(|&&e| (lo..=hi).contains(&e))
        .count();
    let fraction = inside as f64 / per_frame.len() as f64;
    let mean = per_frame.iter().sum::<f64>() / per_frame.len() as f64;
    let (min, max) = per_frame
        .iter()
        .fold((f64::INFINITY, 0.0_f64), |(a, b), &e| (a.min(e), b.max(e)));
    eprintln!(
        "{name}: {dof}-dof NEES over {NEES_RUNS} runs, band [{lo:.3}, {hi:.3}]: {inside}/{} frames \
         inside ({:.1} %), time mean {mean:.3}, range [{min:.3}, {max:.3}]",
        per_frame.len(),
        100.0 * fraction
    );
    assert!(
        fraction >= 0.85,
        "{name}: only {:.1} % inside",
        100.0 * fraction
    );
    assert!(
        (lo..=hi).contains(&mean),
        "{name}: mean NEES {mean} outside [{lo}, {hi}]"
    );
}

#[test]
fn nees_is_consistent_constant_velocity() {
    let (p, pv) = nees_over_runs(MotionModel::ConstantVelocity, 10_000);
    check_nees("CV position", &p, 3);
    check_nees("CV position+velocity", &pv, 6);
}

#[test]
fn nees_is_consistent_constant_acceleration() {
    let (p, pv) = nees_over_runs(MotionModel::ConstantAcceleration, 20_000);
    check_nees("CA position", &p, 3);
    check_nees("CA position+velocity", &pv, 6);
}

/// Not a consistency test (the walk is not the filter's model): reports how the default tuning
/// behaves on it, and checks it is not grossly optimistic.
#[test]
fn nees_on_walking_trajectory_is_reported() {
    let rig = rig();
    let runs = 20;
    let n_ticks = 6000;
    for model in [
        MotionModel::ConstantVelocity,
        MotionModel::ConstantAcceleration,
    ] {
        let mut nees_p = Vec::new();
        let mut nees_pv = Vec::new();
        for run_index in 0..runs {
            let mut rng = StdRng::seed_from_u64(30_000 + run_index);
            let walk = Walk::random(&mut rng);
            let mut filter = TargetEkf::new(rig, config(model)).expect("valid config");
            run(
                &mut filter,
                n_ticks,
                LATENCY_TICKS,
                |_, capture_tick, _| Some(measure(&rig, &walk, capture_tick, &mut rng)),
                |tick, filter, delivered| {
                    if delivered.is_some() && tick > 1000 {
                        let (a, b) = nees(&estimate(filter), &walk.p(tick), &walk.v(tick));
                        nees_p.push(a);
                        nees_pv.push(b);
                    }
                },
            );
        }
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        eprintln!(
            "walk, {model:?}, default tuning: mean NEES position {:.2} (3 expected if matched), \
             position+velocity {:.2} (6), {runs} runs × 5 s",
            mean(&nees_p),
            mean(&nees_pv)
        );
        assert!(mean(&nees_p) < 3.0 * 3.0, "grossly optimistic on the walk");
    }
}

// ---------------------------------------------------------------------------------------------
// Accuracy

/// RMS errors of the filter and of per-frame triangulation on the same walks and noise, with
/// frames delivered after `latency_ticks`: `(filter at each delivery, triangulation of that frame
/// against the truth at its capture time, filter at every tick, latest triangulation held until
/// the next one, at every tick)`, in metres.
fn filter_and_triangulation_rms(latency_ticks: usize) -> (f64, f64, f64, f64) {
    let rig = rig();
    let mut at_frames = (Vec::new(), Vec::new());
    let mut at_ticks = (Vec::new(), Vec::new());
    for run_index in 0..5 {
        let mut rng = StdRng::seed_from_u64(40_000 + run_index);
        let walk = Walk::random(&mut rng);
        let mut filter =
            TargetEkf::new(rig, config(MotionModel::ConstantVelocity)).expect("valid config");
        let triangulated = std::cell::Cell::new(None);
        let mut held = None;
        run(
            &mut filter,
            10_000,
            latency_ticks,
            |_, capture_tick, _| {
                let m = measure(&rig, &walk, capture_tick, &mut rng);
                triangulated.set(match (m.left, m.right) {
                    (Some(l), Some(r)) => rig
                        .triangulate(&l, &r, SIGMA_PX)
                        .ok()
                        .map(|point| (point.p, capture_tick)),
                    _ => None,
                });
                Some(m)
            },
            |tick, filter, delivered| {
                if delivered.is_some() {
                    held = triangulated.get().map(|(p, _)| p);
                }
                if tick <= 1000 {
                    return;
                }
                let e_filter = (estimate(filter).p_cam - walk.p(tick)).norm();
                if let (Some(_), Some((p, capture_tick))) = (delivered, triangulated.get()) {
                    at_frames.0.push(e_filter);
                    at_frames.1.push((p - walk.p(capture_tick)).norm());
                }
                if let Some(p) = held {
                    at_ticks.0.push(e_filter);
                    at_ticks.1.push((p - walk.p(tick)).norm());
                }
            },
        );
    }
    (
        rms(&at_frames.0),
        rms(&at_frames.1),
        rms(&at_ticks.0),
        rms(&at_ticks.1),
    )
}

/// Two comparisons on 5 walks × 9 s, default tuning. (a) Same instant: no latency, the filter
/// right after each update against that frame's triangulation. (b) What the controller gets: 33
/// ms latency, at every tick, the filter's current estimate against the latest triangulation held
/// until the next frame (whose error then includes the motion during the latency).
#[test]
fn filter_beats_raw_triangulation() {
    let (filter_rms, triangulation_rms, _, _) = filter_and_triangulation_rms(0);
    let same_instant = filter_rms / triangulation_rms;
    eprintln!(
        "no latency, at the frames: filter RMS {:.2} mm, per-frame triangulation RMS {:.2} mm: \
         ratio {same_instant:.3}",
        1e3 * filter_rms,
        1e3 * triangulation_rms
    );
    let (_, _, filter_rms, held_rms) = filter_and_triangulation_rms(LATENCY_TICKS);
    let current_time = filter_rms / held_rms;
    eprintln!(
        "33 ms latency, every tick: filter RMS {:.2} mm, held triangulation RMS {:.2} mm: ratio \
         {current_time:.3}",
        1e3 * filter_rms,
        1e3 * held_rms
    );
    // Depth dominates both (σ_Z ≈ Z²·√2·σ/(f·b) ≈ 15 mm at 2 m); a constant-velocity filter at
    // 30 Hz with this process noise keeps roughly the fraction √α ≈ 0.6 of it (α the steady-state
    // position gain).
    assert!(same_instant < 0.7, "same-instant ratio {same_instant}");
    assert!(current_time < 0.7, "current-time ratio {current_time}");
}

/// 50 ms latency on 5 walks × 9 s, every tick after the first second: the latency-aware filter
/// (true capture times) against the same filter fed the same frames stamped with their arrival
/// time. The naive one estimates where the target was 50 ms ago, an error of about `|v|·50 ms`
/// across the cameras' rays, where the pixels are precise; along the rays (depth) the common
/// triangulation noise dominates both.
#[test]
fn latency_aware_update_beats_pretending_current() {
    let rig = rig();
    let latency_ticks = 50;
    let mut aware_errors = (Vec::new(), Vec::new());
    let mut naive_errors = (Vec::new(), Vec::new());
    for run_index in 0..5 {
        let walk = Walk::random(&mut StdRng::seed_from_u64(50_000 + run_index));
        for (aware, errors) in [(true, &mut aware_errors), (false, &mut naive_errors)] {
            // Same noise for both filters.
            let mut rng = StdRng::seed_from_u64(60_000 + run_index);
            let mut filter =
                TargetEkf::new(rig, config(MotionModel::ConstantVelocity)).expect("valid config");
            run(
                &mut filter,
                10_000,
                latency_ticks,
                |_, capture_tick, delivery_tick| {
                    let mut m = measure(&rig, &walk, capture_tick, &mut rng);
                    if !aware {
                        m.t_capture_s = t_of(delivery_tick);
                    }
                    Some(m)
                },
                |tick, filter, _| {
                    if tick > 1000 {
                        let truth = walk.p(tick);
                        let e = estimate(filter).p_cam - truth;
                        let ray = truth.normalize();
                        errors.0.push(e.norm());
                        errors.1.push((e - ray * e.dot(&ray)).norm());
                    }
                },
            );
        }
    }
    let total = (rms(&aware_errors.0), rms(&naive_errors.0));
    let across = (rms(&aware_errors.1), rms(&naive_errors.1));
    eprintln!(
        "50 ms latency, walk, every tick: RMS latency-aware {:.2} mm vs pretending-current {:.2} mm \
         (ratio {:.3}); across the ray {:.2} mm vs {:.2} mm (ratio {:.3})",
        1e3 * total.0,
        1e3 * total.1,
        total.0 / total.1,
        1e3 * across.0,
        1e3 * across.1,
        across.0 / across.1
    );
    assert!(total.0 < 0.85 * total.1);
    assert!(across.0 < 0.4 * across.1);
}

// ---------------------------------------------------------------------------------------------
// Occlusion

/// The right camera is occluded for 1 s (30 frames) on 5 walks; the left camera alone updates the
/// track. Its pixel pins the target across its ray as well as stereo does, so the across-ray error
/// stays at the stereo level (compared with the second before). Along the ray it sees nothing, so
/// that component is the motion model's prediction from the last stereo estimate:
/// `|e(t)| ≤ |e(t₀)| + |e_v(t₀)|·(t − t₀) + ½·a_max·(t − t₀)²` (t₀ just before the first
/// single-camera update, `a_max` the walk's acceleration bound), and the filter must know it
/// (within 3 σ of its reported covariance). When the right camera returns, the first stereo frame
/// is accepted and the error is back at the stereo level.
#[test]
fn right_camera_occlusion_keeps_error_bounded() {
    let rig = rig();
    let occluded = 2000_usize..3000; // capture ticks without the right camera: 1 s
    let first_mono = occluded.start.div_ceil(FRAME_TICKS) * FRAME_TICKS + LATENCY_TICKS;
    let first_after = occluded.end.div_ceil(FRAME_TICKS) * FRAME_TICKS;
    let mono_ticks = first_mono..first_after + LATENCY_TICKS;
    let (mut worst_across, mut worst_across_before) = (0.0_f64, 0.0_f64);
    let (mut worst_along, mut worst_sigmas, mut worst_bound_use) = (0.0_f64, 0.0_f64, 0.0_f64);
    for run_index in 0..5 {
        let mut rng = StdRng::seed_from_u64(70_000 + run_index);
        let walk = Walk::random(&mut rng);
        let mut filter =
            TargetEkf::new(rig, config(MotionModel::ConstantVelocity)).expect("valid config");
        let mut start = (0.0, 0.0);
        let (mut before, mut after) = (Vec::new(), Vec::new());
        let mut mono_accepted = 0;
        run(
            &mut filter,
            4000,
            LATENCY_TICKS,
            |_, capture_tick, _| {
                let mut m = measure(&rig, &walk, capture_tick, &mut rng);
                if occluded.contains(&capture_tick) {
                    m.right = None;
                }
                Some(m)
            },
            |tick, filter, delivered| {
                let Some(est) = filter.estimate() else {
                    return;
                };
                let truth = walk.p(tick);
                let e = est.p_cam - truth;
                // Along and across the left camera's ray through the target.
                let ray = truth.normalize();
                let along = e.dot(&ray);
                let across = (e - ray * along).norm();
                if tick + 1 == first_mono {
                    let e_v = est.v_cam - walk.v(tick);
                    start = (along.abs(), e_v.dot(&ray).abs());
                }
                if let Some(d) = delivered {
                    if occluded.contains(&d.capture_tick) {
                        assert_eq!(d.report.status, UpdateStatus::Accepted, "{:?}", d.report);
                        assert_eq!(d.report.dof, 2);
                        mono_accepted += 1;
                    } else if d.capture_tick == first_after {
                        // The first stereo frame after the occlusion is consistent: not gated.
                        assert_eq!(d.report.status, UpdateStatus::Accepted, "{:?}", d.report);
                    }
                }
                if (first_mono - 1000..first_mono).contains(&tick) {
                    worst_across_before = worst_across_before.max(across);
                    before.push(e.norm());
                }
                if mono_ticks.contains(&tick) {
                    assert_eq!(est.status, TrackStatus::Tracking);
                    let sigma_along = ray.dot(&(est.cov_p_cam * ray)).sqrt();
                    let t = t_of(tick + 1 - first_mono);
                    let bound =
                        start.0 + start.1 * t + 0.5 * walk.max_acceleration_m_s2() * t * t + 0.005;
                    worst_across = worst_across.max(across);
                    worst_along = worst_along.max(along.abs());
                    worst_sigmas = worst_sigmas.max(along.abs() / sigma_along);
                    worst_bound_use = worst_bound_use.max(along.abs() / bound);
                }
                if (occluded.end + 300..occluded.end + 1000).contains(&tick) {
                    after.push(e.norm());
                }
            },
        );
        assert_eq!(mono_accepted, 30);
        let (rms_before, rms_after) = (rms(&before), rms(&after));
        eprintln!(
            "walk {run_index}: RMS error {:.1} mm in the second before, {:.1} mm from 0.3 to 1 s \
             after the occlusion",
            1e3 * rms_before,
            1e3 * rms_after
        );
        // Back to the stereo level (≈ 15 mm at the current time, see the triangulation test).
        assert!(
            rms_after < 0.025,
            "walk {run_index}: {rms_after} m after the occlusion"
        );
    }
    eprintln!(
        "1 s right-camera occlusion (5 walks): worst across-ray error {:.2} mm (stereo, the second \
         before: {:.2} mm); worst along-ray error {:.1} mm = {worst_sigmas:.2} σ reported, \
         {worst_bound_use:.2} of the kinematic bound",
        1e3 * worst_across,
        1e3 * worst_across_before,
        1e3 * worst_along
    );
    assert!(worst_across < 1.5 * worst_across_before + 0.002);
    assert!(worst_bound_use < 1.0);
    assert!(worst_sigmas < 3.0);
}

/// Three seconds with the left camera only: after `mono_lost_after_s` (1.5 s) without a stereo
/// update the depth has been a prediction for too long, the status is Lost and single-camera
/// frames are refused; the first stereo frame restarts the track.
#[test]
fn long_single_camera_spell_counts_as_lost() {
    let rig = rig();
    let mut rng = StdRng::seed_from_u64(75_000);
    let walk = Walk::random(&mut rng);
    let cfg = config(MotionModel::ConstantVelocity);
    let mut filter = TargetEkf::new(rig, cfg).expect("valid config");
    let mono = 1000_usize..4000;
    let last_stereo = (mono.start - 1) / FRAME_TICKS * FRAME_TICKS;
    let first_after = mono.end.div_ceil(FRAME_TICKS) * FRAME_TICKS;
    let mut lost_at = None;
    let mut statuses = Vec::new();
    let mut after = Vec::new();
    run(
        &mut filter,
        6000,
        LATENCY_TICKS,
        |_, capture_tick, _| {
            let mut m = measure(&rig, &walk, capture_tick, &mut rng);
            if mono.contains(&capture_tick) {
                m.right = None;
            }
            Some(m)
        },
        |tick, filter, delivered| {
            let Some(est) = filter.estimate() else {
                return;
            };
            if est.status == TrackStatus::Lost && lost_at.is_none() {
                lost_at = Some(tick);
            }
            if let Some(d) = delivered {
                if mono.contains(&d.capture_tick) {
                    statuses.push(d.report.status);
                }
                if d.capture_tick == first_after {
                    assert_eq!(d.report.status, UpdateStatus::Initialised);
                }
            }
            if tick >= first_after + LATENCY_TICKS {
                assert!(est.since_stereo_update_s <= 0.2);
            }
            if (first_after + 300..first_after + 1000).contains(&tick) {
                after.push((est.p_cam - walk.p(tick)).norm());
            }
        },
    );
    let lost_at = lost_at.expect("lost");
    let expected = last_stereo + 1500;
    let accepted = statuses
        .iter()
        .filter(|s| **s == UpdateStatus::Accepted)
        .count();
    let refused = statuses
        .iter()
        .filter(|s| **s == UpdateStatus::NeedsStereo)
        .count();
    eprintln!(
        "3 s left-camera spell: Lost at {:.3} s ({:.3} s after the last stereo capture), \
         {accepted} single-camera frames accepted, {refused} refused; RMS error after the restart \
         {:.1} mm",
        t_of(lost_at),
        t_of(lost_at - last_stereo),
        1e3 * rms(&after)
    );
    // (±1 tick: 1.5 s after the capture falls on a tick, up to rounding of the times.)
    assert!(lost_at.abs_diff(expected) <= 1, "lost at tick {lost_at}");
    // Accepted while the depth is still trusted (captured up to 1.5 s after the last stereo
    // frame), refused after.
    assert_eq!(accepted + refused, statuses.len());
    assert!((44..=46).contains(&accepted), "{accepted}");
    assert!(rms(&after) < 0.025);
}

#[test]
fn both_cameras_occluded_goes_lost_with_growing_covariance() {
    let rig = rig();
    let mut rng = StdRng::seed_from_u64(80_000);
    let walk = Walk::random(&mut rng);
    let cfg = config(MotionModel::ConstantVelocity);
    let mut filter = TargetEkf::new(rig, cfg).expect("valid config");
    let blind = 1000_usize..2600; // capture ticks seen by no camera: 1.6 s > lost_after_s = 1 s
    let last_before = (blind.start - 1) / FRAME_TICKS * FRAME_TICKS;
    let first_after = blind.end.div_ceil(FRAME_TICKS) * FRAME_TICKS;
    // From the delivery of the last frame before the blind period to that of the first after it.
    let coasting_ticks = last_before + LATENCY_TICKS..first_after + LATENCY_TICKS;
    let mut previous_trace = 0.0;
    let mut statuses = Vec::new();
    let mut restarted = false;
    let mut final_error = 0.0;
    run(
        &mut filter,
        3600,
        LATENCY_TICKS,
        |_, capture_tick, _| {
            let mut m = measure(&rig, &walk, capture_tick, &mut rng);
            if blind.contains(&capture_tick) {
                (m.left, m.right) = (None, None);
            }
            Some(m)
        },
        |tick, filter, delivered| {
            let Some(est) = filter.estimate() else {
                return;
            };
            if coasting_ticks.contains(&tick) {
                let trace = est.cov_p_cam.trace();
                if tick > coasting_ticks.start {
                    assert!(trace >= previous_trace, "covariance shrank at tick {tick}");
                }
                previous_trace = trace;
                if statuses.last() != Some(&est.status) {
                    statuses.push(est.status);
                    eprintln!(
                        "blind: status {:?} at {:.3} s (since update {:.3} s), trace cov_p {:.3e} m²",
                        est.status,
                        t_of(tick),
                        est.since_update_s,
                        trace
                    );
                }
            }
            if let Some(d) = delivered {
                if d.capture_tick == first_after {
                    assert_eq!(d.report.status, UpdateStatus::Initialised);
                    restarted = true;
                }
            }
            final_error = (est.p_cam - walk.p(tick)).norm();
        },
    );
    assert_eq!(
        statuses,
        [
            TrackStatus::Tracking,
            TrackStatus::Coasting,
            TrackStatus::Lost
        ]
    );
    assert!(restarted);
    assert_eq!(filter.status(), TrackStatus::Tracking);
    assert!(final_error < 0.015, "error after restart {final_error} m");
    assert_eq!(filter.counters().initialised, 2);
    assert_eq!(filter.counters().no_view, 48);
}

// ---------------------------------------------------------------------------------------------
// Gating and bad input

/// Kinds of injected outliers.
#[derive(Clone, Copy, Debug)]
enum Outlier {
    /// The left pixel jumps by 30 px (a wrong marker in one image).
    LeftJump,
    /// Both pixels jump by 30 px in the same direction.
    BothJump,
    /// A reflection: a consistent stereo point 20 cm away from the target.
    Reflection,
}

#[test]
fn outliers_are_gated() {
    let rig = rig();
    let n_ticks = 10_000;
    let n_frames = (n_ticks - LATENCY_TICKS - 1) / FRAME_TICKS + 1;
    let mut total_outliers = 0;
    let mut total_gated = 0;
    let mut clean_gated = 0;
    let mut clean_frames = 0;
    let mut worst_deviation: f64 = 0.0;
    for run_index in 0..4 {
        let mut rng = StdRng::seed_from_u64(90_000 + run_index);
        let walk = Walk::random(&mut rng);
        // 5 % of the frames (after the first, which starts the track), of every kind.
        let mut outliers = vec![None; n_frames];
        let kinds = [Outlier::LeftJump, Outlier::BothJump, Outlier::Reflection];
        let mut count = 0;
        while count < n_frames / 20 {
            let frame = rng.random_range(1..n_frames);
            if outliers[frame].is_none() {
                outliers[frame] = Some(kinds[count % 3]);
                count += 1;
            }
        }
        // One noise draw per frame, shared by both filters.
        let frames: Vec<TargetMeasurement> = (0..n_frames)
            .map(|frame| measure(&rig, &walk, frame * FRAME_TICKS, &mut rng))
            .collect();
        let corrupted: Vec<TargetMeasurement> = frames
            .iter()
            .zip(&outliers)
            .map(|(m, kind)| {
                let direction = |rng: &mut StdRng| {
                    let a = rng.random_range(0.0..std::f64::consts::TAU);
                    Vector2::new(a.cos(), a.sin())
                };
                let mut m = *m;
                match kind {
                    None => {}
                    Some(Outlier::LeftJump) => {
                        m.left = m.left.map(|px| px + 30.0 * direction(&mut rng))
                    }
                    Some(Outlier::BothJump) => {
                        let jump = 30.0 * direction(&mut rng);
                        m.left = m.left.map(|px| px + jump);
                        m.right = m.right.map(|px| px + jump);
                    }
                    Some(Outlier::Reflection) => {
                        let tick = (m.t_capture_s / TICK_S).round() as usize;
                        let offset = Vector3::from_fn(|_, _| rng.sample::<f64, _>(StandardNormal))
                            .normalize()
                            * 0.2;
                        (m.left, m.right) = observe(&rig, &(walk.p(tick) + offset), &mut rng);
                    }
                }
                m
            })
            .collect();
        // Reference: the same frames with the outlier frames simply not delivered.
        let mut reference = Vec::with_capacity(n_ticks);
        let mut clean =
            TargetEkf::new(rig, config(MotionModel::ConstantVelocity)).expect("valid config");
        run(
            &mut clean,
            n_ticks,
            LATENCY_TICKS,
            |frame, _, _| outliers[frame].is_none().then_some(frames[frame]),
            |_, filter, _| reference.push(filter.estimate().map(|e| e.p_cam)),
        );
        let mut filter =
            TargetEkf::new(rig, config(MotionModel::ConstantVelocity)).expect("valid config");
        let mut gated_outliers = 0;
        run(
            &mut filter,
            n_ticks,
            LATENCY_TICKS,
            |frame, _, _| Some(corrupted[frame]),
            |tick, filter, delivered| {
                if let Some(d) = delivered {
                    let gated = d.report.status == UpdateStatus::Gated;
                    if outliers[d.frame].is_some() {
                        gated_outliers += usize::from(gated);
                    } else {
                        clean_frames += 1;
                        clean_gated += usize::from(gated);
                    }
                }
                if let (Some(est), Some(Some(p_ref))) = (filter.estimate(), reference.get(tick)) {
                    worst_deviation = worst_deviation.max((est.p_cam - p_ref).norm());
                }
            },
        );
        let gated_count = usize::try_from(filter.counters().gated).expect("small");
        total_outliers += count;
        total_gated += gated_outliers;
        assert!(gated_count >= gated_outliers);
        let _ = clean.counters();
    }
    eprintln!(
        "outliers (30 px jumps in one or both images, reflections 20 cm away; 5 % of 4 × 303 \
         frames): {total_gated}/{total_outliers} gated, {clean_gated}/{clean_frames} clean \
         frames gated, worst deviation from the outlier-free run {:.3} mm",
        1e3 * worst_deviation
    );
    assert!(total_gated * 100 >= total_outliers * 95);
    assert!(worst_deviation < 0.005);
    // The gate is the 0.999 quantile: about 1 clean frame in 1000 is gated by chance. At most
    // 1 % (a miscalibrated covariance or a gate that catches innovations of honest frames
    // after an outlier would exceed it).
    assert!(clean_frames > 1000, "{clean_frames} clean frames");
    assert!(
        clean_gated * 100 <= clean_frames,
        "{clean_gated} of {clean_frames} clean frames gated"
    );
}

#[test]
fn non_finite_measurements_are_rejected_and_counted() {
    let rig = rig();
    let mut rng = StdRng::seed_from_u64(100_000);
    let walk = Walk::random(&mut rng);
    let n_ticks = 3000;
    let n_frames = (n_ticks - LATENCY_TICKS - 1) / FRAME_TICKS + 1;
    let frames: Vec<TargetMeasurement> = (0..n_frames)
        .map(|frame| measure(&rig, &walk, frame * FRAME_TICKS, &mut rng))
        .collect();
    let poison = |frame: usize, m: TargetMeasurement| -> Option<TargetMeasurement> {
        let mut m = m;
        match frame % 10 {
            3 => m.left = Some(Vector2::new(f64::NAN, 200.0)),
            5 => m.right = Some(Vector2::new(300.0, f64::INFINITY)),
            7 => m.t_capture_s = f64::NAN,
            9 if frame > 0 => m.left = Some(Vector2::new(f64::NEG_INFINITY, f64::NAN)),
            _ => return None,
        }
        Some(m)
    };
    let mut reference = Vec::new();
    let mut clean =
        TargetEkf::new(rig, config(MotionModel::ConstantVelocity)).expect("valid config");
    run(
        &mut clean,
        n_ticks,
        LATENCY_TICKS,
        |frame, _, _| {
            poison(frame, frames[frame])
                .is_none()
                .then_some(frames[frame])
        },
        |_, filter, _| reference.push(filter.estimate()),
    );
    let mut filter =
        TargetEkf::new(rig, config(MotionModel::ConstantVelocity)).expect("valid config");
    let mut injected = 0;
    run(
        &mut filter,
        n_ticks,
        LATENCY_TICKS,
        |frame, _, _| {
            let poisoned = poison(frame, frames[frame]);
            injected += usize::from(poisoned.is_some());
            Some(poisoned.unwrap_or(frames[frame]))
        },
        |tick, filter, delivered| {
            if let Some(d) = delivered {
                if poison(d.frame, frames[d.frame]).is_some() {
                    assert_eq!(d.report.status, UpdateStatus::NonFinite);
                }
            }
            let est = filter.estimate();
            if let Some(e) = &est {
                let all = e
                    .p_cam
                    .iter()
                    .chain(e.v_cam.iter())
                    .chain(e.cov_p_cam.iter());
                assert!(all.copied().all(f64::is_finite));
            }
            // Bit for bit the run that never saw the poisoned frames.
            assert_eq!(est, reference[tick]);
        },
    );
    assert_eq!(filter.counters().non_finite, injected as u64);
    eprintln!("non-finite: {injected} poisoned frames rejected and counted, state identical");
    assert!(injected >= 30);
}

#[test]
fn time_checks_order_age_and_future() {
    let rig = rig();
    let p = Vector3::new(0.1, -0.05, 2.0);
    let (left, right) = project(&rig, &p);
    let at = |t| TargetMeasurement {
        t_capture_s: t,
        left,
        right,
    };
    let mut filter = TargetEkf::new(rig, config(MotionModel::ConstantVelocity)).expect("valid");
    assert_eq!(filter.status(), TrackStatus::Uninitialised);
    assert!(filter.estimate().is_none());
    // A single camera cannot start a track.
    let mono = TargetMeasurement {
        right: None,
        ..at(0.0)
    };
    assert_eq!(filter.update(&mono).status, UpdateStatus::NeedsStereo);

    assert_eq!(filter.predict_to(1.0), Ok(TrackStatus::Uninitialised));
    assert_eq!(filter.update(&at(0.95)).status, UpdateStatus::Initialised);
    assert_eq!(filter.status(), TrackStatus::Tracking);
    assert_eq!(filter.update(&at(0.9)).status, UpdateStatus::OutOfOrder);
    let report = filter.update(&at(0.97));
    assert_eq!(report.status, UpdateStatus::Accepted);
    assert!((report.latency_s.expect("evaluated") - 0.03).abs() < 1e-12);
    assert_eq!(report.dof, 4);
    // Right camera only: a 2-dof update.
    let right_only = TargetMeasurement {
        left: None,
        ..at(0.98)
    };
    let report = filter.update(&right_only);
    assert_eq!((report.status, report.dof), (UpdateStatus::Accepted, 2));
    assert!(report.nis.expect("computed") < report.gate.expect("gated"));

    assert_eq!(filter.predict_to(2.0), Ok(TrackStatus::Lost));
    assert_eq!(filter.update(&at(1.5)).status, UpdateStatus::TooOld);
    assert_eq!(filter.update(&at(2.1)).status, UpdateStatus::InFuture);
    // Lost: the next stereo measurement restarts the track.
    assert_eq!(filter.update(&at(1.9)).status, UpdateStatus::Initialised);
    let counters = *filter.counters();
    assert_eq!(
        (
            counters.needs_stereo,
            counters.initialised,
            counters.accepted,
            counters.out_of_order,
            counters.too_old,
            counters.in_future
        ),
        (1, 2, 2, 1, 1, 1)
    );

    assert_eq!(
        filter.predict_to(1.5),
        Err(EkfError::TimeWentBackwards {
            t_s: 1.5,
            clock_s: 2.0
        })
    );
    assert!(matches!(
        filter.predict_to(f64::NAN),
        Err(EkfError::NonFiniteTime { .. })
    ));
    assert_eq!(filter.predict_to(2.0), Ok(TrackStatus::Tracking));
    // A point behind the cameras cannot start a track.
    let mut behind = TargetEkf::new(rig, config(MotionModel::ConstantVelocity)).expect("valid");
    let bogus = TargetMeasurement {
        t_capture_s: 0.0,
        left: Some(Vector2::new(100.0, 100.0)),
        right: Some(Vector2::new(500.0, 100.0)),
    };
    let status = behind.update(&bogus).status;
    assert!(
        matches!(
            status,
            UpdateStatus::BehindCamera | UpdateStatus::TriangulationFailed
        ),
        "{status:?}"
    );
}

/// A target many hours away from its last update still has a finite estimate, or none.
#[test]
fn long_coasting_stays_finite() {
    let rig = rig();
    let (left, right) = project(&rig, &Vector3::new(0.0, 0.0, 2.0));
    let mut filter = TargetEkf::new(rig, config(MotionModel::ConstantAcceleration)).expect("valid");
    filter.predict_to(0.0).expect("forward");
    filter.update(&TargetMeasurement {
        t_capture_s: 0.0,
        left,
        right,
    });
    for t in [2.0, 1e3, 1e6, 1e12, 1e60, 1e100, 1e200] {
        assert_eq!(filter.predict_to(t), Ok(TrackStatus::Lost));
        if let Some(e) = filter.estimate() {
            assert!(e.cov_p_cam.iter().all(|v| v.is_finite()), "t = {t}");
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Orientation

const MARKER_SIDE_M: f64 = 0.12;

/// Marker corners in the target frame (ArUco order: top-left, top-right, bottom-right,
/// bottom-left), in the plane z = 0.
fn marker_corners_target() -> [Vector3<f64>; 4] {
    let h = 0.5 * MARKER_SIDE_M;
    [
        Vector3::new(-h, h, 0.0),
        Vector3::new(h, h, 0.0),
        Vector3::new(h, -h, 0.0),
        Vector3::new(-h, -h, 0.0),
    ]
}

/// The carried target's orientation: facing the cameras (target z towards −z_cam), wobbling
/// slowly (0.15 rad amplitudes, 0.05–0.2 Hz).
struct Wobble {
    amplitude_rad: Vector3<f64>,
    omega_rad_s: Vector3<f64>,
    phase_rad: Vector3<f64>,
}

impl Wobble {
    fn random(rng: &mut StdRng) -> Self {
        let tau = std::f64::consts::TAU;
        Self {
            amplitude_rad: Vector3::from_fn(|_, _| rng.random_range(0.1..0.2)),
            omega_rad_s: Vector3::from_fn(|_, _| tau * rng.random_range(0.05..0.2)),
            phase_rad: Vector3::from_fn(|_, _| rng.random_range(0.0..tau)),
        }
    }

    fn cam_r_target(&self, t: f64) -> UnitQuaternion<f64> {
        let w = self
            .amplitude_rad
            .component_mul(&(self.omega_rad_s * t + self.phase_rad).map(f64::sin));
        so3::exp(&w) * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI)
    }
}

/// Triangulated corners of the marker at `p_cam` with orientation `r`, `None` if a corner is
/// not seen by both cameras.
fn triangulated_corners(
    rig: &StereoRig,
    p_cam: &Vector3<f64>,
    r: &UnitQuaternion<f64>,
    rng: &mut StdRng,
) -> Option<[Vector3<f64>; 4]> {
    let model = marker_corners_target();
    let mut out = [Vector3::zeros(); 4];
    for (corner, model_corner) in out.iter_mut().zip(&model) {
        let (Some(l), Some(rp)) = observe(rig, &(p_cam + r * model_corner), rng) else {
            return None;
        };
        *corner = rig.triangulate(&l, &rp, SIGMA_PX).ok()?.p;
    }
    Some(out)
}

#[test]
fn orientation_filter_beats_per_frame_registration() {
    let rig = rig();
    let model = marker_corners_target();
    let mut filter_errors = Vec::new();
    let mut registration_errors = Vec::new();
    let mut nees_sum = 0.0;
    let (mut frames, mut gated) = (0_u64, 0_u64);
    for run_index in 0..5 {
        let mut rng = StdRng::seed_from_u64(110_000 + run_index);
        let walk = Walk::random(&mut rng);
        let wobble = Wobble::random(&mut rng);
        let mut filter = TargetEkf::new(rig, config(MotionModel::ConstantVelocity)).expect("valid");
        for tick in 0..10_000 {
            filter.predict_to(t_of(tick)).expect("forward");
            if tick < LATENCY_TICKS || (tick - LATENCY_TICKS) % FRAME_TICKS != 0 {
                continue;
            }
            let capture_tick = tick - LATENCY_TICKS;
            let t_capture = t_of(capture_tick);
            let truth_capture = wobble.cam_r_target(t_capture);
            let Some(corners) =
                triangulated_corners(&rig, &walk.p(capture_tick), &truth_capture, &mut rng)
            else {
                continue;
            };
            let report = filter.update_orientation(t_capture, &corners, &model);
            assert!(
                matches!(
                    report.status,
                    UpdateStatus::Accepted | UpdateStatus::Initialised | UpdateStatus::Gated
                ),
                "{report:?}"
            );
            frames += 1;
            if tick > 1000 {
                let fit = rigid_transform(&model, &corners).expect("registration");
                registration_errors.push(fit.b_T_a.rotation.angle_to(&truth_capture));
                let est = filter.orientation_estimate().expect("initialised");
                let truth_now = wobble.cam_r_target(t_of(tick));
                let e = so3::rotation_error(&truth_now, &est.cam_R_target);
                filter_errors.push(e.norm());
                nees_sum += e.dot(&est.cov_rad2.cholesky().expect("SPD").solve(&e));
            }
        }
        gated += filter.orientation_counters().gated;
    }
    let (filter_rms, registration_rms) = (rms(&filter_errors), rms(&registration_errors));
    let ratio = filter_rms / registration_rms;
    eprintln!(
        "orientation (12 cm marker, 1.5–2.5 m, wobble 0.1–0.2 rad at 0.05–0.2 Hz): filtered RMS \
         {:.2} mrad at the current time, per-frame registration RMS {:.2} mrad at capture: ratio \
         {ratio:.3}; mean orientation NEES {:.2} (3 if matched)",
        1e3 * filter_rms,
        1e3 * registration_rms,
        nees_sum / filter_errors.len() as f64
    );
    eprintln!("orientation: {gated} of {frames} clean frames gated");
    assert!(
        gated * 100 <= frames,
        "{gated} of {frames} clean frames gated"
    );
    assert!(ratio < 0.7, "ratio {ratio}");
}

#[test]
fn flipped_marker_is_gated() {
    let rig = rig();
    let model = marker_corners_target();
    let mut rng = StdRng::seed_from_u64(120_000);
    let p = Vector3::new(0.1, 0.0, 2.0);
    let r = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI);
    let mut filter = TargetEkf::new(rig, config(MotionModel::ConstantVelocity)).expect("valid");
    let mut tick = 0;
    let mut feed = |filter: &mut TargetEkf, order: [usize; 4], rng: &mut StdRng| {
        tick += FRAME_TICKS;
        filter.predict_to(t_of(tick)).expect("forward");
        let corners = triangulated_corners(&rig, &p, &r, rng).expect("visible");
        let reordered = order.map(|i| corners[i]);
        filter.update_orientation(t_of(tick), &reordered, &model)
    };
    for _ in 0..30 {
        let status = feed(&mut filter, [0, 1, 2, 3], &mut rng).status;
        assert!(matches!(
            status,
            UpdateStatus::Accepted | UpdateStatus::Initialised
        ));
    }
    let before = filter
        .orientation_estimate()
        .expect("initialised")
        .cam_R_target;
    // Corners matched 180° / 90° round the marker (a flipped or mis-identified marker), and
    // mirrored (the corner order reversed).
    for order in [[2, 3, 0, 1], [1, 2, 3, 0], [3, 2, 1, 0]] {
        let report = feed(&mut filter, order, &mut rng);
        assert_eq!(report.status, UpdateStatus::Gated, "{order:?}: {report:?}");
        eprintln!(
            "corner order {order:?}: NIS {:.0} > gate {:.2}",
            report.nis.expect("computed"),
            report.gate.expect("gate")
        );
    }
    assert_eq!(
        filter.orientation_estimate().expect("kept").cam_R_target,
        before
    );
    assert_eq!(filter.orientation_counters().gated, 3);
    // Non-finite corners are rejected too.
    let mut corners = triangulated_corners(&rig, &p, &r, &mut rng).expect("visible");
    corners[2].y = f64::NAN;
    tick += FRAME_TICKS;
    filter.predict_to(t_of(tick)).expect("forward");
    let report = filter.update_orientation(t_of(tick), &corners, &model);
    assert_eq!(report.status, UpdateStatus::NonFinite);
    assert_eq!(filter.orientation_counters().non_finite, 1);
    assert_eq!(
        filter.orientation_estimate().expect("kept").cam_R_target,
        before
    );
}

// ---------------------------------------------------------------------------------------------
// Configuration and quantiles

#[test]
fn config_validation_names_the_key() {
    assert_eq!(TargetEkfConfig::default().validate(), Ok(()));
    type Edit = fn(&mut TargetEkfConfig);
    let cases: [(&str, Edit); 14] = [
        ("acceleration_psd_m2_s3", |c| c.acceleration_psd_m2_s3 = 0.0),
        ("jerk_psd_m2_s5", |c| c.jerk_psd_m2_s5 = f64::NAN),
        ("pixel_sigma_px", |c| c.pixel_sigma_px = -0.3),
        ("corner_sigma_px", |c| c.corner_sigma_px = f64::INFINITY),
        ("initial_velocity_std_m_s", |c| {
            c.initial_velocity_std_m_s = 0.0
        }),
        ("initial_acceleration_std_m_s2", |c| {
            c.initial_acceleration_std_m_s2 = -1.0
        }),
        ("orientation_random_walk_rad2_s", |c| {
            c.orientation_random_walk_rad2_s = 0.0
        }),
        ("coast_after_s", |c| c.coast_after_s = -0.1),
        ("max_latency_s", |c| c.max_latency_s = f64::NAN),
        ("orientation_sigma_floor_rad", |c| {
            c.orientation_sigma_floor_rad = -1e-3
        }),
        ("gate_probability", |c| c.gate_probability = 1.0),
        ("lost_after_s", |c| c.lost_after_s = 0.1), // below coast_after_s = 0.2
        ("lost_after_s", |c| c.lost_after_s = f64::INFINITY),
        ("mono_lost_after_s", |c| c.mono_lost_after_s = 0.0),
    ];
    for (key, edit) in cases {
        let mut cfg = TargetEkfConfig::default();
        edit(&mut cfg);
        let err = cfg.validate().expect_err(key);
        assert!(
            matches!(err, EkfError::InvalidConfig { key: k, .. } if k == key),
            "{key}: {err:?}"
        );
        assert!(err.to_string().contains(key), "{err}");
        let from_new = TargetEkf::new(rig(), cfg).expect_err(key);
        assert!(matches!(from_new, EkfError::InvalidConfig { key: k, .. } if k == key));
    }
}

#[test]
fn chi_square_quantiles_match_tables() {
    // (p, dof, quantile) from standard chi-square tables (six significant digits or more).
    let table = [
        (0.95, 1, 3.841_459),
        (0.99, 1, 6.634_897),
        (0.999, 1, 10.827_566),
        (0.95, 2, 5.991_465),
        (0.99, 2, 9.210_340),
        (0.999, 2, 13.815_511),
        (0.95, 3, 7.814_728),
        (0.99, 3, 11.344_867),
        (0.999, 3, 16.266_236),
        (0.95, 4, 9.487_729),
        (0.99, 4, 13.276_704),
        (0.999, 4, 18.466_827),
        (0.025, 6, 1.237_344),
        (0.975, 6, 14.449_375),
        (0.05, 10, 3.940_299),
        (0.025, 100, 74.221_927),
        (0.975, 100, 129.561_197),
    ];
    for (p, dof, expected) in table {
        let x = chi_square_quantile(p, dof).expect("valid");
        assert!(
            ((x - expected) / expected).abs() < 2e-7,
            "χ²({p}, {dof}) = {x}, table {expected}"
        );
    }
    // The closed forms of the even cases: k = 2, 1 − p = e^{−x/2}; k = 4, 1 − p = (1 + x/2)e^{−x/2}.
    for p in [0.5, 0.9, 0.99, 0.999_999] {
        let x2 = chi_square_quantile(p, 2).expect("valid");
        assert!(((-0.5 * x2).exp() - (1.0 - p)).abs() < 1e-15);
        let x4 = chi_square_quantile(p, 4).expect("valid");
        assert!(((1.0 + 0.5 * x4) * (-0.5 * x4).exp() - (1.0 - p)).abs() < 1e-14);
    }
    // Odd and even paths agree with the Wilson–Hilferty approximation at large dof (≈ 1e-4).
    for dof in [299, 300, 301] {
        let x = chi_square_quantile(0.975, dof).expect("valid");
        let k = f64::from(dof);
        let wh = k * (1.0 - 2.0 / (9.0 * k) + 1.959_964 * (2.0 / (9.0 * k)).sqrt()).powi(3);
        assert!(((x - wh) / wh).abs() < 1e-4, "dof {dof}: {x} vs {wh}");
    }
    assert!(matches!(
        chi_square_quantile(1.0, 4),
        Err(EkfError::InvalidProbability { .. })
    ));
    assert!(matches!(
        chi_square_quantile(0.5, 0),
        Err(EkfError::InvalidDegreesOfFreedom { dof: 0 })
    ));
}
