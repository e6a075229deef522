//! `uvs-cli report`: read a run's MCAP back, with no simulator, and re-derive its summary and
//! plots. `simulate` makes its plots the same way, from the file it has just written.

use std::path::Path;

use anyhow::{Context, Result, bail};
use nalgebra::{Isometry3, Vector3};
use uvs_core::controller::Mode;
use uvs_sim::metrics::{Metrics, Sample, Summary, pose_error, workspace_error_mm};

use crate::log::{RunInfo, TickIn, parse_calibration};

/// A log read back.
pub struct RunLog {
    /// `/uvs/run`.
    pub info: RunInfo,
    /// Every `/uvs/tick`, in order.
    pub ticks: Vec<TickIn>,
    /// `/uvs/summary`, if the run wrote one.
    pub logged_summary: Option<Summary>,
}

/// Read `path`.
///
/// # Errors
/// The file is not a uvs MCAP log (named, with why).
pub fn read(path: &Path) -> Result<RunLog> {
    let bytes = std::fs::read(path).with_context(|| format!("{}: cannot read", path.display()))?;
    let mut info = None;
    let mut ticks = Vec::new();
    let mut logged_summary = None;
    let stream = mcap::MessageStream::new(&bytes)
        .with_context(|| format!("{}: not an MCAP file", path.display()))?;
    for message in stream {
        let m = message.with_context(|| format!("{}: damaged MCAP file", path.display()))?;
        match m.channel.topic.as_str() {
            "/uvs/run" => {
                info = Some(serde_json::from_slice::<RunInfo>(&m.data).with_context(|| {
                    format!("{}: /uvs/run message does not parse", path.display())
                })?);
            }
            "/uvs/tick" => {
                ticks.push(serde_json::from_slice::<TickIn>(&m.data).with_context(|| {
                    format!(
                        "{}: /uvs/tick message {} does not parse",
                        path.display(),
                        ticks.len()
                    )
                })?)
            }
            "/uvs/summary" => logged_summary = serde_json::from_slice(&m.data).ok(),
            _ => {}
        }
    }
    let Some(info) = info else {
        bail!(
            "{}: no /uvs/run message (not a uvs-cli simulate log)",
            path.display()
        );
    };
    Ok(RunLog {
        info,
        ticks,
        logged_summary,
    })
}

fn inf(x: Option<f64>) -> f64 {
    x.unwrap_or(f64::INFINITY)
}

/// The summary the metrics give for the logged ticks (the same code as the simulator's).
///
/// # Errors
/// A tick names a mode or calibration state this build does not know.
pub fn summarise(log: &RunLog) -> Result<Summary> {
    let mut metrics = Metrics::new(log.info.metrics_config(), log.ticks.len());
    for (i, t) in log.ticks.iter().enumerate() {
        let mode = Mode::from_name(&t.mode)
            .with_context(|| format!("/uvs/tick {i}: unknown mode `{}`", t.mode))?;
        let calibration = parse_calibration(&t.calibration).with_context(|| {
            format!(
                "/uvs/tick {i}: unknown calibration state `{}`",
                t.calibration
            )
        })?;
        metrics.observe(&Sample {
            t_s: t.t_s,
            wall_s: t.wall_s,
            mode,
            calibration,
            q: &t.q,
            qd: &t.qd,
            flange: t.flange.iso(),
            target_seen: t.target_seen.then(|| t.target.iso()),
            rig_true: t.rig_true.iso(),
            rig_estimate: t.rig_estimate.map(|p| p.iso()),
            min_human_m: inf(t.min_human_m),
            min_table_m: inf(t.min_table_m),
            min_self_m: inf(t.min_self_m),
            controller_tick_us: t.controller_tick_us,
            contacts_started: t.contacts_started,
        });
    }
    Ok(metrics.summary())
}

/// Per-tick series the plots draw (time in s).
pub struct Series {
    /// Time (s).
    pub t: Vec<f64>,
    /// Calibration rotation error (deg), NaN without an estimate.
    pub calib_rot_deg: Vec<f64>,
    /// Calibration workspace error (mm).
    pub calib_ws_mm: Vec<f64>,
    /// Tracking error (mm) where the metrics count it, NaN elsewhere.
    pub tracking_mm: Vec<f64>,
    /// True distances (m).
    pub human_m: Vec<f64>,
    /// Table clearance (m).
    pub table_m: Vec<f64>,
    /// Link–link distance (m).
    pub self_m: Vec<f64>,
    /// Joint angles (rad), per joint.
    pub q: Vec<Vec<f64>>,
    /// Force magnitudes (N), per name in [`crate::log::FORCE_NAMES`].
    pub forces: Vec<Vec<f64>>,
    /// Flange, target, head, hands positions (m).
    pub flange: Vec<Vector3<f64>>,
    /// Target.
    pub target: Vec<Vector3<f64>>,
    /// Person (head, left hand, right hand), NaN when absent.
    pub person: [Vec<Vector3<f64>>; 3],
}

