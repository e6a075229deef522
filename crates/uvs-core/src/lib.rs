//! # uvs-core
//!
//! Every algorithm of uncalibrated stereo visual servoing, with no I/O: the robot model
//! (loaded from URDF text), forward kinematics and Jacobians, damped-least-squares inverse
//! kinematics, the pinhole/stereo camera model, linear triangulation with covariance
//! propagation, and rigid registration (the paper's SVD method, eqs. 9–12).
//!
//! Conventions (also in the README):
//! - SI units inside (m, rad, s); a name carries its frame (`p_cam`, `base_T_cam`).
//! - `a_T_b` maps a point expressed in frame `b` to frame `a`: `p_a = a_T_b * p_b`.
//! - Immutable models (`RobotModel`, `StereoRig`) and reusable workspaces (`Kinematics`,
//!   `IkSolver`); the hot paths allocate nothing.
//! - Bad input is an `Err` naming the offending value; an outcome (converged or not) is a status
//!   inside a report.

pub mod calibration;
pub mod camera;
pub mod controller;
pub mod distance;
pub mod ekf;
pub mod human;
pub mod ik;
pub mod impedance;
pub mod kinematics;
pub mod qp;
pub mod registration;
pub mod robot;
pub mod safety;
pub mod so3;
pub mod stereo;
pub mod triangulation;
