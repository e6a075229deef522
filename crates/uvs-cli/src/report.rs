//! `uvs-cli report`: read a run's MCAP back, with no simulator, and re-derive its summary and
//! plots. `simulate` makes its plots the same way, from the file it has just written.

use std::path::Path;

use anyhow::{Context, Result, bail};
use nalgebra::{Isometry3, UnitQuaternion, Vector3};
use uvs_core::controller::Mode;
use uvs_sim::metrics::{
    Metrics, Phase, Sample, Summary, pose_error, tracking_goal, workspace_error_mm,
};

use crate::log::{RunInfo, TickIn, parse_calibration};

/// A log read back: what the plots and the summary table need, gathered in one streaming pass
/// (the file is never held whole, nor its ticks).
pub struct RunLog {
    /// `/uvs/run`.
    pub info: RunInfo,
    /// Number of `/uvs/tick` messages.
    pub ticks: usize,
    /// The summary the metrics derive from the ticks (the simulator's code).
    pub summary: Summary,
    /// The ticks the plots draw (at most about [`PLOT_POINTS`], the last one always).
    pub series: Series,
    /// The tracking phases (acquisition, recovery, steady, constrained), for the plots.
    pub phases: Vec<Phase>,
    /// `/uvs/summary`, if the run wrote one.
    pub logged_summary: Option<Summary>,
    /// Why reading stopped before the end of the file (a truncated or damaged file): the ticks
    /// before the damage are all here; `None` when the whole file was read.
    pub damage: Option<String>,
}

/// About how many ticks the plots keep.
pub const PLOT_POINTS: usize = 4000;

/// Largest MCAP record `read` accepts (bytes): a uvs tick is a few kB, a chunk about a MB, a
/// camera image a few hundred kB. A length field beyond it is damage, refused before anything
/// is allocated for it.
const RECORD_LIMIT_BYTES: usize = 64 << 20;

/// Read `path` in one pass. Damage after the first tick (a run killed mid-write, a file cut
/// short) ends the reading there and is reported in [`RunLog::damage`]: what came before is
/// not lost.
///
/// # Errors
/// The file cannot be read or is not a uvs MCAP log (named, with why): damaged before its first
/// tick (a record length beyond the limit among the damage), a tick before `/uvs/run`, a
/// message that does not parse, a mode or calibration state this build does not know.
pub fn read(path: &Path) -> Result<RunLog> {
    let file =
        std::fs::File::open(path).with_context(|| format!("{}: cannot read", path.display()))?;
    // Every length field is checked against the limit before a byte is allocated for it; the
    // file is read in pieces as the records need them.
    let options = mcap::sans_io::LinearReaderOptions::default()
        .with_record_length_limit(RECORD_LIMIT_BYTES)
        .with_validate_chunk_crcs(true);
    let reader = mcap::io::MessageReader::new_with_options(std::io::BufReader::new(file), options);
    let damaged = || format!("{}: damaged MCAP file", path.display());
    let mut state: Option<(RunInfo, Metrics, SeriesBuilder)> = None;
    let mut ticks = 0usize;
    let mut logged_summary = None;
    let mut damage = None;
    for message in reader {
        let m = match message {
            Ok(m) => m,
            Err(e) if ticks > 0 => {
                damage = Some(format!("{} after tick {ticks}: {e}", damaged()));
                break;
            }
            Err(e) => return Err(anyhow::Error::new(e).context(damaged())),
        };
        match m.channel.topic.as_str() {
            "/uvs/run" => {
                let info = serde_json::from_slice::<RunInfo>(&m.data).with_context(|| {
                    format!("{}: /uvs/run message does not parse", path.display())
                })?;
                if state.is_some() {
                    bail!("{}: a second /uvs/run message", path.display());
                }
                let metrics = Metrics::new(info.metrics_config(), 0);
                let series = SeriesBuilder::new(info.lower.len(), PLOT_POINTS);
                state = Some((info, metrics, series));
            }
            "/uvs/tick" => {
                let Some((info, metrics, series)) = state.as_mut() else {
                    bail!("{}: /uvs/tick before /uvs/run", path.display());
                };
                let tick = serde_json::from_slice::<TickIn>(&m.data).with_context(|| {
                    format!(
                        "{}: /uvs/tick message {ticks} does not parse",
                        path.display()
                    )
                })?;
                observe(metrics, &tick).with_context(|| format!("{}", path.display()))?;
                series.push(info, tick);
                ticks += 1;
            }
            "/uvs/summary" => logged_summary = serde_json::from_slice(&m.data).ok(),
            _ => {}
        }
    }
    let Some((info, metrics, series)) = state else {
        bail!(
            "{}: no /uvs/run message (not a uvs-cli simulate log)",
            path.display()
        );
    };
    Ok(RunLog {
        series: series.finish(&info),
        summary: metrics.summary(),
        phases: metrics.tracking_phases(),
        info,
        ticks,
        logged_summary,
        damage,
    })
}

