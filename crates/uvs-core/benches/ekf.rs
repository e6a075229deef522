//! Benchmarks of the target filter: a 1 ms prediction, stereo, single-camera and latent (33 ms
//! old) updates, and an orientation update. Run with `cargo bench -p uvs-core --bench ekf`.
//!
//! Each update starts from a filter converged on a simulated walk (cloned outside the timed
//! region), with a measurement consistent with it, so the accepted path is timed. An update
//! includes the prediction of the filter's lag state to the capture time and, when the
//! measurement is latent, the re-prediction to the clock (see the `ekf` module docs). For
//! comparison, a filterpy EKF predict + update takes about 20 µs from Python on this machine.

// criterion_group! generates an undocumented function.
#![allow(missing_docs)]

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use nalgebra::{Matrix3, UnitQuaternion, Vector2, Vector3};
use rand::{Rng, SeedableRng, rngs::StdRng};
use rand_distr::{Distribution, Normal};
use std::hint::black_box;
use uvs_core::camera::PinholeCamera;
use uvs_core::ekf::{MotionModel, TargetEkf, TargetEkfConfig, TargetMeasurement, UpdateStatus};
use uvs_core::stereo::StereoRig;

const TICK_S: f64 = 1e-3;
const FRAME_TICKS: usize = 33;
const SIGMA_PX: f64 = 0.3;

fn rig() -> StereoRig {
    let cam = PinholeCamera::from_hfov(640, 480, 60f64.to_radians()).expect("valid camera");
    StereoRig::new(cam, cam, Matrix3::identity(), Vector3::new(-0.2, 0.0, 0.0)).expect("valid rig")
}

fn marker_target() -> [Vector3<f64>; 4] {
    let h = 0.06;
    [
        Vector3::new(-h, h, 0.0),
        Vector3::new(h, h, 0.0),
        Vector3::new(h, -h, 0.0),
        Vector3::new(-h, -h, 0.0),
    ]
}

/// A target walking across the view, 2 m away.
fn p_true(t: f64) -> Vector3<f64> {
    Vector3::new(
        0.4 * (0.9 * t).sin(),
        0.05 * (1.7 * t).cos(),
        2.0 + 0.3 * (0.6 * t).sin(),
    )
}

fn r_true(t: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::from_euler_angles(0.1 * (0.5 * t).sin(), 0.1 * (0.3 * t).cos(), 0.0)
        * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI)
}

struct Sim {
    rig: StereoRig,
    rng: StdRng,
    noise: Normal<f64>,
}

impl Sim {
    fn pixel(&mut self, px: Vector2<f64>) -> Vector2<f64> {
        px + Vector2::new(
            self.noise.sample(&mut self.rng),
            self.noise.sample(&mut self.rng),
        )
    }

    fn measurement(&mut self, t_capture_s: f64) -> TargetMeasurement {
        let px = self.rig.project(&p_true(t_capture_s)).expect("visible");
        TargetMeasurement {
            t_capture_s,
            left: Some(self.pixel(px.left)),
            right: Some(self.pixel(px.right)),
        }
    }

    fn corners(&mut self, t_capture_s: f64) -> [Vector3<f64>; 4] {
        let (p, r) = (p_true(t_capture_s), r_true(t_capture_s));
        marker_target().map(|c| {
            let px = self.rig.project(&(p + r * c)).expect("visible");
            let (l, rp) = (self.pixel(px.left), self.pixel(px.right));
            self.rig
                .triangulate(&l, &rp, SIGMA_PX)
                .expect("triangulable")
                .p
        })
    }
}

