//! `uvs.simulate`: uvs-sim's episode runner (a scenario played against the controller at
//! 1 kHz) with a recorder that keeps the ground-truth time series in numpy arrays.

use std::path::{Path, PathBuf};

use numpy::ndarray::{Array1, Array2};
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::exceptions::{PyOSError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use uvs_core::controller::Mode;
use uvs_sim::episode::{Episode, EpisodeOptions, Recorder, TickRecord};
use uvs_sim::scenario::{self, Scenario};

/// The per-tick series: every `keep_every`-th tick (none for 0). The buffers grow with the
/// ticks kept, not with the duration asked for.
struct Series {
    dof: usize,
    keep_every: usize,
    t: Vec<f64>,
    q: Vec<f64>,
    q_cmd: Vec<f64>,
    flange: Vec<f64>,
    target: Vec<f64>,
    mode: Vec<Mode>,
    min_human: Vec<f64>,
}

impl Series {
    fn new(dof: usize, keep_every: usize) -> Self {
        Self {
            dof,
            keep_every,
            t: Vec::new(),
            q: Vec::new(),
            q_cmd: Vec::new(),
            flange: Vec::new(),
            target: Vec::new(),
            mode: Vec::new(),
            min_human: Vec::new(),
        }
    }
}

impl Recorder for Series {
    type Error = std::convert::Infallible;
    fn record(&mut self, tick: &TickRecord<'_>) -> Result<(), Self::Error> {
        if self.keep_every == 0 || tick.index % self.keep_every != 0 {
            return Ok(());
        }
        self.t.push(tick.t_s);
        self.q.extend_from_slice(tick.q);
        match tick.q_cmd {
            Some(q) => self.q_cmd.extend_from_slice(q),
            None => self.q_cmd.extend(std::iter::repeat_n(f64::NAN, self.dof)),
        }
        self.flange
            .extend_from_slice(tick.flange.translation.vector.as_slice());
        // A simulation always knows its target; NaN if it ever does not.
        let target = tick
            .target
            .map_or(nalgebra::Vector3::repeat(f64::NAN), |p| {
                p.translation.vector
            });
        self.target.extend_from_slice(target.as_slice());
        self.mode.push(tick.diagnostics.mode);
        self.min_human.push(tick.truth.human_m);
        Ok(())
    }
}

/// A built-in scenario name, else a path to a scenario file.
fn resolve(scenario: &str) -> Result<Scenario, String> {
    let looks_like_path = scenario.ends_with(".toml")
        || scenario.contains(std::path::MAIN_SEPARATOR)
        || scenario.contains('/');
    let result = if scenario::builtin(scenario).is_some() || !looks_like_path {
        Scenario::builtin(scenario)
    } else {
        Scenario::load(scenario)
    };
    result.map_err(|e| e.to_string())
}

/// What the GIL-free part hands back.
struct Run {
    summary_json: String,
    series: Series,
}

fn run(
    scenario: &str,
    seed: Option<u64>,
    duration: Option<f64>,
    keep_every: usize,
) -> Result<Run, String> {
    let scenario = resolve(scenario)?;
    let mut episode = Episode::new(
        &scenario,
        EpisodeOptions {
            seed,
            duration_s: duration,
            ..EpisodeOptions::default()
        },
    )
    .map_err(|e| e.to_string())?;
    let mut series = Series::new(episode.model().dof(), keep_every);
    let summary = match episode.run(&mut series) {
        Ok(s) => s,
        Err(never) => match never {},
    };
    let mut summary_json = serde_json::to_string_pretty(&summary).map_err(|e| e.to_string())?;
    summary_json.push('\n');
    Ok(Run {
        summary_json,
        series,
    })
}

fn rows(data: Vec<f64>, cols: usize) -> PyResult<Array2<f64>> {
    let n = data.len().checked_div(cols).unwrap_or(0);
    Array2::from_shape_vec((n, cols), data).map_err(|e| PyValueError::new_err(e.to_string()))
}

/// The outcome of `uvs.simulate`: the summary and the ground truth of the ticks kept (every
/// 1 ms tick by default; see `keep_every`).
#[pyclass(module = "uvs._uvs", frozen, get_all)]
pub struct SimulationResult {
    /// The episode's summary (uvs-sim's `Summary`, as in `summary.json`).
    summary: Py<PyDict>,
    /// Simulated time of each tick (s), (N,).
    t: Py<PyArray1<f64>>,
    /// True joint angles at the start of each tick (rad), (N, dof).
    q: Py<PyArray2<f64>>,
    /// The controller's joint command of each tick (rad), (N, dof).
    q_cmd: Py<PyArray2<f64>>,
    /// True flange position in base (m), (N, 3).
    flange: Py<PyArray2<f64>>,
    /// True target position in base (m), (N, 3).
    target: Py<PyArray2<f64>>,
    /// The controller's mode at each tick, a numpy array of str, (N,).
    mode: Py<PyAny>,
    /// True smallest arm–person distance (m; inf when there is no person), (N,).
    min_human_distance: Py<PyArray1<f64>>,
}

#[pymethods]
impl SimulationResult {
    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let s = self.summary.bind(py);
        let get = |k: &str| -> PyResult<String> {
            Ok(match s.get_item(k)? {
                Some(v) => v.repr()?.to_string(),
                None => "None".into(),
            })
        };
        Ok(format!(
            "SimulationResult(scenario={}, seed={}, ticks={})",
            get("scenario")?,
            get("seed")?,
            get("ticks")?
        ))
    }
}

