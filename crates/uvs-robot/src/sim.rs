//! A simulated robot controller: the rapier arm of `uvs-sim` behind the simple_message
//! protocol, on two TCP ports, in real time.
//!
//! It follows the Stäubli VAL3 driver where that is documented (`docs/robot.md`): a bounded
//! point queue, a 4 ms motion cycle that takes the next point once the last is reached, points
//! outside the joint limits or with a velocity ≤ 0 refused with FAILURE, a full queue refused
//! with FAILURE, STOP_TRAJECTORY clearing the queue and stopping, replies only to requests,
//! joint state every 20 ms and STATUS every fifth state cycle. Our choices where the driver is
//! silent: one client per port (a second is accepted and closed at once), a client that
//! vanishes (or sends bytes that are not simple_message) stops the arm, state latency and
//! jitter, and an e-stop that tests can engage.

use std::collections::VecDeque;
use std::io::{ErrorKind, Read, Write};
use std::net::{IpAddr, SocketAddr, TcpListener, TcpStream};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use thiserror::Error;
use uvs_core::robot::RobotModel;
use uvs_sim::world::{World, WorldConfig, WorldError};

use crate::message::{
    self, Body, CommType, FEEDBACK_POSITIONS, FEEDBACK_TIME, FEEDBACK_VELOCITIES, FrameBuffer,
    JointFeedback, JointPosition, MAX_FRAME, MAX_JOINTS, Message, ReplyCode, RobotStatus,
    SEQ_STOP_TRAJECTORY, TriState,
};

/// The world's tick (s).
const TICK_S: f64 = 0.001;

/// Which joint-state message the state port publishes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StateMessage {
    /// JOINT_POSITION (what the VAL3 driver sends).
    JointPosition,
    /// JOINT_FEEDBACK with time, positions and velocities.
    JointFeedback,
}

/// Settings of a [`RobotSim`].
#[derive(Debug, Clone, PartialEq)]
pub struct RobotSimConfig {
    /// Address to listen on (loopback by default).
    pub bind: IpAddr,
    /// Motion port (0: any free port).
    pub motion_port: u16,
    /// State port (0: any free port).
    pub state_port: u16,
    /// Initial joint angles (rad); empty: the model's zero, clamped into the limits.
    pub q0: Vec<f64>,
    /// Delay of every state message (s, ≥ 0).
    pub latency_s: f64,
    /// Uniform jitter added to the delay (± s, ≥ 0; messages keep their order).
    pub jitter_s: f64,
    /// Points the queue holds (the VAL3 driver: 10).
    pub queue_capacity: usize,
    /// Period of the joint state (s; the VAL3 feedback task: 20 ms).
    pub state_period_s: f64,
    /// STATUS goes out with every n-th state message (VAL3: 5).
    pub status_every: usize,
    /// Period of the motion task (s; VAL3: 4 ms).
    pub motion_cycle_s: f64,
    /// The joint-state message.
    pub state_message: StateMessage,
    /// Seed of the jitter.
    pub seed: u64,
}

impl Default for RobotSimConfig {
    fn default() -> Self {
        Self {
            bind: IpAddr::from([127, 0, 0, 1]),
            motion_port: 11000,
            state_port: 11002,
            q0: Vec::new(),
            latency_s: 0.0,
            jitter_s: 0.0,
            queue_capacity: 10,
            state_period_s: 0.02,
            status_every: 5,
            motion_cycle_s: 0.004,
            state_message: StateMessage::JointPosition,
            seed: 1,
        }
    }
}

