//! # uvs-sim
//!
//! The simulated world uvs is tested against, and the main job's embedded default: no hardware
//! needed. [`world`] is the rapier cell (the arm as a motor-driven multibody, table, column, the
//! person as kinematic capsules, contacts); [`scenario`] the typed scenario files and their
//! script; [`sensor`] the stereo rig, skeleton tracker and encoders ([`rendered`]: the rig's
//! cameras as rendered images and the real detector); [`episode`] plays a scenario
//! against the controller at 1 kHz and hands every tick to a recorder; [`metrics`] turns the
//! ticks into the run's [`metrics::Summary`], with [`reach`] judging from the truth whether
//! the tracking goal could be reached; [`sweep`] runs many seeds of a scenario on all cores
//! (a `[randomize]` table draws each seed's cell).

pub mod episode;
pub mod meshes;
pub mod metrics;
pub mod reach;
pub mod rendered;
pub mod scenario;
pub mod sensor;
pub mod sweep;
pub mod worker;
pub mod world;
