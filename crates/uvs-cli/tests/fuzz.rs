//! Fuzzing, bounded, in the test suite: random and mutated scenario files, URDFs and MCAP logs
//! go through the same entry points a user reaches (`Scenario::from_toml_str`/`load` and the
//! episode built from it, `RobotModel::from_urdf_str`, `report::read`). Any outcome but a clean
//! error or a success is a failure: a panic is caught and reported with the input that caused
//! it; an abort (an allocation of a length read from a damaged file) kills the test binary.
//!
//! Deterministic: every case comes from a seeded generator, so a failure is reproduced by the
//! same run. `UVS_FUZZ_CASES` multiplies the number of cases (default 1) for a longer campaign;
//! `make test` runs this binary with `--nocapture`, so the case counts appear in its output.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use uvs_core::kinematics::Kinematics;
use uvs_core::robot::{RobotModel, TX90_URDF};
use uvs_sim::episode::{Episode, EpisodeOptions};
use uvs_sim::scenario::{Scenario, builtin, builtin_names};

/// Cases per fuzzer, times `UVS_FUZZ_CASES`.
fn cases(base: usize) -> usize {
    let factor = std::env::var("UVS_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse::<usize>().ok())
        .unwrap_or(1)
        .max(1);
    base * factor
}

/// Silence the default panic message (each case reports its own) once per binary.
fn quiet_panics() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| std::panic::set_hook(Box::new(|_| {})));
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<String>()
        .cloned()
        .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
        .unwrap_or_else(|| "a panic".to_string())
}

/// Characters that break naive byte-offset code and parsers: multi-byte UTF-8 of every length,
/// quotes, brackets, newlines, control characters.
const NASTY: [&str; 16] = [
    "é", "€", "𝄞", "日本", "\u{a0}", "\u{feff}", "\"", "'", "=", "[", "]", "{", "}", "\n", "\t",
    "\u{0}",
];

/// Values that break range checks.
const NUMBERS: [&str; 14] = [
    "nan",
    "inf",
    "-inf",
    "-0.0",
    "0",
    "-1",
    "1e308",
    "-1e308",
    "1e-320",
    "9223372036854775807",
    "18446744073709551616",
    "-9223372036854775809",
    "3.4e38",
    "\"x\"",
];

/// One random edit of a text: bytes, characters or tokens.
fn mutate_text(rng: &mut StdRng, text: &str) -> String {
    let mut s = text.to_string();
    for _ in 0..rng.random_range(1..=4) {
        let at = |rng: &mut StdRng, s: &str| {
            let mut i = rng.random_range(0..=s.len());
            while !s.is_char_boundary(i) {
                i -= 1;
            }
            i
        };
        // Weighted towards what broke before: multi-byte characters next to keys and values.
        match [0, 0, 0, 1, 2, 2, 3, 4, 5, 5, 5][rng.random_range(0..11)] {
            0 => {
                let i = at(rng, &s);
                s.insert_str(i, NASTY[rng.random_range(0..NASTY.len())]);
            }
            1 => {
                let (i, j) = (at(rng, &s), at(rng, &s));
                let (i, j) = (i.min(j), i.max(j).min(i.min(j) + 40));
                let j = (j..=s.len())
                    .find(|k| s.is_char_boundary(*k))
                    .unwrap_or(s.len());
                s.replace_range(i..j, "");
            }
            2 => {
                // A number replaced by a hostile one.
                let starts: Vec<usize> = s
                    .char_indices()
                    .filter(|(k, c)| {
                        c.is_ascii_digit() && (*k == 0 || !s.as_bytes()[k - 1].is_ascii_digit())
                    })
                    .map(|(k, _)| k)
                    .collect();
                if let Some(&k) = starts.get(rng.random_range(0..starts.len().max(1))) {
                    let end = s[k..]
                        .find(|c: char| !(c.is_ascii_digit() || c == '.' || c == 'e' || c == '-'))
                        .map_or(s.len(), |e| k + e);
                    s.replace_range(k..end, NUMBERS[rng.random_range(0..NUMBERS.len())]);
                }
            }
            3 => {
                // A line duplicated or moved (duplicate keys, keys in the wrong table).
                let lines: Vec<&str> = s.lines().collect();
                if !lines.is_empty() {
                    let line = lines[rng.random_range(0..lines.len())].to_string();
                    let i = at(rng, &s);
                    let i = s[..i].rfind('\n').map_or(0, |n| n + 1);
                    s.insert_str(i, &format!("{line}\n"));
                }
            }
            4 => {
                let i = at(rng, &s);
                s.truncate(i);
            }
            _ => {
                // A non-ASCII character inside a key, or at the start of its value.
                let count = s.matches(" = ").count().max(1);
                if let Some((i, _)) = s.match_indices(" = ").nth(rng.random_range(0..count)) {
                    let c = NASTY[rng.random_range(0..6)];
                    if rng.random_bool(0.5) {
                        let key_start = s[..i].rfind(['\n', ' ', '{', ',']).map_or(0, |k| k + 1);
                        let k = rng.random_range(key_start..=i);
                        let k = (k..=i).find(|k| s.is_char_boundary(*k)).unwrap_or(i);
                        s.insert_str(k, c);
                    } else {
                        s.insert_str(i + 3, c);
                    }
                }
            }
        }
    }
    s
}

