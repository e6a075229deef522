//! The tracking part of the metrics: what the error was, in which phase, and why.
//!
//! Every tick in `Tracking` mode whose latest camera frame shows the target is a *tracking
//! tick*. A *stint* is one uninterrupted stay in `Tracking`. Within a stint, the ticks where the
//! true goal cannot be reached ([`crate::reach`]) are *constrained*; the others form runs, each
//! of which starts *settling*: an acquisition at the start of the stint, a recovery after a
//! constrained run. A run has settled at its first tick from which the position error stays
//! below [`SETTLE_BAND_MM`] and the orientation error below [`SETTLE_BAND_DEG`] for
//! [`SETTLE_HOLD_S`] (the flange often arrives turned far from the target's orientation, and
//! the turn takes longer than the approach); from there to the end of the run its ticks are
//! *steady*, whatever the error does later (an excursion after settling is a following error
//! and counts). A run that ends before it settles has no steady ticks.
//!
//! The steady figures (error, its parts, field activity, path ratio) are over the steady ticks
//! only: the following a user sees once the arm has caught up, while it can catch up at all.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// The settling band (mm): the position error must stay below it for [`SETTLE_HOLD_S`].
pub const SETTLE_BAND_MM: f64 = 50.0;

/// The settling band of the orientation error (deg).
pub const SETTLE_BAND_DEG: f64 = 10.0;

/// How long the error must stay in the band for the run to count as settled (s).
pub const SETTLE_HOLD_S: f64 = 0.5;

/// One tracking tick, as kept for the analysis.
#[derive(Debug, Clone, Copy)]
pub(crate) struct TrackTick {
    pub t_s: f64,
    /// True flange position (base, m).
    pub flange: Vector3<f64>,
    /// True tracking goal (base, m).
    pub goal: Vector3<f64>,
    /// Orientation error (deg).
    pub orientation_deg: f64,
    /// The controller's goal against the true goal (mm; NaN without one).
    pub estimation_mm: f64,
    /// The controller's target normal against the true one (deg; NaN without one).
    pub normal_deg: f64,
    /// The flange against the controller's goal (mm; NaN without one).
    pub following_mm: f64,
    pub reachable: bool,
    /// The bang-bang floor of the stint's move (s), on its first tick; NaN elsewhere.
    pub floor_s: f64,
    pub field_active: bool,
    /// Index of the stint.
    pub stint: usize,
}

impl TrackTick {
    fn error(&self) -> Vector3<f64> {
        self.flange - self.goal
    }

    pub(crate) fn error_mm(&self) -> f64 {
        self.error().norm() * 1e3
    }
}

/// One entry into tracking (`summary.json`: `tracking.acquisitions`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Acquisition {
    /// When the controller entered `Tracking` (s).
    pub t_s: f64,
    /// The error at the first tracking tick (mm).
    pub start_error_mm: f64,
    /// From the entry until the error settled ([`SETTLE_BAND_MM`] and [`SETTLE_BAND_DEG`] for
    /// [`SETTLE_HOLD_S`]) (s);
    /// `None`: it did not settle (the stint ended first, or the goal was out of reach).
    pub settle_s: Option<f64>,
    /// How far the flange went past the goal, along the direction it approached from, before
    /// it settled (mm; 0 for an approach from one side).
    pub overshoot_mm: f64,
    /// The time floor of the move at the entry: every joint from where it was to a
    /// configuration at the goal, rest to rest, at its speed limit and the safety filter's
    /// acceleration bound, the slowest deciding ([`crate::reach::bang_bang_s`]); `None` when
    /// the goal could not be reached at the entry.
    #[serde(default)]
    pub floor_s: Option<f64>,
}

/// What a stretch of tracking was (for the plots).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PhaseKind {
    /// Settling after an entry into tracking.
    Acquisition,
    /// Settling after the goal became reachable again.
    Recovery,
    /// Settled, goal reachable.
    Steady,
    /// The goal out of reach.
    Constrained,
}