fn inf(x: Option<f64>) -> f64 {
    x.unwrap_or(f64::INFINITY)
}

/// Feed one logged tick to the metrics: the same per-tick sample the simulator fed them.
fn observe(metrics: &mut Metrics, t: &TickIn) -> Result<()> {
    let mode = Mode::from_name(&t.mode)
        .with_context(|| format!("/uvs/tick at {} s: unknown mode `{}`", t.t_s, t.mode))?;
    let calibration = parse_calibration(&t.calibration).with_context(|| {
        format!(
            "/uvs/tick at {} s: unknown calibration state `{}`",
            t.t_s, t.calibration
        )
    })?;
    let dof = metrics.config().lower.len();
    if t.q.len() != dof || t.qd.len() != dof {
        bail!(
            "/uvs/tick at {} s: {} joint values for a {dof}-joint robot",
            t.t_s,
            t.q.len()
        );
    }
    metrics.observe(&Sample {
        t_s: t.t_s,
        wall_s: t.wall_s,
        mode,
        calibration,
        q: &t.q,
        qd: &t.qd,
        flange: t.flange.iso(),
        target_seen: t.target.filter(|_| t.target_seen).map(|p| p.iso()),
        marker_seen: t.marker_seen,
        rig_true: t.rig_true.map(|p| p.iso()),
        rig_estimate: t.rig_estimate.map(|p| p.iso()),
        min_human_m: inf(t.min_human_m),
        min_table_m: inf(t.min_table_m),
        min_self_m: inf(t.min_self_m),
        sigma_min: t.sigma_min.unwrap_or(f64::NAN),
        controller_tick_us: t.controller_tick_us,
        contacts_started: t.contacts_started,
        goal_reachable: t.goal_reachable,
        acquisition_floor_s: t.acquisition_floor_s,
        goal_estimate: t.goal.map(Vector3::from),
        normal_estimate: t.goal_normal.map(Vector3::from),
        field_active: t.field_active,
        human_approach_mps: t.human_approach_mps.unwrap_or(f64::NAN),
        near_person_speed_mps: t.near_person_speed_mps.unwrap_or(f64::NAN),
        human_part: t.human_part.as_deref(),
    });
    Ok(())
}

/// Per-tick series the plots draw (time in s).
#[derive(Default)]
pub struct Series {
    /// Time (s).
    pub t: Vec<f64>,
    /// Calibration rotation error (deg), NaN without an estimate.
    pub calib_rot_deg: Vec<f64>,
    /// Calibration workspace error (mm).
    pub calib_ws_mm: Vec<f64>,
    /// Tracking error (mm) where the metrics count it, NaN elsewhere.
    pub tracking_mm: Vec<f64>,
    /// Whether the controller was in `Tracking` mode.
    pub in_tracking: Vec<bool>,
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

impl Series {
    /// Keep every other point (the first one included).
    fn halve(&mut self) {
        fn every_other<T>(v: &mut Vec<T>) {
            let mut k = 0;
            v.retain(|_| {
                k += 1;
                k % 2 == 1
            });
        }
        every_other(&mut self.t);
        every_other(&mut self.calib_rot_deg);
        every_other(&mut self.calib_ws_mm);
        every_other(&mut self.tracking_mm);
        every_other(&mut self.in_tracking);
        every_other(&mut self.human_m);
        every_other(&mut self.table_m);
        every_other(&mut self.self_m);
        self.q.iter_mut().for_each(every_other);
        self.forces.iter_mut().for_each(every_other);
        every_other(&mut self.flange);
        every_other(&mut self.target);
        self.person.iter_mut().for_each(every_other);
    }

