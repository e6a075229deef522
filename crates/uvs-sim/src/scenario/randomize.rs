//! `[randomize]`: a scenario that is a family of cells, one drawn per seed.
//!
//! Each key of the table names one quantity of the cell and a distribution for it: `[low,
//! high]` (uniform) or `{ mean = m, sd = s, min = low, max = high }` (a normal truncated to
//! `[low, high]`). [`Scenario::draw`] takes a seed, draws every key from a stream of its own
//! (so that adding a key changes no other key's draws), applies the draws to the scenario's file
//! and validates the result as any file is validated. The drawn values are named in
//! [`Drawn::values`], and from there in the episode's summary (`drawn`).
//!
//! Keys and what they change (see `data/scenarios/README.md`):
//!
//! | key | unit | change |
//! |---|---|---|
//! | `person_height_m` | m | `person.height_m` |
//! | `person_speed_scale` | – | the floor path scaled about its centroid: every walking speed × it, the timing kept |
//! | `hand_path_scale` | – | each hand's scripted positions scaled about their mean |
//! | `rig_x_m`, `rig_y_m`, `rig_z_m` | m | the rig moved (its aim kept) |
//! | `rig_yaw_deg`, `rig_pitch_deg` | deg | the rig's aim turned about the vertical, tilted up |
//! | `pixel_noise_px` | px | `rig.pixel_noise_px` |
//! | `skeleton_noise_m` | m | `skeleton.noise_m` |
//! | `camera_latency_s` | s | `rig.latency_s` |
//! | `rig_event_shift_s` | s | each rig move's start shifted (one draw per move) |
//! | `rig_event_scale` | – | each rig move's translation and roll, pitch, yaw scaled (one draw per move) |
//! | `marker_error_mm` | mm | each axis of the true end-effector marker's offset from the nominal one |
//! | `q0_offset_deg` | deg | each start joint angle offset (one draw per joint; the world clamps to the limits) |

use std::collections::BTreeMap;
use std::path::PathBuf;

use nalgebra::{Vector2, Vector3};
use rand::{Rng, SeedableRng, rngs::StdRng};
use rand_distr::{Distribution, Normal};

use super::{ScenarioError, ScenarioFile, Validator, default_q0_deg};

/// A quantity `[randomize]` can draw.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Key {
    PersonHeight,
    PersonSpeedScale,
    HandPathScale,
    RigX,
    RigY,
    RigZ,
    RigYaw,
    RigPitch,
    PixelNoise,
    SkeletonNoise,
    CameraLatency,
    RigEventShift,
    RigEventScale,
    MarkerError,
    Q0Offset,
}

impl Key {
    const ALL: [Key; 15] = [
        Key::PersonHeight,
        Key::PersonSpeedScale,
        Key::HandPathScale,
        Key::RigX,
        Key::RigY,
        Key::RigZ,
        Key::RigYaw,
        Key::RigPitch,
        Key::PixelNoise,
        Key::SkeletonNoise,
        Key::CameraLatency,
        Key::RigEventShift,
        Key::RigEventScale,
        Key::MarkerError,
        Key::Q0Offset,
    ];

