//! `uvs-cli`: the command line of uvs.
//!
//! `uvs-cli simulate` plays a scenario against the controller in the simulator and writes an
//! MCAP log of every tick, the summary and plots; `report` re-derives the summary and plots from
//! a log; `sweep` runs many seeds of a scenario on all cores; `scenarios` lists the built-ins;
//! `check` validates a scenario file.
//!
//! `uvs-cli demo` runs the core end to end on a synthetic cell (see [`uvs_cli::demo`]).
//!
//! `calibrate-rig`, `render-board` and `detect` are the camera commands ([`uvs_cli::vision`]).
//!
//! `robot-sim` is a simulated robot controller on TCP and `run` drives a robot over the link
//! ([`uvs_cli::robot`]).
//!
//! `view` serves the browser viewer for a log or a live run ([`uvs_cli::view`]).

use clap::{Parser, Subcommand};
use std::process::ExitCode;
use uvs_cli::{demo, robot, simulate, sweep, view, vision};

#[derive(Parser)]
#[command(
    name = "uvs-cli",
    version,
    about = "Uncalibrated stereo visual servoing"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a scenario in the simulator: MCAP log, summary.json and plots in the output directory.
    Simulate(simulate::SimulateArgs),
    /// Run many seeds of a scenario on all cores: results.csv, aggregate.json (failure rates
    /// with Wilson bounds), histograms, and each failing seed again with its log.
    Sweep(sweep::SweepArgs),
    /// Re-derive summary.json and the plots from a run's MCAP log (no simulator).
    Report(simulate::ReportArgs),
    /// List the built-in scenarios.
    Scenarios,
    /// Validate a scenario TOML file (schema, ranges, its URDF, the controller overrides).
    Check {
        /// The scenario file.
        file: std::path::PathBuf,
    },
    /// Calibrate a synthetic stereo rig from the arm's own motion, then track a moving target.
    Demo(demo::DemoArgs),
    /// Calibrate a stereo rig from views of a ChArUco board: writes RIG.toml.
    CalibrateRig(vision::CalibrateRigArgs),
    /// Render views of a ChArUco board as a known rig sees it (to try calibrate-rig).
    RenderBoard(vision::RenderBoardArgs),
    /// Detect ArUco markers in two cameras, video files or image sequences.
    Detect(vision::DetectArgs),
    /// A simulated robot controller (the rapier arm) speaking ROS-Industrial simple_message.
    RobotSim(robot::RobotSimArgs),
    /// Run the controller on a robot over TCP (simple_message), as a cell file describes.
    Run(robot::RunArgs),
    /// Show a run's log, or a live run (ws://HOST:PORT), in the browser: serves the viewer page
    /// on 127.0.0.1.
    View(view::ViewArgs),
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => {
            // --help, --version.
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            // clap's first line names the argument; its usage lines follow on --help.
            let text = e.render().to_string();
            eprintln!("{}", text.lines().next().unwrap_or("error: bad arguments"));
            return ExitCode::from(2);
        }
    };
    let result = match cli.command {
        Command::Simulate(args) => simulate::simulate(&args),
        Command::Sweep(args) => sweep::sweep(&args),
        Command::Report(args) => simulate::report_cmd(&args),
        Command::Scenarios => {
            simulate::scenarios();
            Ok(simulate::Outcome::Done)
        }
        Command::Check { file } => simulate::check(&file).map(|()| simulate::Outcome::Done),
        Command::Demo(args) => demo::demo(&args).map(|()| simulate::Outcome::Done),
        Command::CalibrateRig(args) => {
            vision::calibrate_rig(&args).map(|()| simulate::Outcome::Done)
        }
        Command::RenderBoard(args) => vision::render_board(&args).map(|()| simulate::Outcome::Done),
        Command::Detect(args) => vision::detect(&args).map(|()| simulate::Outcome::Done),
        Command::RobotSim(args) => robot::robot_sim(&args),
        Command::Run(args) => robot::run(&args),
        Command::View(args) => view::view(&args),
    };
    match result {
        Ok(simulate::Outcome::Done) => ExitCode::SUCCESS,
        Ok(simulate::Outcome::BoundsNotMet) => ExitCode::from(1),
        Ok(simulate::Outcome::Interrupted) => ExitCode::from(130),
        Err(e) => {
            eprintln!("error: {}", one_line(&format!("{e:#}")));
            ExitCode::from(2)
        }
    }
}

/// An error message on one line: TOML's source excerpt (`  |`, `3 | text`, `  ^^^`) dropped,
/// the remaining lines joined.
fn one_line(message: &str) -> String {
    let excerpt = |l: &str| {
        let t = l.trim_start();
        t.starts_with('|')
            || t.starts_with('^')
            || t.split_once('|').is_some_and(|(n, _)| {
                !n.trim().is_empty() && n.trim().chars().all(|c| c.is_ascii_digit())
            })
    };
    message
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !excerpt(l))
        .collect::<Vec<_>>()
        .join(": ")
}

#[cfg(test)]
mod tests {
    use super::one_line;

    #[test]
    fn toml_errors_become_one_line() {
        let message = "a.toml: key `x`: TOML parse error at line 3, column 1\n  |\n3 | x = 1\n  | ^\nunknown field `x`, expected one of `name`\n";
        assert_eq!(
            one_line(message),
            "a.toml: key `x`: TOML parse error at line 3, column 1: unknown field `x`, expected one of `name`"
        );
        assert_eq!(one_line("plain"), "plain");
    }
}