fn write_summary(dir: &Path, json: &str) -> PyResult<()> {
    let file = dir.join("summary.json");
    std::fs::write(&file, json)
        .map_err(|e| PyOSError::new_err(format!("{}: cannot write: {e}", file.display())))
}

/// Run a simulated episode: uvs-sim's runner plays `scenario` against the controller at 1 kHz.
///
/// `scenario` is a built-in name ("default", "track", …) or the path of a scenario .toml (a
/// `str` or any path-like object, `pathlib.Path` included); `seed` (0 to 2^64 − 1) and
/// `duration` (s) override the scenario's `seed_default` and `duration_s`. The episode runs
/// with the GIL released. Returns a `SimulationResult`: `.summary` (dict) and the ground truth
/// of every `keep_every`-th tick (default 1: every tick; 0: none, for the summary alone; the
/// arrays take about 160 bytes a kept tick) as numpy arrays (`t`, `q`, `q_cmd` (NaN rows on
/// ticks without a command), `flange`, `target`, `mode`, `min_human_distance`). `out`, if
/// given, is a directory (created if needed) where only `summary.json` is written; MCAP logs
/// are the CLI's (`uvs-cli simulate`).
///
/// Raises `ValueError` for an unknown scenario, a scenario file that cannot be read or is
/// invalid, or an option out of range (named); `OSError` when `out` cannot be created or
/// written.
#[pyfunction]
#[pyo3(signature = (scenario=PathBuf::from("default"), seed=None, duration=None, out=None, keep_every=None))]
pub fn simulate(
    py: Python<'_>,
    scenario: PathBuf,
    seed: Option<&Bound<'_, PyAny>>,
    duration: Option<f64>,
    out: Option<PathBuf>,
    keep_every: Option<&Bound<'_, PyAny>>,
) -> PyResult<SimulationResult> {
    let scenario = scenario.display().to_string();
    let seed = seed
        .map(|s| {
            s.extract::<u64>().map_err(|_| {
                PyValueError::new_err(format!(
                    "seed: expected an integer in [0, 2^64 - 1], got {s}"
                ))
            })
        })
        .transpose()?;
    let keep_every = crate::count("keep_every", keep_every)?.unwrap_or(1);
    // Fail before the run, not after it, when the output directory cannot be made.
    if let Some(dir) = &out {
        std::fs::create_dir_all(dir).map_err(|e| {
            PyOSError::new_err(format!("{}: cannot create directory: {e}", dir.display()))
        })?;
    }
    let Run {
        summary_json,
        series,
    } = py
        .detach(|| run(&scenario, seed, duration, keep_every))
        .map_err(PyValueError::new_err)?;
    if let Some(dir) = &out {
        write_summary(dir, &summary_json)?;
    }
    let summary = py
        .import("json")?
        .call_method1("loads", (summary_json.as_str(),))?
        .cast_into::<PyDict>()?;
    let modes: Vec<&'static str> = series.mode.iter().map(|m| m.name()).collect();
    let mode = py.import("numpy")?.call_method1("array", (modes,))?;
    let dof = series.dof;
    Ok(SimulationResult {
        summary: summary.unbind(),
        t: Array1::from(series.t).into_pyarray(py).unbind(),
        q: rows(series.q, dof)?.into_pyarray(py).unbind(),
        q_cmd: rows(series.q_cmd, dof)?.into_pyarray(py).unbind(),
        flange: rows(series.flange, 3)?.into_pyarray(py).unbind(),
        target: rows(series.target, 3)?.into_pyarray(py).unbind(),
        mode: mode.unbind(),
        min_human_distance: Array1::from(series.min_human).into_pyarray(py).unbind(),
    })
}