    fn name(self) -> &'static str {
        match self {
            Key::PersonHeight => "person_height_m",
            Key::PersonSpeedScale => "person_speed_scale",
            Key::HandPathScale => "hand_path_scale",
            Key::RigX => "rig_x_m",
            Key::RigY => "rig_y_m",
            Key::RigZ => "rig_z_m",
            Key::RigYaw => "rig_yaw_deg",
            Key::RigPitch => "rig_pitch_deg",
            Key::PixelNoise => "pixel_noise_px",
            Key::SkeletonNoise => "skeleton_noise_m",
            Key::CameraLatency => "camera_latency_s",
            Key::RigEventShift => "rig_event_shift_s",
            Key::RigEventScale => "rig_event_scale",
            Key::MarkerError => "marker_error_mm",
            Key::Q0Offset => "q0_offset_deg",
        }
    }

    /// The values a draw may take (the distribution's support must lie inside).
    fn domain(self) -> (f64, f64) {
        match self {
            Key::PersonHeight => (1.2, 2.2),
            Key::PersonSpeedScale | Key::HandPathScale => (0.0, 3.0),
            Key::RigX | Key::RigY | Key::RigZ => (-2.0, 2.0),
            Key::RigYaw => (-180.0, 180.0),
            Key::RigPitch => (-60.0, 60.0),
            Key::PixelNoise => (0.0, 20.0),
            Key::SkeletonNoise => (0.0, 0.5),
            Key::CameraLatency => (0.0, crate::sensor::MAX_LATENCY_S),
            Key::RigEventShift => (-86_400.0, 86_400.0),
            Key::RigEventScale => (0.0, 5.0),
            // The episode accepts a marker error of at most 50 mm: √3 · 28 < 50.
            Key::MarkerError => (-28.0, 28.0),
            Key::Q0Offset => (-180.0, 180.0),
        }
    }
}

/// A distribution of one key.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Dist {
    /// Uniform on `[lo, hi]`.
    Uniform { lo: f64, hi: f64 },
    /// Normal, truncated to `[lo, hi]`.
    Normal {
        mean: f64,
        sd: f64,
        lo: f64,
        hi: f64,
    },
}

/// Draws of a truncated normal before it is clamped instead (a support far in a tail).
const NORMAL_TRIES: usize = 64;

impl Dist {
    fn support(self) -> (f64, f64) {
        match self {
            Dist::Uniform { lo, hi } | Dist::Normal { lo, hi, .. } => (lo, hi),
        }
    }

    fn sample(self, rng: &mut StdRng) -> f64 {
        match self {
            Dist::Uniform { lo, hi } if lo == hi => lo,
            Dist::Uniform { lo, hi } => rng.random_range(lo..=hi),
            Dist::Normal { mean, sd, lo, hi } => {
                let Ok(normal) = Normal::new(mean, sd) else {
                    return mean.clamp(lo, hi);
                };
                let mut x = mean;
                for _ in 0..NORMAL_TRIES {
                    x = normal.sample(rng);
                    if (lo..=hi).contains(&x) {
                        return x;
                    }
                }
                x.clamp(lo, hi)
            }
        }
    }

    fn describe(self) -> String {
        match self {
            Dist::Uniform { lo, hi } => format!("uniform on [{lo}, {hi}]"),
            Dist::Normal { mean, sd, lo, hi } => {
                format!("normal (mean {mean}, sd {sd}) truncated to [{lo}, {hi}]")
            }
        }
    }
}

/// A validated `[randomize]` table, with the file it applies to.
#[derive(Debug, Clone)]
pub(super) struct Randomize {
    /// The keys in [`Key::ALL`] order.
    draws: Vec<(Key, Dist)>,
    /// The scenario's file, `[randomize]` removed.
    file: Box<ScenarioFile>,
    /// Where it came from (for the drawn scenario's errors) and its directory.
    source: String,
    dir: Option<PathBuf>,
}

/// The same draws from the same file (where it was read from aside: a built-in and its file on
/// disk are one scenario).
impl PartialEq for Randomize {
    fn eq(&self, other: &Self) -> bool {
        self.draws == other.draws && self.file == other.file
    }
}

/// A scenario drawn from a randomized one ([`super::Scenario::draw`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Drawn {
    /// The cell of this seed (no longer randomized).
    pub scenario: super::Scenario,
    /// Every drawn value by name: the key, with `[i]` for keys drawn once per rig move, axis or
    /// joint (`rig_event_shift_s[1]`, `marker_error_mm[2]`). Empty for a scenario without
    /// `[randomize]`.
    pub values: BTreeMap<String, f64>,
    /// The drawn true offset of the end-effector marker from its nominal place, in the flange
    /// frame (m), when `marker_error_mm` is drawn.
    pub marker_error_m: Option<Vector3<f64>>,
}