/// A filter run for 3 s of 1 kHz ticks and 30 Hz frames with 33 ms latency, ending at a frame
/// tick; returns it with its clock.
fn converged(model: MotionModel, sim: &mut Sim) -> (TargetEkf, f64) {
    let config = TargetEkfConfig {
        motion_model: model,
        pixel_sigma_px: SIGMA_PX,
        corner_sigma_px: SIGMA_PX,
        ..TargetEkfConfig::default()
    };
    let mut filter = TargetEkf::new(sim.rig, config).expect("valid config");
    let last = 90 * FRAME_TICKS;
    for tick in 0..=last {
        let t = tick as f64 * TICK_S;
        filter.predict_to(t).expect("forward");
        if tick >= FRAME_TICKS && tick % FRAME_TICKS == 0 {
            let t_capture = t - FRAME_TICKS as f64 * TICK_S;
            filter.update(&sim.measurement(t_capture));
            let corners = sim.corners(t_capture);
            filter.update_orientation(t_capture, &corners, &marker_target());
        }
    }
    (filter, last as f64 * TICK_S)
}

fn ekf(c: &mut Criterion) {
    let mut sim = Sim {
        rig: rig(),
        rng: StdRng::seed_from_u64(7),
        noise: Normal::new(0.0, SIGMA_PX).expect("valid sigma"),
    };
    for (model, suffix) in [
        (MotionModel::ConstantVelocity, ""),
        (MotionModel::ConstantAcceleration, "_ca"),
    ] {
        let (base, t_now) = converged(model, &mut sim);

        // Predictions at 1 ms steps; the filter is reset every 1000 ticks so that the state stays
        // that of a tracked target.
        let mut filter = base.clone();
        let mut tick = 0_u32;
        c.bench_function(&format!("ekf_predict{suffix}"), |b| {
            b.iter(|| {
                tick += 1;
                if tick == 1000 {
                    tick = 1;
                    filter = base.clone();
                }
                black_box(filter.predict_to(black_box(t_now + f64::from(tick) * TICK_S)))
            })
        });

        // Measurements captured a frame after the last one; zero latency for the stereo and mono
        // cases, 33 ms for the latent one.
        let t_next = t_now + FRAME_TICKS as f64 * TICK_S;
        let stereo: Vec<TargetMeasurement> = (0..64).map(|_| sim.measurement(t_next)).collect();
        let mut at_clock = base.clone();
        at_clock.predict_to(t_next).expect("forward");
        let mut latent_base = base.clone();
        latent_base
            .predict_to(t_next + FRAME_TICKS as f64 * TICK_S)
            .expect("forward");
        let cases = [
            ("ekf_update_stereo", &at_clock, false),
            ("ekf_update_mono", &at_clock, true),
            ("ekf_update_latent", &latent_base, false),
        ];
        for (name, start, mono) in cases {
            let mut i = 0;
            let first = {
                let mut f = start.clone();
                let mut m = stereo[0];
                if mono {
                    m.right = None;
                }
                f.update(&m).status
            };
            assert_eq!(first, UpdateStatus::Accepted, "{name}");
            c.bench_function(&format!("{name}{suffix}"), |b| {
                b.iter_batched_ref(
                    || start.clone(),
                    |f| {
                        i = (i + 1) % stereo.len();
                        let mut m = stereo[i];
                        if mono {
                            m.right = None;
                        }
                        black_box(f.update(black_box(&m)))
                    },
                    BatchSize::SmallInput,
                )
            });
        }

        if suffix.is_empty() {
            let corners: Vec<[Vector3<f64>; 4]> = (0..64).map(|_| sim.corners(t_next)).collect();
            let model_corners = marker_target();
            let mut i = 0;
            c.bench_function("ekf_orientation_update", |b| {
                b.iter_batched_ref(
                    || at_clock.clone(),
                    |f| {
                        i = (i + 1) % corners.len();
                        black_box(f.update_orientation(t_next, &corners[i], &model_corners))
                    },
                    BatchSize::SmallInput,
                )
            });
        }
        // Keep the generator's draws independent of the benchmark's iteration counts.
        sim.rng = StdRng::seed_from_u64(sim.rng.random());
    }
}

criterion_group!(benches, ekf);
criterion_main!(benches);