/// Why a simulated controller cannot start.
#[derive(Debug, Error)]
pub enum RobotSimError {
    /// A setting is out of range.
    #[error("robot-sim: {key} = {value}: {expected}")]
    BadSetting {
        /// The key.
        key: &'static str,
        /// Its value.
        value: f64,
        /// What it must be.
        expected: &'static str,
    },
    /// A port cannot be opened.
    #[error("robot-sim: cannot listen on {addr}: {reason}")]
    Listen {
        /// The address.
        addr: SocketAddr,
        /// Why.
        reason: String,
    },
    /// The world refused its settings.
    #[error("robot-sim: {0}")]
    World(#[from] WorldError),
    /// The thread could not start.
    #[error("robot-sim: cannot start its thread: {0}")]
    Thread(String),
}

/// What the simulated controller did (for tests and its exit line).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct RobotSimCounters {
    /// Points taken into the queue.
    pub points_accepted: u64,
    /// Points refused: outside the joint limits or not finite.
    pub refused_limits: u64,
    /// Points refused: velocity ≤ 0 (or not finite).
    pub refused_velocity: u64,
    /// Points refused: the queue was full.
    pub refused_queue_full: u64,
    /// Points refused: e-stopped.
    pub refused_estop: u64,
    /// STOP_TRAJECTORY messages taken.
    pub stops: u64,
    /// Points the motion task completed.
    pub points_done: u64,
    /// Connections on the motion and the state port.
    pub connections: u64,
    /// Second clients refused.
    pub clients_refused: u64,
    /// Connections dropped for bytes that were not simple_message.
    pub decode_errors: u64,
    /// State messages sent (joint state and STATUS).
    pub state_sent: u64,
    /// 1 ms steps that started more than 5 ms late.
    pub late_steps: u64,
}

#[derive(Debug)]
struct Snapshot {
    q: [f64; MAX_JOINTS],
    t_s: f64,
    counters: RobotSimCounters,
    motion_client: bool,
    state_client: bool,
}

#[derive(Debug)]
struct Control {
    shutdown: AtomicBool,
    estop: AtomicBool,
    snapshot: Mutex<Snapshot>,
}

/// A running simulated controller. [`RobotSim::stop`] (or dropping it) ends it and closes its
/// ports.
pub struct RobotSim {
    motion_addr: SocketAddr,
    state_addr: SocketAddr,
    dof: usize,
    control: Arc<Control>,
    thread: Option<JoinHandle<()>>,
}

impl std::fmt::Debug for RobotSim {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RobotSim")
            .field("motion_addr", &self.motion_addr)
            .field("state_addr", &self.state_addr)
            .finish_non_exhaustive()
    }
}

fn listen(ip: IpAddr, port: u16) -> Result<TcpListener, RobotSimError> {
    let addr = SocketAddr::new(ip, port);
    let l = TcpListener::bind(addr).map_err(|e| RobotSimError::Listen {
        addr,
        reason: e.to_string(),
    })?;
    l.set_nonblocking(true).map_err(|e| RobotSimError::Listen {
        addr,
        reason: e.to_string(),
    })?;
    Ok(l)
}

impl RobotSim {
    /// Start the controller for `model` (its world built with `world`, whose `q0` is replaced
    /// by `config.q0`): bind both ports, then run on a thread of its own.
    ///
    /// # Errors
    /// [`RobotSimError`] for a bad setting, a port in use, or a world that cannot be built.
    pub fn start(
        model: &RobotModel,
        world: WorldConfig,
        config: RobotSimConfig,
    ) -> Result<Self, RobotSimError> {
        let bad = |key, value: f64, expected| RobotSimError::BadSetting {
            key,
            value,
            expected,
        };
        let finite_in = |v: f64, lo: f64, hi: f64| v.is_finite() && (lo..=hi).contains(&v);
        if !finite_in(config.latency_s, 0.0, 10.0) {
            return Err(bad("latency_s", config.latency_s, "0 to 10 s"));
        }
        if !finite_in(config.jitter_s, 0.0, 10.0) {
            return Err(bad("jitter_s", config.jitter_s, "0 to 10 s"));
        }
        if !(1..=10_000).contains(&config.queue_capacity) {
            return Err(bad(
                "queue_capacity",
                config.queue_capacity as f64,
                "1 to 10000 points",
            ));
        }
        if !finite_in(config.state_period_s, 0.001, 1.0) {
            return Err(bad("state_period_s", config.state_period_s, "0.001 to 1 s"));
        }
        if !finite_in(config.motion_cycle_s, 0.001, 1.0) {
            return Err(bad("motion_cycle_s", config.motion_cycle_s, "0.001 to 1 s"));
        }
        if config.status_every == 0 {
            return Err(bad("status_every", 0.0, "≥ 1"));
        }
        let dof = model.dof();
        if dof > MAX_JOINTS {
            return Err(bad(
                "joints",
                dof as f64,
                "at most 10 joints (simple_message)",
            ));
        }
        if !config.q0.is_empty() && config.q0.len() != dof {
            return Err(bad("q0", config.q0.len() as f64, "one angle per joint"));
        }
        let world = World::new(
            model,
            WorldConfig {
                q0: config.q0.clone(),
                max_human_capsules: 0,
                ..world
            },
        )?;
        let motion = listen(config.bind, config.motion_port)?;
        let state = listen(config.bind, config.state_port)?;
        let local = |l: &TcpListener, port| {
            l.local_addr()
                .unwrap_or_else(|_| SocketAddr::new(config.bind, port))
        };
        let motion_addr = local(&motion, config.motion_port);
        let state_addr = local(&state, config.state_port);
        let mut q = [0.0; MAX_JOINTS];
        q[..dof].copy_from_slice(world.q());
        let control = Arc::new(Control {
            shutdown: AtomicBool::new(false),
            estop: AtomicBool::new(false),
            snapshot: Mutex::new(Snapshot {
                q,
                t_s: 0.0,
                counters: RobotSimCounters::default(),
                motion_client: false,
                state_client: false,
            }),
        });
        let mut cell = Cell::new(model, world, config, motion, state, control.clone());
        let thread = std::thread::Builder::new()
            .name("uvs-robot-sim".into())
            .spawn(move || cell.run())
            .map_err(|e| RobotSimError::Thread(e.to_string()))?;
        Ok(Self {
            motion_addr,
            state_addr,
            dof,
            control,
            thread: Some(thread),
        })
    }