/// Parse and check the `[randomize]` table against the rest of the file (validated as
/// `scenario`).
pub(super) fn validate(
    table: &toml::Table,
    file: ScenarioFile,
    scenario: &super::Scenario,
    v: &Validator<'_>,
) -> Result<Randomize, ScenarioError> {
    for name in table.keys() {
        if !Key::ALL.iter().any(|k| k.name() == name) {
            return Err(v.err(
                format!("randomize.{name}"),
                format!(
                    "not a key that can be randomized (known: {})",
                    Key::ALL.map(Key::name).join(", ")
                ),
            ));
        }
    }
    let mut draws = Vec::new();
    for key in Key::ALL {
        let Some(value) = table.get(key.name()) else {
            continue;
        };
        let path = format!("randomize.{}", key.name());
        let dist = dist(&path, value, v)?;
        let (lo, hi) = dist.support();
        let (dlo, dhi) = key.domain();
        if lo < dlo || hi > dhi {
            return Err(v.err(
                &path,
                format!("[{lo}, {hi}] is not inside the key's range [{dlo}, {dhi}]"),
            ));
        }
        draws.push((key, dist));
    }
    let randomize = Randomize {
        draws,
        file: Box::new(file),
        source: v.source.to_string(),
        dir: v.dir.map(PathBuf::from),
    };
    randomize.check_rig_events(scenario, v)?;
    Ok(randomize)
}

/// `[low, high]` or `{ mean, sd, min, max }`.
fn dist(path: &str, value: &toml::Value, v: &Validator<'_>) -> Result<Dist, ScenarioError> {
    let number = |name: &str, x: &toml::Value| -> Result<f64, ScenarioError> {
        let n = match x {
            toml::Value::Float(f) => *f,
            toml::Value::Integer(i) => *i as f64,
            other => {
                return Err(v.err(
                    format!("{path}{name}"),
                    format!("expected a number, found {}", other.type_str()),
                ));
            }
        };
        v.finite(&format!("{path}{name}"), n)
    };
    let ordered = |lo: f64, hi: f64| {
        if lo <= hi {
            Ok(())
        } else {
            Err(v.err(
                path,
                format!("the lower end {lo} exceeds the upper end {hi}"),
            ))
        }
    };
    match value {
        toml::Value::Array(a) if a.len() == 2 => {
            let lo = number("[0]", &a[0])?;
            let hi = number("[1]", &a[1])?;
            ordered(lo, hi)?;
            Ok(Dist::Uniform { lo, hi })
        }
        toml::Value::Table(t) => {
            for k in t.keys() {
                if !["mean", "sd", "min", "max"].contains(&k.as_str()) {
                    return Err(v.err(
                        format!("{path}.{k}"),
                        "unknown key (a normal takes mean, sd, min and max)",
                    ));
                }
            }
            let get = |k: &str| {
                t.get(k)
                    .ok_or_else(|| {
                        v.err(
                            path,
                            format!("a normal needs `{k}` (mean, sd, min and max: it is truncated to [min, max])"),
                        )
                    })
                    .and_then(|x| number(&format!(".{k}"), x))
            };
            let (mean, sd, lo, hi) = (get("mean")?, get("sd")?, get("min")?, get("max")?);
            if sd < 0.0 {
                return Err(v.err(format!("{path}.sd"), format!("{sd} must be non-negative")));
            }
            ordered(lo, hi)?;
            if !(lo..=hi).contains(&mean) {
                return Err(v.err(
                    format!("{path}.mean"),
                    format!("{mean} is outside [min, max] = [{lo}, {hi}]"),
                ));
            }
            Ok(Dist::Normal { mean, sd, lo, hi })
        }
        other => Err(v.err(
            path,
            format!(
                "expected [low, high] (uniform) or {{ mean, sd, min, max }} (truncated normal), found {}",
                describe_value(other)
            ),
        )),
    }
}