/// A stretch of tracking of one kind, `[t0_s, t1_s]` (the times of its first and last ticks).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Phase {
    /// Its kind.
    pub kind: PhaseKind,
    /// First tick (s).
    pub t0_s: f64,
    /// Last tick (s).
    pub t1_s: f64,
}

/// The tracking analysis of a run.
#[derive(Debug, Clone, Default, PartialEq)]
pub(crate) struct Analysis {
    pub steady_mm: Vec<f64>,
    pub steady_orientation_sq: f64,
    pub estimation_sq: (f64, usize),
    pub normal_sq: (f64, usize),
    pub following_sq: (f64, usize),
    pub field_active: usize,
    pub flange_path_m: f64,
    pub goal_path_m: f64,
    pub constrained_s: f64,
    pub acquisitions: Vec<Acquisition>,
    pub recovery_s: Vec<Option<f64>>,
    pub phases: Vec<Phase>,
}

/// The first index `i` of `run` from which the error stays below the band for the hold time,
/// the run lasting at least that long after it.
fn settle_index(run: &[TrackTick]) -> Option<usize> {
    let last_t = run.last()?.t_s;
    let mut next_bad_t = f64::INFINITY;
    let mut first = None;
    for (i, tick) in run.iter().enumerate().rev() {
        if tick.error_mm() >= SETTLE_BAND_MM || tick.orientation_deg >= SETTLE_BAND_DEG {
            next_bad_t = tick.t_s;
            continue;
        }
        let hold_end = tick.t_s + SETTLE_HOLD_S - 1e-9;
        if next_bad_t >= hold_end && last_t >= hold_end {
            first = Some(i);
        }
    }
    first
}

fn add(sum: &mut (f64, usize), x: f64) {
    if x.is_finite() {
        sum.0 += x * x;
        sum.1 += 1;
    }
}

/// Analyse the tracking ticks (in order) of a run; `entries[k]` is the time stint `k` began,
/// `dt_s` the control period.
pub(crate) fn analyse(ticks: &[TrackTick], entries: &[f64], dt_s: f64) -> Analysis {
    let mut a = Analysis::default();
    let mut start = 0;
    while start < ticks.len() {
        // One stint.
        let stint = ticks[start].stint;
        let end = ticks[start..]
            .iter()
            .position(|t| t.stint != stint)
            .map_or(ticks.len(), |k| start + k);
        let entry_t = entries.get(stint).copied().unwrap_or(ticks[start].t_s);
        analyse_stint(&ticks[start..end], entry_t, dt_s, &mut a);
        start = end;
    }
    a
}

