//! # uvs-sim
//!
//! The simulated world uvs is tested against. So far: a synthetic stereo sensor that knows the
//! true pose of the rig in the robot base (which the controller does not) and turns base-frame
//! points into noisy pixels, the way two webcams on a tripod would. The rapier arm, the human and
//! the scenarios build on it (see the project's issues).

pub mod scenario;
pub mod sensor;
pub mod world;