fn describe_value(value: &toml::Value) -> String {
    match value {
        toml::Value::Array(a) => format!("an array of {} value(s)", a.len()),
        other => format!("a {}", other.type_str()),
    }
}

/// A key's own random stream for `seed` (FNV-1a of its name, mixed with the seed).
fn stream(seed: u64, key: Key) -> StdRng {
    let mut h: u64 = 0xCBF2_9CE4_8422_2325;
    for b in key.name().bytes() {
        h = (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01B3);
    }
    StdRng::seed_from_u64(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ h)
}

impl Randomize {
    fn has(&self, key: Key) -> bool {
        self.draws.iter().any(|(k, _)| *k == key)
    }

    fn dist(&self, key: Key) -> Option<Dist> {
        self.draws.iter().find(|(k, _)| *k == key).map(|(_, d)| *d)
    }

    /// Any shift in the range keeps the rig moves inside the episode, in order and apart.
    fn check_rig_events(
        &self,
        scenario: &super::Scenario,
        v: &Validator<'_>,
    ) -> Result<(), ScenarioError> {
        let events = &scenario.rig_events;
        if self.has(Key::RigEventScale) && events.is_empty() {
            return Err(v.err(
                "randomize.rig_event_scale",
                "the scenario has no rig_events to scale",
            ));
        }
        let key = "randomize.rig_event_shift_s";
        let Some(d) = self.dist(Key::RigEventShift) else {
            return Ok(());
        };
        let (lo, hi) = d.support();
        if events.is_empty() {
            return Err(v.err(key, "the scenario has no rig_events to shift"));
        }
        let first = events[0].t_s;
        if first + lo < 0.0 {
            return Err(v.err(
                key,
                format!(
                    "a shift of {lo} s would start rig_events[0] ({first} s) before the episode"
                ),
            ));
        }
        for (i, w) in events.windows(2).enumerate() {
            let gap = w[1].t_s - (w[0].t_s + w[0].duration_s);
            if gap < hi - lo {
                return Err(v.err(
                    key,
                    format!(
                        "shifts over [{lo}, {hi}] s could make rig_events[{i}] and [{}] overlap (they are {gap} s apart)",
                        i + 1
                    ),
                ));
            }
        }
        if let Some(last) = events.last() {
            let end = last.t_s + last.duration_s + hi;
            if end > scenario.duration_s {
                return Err(v.err(
                    key,
                    format!(
                        "a shift of {hi} s would end rig_events[{}] at {end} s, after the episode ({} s)",
                        events.len() - 1,
                        scenario.duration_s
                    ),
                ));
            }
        }
        Ok(())
    }

    /// One line per key, for `uvs-cli check` and reports.
    pub(super) fn describe(&self) -> Vec<String> {
        self.draws
            .iter()
            .map(|(k, d)| format!("{}: {}", k.name(), d.describe()))
            .collect()
    }