/// The seeds of `uvs.sweep`: integers in [0, 2^64 − 1], each named by its position when not.
fn seeds_of(seeds: &Bound<'_, PyAny>) -> PyResult<Vec<u64>> {
    let mut out = Vec::new();
    for (i, s) in seeds
        .try_iter()
        .map_err(|_| {
            pyo3::exceptions::PyTypeError::new_err(format!(
                "seeds: expected an iterable of integers, got {seeds}"
            ))
        })?
        .enumerate()
    {
        let s = s?;
        if !s.is_instance_of::<pyo3::types::PyInt>() || s.is_instance_of::<pyo3::types::PyBool>() {
            return Err(pyo3::exceptions::PyTypeError::new_err(format!(
                "seeds[{i}]: expected an integer, got {s}"
            )));
        }
        out.push(s.extract::<u64>().map_err(|_| {
            PyValueError::new_err(format!(
                "seeds[{i}]: expected an integer in [0, 2^64 - 1], got {s}"
            ))
        })?);
    }
    if out.is_empty() {
        return Err(PyValueError::new_err(
            "seeds: empty; give at least one seed",
        ));
    }
    Ok(out)
}

/// The scenario of a sweep, checked: every seed's cell drawn and the first episode built, so
/// that a bad scenario, seed or duration fails before any episode runs.
fn checked(scenario: &str, seeds: &[u64], duration: Option<f64>) -> Result<Scenario, String> {
    if let Some(d) = duration
        && !(d.is_finite() && d > 0.0 && d <= 86_400.0)
    {
        return Err(format!(
            "duration: {d}: expected a simulated time in (0, 86400] s"
        ));
    }
    let scenario = resolve(scenario)?;
    uvs_sim::sweep::draw_all(&scenario, seeds).map_err(|e| e.to_string())?;
    if let Some(&first) = seeds.first() {
        uvs_sim::sweep::episode(&scenario, first, duration).map_err(|e| e.to_string())?;
    }
    Ok(scenario)
}

/// The episodes of `seeds` on `jobs` threads (`uvs.sweep`'s engine; see `uvs-sim`'s `sweep`):
/// each seed's summary as JSON, in the order of `seeds`.
fn sweep_json(
    scenario: &str,
    seeds: &[u64],
    duration: Option<f64>,
    jobs: usize,
) -> Result<Vec<String>, String> {
    use uvs_sim::sweep::{SeedOutcome, run_seeds};
    let scenario = checked(scenario, seeds, duration)?;
    let never = std::sync::atomic::AtomicBool::new(false);
    let outcomes = run_seeds(&scenario, seeds, duration, jobs, &never, |_| {})
        .map_err(|e| format!("cannot start {jobs} threads: {e}"))?;
    outcomes
        .into_iter()
        .zip(seeds)
        .map(|(o, seed)| match o {
            SeedOutcome::Done(run) => {
                serde_json::to_string(&run.summary).map_err(|e| e.to_string())
            }
            SeedOutcome::Stopped => Err(format!("seed {seed}: stopped")),
            SeedOutcome::Failed(e) => Err(format!("seed {seed}: {e}")),
        })
        .collect()
}

/// `uvs.sweep`'s local engine: the summaries of `seeds` (JSON text, in their order), run on
/// `jobs` threads (default: the machine's cores) with the GIL released. `uvs.sweep` is the
/// documented entry point (it adds the Ray backend).
#[pyfunction]
#[pyo3(signature = (scenario, seeds, duration=None, jobs=None))]
pub fn _sweep_json(
    py: Python<'_>,
    scenario: PathBuf,
    seeds: &Bound<'_, PyAny>,
    duration: Option<f64>,
    jobs: Option<&Bound<'_, PyAny>>,
) -> PyResult<Vec<String>> {
    let scenario = scenario.display().to_string();
    let seeds = seeds_of(seeds)?;
    let jobs = match crate::count("jobs", jobs)? {
        Some(0) => return Err(PyValueError::new_err("jobs: expected at least 1, got 0")),
        Some(j) => j,
        None => uvs_sim::sweep::available_jobs(),
    };
    py.detach(|| sweep_json(&scenario, &seeds, duration, jobs))
        .map_err(PyValueError::new_err)
}

/// `uvs.sweep`'s check before it submits Ray tasks: the errors `_sweep_json` would raise for the
/// scenario, the seeds (every seed's cell drawn) and the duration, without running an episode.
#[pyfunction]
#[pyo3(signature = (scenario, seeds, duration=None))]
pub fn _sweep_check(
    py: Python<'_>,
    scenario: PathBuf,
    seeds: &Bound<'_, PyAny>,
    duration: Option<f64>,
) -> PyResult<()> {
    let scenario = scenario.display().to_string();
    let seeds = seeds_of(seeds)?;
    py.detach(|| checked(&scenario, &seeds, duration).map(drop))
        .map_err(PyValueError::new_err)
}