fn analyse_stint(ticks: &[TrackTick], entry_t: f64, dt_s: f64, a: &mut Analysis) {
    let mut acquisition = Acquisition {
        t_s: entry_t,
        start_error_mm: ticks.first().map_or(f64::NAN, TrackTick::error_mm),
        settle_s: None,
        overshoot_mm: 0.0,
        floor_s: ticks.first().map(|t| t.floor_s).filter(|f| f.is_finite()),
    };
    let mut start = 0;
    while start < ticks.len() {
        let reachable = ticks[start].reachable;
        let len = ticks[start..]
            .iter()
            .position(|t| t.reachable != reachable)
            .unwrap_or(ticks.len() - start);
        let run = &ticks[start..start + len];
        let (t0, t1) = (run[0].t_s, run[len - 1].t_s);
        if !reachable {
            a.constrained_s += len as f64 * dt_s;
            a.phases.push(Phase {
                kind: PhaseKind::Constrained,
                t0_s: t0,
                t1_s: t1,
            });
            start += len;
            continue;
        }
        let first_run = start == 0;
        let settled = settle_index(run);
        let settling_end = settled.map_or(len, |i| i);
        if settling_end > 0 {
            a.phases.push(Phase {
                kind: if first_run {
                    PhaseKind::Acquisition
                } else {
                    PhaseKind::Recovery
                },
                t0_s: t0,
                t1_s: run[settling_end - 1].t_s,
            });
        }
        if first_run {
            acquisition.settle_s = settled.map(|i| run[i].t_s - entry_t);
            // Overshoot: the error's component against the direction of the first error, over
            // the settling and the hold after it.
            if let Some(d) = run[0].error().try_normalize(1e-9) {
                let until = settled.map_or(f64::INFINITY, |i| run[i].t_s + SETTLE_HOLD_S);
                acquisition.overshoot_mm = run
                    .iter()
                    .take_while(|t| t.t_s <= until)
                    .map(|t| (-t.error().dot(&d)).max(0.0) * 1e3)
                    .fold(0.0, f64::max);
            }
        } else {
            a.recovery_s.push(settled.map(|i| run[i].t_s - t0));
        }
        if let Some(i) = settled {
            let steady = &run[i..];
            a.phases.push(Phase {
                kind: PhaseKind::Steady,
                t0_s: steady[0].t_s,
                t1_s: t1,
            });
            for (k, t) in steady.iter().enumerate() {
                let e = t.error_mm();
                a.steady_mm.push(e);
                a.steady_orientation_sq += t.orientation_deg * t.orientation_deg;
                add(&mut a.estimation_sq, t.estimation_mm);
                add(&mut a.normal_sq, t.normal_deg);
                add(&mut a.following_sq, t.following_mm);
                a.field_active += usize::from(t.field_active);
                // Path lengths between consecutive ticks only (not across an unseen gap).
                if k > 0 && t.t_s - steady[k - 1].t_s < 1.5 * dt_s {
                    a.flange_path_m += (t.flange - steady[k - 1].flange).norm();
                    a.goal_path_m += (t.goal - steady[k - 1].goal).norm();
                }
            }
        }
        start += len;
    }
    a.acquisitions.push(acquisition);
}

#[cfg(test)]
mod tests {
    use super::*;

    const DT: f64 = 0.001;

    /// A tracking tick at `t` whose flange is `error_mm` off the goal along x.
    fn tick(t: f64, error_mm: f64, reachable: bool, stint: usize) -> TrackTick {
        TrackTick {
            t_s: t,
            flange: Vector3::new(error_mm * 1e-3, 0.0, 0.0),
            goal: Vector3::zeros(),
            orientation_deg: 1.0,
            estimation_mm: 2.0,
            normal_deg: 0.5,
            following_mm: 3.0,
            reachable,
            floor_s: if t == 0.0 { 0.4 } else { f64::NAN },
            field_active: false,
            stint,
        }
    }

    /// An exponential approach from 300 mm with a 0.2 s time constant crosses 50 mm at
    /// 0.2·ln 6 = 0.358 s: that is the settle time, and the ticks after it are the steady ones.
    #[test]
    fn an_exponential_approach_settles_where_it_enters_the_band() {
        let ticks: Vec<_> = (0..2000)
            .map(|k| {
                let t = k as f64 * DT;
                tick(t, 300.0 * (-t / 0.2).exp(), true, 0)
            })
            .collect();
        let a = analyse(&ticks, &[0.0], DT);
        let settle = a.acquisitions[0].settle_s.expect("settled");
        assert!((settle - 0.2 * 6f64.ln()).abs() < 1.5e-3, "{settle}");
        assert_eq!(a.acquisitions[0].overshoot_mm, 0.0);
        assert!((a.acquisitions[0].start_error_mm - 300.0).abs() < 1e-9);
        assert_eq!(a.acquisitions[0].floor_s, Some(0.4));
        let steady = a.steady_mm.len();
        assert_eq!(steady, 2000 - 359, "{steady}");
        assert_eq!(a.phases.len(), 2);
        assert_eq!(a.phases[0].kind, PhaseKind::Acquisition);
        assert_eq!(a.phases[1].kind, PhaseKind::Steady);
    }

