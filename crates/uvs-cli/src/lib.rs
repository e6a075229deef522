//! The library behind the `uvs-cli` binary: each command's implementation, so that the binary
//! stays a thin dispatcher and the tests (fuzzers included) reach the commands in process.
//!
//! `simulate` plays a scenario against the controller in the simulator and writes an MCAP log of
//! every tick ([`log`]), the summary and plots ([`plots`]); [`report`] re-derives the summary and
//! plots from a log; [`sweep`] runs many seeds of a scenario on all cores; [`demo`] runs the core end to end on a synthetic cell; [`vision`] holds the
//! camera commands (`calibrate-rig`, `render-board`, `detect`); [`robot`] the robot link
//! commands (`robot-sim`, `run`) and [`feeds`] the live cameras and skeleton tracker of `run`.

/// `println!` that ignores a closed stdout (`uvs-cli simulate | head -1`): the command goes on
/// and finishes its files instead of panicking on the broken pipe.
macro_rules! out {
    () => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout());
    }};
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($arg)*);
    }};
}

pub mod demo;
pub mod feeds;
pub mod live;
pub mod log;
pub mod plots;
pub mod report;
pub mod robot;
pub mod simulate;
pub mod sweep;
pub mod view;
pub mod vision;