    fn push(&mut self, info: &RunInfo, t: &TickIn) {
        let nan3 = Vector3::repeat(f64::NAN);
        let point = |p: &Option<[Option<f64>; 3]>| match p {
            Some([Some(x), Some(y), Some(z)]) => Vector3::new(*x, *y, *z),
            _ => nan3,
        };
        self.t.push(t.t_s);
        match t.rig_estimate.zip(t.rig_true) {
            Some((e, rig)) => {
                let (e, rig): (Isometry3<f64>, Isometry3<f64>) = (e.iso(), rig.iso());
                self.calib_rot_deg.push(pose_error(&e, &rig).0);
                self.calib_ws_mm.push(workspace_error_mm(&e, &rig));
            }
            None => {
                self.calib_rot_deg.push(f64::NAN);
                self.calib_ws_mm.push(f64::NAN);
            }
        }
        let flange = t.flange.iso();
        let target = t.target.map(|p| p.iso());
        let tracking = if let Some(target) =
            target.filter(|_| t.mode == Mode::Tracking.name() && t.target_seen)
        {
            let goal = tracking_goal(
                &target,
                info.tracking_standoff_m,
                &UnitQuaternion::identity(),
            );
            (flange.translation.vector - goal.translation.vector).norm() * 1e3
        } else {
            f64::NAN
        };
        self.tracking_mm.push(tracking);
        self.in_tracking.push(t.mode == Mode::Tracking.name());
        self.human_m.push(t.min_human_m.unwrap_or(f64::NAN));
        self.table_m.push(t.min_table_m.unwrap_or(f64::NAN));
        self.self_m.push(t.min_self_m.unwrap_or(f64::NAN));
        for (j, q) in self.q.iter_mut().enumerate() {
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
            self.forces[k].push(v);
        }
        self.flange.push(flange.translation.vector);
        self.target
            .push(target.map_or(nan3, |p| p.translation.vector));
        self.person[0].push(point(&t.person_head));
        self.person[1].push(point(&t.person_hand_left));
        self.person[2].push(point(&t.person_hand_right));
    }
}

/// Decimates the ticks into a [`Series`] as they stream by: every `step`-th tick, the step
/// doubling whenever twice the wanted number of points is reached, and the last tick.
struct SeriesBuilder {
    series: Series,
    max_points: usize,
    step: usize,
    seen: usize,
    /// The latest tick not kept (drawn at the end, so the plots reach the end of the run).
    last: Option<TickIn>,
}

impl SeriesBuilder {
    fn new(dof: usize, max_points: usize) -> Self {
        Self {
            series: Series {
                q: vec![Vec::new(); dof],
                forces: vec![Vec::new(); crate::log::FORCE_NAMES.len()],
                ..Series::default()
            },
            max_points: max_points.max(1),
            step: 1,
            seen: 0,
            last: None,
        }
    }

    fn push(&mut self, info: &RunInfo, tick: TickIn) {
        if self.seen % self.step == 0 {
            self.series.push(info, &tick);
            self.last = None;
            if self.series.t.len() >= 2 * self.max_points {
                self.series.halve();
                self.step *= 2;
            }
        } else {
            self.last = Some(tick);
        }
        self.seen += 1;
    }

    fn finish(mut self, info: &RunInfo) -> Series {
        if let Some(tick) = self.last.take() {
            self.series.push(info, &tick);
        }
        self.series
    }
}

/// Write `summary.json` and the plots of `log` into `out`; returns the summary and the plot
/// files written (or why there are none).
///
/// # Errors
/// `out` cannot be written.
pub fn write_outputs(
    log: &RunLog,
    out: &Path,
) -> Result<std::result::Result<Vec<std::path::PathBuf>, String>> {
    let summary = &log.summary;
    std::fs::create_dir_all(out).with_context(|| format!("{}: cannot create", out.display()))?;
    let json = serde_json::to_string_pretty(summary)?;
    let path = out.join("summary.json");
    std::fs::write(&path, json + "\n")
        .with_context(|| format!("{}: cannot write", path.display()))?;
    let plots = out.join("plots");
    std::fs::create_dir_all(&plots)
        .with_context(|| format!("{}: cannot create", plots.display()))?;
    Ok(crate::plots::draw_all(log, &log.series, &plots))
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
        assert_eq!(log.ticks, 500);
        assert_eq!(log.info, info);
        assert_eq!(log.summary, summary);
        assert_eq!(log.logged_summary, Some(summary));
        // Every tick fits in the plots' 4000 points: all kept, in order.
        assert_eq!(log.series.t.len(), 500);
        assert!(log.series.t.windows(2).all(|w| w[0] < w[1]));
    }
}
