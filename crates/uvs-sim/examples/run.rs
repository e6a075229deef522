//! Run a built-in scenario with no log and print its summary as JSON, where the wall time
//! went, and what the stereo rig saw of each marker's corners:
//! `cargo run --release -p uvs-sim --example run -- default [seed] [duration_s] [projected|rendered]`
//! (in rendered mode also the detector's corner error against the truth).

use std::collections::BTreeMap;

use uvs_sim::episode::{Episode, EpisodeOptions, Recorder, TickRecord};
use uvs_sim::scenario::{CameraMode, Scenario};

/// Counts what the target's and the end-effector marker's corners met, by kind.
#[derive(Default)]
struct Fates {
    target: BTreeMap<String, usize>,
    marker: BTreeMap<String, usize>,
}

impl Recorder for Fates {
    type Error = std::convert::Infallible;
    fn record(&mut self, tick: &TickRecord<'_>) -> Result<(), Self::Error> {
        if let Some(c) = tick.capture {
            for f in c.target.iter().flatten() {
                *self.target.entry(format!("{f:?}")).or_default() += 1;
            }
            for f in c.marker.iter().flatten() {
                *self.marker.entry(format!("{f:?}")).or_default() += 1;
            }
        }
        Ok(())
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let name = args.next().unwrap_or_else(|| "default".into());
    let seed = args.next().map(|s| s.parse()).transpose()?;
    let duration_s = args.next().map(|s| s.parse()).transpose()?;
    let camera = args
        .next()
        .map(|m| {
            CameraMode::from_name(&m).ok_or(format!("camera mode {m:?}: projected or rendered"))
        })
        .transpose()?;
    let scenario = Scenario::builtin(&name)?;
    let mut episode = Episode::new(
        &scenario,
        EpisodeOptions {
            seed,
            duration_s,
            camera,
            ..EpisodeOptions::default()
        },
    )?;
    let mut fates = Fates::default();
    let summary = match episode.run(&mut fates) {
        Ok(s) => s,
        Err(never) => match never {},
    };
    println!("{}", serde_json::to_string_pretty(&summary)?);
    eprintln!("{:?}", episode.profile());
    eprintln!("target corners (both images): {:?}", fates.target);
    eprintln!("end-effector marker corners: {:?}", fates.marker);
    let mut errors: Vec<f32> = episode.rendered_corner_errors_px().to_vec();
    if !errors.is_empty() {
        errors.sort_by(f32::total_cmp);
        let rms = (errors.iter().map(|e| e * e).sum::<f32>() / errors.len() as f32).sqrt();
        let p95 = errors[(errors.len() * 95 / 100).min(errors.len() - 1)];
        eprintln!(
            "rendered: {} corners detected (left), error against the truth RMS {rms:.3} px, p95 {p95:.3} px",
            errors.len()
        );
    }
    Ok(())
}