    /// The motion port's address.
    pub fn motion_addr(&self) -> SocketAddr {
        self.motion_addr
    }

    /// The state port's address.
    pub fn state_addr(&self) -> SocketAddr {
        self.state_addr
    }

    /// Engage (or release) the emergency stop: the queue is cleared, the arm holds, points
    /// are refused and STATUS reports it.
    pub fn set_estop(&self, engaged: bool) {
        self.control.estop.store(engaged, Ordering::SeqCst);
    }

    /// The arm's joints now (the simulator's truth, no latency) and its time (s since start).
    pub fn joints(&self) -> (Vec<f64>, f64) {
        let s = self
            .control
            .snapshot
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        (s.q[..self.dof].to_vec(), s.t_s)
    }

    /// Whether a client holds the motion and the state port.
    pub fn clients(&self) -> (bool, bool) {
        let s = self
            .control
            .snapshot
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        (s.motion_client, s.state_client)
    }

    /// The counters so far.
    pub fn counters(&self) -> RobotSimCounters {
        self.control
            .snapshot
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .counters
    }

    /// Whether the controller's thread is still running.
    pub fn running(&self) -> bool {
        self.thread.as_ref().is_some_and(|t| !t.is_finished())
    }

    /// Stop the controller, close its ports, and return its counters.
    pub fn stop(mut self) -> RobotSimCounters {
        self.join();
        self.counters()
    }

