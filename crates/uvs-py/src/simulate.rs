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

/// The per-tick series, in buffers sized for the whole episode before it starts.
struct Series {
    dof: usize,
    t: Vec<f64>,
    q: Vec<f64>,
    q_cmd: Vec<f64>,
    flange: Vec<f64>,
    target: Vec<f64>,
    mode: Vec<Mode>,
    min_human: Vec<f64>,
}

impl Series {
    fn new(dof: usize, ticks: usize) -> Self {
        Self {
            dof,
            t: Vec::with_capacity(ticks),
            q: Vec::with_capacity(ticks * dof),
            q_cmd: Vec::with_capacity(ticks * dof),
            flange: Vec::with_capacity(ticks * 3),
            target: Vec::with_capacity(ticks * 3),
            mode: Vec::with_capacity(ticks),
            min_human: Vec::with_capacity(ticks),
        }
    }
}

impl Recorder for Series {
    type Error = std::convert::Infallible;
    fn record(&mut self, tick: &TickRecord<'_>) -> Result<(), Self::Error> {
        self.t.push(tick.t_s);
        self.q.extend_from_slice(tick.q);
        self.q_cmd.extend_from_slice(tick.q_cmd);
        self.flange
            .extend_from_slice(tick.flange.translation.vector.as_slice());
        self.target
            .extend_from_slice(tick.target.translation.vector.as_slice());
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

fn run(scenario: &str, seed: Option<u64>, duration: Option<f64>) -> Result<Run, String> {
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
    let mut series = Series::new(episode.model().dof(), episode.ticks_total());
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

/// The outcome of `uvs.simulate`: the summary and the ground truth of every 1 ms tick.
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
/// `scenario` is a built-in name ("default", "track", …) or the path of a scenario .toml;
/// `seed` and `duration` (s) override the scenario's `seed_default` and `duration_s`. The
/// episode runs with the GIL released. Returns a `SimulationResult`: `.summary` (dict) and the
/// ground truth of every tick as numpy arrays (`t`, `q`, `q_cmd`, `flange`, `target`, `mode`,
/// `min_human_distance`). `out`, if given, is a directory (created if needed) where only
/// `summary.json` is written; MCAP logs are the CLI's (`uvs-cli simulate`).
///
/// Raises `ValueError` for an unknown scenario, a scenario file that cannot be read or is
/// invalid, or an option out of range (the library's message); `OSError` when `out` cannot be
/// created or written.
#[pyfunction]
#[pyo3(signature = (scenario="default", seed=None, duration=None, out=None))]
pub fn simulate(
    py: Python<'_>,
    scenario: &str,
    seed: Option<u64>,
    duration: Option<f64>,
    out: Option<PathBuf>,
) -> PyResult<SimulationResult> {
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
        .detach(|| run(scenario, seed, duration))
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