/// Take every `step`-th tick (and the last) into the plot series.
pub fn series(log: &RunLog, max_points: usize) -> Series {
    let n = log.ticks.len();
    let step = n.div_ceil(max_points.max(1)).max(1);
    let dof = log.info.lower.len();
    let nan3 = Vector3::repeat(f64::NAN);
    let point = |p: &Option<[Option<f64>; 3]>| match p {
        Some([Some(x), Some(y), Some(z)]) => Vector3::new(*x, *y, *z),
        _ => nan3,
    };
    let mut s = Series {
        t: Vec::new(),
        calib_rot_deg: Vec::new(),
        calib_ws_mm: Vec::new(),
        tracking_mm: Vec::new(),
        human_m: Vec::new(),
        table_m: Vec::new(),
        self_m: Vec::new(),
        q: vec![Vec::new(); dof],
        forces: vec![Vec::new(); crate::log::FORCE_NAMES.len()],
        flange: Vec::new(),
        target: Vec::new(),
        person: [Vec::new(), Vec::new(), Vec::new()],
    };
    for (i, t) in log.ticks.iter().enumerate() {
        if i % step != 0 && i + 1 != n {
            continue;
        }
        s.t.push(t.t_s);
        let rig: Isometry3<f64> = t.rig_true.iso();
        match t.rig_estimate {
            Some(e) => {
                let e = e.iso();
                s.calib_rot_deg.push(pose_error(&e, &rig).0);
                s.calib_ws_mm.push(workspace_error_mm(&e, &rig));
            }
            None => {
                s.calib_rot_deg.push(f64::NAN);
                s.calib_ws_mm.push(f64::NAN);
            }
        }
        let flange = t.flange.iso();
        let target = t.target.iso();
        let tracking = if t.mode == Mode::Tracking.name() && t.target_seen {
            let normal = target.rotation * Vector3::z();
            let goal = target.translation.vector + normal * log.info.tracking_standoff_m;
            (flange.translation.vector - goal).norm() * 1e3
        } else {
            f64::NAN
        };
        s.tracking_mm.push(tracking);
        s.human_m.push(t.min_human_m.unwrap_or(f64::NAN));
        s.table_m.push(t.min_table_m.unwrap_or(f64::NAN));
        s.self_m.push(t.min_self_m.unwrap_or(f64::NAN));
        for (j, q) in s.q.iter_mut().enumerate() {
            q.push(t.q.get(j).copied().unwrap_or(f64::NAN));
        }
        for (k, name) in crate::log::FORCE_NAMES.iter().enumerate() {
            let v = t
                .controller
                .as_ref()
                .and_then(|c| c.forces.get(*name))
                .map_or(f64::NAN, |f| match f {
                    [Some(x), Some(y), Some(z)] => Vector3::new(*x, *y, *z).norm(),
                    _ => f64::NAN,
                });
            s.forces[k].push(v);
        }
        s.flange.push(flange.translation.vector);
        s.target.push(target.translation.vector);
        s.person[0].push(point(&t.person_head));
        s.person[1].push(point(&t.person_hand_left));
        s.person[2].push(point(&t.person_hand_right));
    }
    s
}

/// Write `summary.json` and the plots of `log` into `out`; returns the summary and the plot
/// files written (or why there are none).
///
/// # Errors
/// `out` cannot be written.
pub fn write_outputs(
    log: &RunLog,
    summary: &Summary,
    out: &Path,
) -> Result<std::result::Result<Vec<std::path::PathBuf>, String>> {
    std::fs::create_dir_all(out).with_context(|| format!("{}: cannot create", out.display()))?;
    let json = serde_json::to_string_pretty(summary)?;
    let path = out.join("summary.json");
    std::fs::write(&path, json + "\n")
        .with_context(|| format!("{}: cannot write", path.display()))?;
    let plots = out.join("plots");
    std::fs::create_dir_all(&plots)
        .with_context(|| format!("{}: cannot create", plots.display()))?;
    Ok(crate::plots::draw_all(log, &series(log, 4000), &plots))
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;
    use std::sync::atomic::AtomicBool;

    use uvs_sim::episode::{Episode, EpisodeOptions};
    use uvs_sim::scenario::Scenario;

    use crate::log::{McapRecorder, RunInfo};

    /// The summary `report` derives from the log equals the one the episode computed.
    #[test]
    fn summary_from_the_log_equals_the_episode_summary() {
        let scenario = Scenario::builtin("rig-move").expect("built-in");
        let mut episode = Episode::new(
            &scenario,
            EpisodeOptions {
                duration_s: Some(0.5),
                ..EpisodeOptions::default()
            },
        )
        .expect("episode");
        let dir = std::env::temp_dir().join(format!("uvs-cli-report-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        let path = dir.join("run.mcap");
        let info = RunInfo::of(&episode);
        let mut recorder =
            McapRecorder::create(&path, &episode, &info, Arc::new(AtomicBool::new(false)))
                .expect("recorder");
        let summary = episode.run(&mut recorder).expect("run");
        recorder
            .finish(Some(&summary), episode.time_s())
            .expect("finish");
        let log = super::read(&path).expect("read back");
        let _ = std::fs::remove_dir_all(&dir);
        assert_eq!(log.ticks.len(), 500);
        assert_eq!(log.info, info);
        assert_eq!(super::summarise(&log).expect("summary"), summary);
        assert_eq!(log.logged_summary, Some(summary));
    }
}