    /// A dip into the band shorter than the hold is not settling; a run too short to hold is
    /// never settled; passing through the goal is an overshoot.
    #[test]
    fn a_short_dip_does_not_settle_and_an_overshoot_is_measured() {
        let mut ticks = Vec::new();
        for k in 0..1500 {
            let t = k as f64 * DT;
            // 200 mm, a 0.1 s dip to 40 mm at 0.2 s, back to 200, then from 0.6 s past the
            // goal to −30 mm (on the other side) and slowly back to −5 mm.
            let e = if t < 0.2 {
                200.0
            } else if t < 0.3 {
                40.0
            } else if t < 0.6 {
                200.0
            } else {
                -30.0 + 25.0 * ((t - 0.6) / 0.9)
            };
            ticks.push(tick(t, e, true, 0));
        }
        let a = analyse(&ticks, &[0.0], DT);
        let acq = &a.acquisitions[0];
        assert!(
            (acq.settle_s.expect("settled") - 0.6).abs() < 1e-9,
            "{acq:?}"
        );
        assert!((acq.overshoot_mm - 30.0).abs() < 1e-6, "{acq:?}");

        // The same but cut at 0.9 s: 0.3 s in the band is not enough.
        let a = analyse(&ticks[..900], &[0.0], DT);
        assert_eq!(a.acquisitions[0].settle_s, None);
        assert!(a.steady_mm.is_empty());

        // In the band from 0.6 s but turned 20° until 0.9 s: settled only then.
        for t in &mut ticks[..900] {
            t.orientation_deg = 20.0;
        }
        let a = analyse(&ticks, &[0.0], DT);
        let settle = a.acquisitions[0].settle_s.expect("settled");
        assert!((settle - 0.9).abs() < 1e-9, "{settle}");
    }

    /// Constrained ticks are counted as such, and the run after them is a recovery whose
    /// settling is excluded from the steady ticks; a new stint is a new acquisition.
    #[test]
    fn constrained_runs_recoveries_and_stints() {
        let mut ticks = Vec::new();
        let mut t = 0.0;
        let mut push = |n: usize, e: f64, reachable: bool, stint: usize| {
            for _ in 0..n {
                ticks.push(tick(t, e, reachable, stint));
                t += DT;
            }
        };
        push(1000, 10.0, true, 0); // settled at once: 1000 steady
        push(300, 120.0, false, 0); // constrained 0.3 s
        push(200, 80.0, true, 0); // recovery, 0.2 s outside the band
        push(800, 10.0, true, 0); // settles; 800 steady
        push(100, 120.0, false, 0); // constrained again 0.1 s
        push(300, 60.0, true, 0); // a recovery that never settles
        push(700, 10.0, true, 1); // a new stint, settled at once
        let entries = [0.0, 2.7];
        let a = analyse(&ticks, &entries, DT);
        assert!((a.constrained_s - 0.4).abs() < 1e-9);
        assert_eq!(a.recovery_s.len(), 2);
        assert!((a.recovery_s[0].expect("recovered") - 0.2).abs() < 1e-6);
        assert_eq!(a.recovery_s[1], None);
        assert_eq!(a.acquisitions.len(), 2);
        assert!((a.acquisitions[1].t_s - 2.7).abs() < 1e-12);
        assert_eq!(a.steady_mm.len(), 1000 + 800 + 700);
        let kinds: Vec<_> = a.phases.iter().map(|p| p.kind).collect();
        assert_eq!(
            kinds,
            [
                PhaseKind::Steady,
                PhaseKind::Constrained,
                PhaseKind::Recovery,
                PhaseKind::Steady,
                PhaseKind::Constrained,
                PhaseKind::Recovery,
                PhaseKind::Steady
            ]
        );
        assert_eq!(a.estimation_sq.1, 2500);
    }
}
