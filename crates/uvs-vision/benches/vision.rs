//! Rendering and detection on 640×480 frames (the aims: rendering ≤ 2 ms a frame,
//! detection on a stereo pair with 2–6 markers ≤ 2.5 ms). `cargo bench -p uvs-vision`.

// criterion_group! generates an undocumented function.
#![allow(missing_docs)]

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::{Isometry3, Translation3, UnitQuaternion};
use uvs_core::camera::{Distortion, PinholeCamera};
use uvs_vision::opencv::prelude::MatTraitConst;
use uvs_vision::render::{CameraRenderer, MarkerInView, RenderSettings};
use uvs_vision::{DetectorSettings, Dictionary, MarkerDetector};

fn camera() -> PinholeCamera {
    PinholeCamera::from_hfov(640, 480, 60f64.to_radians())
        .expect("camera")
        .with_distortion(Distortion {
            k1: -0.1,
            k2: 0.02,
            ..Distortion::default()
        })
        .expect("distortion")
}

/// `n` still markers spread over the image, 1.2–2 m away, 60–80 mm.
fn markers(n: usize, moving: bool) -> Vec<MarkerInView> {
    (0..n)
        .map(|k| {
            let x = -0.45 + 0.9 * (k as f64 + 0.5) / n as f64;
            let z = 1.2 + 0.15 * (k % 4) as f64;
            let pose = Isometry3::from_parts(
                Translation3::new(x, 0.12 * ((k % 3) as f64 - 1.0), z),
                UnitQuaternion::from_euler_angles(std::f64::consts::PI + 0.2, 0.15 * k as f64, 0.1),
            );
            let end = if moving {
                Isometry3::from_parts(
                    Translation3::from(
                        pose.translation.vector + nalgebra::Vector3::new(0.004, 0.0, 0.0),
                    ),
                    pose.rotation,
                )
            } else {
                pose
            };
            MarkerInView {
                id: k as i32,
                side_m: 0.06 + 0.01 * (k % 3) as f64,
                cam_T_marker_start: pose,
                cam_T_marker_end: end,
            }
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let mut r = CameraRenderer::new(
        camera(),
        Dictionary::by_name("DICT_4X4_50").expect("dict"),
        RenderSettings::default(),
    )
    .expect("renderer");
    for n in [2usize, 6] {
        let m = markers(n, false);
        c.bench_function(&format!("render 640x480, {n} still markers"), |b| {
            b.iter(|| r.render(&m, &[]).expect("render").rows())
        });
        let m = markers(n, true);
        c.bench_function(&format!("render 640x480, {n} markers moving 2 px"), |b| {
            b.iter(|| r.render(&m, &[]).expect("render").rows())
        });
    }
    let mut det = MarkerDetector::new("DICT_4X4_50", DetectorSettings::default()).expect("det");
    for n in [2usize, 6] {
        let left = r
            .render(&markers(n, false), &[])
            .expect("render")
            .try_clone()
            .expect("clone");
        let right = left.try_clone().expect("clone");
        c.bench_function(&format!("detect a 640x480 stereo pair, {n} markers"), |b| {
            b.iter(|| {
                det.detect(&left).expect("detect").len() + det.detect(&right).expect("detect").len()
            })
        });
        // The stream the simulator and the cameras give: whole images every 15th frame, the
        // markers' surroundings in between.
        let mut tracking = [
            uvs_vision::TrackingDetector::new(
                MarkerDetector::new("DICT_4X4_50", DetectorSettings::default()).expect("det"),
                15,
            )
            .expect("tracking"),
            uvs_vision::TrackingDetector::new(
                MarkerDetector::new("DICT_4X4_50", DetectorSettings::default()).expect("det"),
                15,
            )
            .expect("tracking"),
        ];
        c.bench_function(
            &format!("track a 640x480 stereo pair, {n} markers (full search 1 in 15)"),
            |b| {
                b.iter(|| {
                    tracking[0].detect(&left).expect("detect").len()
                        + tracking[1].detect(&right).expect("detect").len()
                })
            },
        );
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(3));
    targets = bench
}
criterion_main!(benches);
