//! # uvs-robot
//!
//! The link between uvs and a robot controller: [`message`], the ROS-Industrial simple_message
//! codec (bytes in, typed messages out, no I/O); [`client`], the TCP client that streams joint
//! points and reads joint state and STATUS; [`sim`], a simulated controller (the rapier arm of
//! `uvs-sim`) behind the same protocol, for tests on loopback and hardware-in-the-loop runs;
//! [`arm`], the link as the arm an episode drives (`uvs-cli run`).

pub mod arm;
pub mod client;
pub mod message;
pub mod sim;