    /// The cell of `seed`.
    pub(super) fn draw(&self, seed: u64) -> Result<Drawn, ScenarioError> {
        let mut f = (*self.file).clone();
        let mut values = BTreeMap::new();
        let mut marker_error_m = None;
        for &(key, dist) in &self.draws {
            let mut rng = stream(seed, key);
            let mut one = |values: &mut BTreeMap<String, f64>| {
                let x = dist.sample(&mut rng);
                values.insert(key.name().to_string(), x);
                x
            };
            match key {
                Key::PersonHeight => f.person.height_m = one(&mut values),
                Key::PersonSpeedScale => {
                    let s = one(&mut values);
                    let kfs = &mut f.person.keyframes;
                    let n = kfs.len().max(1) as f64;
                    let c = kfs
                        .iter()
                        .fold(Vector2::zeros(), |a, k| a + Vector2::from(k.position_m) / n);
                    for k in kfs.iter_mut() {
                        k.position_m = (c + (Vector2::from(k.position_m) - c) * s).into();
                    }
                }
                Key::HandPathScale => {
                    let s = one(&mut values);
                    let kfs = &mut f.person.keyframes;
                    scale_about_mean(kfs.iter_mut().filter_map(|k| k.left_hand_m.as_mut()), s);
                    scale_about_mean(kfs.iter_mut().filter_map(|k| k.right_hand_m.as_mut()), s);
                }
                Key::RigX | Key::RigY | Key::RigZ => {
                    let axis = match key {
                        Key::RigX => 0,
                        Key::RigY => 1,
                        _ => 2,
                    };
                    let d = one(&mut values);
                    f.rig.position_m[axis] += d;
                    f.rig.look_at_m[axis] += d;
                }
                Key::RigYaw | Key::RigPitch => {
                    let a = one(&mut values).to_radians();
                    let p = Vector3::from(f.rig.position_m);
                    let dir = Vector3::from(f.rig.look_at_m) - p;
                    let r = dir.norm();
                    let mut heading = dir.y.atan2(dir.x);
                    let mut elevation = dir.z.atan2(dir.xy().norm());
                    if key == Key::RigYaw {
                        heading += a;
                    } else {
                        elevation += a;
                    }
                    let turned = Vector3::new(
                        r * elevation.cos() * heading.cos(),
                        r * elevation.cos() * heading.sin(),
                        r * elevation.sin(),
                    );
                    f.rig.look_at_m = (p + turned).into();
                }
                Key::PixelNoise => f.rig.pixel_noise_px = one(&mut values),
                Key::SkeletonNoise => f.skeleton.noise_m = one(&mut values),
                Key::CameraLatency => f.rig.latency_s = Some(one(&mut values)),
                Key::RigEventShift | Key::RigEventScale => {
                    for (i, e) in f.rig_events.iter_mut().enumerate() {
                        let x = dist.sample(&mut rng);
                        values.insert(format!("{}[{i}]", key.name()), x);
                        if key == Key::RigEventShift {
                            e.t_s += x;
                        } else {
                            e.translation_m = e.translation_m.map(|t| t * x);
                            e.rpy_deg = e.rpy_deg.map(|a| a * x);
                        }
                    }
                }
                Key::MarkerError => {
                    let mut e = Vector3::zeros();
                    for i in 0..3 {
                        let x = dist.sample(&mut rng);
                        values.insert(format!("{}[{i}]", key.name()), x);
                        e[i] = x * 1e-3;
                    }
                    marker_error_m = Some(e);
                }
                Key::Q0Offset => {
                    let q0 = f.robot.q0_deg.get_or_insert_with(default_q0_deg);
                    for (i, q) in q0.iter_mut().enumerate() {
                        let x = dist.sample(&mut rng);
                        values.insert(format!("{}[{i}]", key.name()), x);
                        *q += x;
                    }
                }
            }
        }
        let source = format!("{} (drawn for seed {seed})", self.source);
        let scenario = super::Scenario::validate(
            f,
            &Validator {
                source: &source,
                dir: self.dir.as_deref(),
            },
        )?;
        Ok(Drawn {
            scenario,
            values,
            marker_error_m,
        })
    }
}

/// Points scaled by `s` about their mean.
fn scale_about_mean<'a>(points: impl Iterator<Item = &'a mut [f64; 3]>, s: f64) {
    let mut points: Vec<&mut [f64; 3]> = points.collect();
    if points.is_empty() {
        return;
    }
    let n = points.len() as f64;
    let c = points
        .iter()
        .fold(Vector3::zeros(), |a, p| a + Vector3::from(**p) / n);
    for p in &mut points {
        **p = (c + (Vector3::from(**p) - c) * s).into();
    }
}