    fn join(&mut self) {
        self.control.shutdown.store(true, Ordering::SeqCst);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

impl Drop for RobotSim {
    fn drop(&mut self) {
        self.join();
    }
}

/// One point of the queue.
#[derive(Debug, Clone, Copy)]
struct Point {
    q: [f64; MAX_JOINTS],
    velocity: f64,
}

/// A connected client and its reassembly buffer.
struct Client {
    stream: TcpStream,
    frames: FrameBuffer,
}

impl Client {
    fn new(stream: TcpStream) -> Self {
        let _ = stream.set_nonblocking(true);
        let _ = stream.set_nodelay(true);
        Self {
            stream,
            frames: FrameBuffer::new(),
        }
    }

    /// Read what has arrived; false once the peer closed (or the connection failed).
    fn read(&mut self) -> bool {
        loop {
            let spare = self.frames.spare();
            if spare.is_empty() {
                return true;
            }
            match self.stream.read(spare) {
                Ok(0) => return false,
                Ok(n) => self.frames.filled(n),
                Err(e) if e.kind() == ErrorKind::WouldBlock => return true,
                Err(e) if e.kind() == ErrorKind::Interrupted => {}
                Err(_) => return false,
            }
        }
    }

    /// Send one message; false when the connection is broken (or its buffer full for 20 ms).
    fn send(&mut self, m: &Message) -> bool {
        let mut out = [0u8; MAX_FRAME];
        let Ok(n) = message::encode(m, &mut out) else {
            return true;
        };
        let mut bytes = &out[..n];
        let until = Instant::now() + Duration::from_millis(20);
        while !bytes.is_empty() {
            match self.stream.write(bytes) {
                Ok(0) => return false,
                Ok(k) => bytes = &bytes[k..],
                Err(e) if matches!(e.kind(), ErrorKind::WouldBlock | ErrorKind::Interrupted) => {
                    if Instant::now() > until {
                        return false;
                    }
                    std::thread::sleep(Duration::from_micros(200));
                }
                Err(_) => return false,
            }
        }
        true
    }
}

/// The simulated cell: the world, the queue, the ports.
struct Cell {
    config: RobotSimConfig,
    world: World,
    dof: usize,
    lower: Vec<f64>,
    upper: Vec<f64>,
    vmax: Vec<f64>,
    motion: TcpListener,
    state: TcpListener,
    motion_client: Option<Client>,
    state_client: Option<Client>,
    control: Arc<Control>,
    queue: VecDeque<Point>,
    goal: Option<Point>,
    q_set: Vec<f64>,
    qd: Vec<f64>,
    /// State messages waiting for their delivery time (s).
    pending: VecDeque<(f64, Message)>,
    last_delivery_s: f64,
    rng: StdRng,
    counters: RobotSimCounters,
    tick: u64,
    estopped: bool,
    state_count: u64,
    sequence: i32,
}

impl Cell {
    fn new(
        model: &RobotModel,
        world: World,
        config: RobotSimConfig,
        motion: TcpListener,
        state: TcpListener,
        control: Arc<Control>,
    ) -> Self {
        let dof = model.dof();
        let q_set = world.q().to_vec();
        Self {
            rng: StdRng::seed_from_u64(config.seed),
            queue: VecDeque::with_capacity(config.queue_capacity),
            config,
            world,
            dof,
            lower: model.lower_limits().to_vec(),
            upper: model.upper_limits().to_vec(),
            vmax: model.velocity_limits().to_vec(),
            motion,
            state,
            motion_client: None,
            state_client: None,
            control,
            goal: None,
            q_set,
            qd: vec![0.0; dof],
            pending: VecDeque::with_capacity(256),
            last_delivery_s: 0.0,
            counters: RobotSimCounters::default(),
            tick: 0,
            estopped: false,
            state_count: 0,
            sequence: 0,
        }
    }

    fn run(&mut self) {
        // The motion task, the state task and the setpoint run on the wall clock; the physics
        // takes 1 ms steps at 1 kHz. On a machine too busy to step every millisecond the arm
        // lags its setpoint, but the queue still drains at the driver's rate.
        let start = Instant::now();
        let cycle = self.config.motion_cycle_s;
        let period = self.config.state_period_s;
        let (mut next_cycle, mut next_state, mut last_wall) = (0.0, 0.0, 0.0);
        while !self.control.shutdown.load(Ordering::SeqCst) {
            let wall = start.elapsed().as_secs_f64();
            if wall - self.tick as f64 * TICK_S > 0.005 {
                self.counters.late_steps += 1;
            }
            self.accept();
            self.serve_motion();
            self.serve_state();
            let estop = self.control.estop.load(Ordering::SeqCst);
            if estop && !self.estopped {
                // Engaged: stop where the arm is and stay there (the brakes).
                self.halt();
            }
            self.estopped = estop;
            // Every motion cycle since the last step, in order: the setpoint moves up to the
            // cycle, which takes the next point if the last is reached.
            let mut remaining = (wall - last_wall).clamp(0.0, 0.05);
            while wall >= next_cycle {
                let to_cycle = (next_cycle - (wall - remaining)).clamp(0.0, remaining);
                self.move_setpoint(to_cycle);
                remaining -= to_cycle;
                if self.reached() {
                    if self.goal.take().is_some() {
                        self.counters.points_done += 1;
                    }
                    self.goal = self.queue.pop_front();
                }
                next_cycle += cycle;
                if wall - next_cycle > 0.05 {
                    next_cycle = wall + cycle;
                }
            }
            self.move_setpoint(remaining);
            last_wall = wall;
            self.world.set_command(&self.q_set);
            self.world.step();
            if wall >= next_state {
                next_state = (next_state + period).max(wall - period);
                self.publish(wall);
            }
            self.deliver(wall);
            self.snapshot(wall);
            self.tick += 1;
            // Real time: the next step at its wall time; far behind, catch up without a burst.
            let next = (self.tick as f64 * TICK_S) - start.elapsed().as_secs_f64();
            if next > 0.0 {
                std::thread::sleep(Duration::from_secs_f64(next));
            } else if next < -0.05 {
                self.tick = (start.elapsed().as_secs_f64() / TICK_S) as u64;
            }
        }
        // Closing: the arm stops where it is.
        self.halt();
    }

    fn accept(&mut self) {
        for motion in [true, false] {
            let listener = if motion { &self.motion } else { &self.state };
            let Ok((stream, _)) = listener.accept() else {
                continue;
            };
            let slot = if motion {
                &mut self.motion_client
            } else {
                &mut self.state_client
            };
            if slot.is_some() {
                // One client per port: the second is closed at once.
                let _ = stream.shutdown(std::net::Shutdown::Both);
                self.counters.clients_refused += 1;
            } else {
                *slot = Some(Client::new(stream));
                self.counters.connections += 1;
            }
        }
    }

    /// Stop: clear the queue, hold where the arm is.
    fn halt(&mut self) {
        self.queue.clear();
        self.goal = None;
        self.q_set.copy_from_slice(self.world.q());
    }

    fn serve_motion(&mut self) {
        let Some(mut client) = self.motion_client.take() else {
            return;
        };
        // What arrived before a close is still taken (a STOP_TRAJECTORY right before it).
        let closed = !client.read();
        let mut open = true;
        while open {
            let Some(m) = client.frames.next_message() else {
                break;
            };
            match m {
                Ok(m) => {
                    if let Some(reply) = self.take(&m)
                        && m.comm == CommType::ServiceRequest
                    {
                        open = client.send(&Message::reply(m.body.msg_type(), reply));
                    }
                }
                Err(e) => {
                    // A whole frame of a known type but the wrong size is skipped; anything
                    // else puts the stream out of step.
                    self.counters.decode_errors += 1;
                    open = !e.desynchronizes();
                }
            }
        }
        if open && !closed {
            self.motion_client = Some(client);
        } else {
            // The client vanished (or spoke garbage): the arm stops, not on its last command.
            self.halt();
        }
    }

    /// Act on a motion-port message; the reply code a request gets.
    fn take(&mut self, m: &Message) -> Option<ReplyCode> {
        match &m.body {
            Body::Ping => Some(ReplyCode::Success),
            Body::JointTrajPt(p) if p.sequence == SEQ_STOP_TRAJECTORY => {
                self.counters.stops += 1;
                self.halt();
                Some(ReplyCode::Success)
            }
            Body::JointTrajPt(p) if p.sequence < 0 => Some(ReplyCode::Success),
            Body::JointTrajPt(p) => Some(self.enqueue(p)),
            _ => Some(ReplyCode::Failure),
        }
    }

    fn enqueue(&mut self, p: &message::JointTrajPt) -> ReplyCode {
        if self.control.estop.load(Ordering::SeqCst) {
            self.counters.refused_estop += 1;
            return ReplyCode::Failure;
        }
        let v = f64::from(p.velocity);
        if !(v.is_finite() && v > 0.0) {
            self.counters.refused_velocity += 1;
            return ReplyCode::Failure;
        }
        let mut q = [0.0; MAX_JOINTS];
        // f32 on the wire: a limit itself rounds to within a few µrad of it.
        let tol = 1e-5;
        for (((dst, x), lo), hi) in q
            .iter_mut()
            .zip(&p.joints)
            .zip(&self.lower)
            .zip(&self.upper)
        {
            let x = f64::from(*x);
            if !(x.is_finite() && x >= lo - tol && x <= hi + tol) {
                self.counters.refused_limits += 1;
                return ReplyCode::Failure;
            }
            *dst = x.clamp(*lo, *hi);
        }
        if self.queue.len() >= self.config.queue_capacity {
            self.counters.refused_queue_full += 1;
            return ReplyCode::Failure;
        }
        self.queue.push_back(Point {
            q,
            velocity: v.min(1.0),
        });
        self.counters.points_accepted += 1;
        ReplyCode::Success
    }

    fn serve_state(&mut self) {
        let Some(mut client) = self.state_client.take() else {
            return;
        };
        let mut open = client.read();
        while open {
            match client.frames.next_message() {
                None => break,
                Some(Ok(_)) => {}
                Some(Err(e)) => {
                    self.counters.decode_errors += 1;
                    open = !e.desynchronizes();
                }
            }
        }
        if open {
            self.state_client = Some(client);
        } else {
            self.pending.clear();
        }
    }

    fn reached(&self) -> bool {
        self.goal.is_none_or(|g| {
            self.q_set
                .iter()
                .zip(&g.q)
                .all(|(a, b)| (a - b).abs() < 1e-9)
        })
    }

    /// Move the setpoint towards the goal at the goal's speed, every joint arriving together
    /// (a `movej`).
    fn move_setpoint(&mut self, dt: f64) {
        let Some(g) = self.goal else {
            return;
        };
        let mut t_needed: f64 = 0.0;
        for j in 0..self.dof {
            let d = (g.q[j] - self.q_set[j]).abs();
            t_needed = t_needed.max(d / (g.velocity * self.vmax[j]));
        }
        let share = if t_needed <= dt { 1.0 } else { dt / t_needed };
        for j in 0..self.dof {
            self.q_set[j] += (g.q[j] - self.q_set[j]) * share;
            if share >= 1.0 {
                self.q_set[j] = g.q[j];
            }
        }
    }

    fn publish(&mut self, t_s: f64) {
        if self.state_client.is_none() {
            return;
        }
        let mut joints = [0.0f32; MAX_JOINTS];
        for (dst, q) in joints.iter_mut().zip(self.world.q()) {
            *dst = *q as f32;
        }
        self.sequence = self.sequence.wrapping_add(1).max(0);
        let body = match self.config.state_message {
            StateMessage::JointPosition => Body::JointPosition(JointPosition {
                sequence: self.sequence,
                joints,
            }),
            StateMessage::JointFeedback => {
                self.world.qd(&mut self.qd);
                let mut velocities = [0.0f32; MAX_JOINTS];
                for (dst, v) in velocities.iter_mut().zip(&self.qd) {
                    *dst = *v as f32;
                }
                Body::JointFeedback(JointFeedback {
                    robot_id: 0,
                    valid_fields: FEEDBACK_TIME | FEEDBACK_POSITIONS | FEEDBACK_VELOCITIES,
                    time: t_s as f32,
                    positions: joints,
                    velocities,
                    accelerations: [0.0; MAX_JOINTS],
                })
            }
        };
        self.queue_state(t_s, Message::topic(body));
        self.state_count += 1;
        if self.state_count % self.config.status_every as u64 == 0 {
            let estop = self.control.estop.load(Ordering::SeqCst);
            let moving = self.goal.is_some() || !self.queue.is_empty();
            self.queue_state(
                t_s,
                Message::topic(Body::Status(RobotStatus {
                    drives_powered: TriState::from(!estop),
                    e_stopped: TriState::from(estop),
                    error_code: 0,
                    in_error: TriState::False,
                    in_motion: TriState::from(moving),
                    mode: 2,
                    motion_possible: TriState::from(!estop),
                })),
            );
        }
    }

    fn queue_state(&mut self, now: f64, m: Message) {
        let jitter = if self.config.jitter_s > 0.0 {
            self.rng
                .random_range(-self.config.jitter_s..=self.config.jitter_s)
        } else {
            0.0
        };
        let at = (now + self.config.latency_s + jitter).max(self.last_delivery_s);
        self.last_delivery_s = at;
        if self.pending.len() < self.pending.capacity() {
            self.pending.push_back((at, m));
        }
    }

    fn deliver(&mut self, t_s: f64) {
        let Some(mut client) = self.state_client.take() else {
            return;
        };
        let mut open = true;
        while let Some((at, _)) = self.pending.front() {
            if *at > t_s {
                break;
            }
            let Some((_, m)) = self.pending.pop_front() else {
                break;
            };
            if !client.send(&m) {
                open = false;
                break;
            }
            self.counters.state_sent += 1;
        }
        if open {
            self.state_client = Some(client);
        } else {
            self.pending.clear();
        }
    }

    fn snapshot(&mut self, t_s: f64) {
        let mut s = self
            .control
            .snapshot
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        s.q[..self.dof].copy_from_slice(self.world.q());
        s.t_s = t_s;
        s.counters = self.counters;
        s.motion_client = self.motion_client.is_some();
        s.state_client = self.state_client.is_some();
    }
}