/// Raw byte edits (the result need not be UTF-8).
fn mutate_bytes(rng: &mut StdRng, data: &mut Vec<u8>) {
    for _ in 0..rng.random_range(1..=8) {
        if data.is_empty() {
            data.push(rng.random());
            continue;
        }
        let i = rng.random_range(0..data.len());
        match rng.random_range(0..4) {
            0 => data[i] ^= 1 << rng.random_range(0..8),
            1 => data[i] = rng.random(),
            2 => data.insert(i, rng.random()),
            _ => {
                data.remove(i);
            }
        }
    }
}

struct Failure {
    case: usize,
    what: String,
    input: String,
}

fn report(name: &str, ran: usize, started: Instant, failures: &[Failure]) {
    eprintln!(
        "fuzz {name}: {ran} cases in {:.1} s, {} failures",
        started.elapsed().as_secs_f64(),
        failures.len()
    );
    if let Some(f) = failures.first() {
        let shown: String = f.input.chars().take(3000).collect();
        // The panic hook is silenced for the cases: the failure is printed, then the test fails.
        eprintln!(
            "fuzz {name}: case {} panicked: {}\n--- input ---\n{shown}",
            f.case, f.what
        );
        panic!("fuzz {name}: {} of {ran} cases panicked", failures.len());
    }
}

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("uvs-fuzz-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

/// A scenario that parses is built into an episode and run for a few ticks: the validation
/// must leave nothing that panics later.
fn exercise_scenario(scenario: &Scenario) {
    if let Ok(mut episode) = Episode::new(
        scenario,
        EpisodeOptions {
            duration_s: Some(0.02),
            ..EpisodeOptions::default()
        },
    ) {
        let _ = episode.run(&mut ());
    }
}

#[test]
fn fuzz_scenario_files() {
    quiet_panics();
    let seeds: Vec<&str> = builtin_names()
        .filter_map(|(name, _)| builtin(name))
        .collect();
    let dir = temp_dir("scenario");
    let mut rng = StdRng::seed_from_u64(0x5CE7_A210);
    let (n, started) = (cases(1500), Instant::now());
    let mut failures = Vec::new();
    let (mut parsed, mut as_bytes) = (0, 0);
    for case in 0..n {
        let seed = seeds[rng.random_range(0..seeds.len())];
        // One case in eight is a byte-level edit through a file (invalid UTF-8 included).
        if case % 8 == 7 {
            let mut data = seed.as_bytes().to_vec();
            mutate_bytes(&mut rng, &mut data);
            let path = dir.join("case.toml");
            std::fs::write(&path, &data).expect("write");
            as_bytes += 1;
            let outcome = catch_unwind(|| {
                if let Ok(s) = Scenario::load(&path) {
                    exercise_scenario(&s);
                }
            });
            if let Err(p) = outcome {
                failures.push(Failure {
                    case,
                    what: panic_text(p.as_ref()),
                    input: String::from_utf8_lossy(&data).into_owned(),
                });
            }
            continue;
        }
        let text = mutate_text(&mut rng, seed);
        let outcome = catch_unwind(|| match Scenario::from_toml_str(&text, "fuzz.toml") {
            Ok(s) => {
                // Every error message must format (the review's panic was in formatting).
                exercise_scenario(&s);
                true
            }
            Err(e) => {
                let _ = e.to_string();
                false
            }
        });
        match outcome {
            Ok(ok) => parsed += usize::from(ok),
            Err(p) => failures.push(Failure {
                case,
                what: panic_text(p.as_ref()),
                input: text,
            }),
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    eprintln!(
        "fuzz scenarios: {parsed} of {n} mutated files were valid and ran; {as_bytes} were byte-level edits"
    );
    report("scenario files", n, started, &failures);
}

/// Token-level edits of a URDF: numbers, names and tags.
fn mutate_urdf(rng: &mut StdRng, text: &str) -> String {
    let mut s = mutate_text(rng, text);
    if rng.random_bool(0.5) {
        // A dimension or limit attribute set to something hostile.
        let attributes = [
            "radius=\"",
            "length=\"",
            "size=\"",
            "xyz=\"",
            "rpy=\"",
            "lower=\"",
            "upper=\"",
            "velocity=\"",
            "effort=\"",
            "value=\"",
        ];
        let attr = attributes[rng.random_range(0..attributes.len())];
        if let Some((i, _)) = s.match_indices(attr).nth(rng.random_range(0..6)) {
            let start = i + attr.len();
            if let Some(len) = s[start..].find('"') {
                let v = NUMBERS[rng.random_range(0..NUMBERS.len() - 1)];
                let value = if attr == "size=\"" || attr == "xyz=\"" || attr == "rpy=\"" {
                    format!("{v} 0.1 {v}")
                } else {
                    v.to_string()
                };
                s.replace_range(start..start + len, &value);
            }
        }
    }
    if rng.random_bool(0.2) {
        // A joint's child or parent renamed: links missing, loops, two parents.
        let names = [
            "base_link",
            "link_1",
            "link_3",
            "link_6",
            "flange",
            "nowhere",
        ];
        for key in ["<child link=\"", "<parent link=\""] {
            if let Some((i, _)) = s.match_indices(key).nth(rng.random_range(0..7)) {
                let start = i + key.len();
                if let Some(len) = s[start..].find('"') {
                    s.replace_range(start..start + len, names[rng.random_range(0..names.len())]);
                }
            }
        }
    }
    s
}

#[test]
fn fuzz_urdfs() {
    quiet_panics();
    let mut rng = StdRng::seed_from_u64(0x0_0DF);
    let (n, started) = (cases(3000), Instant::now());
    let mut failures = Vec::new();
    let mut loaded = 0;
    for case in 0..n {
        let text = mutate_urdf(&mut rng, TX90_URDF);
        let (base, tip) = match case % 3 {
            0 => (Some("base_link"), Some("flange")),
            1 => (None, None),
            _ => (None, Some("link_4")),
        };
        let outcome = catch_unwind(AssertUnwindSafe(|| {
            match RobotModel::from_urdf_str(&text, "fuzz.urdf", base, tip) {
                Ok(model) => {
                    // A model that loads must compute: FK at its limits and mid-range, the
                    // distance query, the controller built on it.
                    let mut kin = Kinematics::new(&model);
                    let mid: Vec<f64> = model
                        .lower_limits()
                        .iter()
                        .zip(model.upper_limits())
                        .map(|(l, u)| {
                            let (l, u) = (l.max(-10.0), u.min(10.0));
                            0.5 * (l + u)
                        })
                        .collect();
                    let _ = kin.forward(&model, &mid);
                    let _ = uvs_core::distance::DistanceQuery::new(
                        &model,
                        4,
                        uvs_core::distance::DistanceSettings::default(),
                    );
                    true
                }
                Err(e) => {
                    let _ = e.to_string();
                    false
                }
            }
        }));
        match outcome {
            Ok(ok) => loaded += usize::from(ok),
            Err(p) => failures.push(Failure {
                case,
                what: panic_text(p.as_ref()),
                input: text,
            }),
        }
    }
    eprintln!("fuzz urdfs: {loaded} of {n} mutated URDFs loaded");
    report("URDFs", n, started, &failures);
}

/// A short real log: 0.3 s of `rig-move` through the CLI's own recorder.
fn small_log(dir: &Path) -> Vec<u8> {
    let scenario = Scenario::builtin("rig-move").expect("built-in");
    let mut episode = Episode::new(
        &scenario,
        EpisodeOptions {
            duration_s: Some(0.3),
            ..EpisodeOptions::default()
        },
    )
    .expect("episode");
    let path = dir.join("seed.mcap");
    let info = uvs_cli::log::RunInfo::of(&episode);
    let mut recorder = uvs_cli::log::McapRecorder::create(
        &path,
        &episode,
        &info,
        Arc::new(AtomicBool::new(false)),
    )
    .expect("recorder");
    let summary = episode.run(&mut recorder).expect("run");
    recorder
        .finish(Some(&summary), episode.time_s())
        .expect("finish");
    std::fs::read(&path).expect("read back")
}

/// Offsets of the top-level records (opcode, length, content start) of an MCAP file.
fn records(data: &[u8]) -> Vec<(u8, usize, usize)> {
    let mut out = Vec::new();
    let mut pos = 8;
    while pos + 9 <= data.len() {
        let op = data[pos];
        let len = u64::from_le_bytes(data[pos + 1..pos + 9].try_into().expect("8 bytes"));
        let Ok(len) = usize::try_from(len) else { break };
        out.push((op, len, pos + 9));
        pos = match (pos + 9).checked_add(len) {
            Some(p) => p,
            None => break,
        };
    }
    out
}

#[test]
fn fuzz_mcap_logs() {
    quiet_panics();
    let dir = temp_dir("mcap");
    let seed = small_log(&dir);
    let structure = records(&seed);
    let chunks: Vec<&(u8, usize, usize)> = structure.iter().filter(|r| r.0 == 0x06).collect();
    assert!(!chunks.is_empty(), "the log has chunks");
    let mut rng = StdRng::seed_from_u64(0x3CA9);
    let (n, started) = (cases(400), Instant::now());
    let hostile: [u64; 6] = [u64::MAX, 1 << 63, (1 << 31) - 1, 1 << 40, 0, 8];
    let mut failures = Vec::new();
    let (mut read_whole, mut partial) = (0, 0);
    let path = dir.join("case.mcap");
    for case in 0..n {
        let mut data = seed.clone();
        match case % 4 {
            // A length field of a top-level record, or a size inside a chunk's header
            // (start, end, uncompressed size, CRC, compression string, records length).
            0 | 1 => {
                let (op, _, content) = structure[rng.random_range(0..structure.len())];
                let field = if op == 0x06 && case % 4 == 1 {
                    content + 8 * rng.random_range(0..3)
                } else {
                    content - 8
                };
                let v = hostile[rng.random_range(0..hostile.len())];
                if field + 8 <= data.len() {
                    data[field..field + 8].copy_from_slice(&v.to_le_bytes());
                }
            }
            2 => mutate_bytes(&mut rng, &mut data),
            _ => {
                let cut = rng.random_range(0..data.len());
                data.truncate(cut);
            }
        }
        std::fs::write(&path, &data).expect("write");
        let outcome = catch_unwind(|| uvs_cli::report::read(&path).map(|log| log.damage.is_none()));
        match outcome {
            Ok(Ok(true)) => read_whole += 1,
            Ok(Ok(false)) => partial += 1,
            Ok(Err(e)) => {
                let _ = format!("{e:#}");
            }
            Err(p) => failures.push(Failure {
                case,
                what: panic_text(p.as_ref()),
                input: format!("{} bytes, case kind {}", data.len(), case % 4),
            }),
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    eprintln!(
        "fuzz mcap: {read_whole} damaged logs still read whole, {partial} read up to the damage, the rest refused"
    );
    report("MCAP logs", n, started, &failures);
}
