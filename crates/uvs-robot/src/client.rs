//! The client side of the link: joint points streamed to the motion port, joint state and
//! STATUS read from the state port, each on its own thread with its own reconnection; the
//! controller's thread only reads the latest state and leaves the latest command
//! ([`RobotLink::joints`], [`RobotLink::command`]), which lock a mutex over fixed arrays and
//! allocate nothing.

use std::io::{ErrorKind, Read, Write};
use std::net::{SocketAddr, TcpStream, ToSocketAddrs};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use thiserror::Error;

use crate::message::{
    self, Body, CommType, FEEDBACK_POSITIONS, FEEDBACK_TIME, FrameBuffer, JOINT_TRAJ_PT,
    JointTrajPt, MAX_FRAME, MAX_JOINTS, Message, ReplyCode, SEQ_STOP_TRAJECTORY, StatusRefusal,
};

/// How the link reaches the controller (the `[robot]` table of a cell file).
#[derive(Debug, Clone, PartialEq)]
pub struct LinkConfig {
    /// Host name or address of the robot controller.
    pub host: String,
    /// Motion port (simple_message: 11000).
    pub motion_port: u16,
    /// State port (simple_message: 11002).
    pub state_port: u16,
    /// Rate at which points are streamed (Hz; default 250, the VAL3 driver's 4 ms motion task).
    pub stream_rate_hz: f64,
    /// No fresh state (or no fresh command from the controller) for this long stops the
    /// stream (s; default 0.1, MoveIt Servo's `incoming_command_timeout`).
    pub command_timeout_s: f64,
    /// Time allowed for one TCP connection attempt (s).
    pub attempt_timeout_s: f64,
    /// Longest wait between reconnection attempts (s; the wait doubles from 50 ms up to it).
    pub max_backoff_s: f64,
}

impl Default for LinkConfig {
    fn default() -> Self {
        Self {
            host: "127.0.0.1".into(),
            motion_port: 11000,
            state_port: 11002,
            stream_rate_hz: 250.0,
            command_timeout_s: 0.1,
            attempt_timeout_s: 0.5,
            max_backoff_s: 1.0,
        }
    }
}

/// The joint model the link needs: the joint limits it checks the feedback against and the
/// speed limits its velocity fractions are relative to.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkJoints {
    /// Lower position limits (rad).
    pub lower: Vec<f64>,
    /// Upper position limits (rad).
    pub upper: Vec<f64>,
    /// Speed limits (rad/s, > 0).
    pub velocity: Vec<f64>,
}

impl LinkJoints {
    /// The joints of `model`.
    pub fn of(model: &uvs_core::robot::RobotModel) -> Self {
        Self {
            lower: model.lower_limits().to_vec(),
            upper: model.upper_limits().to_vec(),
            velocity: model.velocity_limits().to_vec(),
        }
    }
}

/// Why a link cannot be made.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum LinkError {
    /// A setting is out of range.
    #[error("robot link: {key} = {value}: {expected}")]
    BadSetting {
        /// The key.
        key: &'static str,
        /// Its value.
        value: String,
        /// What it must be.
        expected: &'static str,
    },
    /// The host does not resolve.
    #[error("robot link: cannot resolve {host}: {reason}")]
    Resolve {
        /// The host.
        host: String,
        /// Why.
        reason: String,
    },
    /// A thread could not be started.
    #[error("robot link: cannot start a thread: {0}")]
    Thread(String),
}

/// A fault the link found in what the robot sent (latched until the state port reconnects:
/// the connection is dropped and reopened).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FeedbackFault {
    /// A joint position was not finite.
    NotFinite,
    /// A joint was outside its limits (by more than 0.05 rad).
    OutOfRange,
    /// JOINT_FEEDBACK's time went backwards.
    TimeBackwards,
    /// The bytes were not simple_message (or a length beyond the largest message).
    Garbage,
}

/// The link's counters (for the run's summary).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct LinkCounters {
    /// JOINT_TRAJ_PT points sent.
    pub points_sent: u64,
    /// STOP_TRAJECTORY messages sent.
    pub stops_sent: u64,
    /// SUCCESS replies to points.
    pub replies_success: u64,
    /// FAILURE replies to points (the controller refused them: counted, never ignored).
    pub replies_failure: u64,
    /// Joint state messages received.
    pub state_messages: u64,
    /// STATUS messages received.
    pub status_messages: u64,
    /// Connections of the motion port after the first.
    pub motion_reconnects: u64,
    /// Connections of the state port after the first.
    pub state_reconnects: u64,
    /// Frames that were not valid simple_message (each drops its connection).
    pub decode_errors: u64,
    /// Faults found in the feedback.
    pub feedback_faults: u64,
}

/// The joints at a tick, as [`RobotLink::joints`] hands them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointReading {
    /// Time the joints are for (s on the link's clock): the tick's time while extrapolation
    /// covers it, else the last time it reached.
    pub t_s: f64,
    /// Seconds since the last state message arrived.
    pub age_s: f64,
    /// More than one state period since the last message: the joints are held there.
    pub stale: bool,
}

/// Why the link does not let the arm move now.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Blocked {
    /// A port is not connected.
    Disconnected,
    /// No state since the state port (re)connected.
    NoState,
    /// The last state is older than `command_timeout_s`.
    StateTimeout,
    /// The robot's STATUS forbids motion.
    Status(StatusRefusal),
    /// The feedback was invalid.
    Feedback(FeedbackFault),
}

#[derive(Debug, Clone, Copy)]
struct StateSample {
    t_s: f64,
    q: [f64; MAX_JOINTS],
}

/// Least receive-time spacing of the two state samples the velocity and the extrapolation are
/// formed from (s). A controller that stalls and then sends two messages back to back delivers
/// them microseconds apart: their difference quotient was a joint speed of 265 rad/s in a
/// loopback run. A message closer than this to the newest sample replaces it and keeps the
/// older one. 5 ms: a quarter of the VAL3 driver's state period, room for 200 Hz streams.
const MIN_SAMPLE_SPACING_S: f64 = 0.005;

/// Enters a state sample into the pair `samples` (`n` of them valid), keeping the two at least
/// [`MIN_SAMPLE_SPACING_S`] apart.
fn push_sample(samples: &mut [StateSample; 2], n: &mut usize, sample: StateSample) {
    if *n > 0 && sample.t_s - samples[1].t_s < MIN_SAMPLE_SPACING_S {
        samples[1] = sample;
        return;
    }
    samples[0] = samples[1];
    samples[1] = sample;
    *n = (*n + 1).min(2);
}

#[derive(Debug)]
struct Shared {
    dof: usize,
    samples: [StateSample; 2],
    n_samples: usize,
    feedback_time: Option<f32>,
    state_connected: bool,
    motion_connected: bool,
    refusal: Option<StatusRefusal>,
    in_motion: Option<bool>,
    fault: Option<FeedbackFault>,
    cmd: [f64; MAX_JOINTS],
    cmd_t_s: Option<f64>,
    counters: LinkCounters,
}

/// A link to a robot controller speaking simple_message. Its threads connect, and reconnect
/// with backoff, by themselves; [`RobotLink::close`] (or dropping it) stops them.
pub struct RobotLink {
    config: LinkConfig,
    epoch: Instant,
    shared: Arc<Mutex<Shared>>,
    shutdown: Arc<AtomicBool>,
    threads: Vec<JoinHandle<()>>,
}

impl std::fmt::Debug for RobotLink {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RobotLink")
            .field("config", &self.config)
            .finish_non_exhaustive()
    }
}

fn lock(m: &Mutex<Shared>) -> MutexGuard<'_, Shared> {
    // A thread that panicked while holding the lock leaves plain data behind: still usable.
    m.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

fn resolve(host: &str, port: u16) -> Result<SocketAddr, LinkError> {
    let err = |reason: String| LinkError::Resolve {
        host: host.to_string(),
        reason,
    };
    (host, port)
        .to_socket_addrs()
        .map_err(|e| err(e.to_string()))?
        .next()
        .ok_or_else(|| err("no address".into()))
}

impl RobotLink {
    /// Start the link: resolve the host and start the motion and state threads (they connect
    /// in the background; see [`Self::blocked`]). Times are seconds since `epoch`.
    ///
    /// # Errors
    /// [`LinkError`] for a bad setting, a host that does not resolve or a thread that cannot
    /// start.
    pub fn start(
        config: LinkConfig,
        joints: LinkJoints,
        epoch: Instant,
    ) -> Result<Self, LinkError> {
        let bad = |key, value: f64, expected| LinkError::BadSetting {
            key,
            value: value.to_string(),
            expected,
        };
        if !(config.stream_rate_hz.is_finite() && (1.0..=1000.0).contains(&config.stream_rate_hz)) {
            return Err(bad("stream_rate_hz", config.stream_rate_hz, "1 to 1000 Hz"));
        }
        if !(config.command_timeout_s.is_finite()
            && (0.001..=10.0).contains(&config.command_timeout_s))
        {
            return Err(bad(
                "command_timeout_s",
                config.command_timeout_s,
                "0.001 to 10 s",
            ));
        }
        if !(config.attempt_timeout_s.is_finite() && config.attempt_timeout_s > 0.0) {
            return Err(bad("attempt_timeout_s", config.attempt_timeout_s, "> 0 s"));
        }
        if !(config.max_backoff_s.is_finite() && config.max_backoff_s >= 0.05) {
            return Err(bad("max_backoff_s", config.max_backoff_s, "≥ 0.05 s"));
        }
        let dof = joints.lower.len();
        let lengths_ok = joints.upper.len() == dof && joints.velocity.len() == dof;
        if dof == 0 || dof > MAX_JOINTS || !lengths_ok {
            return Err(bad(
                "joints",
                dof as f64,
                "1 to 10 joints with limits for each",
            ));
        }
        if !joints.velocity.iter().all(|v| v.is_finite() && *v > 0.0) {
            return Err(bad("joints.velocity", f64::NAN, "finite speed limits > 0"));
        }
        let motion_addr = resolve(&config.host, config.motion_port)?;
        let state_addr = resolve(&config.host, config.state_port)?;
        let shared = Arc::new(Mutex::new(Shared {
            dof,
            samples: [StateSample {
                t_s: 0.0,
                q: [0.0; MAX_JOINTS],
            }; 2],
            n_samples: 0,
            feedback_time: None,
            state_connected: false,
            motion_connected: false,
            refusal: None,
            in_motion: None,
            fault: None,
            cmd: [0.0; MAX_JOINTS],
            cmd_t_s: None,
            counters: LinkCounters::default(),
        }));
        let shutdown = Arc::new(AtomicBool::new(false));
        let mut threads = Vec::with_capacity(2);
        let spawn = |name: &str, f: Box<dyn FnOnce() + Send>| {
            std::thread::Builder::new()
                .name(name.into())
                .spawn(f)
                .map_err(|e| LinkError::Thread(e.to_string()))
        };
        let state = Task {
            addr: state_addr,
            config: config.clone(),
            joints: joints.clone(),
            epoch,
            shared: shared.clone(),
            shutdown: shutdown.clone(),
        };
        threads.push(spawn(
            "uvs-link-state",
            Box::new(move || state.run_state()),
        )?);
        let motion = Task {
            addr: motion_addr,
            config: config.clone(),
            joints,
            epoch,
            shared: shared.clone(),
            shutdown: shutdown.clone(),
        };
        match spawn("uvs-link-motion", Box::new(move || motion.run_motion())) {
            Ok(t) => threads.push(t),
            Err(e) => {
                shutdown.store(true, Ordering::SeqCst);
                for t in threads {
                    let _ = t.join();
                }
                return Err(e);
            }
        }
        Ok(Self {
            config,
            epoch,
            shared,
            shutdown,
            threads,
        })
    }

    /// The settings.
    pub fn config(&self) -> &LinkConfig {
        &self.config
    }

    /// Seconds since the link's epoch.
    pub fn now_s(&self) -> f64 {
        self.epoch.elapsed().as_secs_f64()
    }

    /// The joints at `t_s` (s since the epoch) into `q` (the first `dof` entries): from the
    /// last two state messages, extrapolated to `t_s` but no further than one state period past
    /// the last (then `stale`). `None` while there is no state since the state port
    /// (re)connected.
    pub fn joints(&self, t_s: f64, q: &mut [f64]) -> Option<JointReading> {
        self.joints_and_velocity(t_s, q, &mut [])
    }

    /// [`Self::joints`], with the velocities (rad/s) the last two messages give into `qd` (its
    /// first `dof` entries; zero after a single message).
    pub fn joints_and_velocity(
        &self,
        t_s: f64,
        q: &mut [f64],
        qd: &mut [f64],
    ) -> Option<JointReading> {
        let s = lock(&self.shared);
        if s.n_samples == 0 || !s.state_connected {
            return None;
        }
        let last = s.samples[1];
        let age_s = (t_s - last.t_s).max(0.0);
        let n = s.dof.min(q.len());
        for v in qd.iter_mut() {
            *v = 0.0;
        }
        if s.n_samples < 2 {
            q[..n].copy_from_slice(&last.q[..n]);
            return Some(JointReading {
                t_s: last.t_s,
                age_s,
                stale: true,
            });
        }
        let prev = s.samples[0];
        let period = last.t_s - prev.t_s;
        let horizon = age_s.min(period);
        let stale = age_s > period;
        for (j, out) in q[..n].iter_mut().enumerate() {
            let v = if period > 0.0 {
                (last.q[j] - prev.q[j]) / period
            } else {
                0.0
            };
            *out = last.q[j] + v * horizon;
            if let Some(dst) = qd.get_mut(j) {
                *dst = v;
            }
        }
        Some(JointReading {
            t_s: last.t_s + horizon,
            age_s,
            stale,
        })
    }

    /// Leave the command for the streamer (joint positions, the first `dof` entries), set at
    /// `t_s`. The streamer sends the latest command at each of its periods while it is fresh
    /// (younger than `command_timeout_s`) and nothing blocks motion.
    pub fn command(&self, t_s: f64, q_cmd: &[f64]) {
        let mut s = lock(&self.shared);
        let n = s.dof.min(q_cmd.len());
        if q_cmd[..n].iter().all(|v| v.is_finite()) {
            s.cmd[..n].copy_from_slice(&q_cmd[..n]);
            s.cmd_t_s = Some(t_s);
        }
    }

    /// Withdraw the command: the streamer sends one STOP_TRAJECTORY and then nothing until
    /// the next [`Self::command`].
    pub fn stop(&self) {
        lock(&self.shared).cmd_t_s = None;
    }

    /// What keeps the arm from moving at `t_s`, if anything (the first of: a port down, no
    /// state yet, state older than `command_timeout_s`, invalid feedback, a STATUS refusal).
    pub fn blocked(&self, t_s: f64) -> Option<Blocked> {
        let s = lock(&self.shared);
        if !(s.state_connected && s.motion_connected) {
            return Some(Blocked::Disconnected);
        }
        if let Some(f) = s.fault {
            return Some(Blocked::Feedback(f));
        }
        if s.n_samples == 0 {
            return Some(Blocked::NoState);
        }
        if t_s - s.samples[1].t_s > self.config.command_timeout_s {
            return Some(Blocked::StateTimeout);
        }
        s.refusal.map(Blocked::Status)
    }

    /// The last STATUS's `in_motion` (None: unknown or no STATUS yet).
    pub fn in_motion(&self) -> Option<bool> {
        lock(&self.shared).in_motion
    }

    /// The counters so far.
    pub fn counters(&self) -> LinkCounters {
        lock(&self.shared).counters
    }

    /// Stop the threads (the motion thread sends a last STOP_TRAJECTORY if a command was
    /// active) and return the counters.
    pub fn close(mut self) -> LinkCounters {
        self.join();
        self.counters()
    }

    fn join(&mut self) {
        lock(&self.shared).cmd_t_s = None;
        self.shutdown.store(true, Ordering::SeqCst);
        for t in self.threads.drain(..) {
            let _ = t.join();
        }
    }
}

impl Drop for RobotLink {
    fn drop(&mut self) {
        self.join();
    }
}

/// Connect to `addr` until it works or `shutdown`, waiting 50 ms, 100 ms, … up to
/// `max_backoff_s` between attempts.
fn connect(addr: &SocketAddr, config: &LinkConfig, shutdown: &AtomicBool) -> Option<TcpStream> {
    let mut wait = Duration::from_millis(50);
    let max = Duration::from_secs_f64(config.max_backoff_s);
    let timeout = Duration::from_secs_f64(config.attempt_timeout_s);
    while !shutdown.load(Ordering::SeqCst) {
        if let Ok(s) = TcpStream::connect_timeout(addr, timeout) {
            // The Stäubli driver turns Nagle off on both ports: points must not wait.
            let _ = s.set_nodelay(true);
            return Some(s);
        }
        let until = Instant::now() + wait;
        while Instant::now() < until && !shutdown.load(Ordering::SeqCst) {
            std::thread::sleep(Duration::from_millis(5));
        }
        wait = (wait * 2).min(max);
    }
    None
}

/// Connect, serve the connection until it ends, and reconnect, until `shutdown`:
/// `on_connect` (told whether it is a reconnection) and `on_close` update the shared state.
fn keep_connected(
    addr: &SocketAddr,
    config: &LinkConfig,
    shutdown: &AtomicBool,
    shared: &Mutex<Shared>,
    mut on_connect: impl FnMut(&mut Shared, bool),
    mut on_close: impl FnMut(&mut Shared),
    mut serve: impl FnMut(&mut TcpStream, &mut FrameBuffer),
) {
    let mut frames = FrameBuffer::new();
    let mut reconnect = false;
    while let Some(mut stream) = connect(addr, config, shutdown) {
        on_connect(&mut lock(shared), reconnect);
        reconnect = true;
        frames.clear();
        serve(&mut stream, &mut frames);
        on_close(&mut lock(shared));
    }
}

/// One port's thread: the state port's or the motion port's (`run_state`, `run_motion`).
struct Task {
    addr: SocketAddr,
    config: LinkConfig,
    joints: LinkJoints,
    epoch: Instant,
    shared: Arc<Mutex<Shared>>,
    shutdown: Arc<AtomicBool>,
}

impl Task {
    fn run_state(self) {
        keep_connected(
            &self.addr,
            &self.config,
            &self.shutdown,
            &self.shared,
            |s, reconnect| {
                s.state_connected = true;
                s.n_samples = 0;
                s.feedback_time = None;
                s.fault = None;
                s.refusal = None;
                s.in_motion = None;
                s.counters.state_reconnects += u64::from(reconnect);
            },
            |s| s.state_connected = false,
            |stream, frames| {
                let _ = stream.set_read_timeout(Some(Duration::from_millis(10)));
                self.serve_state(stream, frames);
            },
        );
    }

    /// Read the connection until it closes, fails or sends something invalid.
    fn serve_state(&self, stream: &mut TcpStream, frames: &mut FrameBuffer) {
        while !self.shutdown.load(Ordering::SeqCst) {
            match stream.read(frames.spare()) {
                Ok(0) => return,
                Ok(n) => frames.filled(n),
                Err(e) if matches!(e.kind(), ErrorKind::WouldBlock | ErrorKind::TimedOut) => {
                    continue;
                }
                Err(e) if e.kind() == ErrorKind::Interrupted => continue,
                Err(_) => return,
            }
            let t_s = self.epoch.elapsed().as_secs_f64();
            while let Some(m) = frames.next_message() {
                let fault = match m {
                    Ok(m) => self.take(&m, t_s),
                    Err(_) => Some(FeedbackFault::Garbage),
                };
                if let Some(f) = fault {
                    let mut s = lock(&self.shared);
                    s.fault = Some(f);
                    if f == FeedbackFault::Garbage {
                        s.counters.decode_errors += 1;
                    } else {
                        s.counters.feedback_faults += 1;
                    }
                    return;
                }
            }
        }
    }

    /// Take one message; a fault drops the connection.
    fn take(&self, m: &Message, t_s: f64) -> Option<FeedbackFault> {
        let positions = match &m.body {
            Body::JointPosition(p) => Some((p.joints, None)),
            Body::JointFeedback(f) if f.valid_fields & FEEDBACK_POSITIONS != 0 => Some((
                f.positions,
                (f.valid_fields & FEEDBACK_TIME != 0).then_some(f.time),
            )),
            Body::Status(st) => {
                let mut s = lock(&self.shared);
                s.refusal = st.refusal();
                s.in_motion = match st.in_motion {
                    message::TriState::True => Some(true),
                    message::TriState::False => Some(false),
                    message::TriState::Unknown => None,
                };
                s.counters.status_messages += 1;
                None
            }
            _ => None,
        };
        let (joints, time) = positions?;
        let mut s = lock(&self.shared);
        let dof = s.dof;
        let mut q = [0.0; MAX_JOINTS];
        for j in 0..dof {
            let v = f64::from(joints[j]);
            if !v.is_finite() {
                return Some(FeedbackFault::NotFinite);
            }
            if v < self.joints.lower[j] - 0.05 || v > self.joints.upper[j] + 0.05 {
                return Some(FeedbackFault::OutOfRange);
            }
            q[j] = v;
        }
        if let Some(t) = time {
            if !t.is_finite() || s.feedback_time.is_some_and(|p| t < p) {
                return Some(FeedbackFault::TimeBackwards);
            }
            s.feedback_time = Some(t);
        }
        let Shared {
            samples, n_samples, ..
        } = &mut *s;
        push_sample(samples, n_samples, StateSample { t_s, q });
        s.counters.state_messages += 1;
        None
    }
}

/// A command the streamer may send now, if any.
struct Due {
    q: [f64; MAX_JOINTS],
    /// The last reported joints (the first point's velocity fraction is relative to them).
    q_measured: [f64; MAX_JOINTS],
}

impl Task {
    fn run_motion(self) {
        keep_connected(
            &self.addr,
            &self.config,
            &self.shutdown,
            &self.shared,
            |s, reconnect| {
                s.motion_connected = true;
                s.counters.motion_reconnects += u64::from(reconnect);
            },
            |s| s.motion_connected = false,
            |stream, frames| {
                let _ = stream.set_nonblocking(true);
                self.serve_motion(stream, frames);
            },
        );
    }

    fn due(&self, t_s: f64) -> Option<Due> {
        let s = lock(&self.shared);
        let fresh_state = s.state_connected
            && s.n_samples > 0
            && s.fault.is_none()
            && t_s - s.samples[1].t_s <= self.config.command_timeout_s;
        let fresh_cmd = s
            .cmd_t_s
            .is_some_and(|t| t_s - t <= self.config.command_timeout_s);
        (fresh_state && fresh_cmd && s.refusal.is_none()).then_some(Due {
            q: s.cmd,
            q_measured: s.samples[1].q,
        })
    }

    fn serve_motion(&self, stream: &mut TcpStream, frames: &mut FrameBuffer) {
        let period = Duration::from_secs_f64(1.0 / self.config.stream_rate_hz);
        let period_s = period.as_secs_f64();
        let dof = self.joints.velocity.len();
        let mut out = [0u8; MAX_FRAME];
        let mut next = Instant::now();
        let mut sequence = 0i32;
        // Where the last point sent was (for its velocity fraction), and whether the robot
        // may be moving on our points (a STOP_TRAJECTORY is owed when the stream ends).
        let mut last_sent: Option<[f64; MAX_JOINTS]> = None;
        // A new connection opens with a STOP_TRAJECTORY unless a command is due at once: the
        // robot may still hold points of the last connection.
        let mut streaming = true;
        loop {
            let finishing = self.shutdown.load(Ordering::SeqCst);
            // Replies.
            loop {
                match stream.read(frames.spare()) {
                    Ok(0) => return,
                    Ok(n) => frames.filled(n),
                    Err(e) if e.kind() == ErrorKind::WouldBlock => break,
                    Err(e) if e.kind() == ErrorKind::Interrupted => continue,
                    Err(_) => return,
                }
            }
            while let Some(m) = frames.next_message() {
                let mut s = lock(&self.shared);
                match m {
                    Ok(m)
                        if m.comm == CommType::ServiceReply
                            && m.body.msg_type() == JOINT_TRAJ_PT =>
                    {
                        match m.reply {
                            ReplyCode::Success => s.counters.replies_success += 1,
                            _ => s.counters.replies_failure += 1,
                        }
                    }
                    Ok(_) => {}
                    Err(e) => {
                        s.counters.decode_errors += 1;
                        if e.desynchronizes() {
                            return;
                        }
                    }
                }
            }
            let t_s = self.epoch.elapsed().as_secs_f64();
            let due = if finishing { None } else { self.due(t_s) };
            let msg = match due {
                Some(d) => {
                    let mut joints = [0.0f32; MAX_JOINTS];
                    let mut fraction: f64 = 0.0;
                    let from = last_sent.unwrap_or(d.q_measured);
                    for j in 0..dof {
                        joints[j] = d.q[j] as f32;
                        let need = (d.q[j] - from[j]).abs() / (period_s * self.joints.velocity[j]);
                        fraction = fraction.max(need);
                    }
                    // Reach the point well inside the period (the motion task takes the next
                    // point only once this one is reached), never 0 (refused), never above 1.
                    let velocity = (1.5 * fraction).clamp(0.01, 1.0) as f32;
                    last_sent = Some(d.q);
                    streaming = true;
                    sequence = sequence.wrapping_add(1).max(0);
                    Some(JointTrajPt {
                        sequence,
                        joints,
                        velocity,
                        duration: period_s as f32,
                    })
                }
                None if streaming => {
                    streaming = false;
                    last_sent = None;
                    Some(JointTrajPt {
                        sequence: SEQ_STOP_TRAJECTORY,
                        joints: [0.0; MAX_JOINTS],
                        velocity: 0.0,
                        duration: 0.0,
                    })
                }
                None => None,
            };
            if let Some(p) = msg {
                let stop = p.sequence == SEQ_STOP_TRAJECTORY;
                let m = Message::request(Body::JointTrajPt(p));
                let Ok(n) = message::encode(&m, &mut out) else {
                    return;
                };
                if write_all(stream, &out[..n]).is_err() {
                    return;
                }
                let mut s = lock(&self.shared);
                if stop {
                    s.counters.stops_sent += 1;
                } else {
                    s.counters.points_sent += 1;
                }
            }
            if finishing {
                return;
            }
            next += period;
            let now = Instant::now();
            if next > now {
                std::thread::sleep(next - now);
            } else {
                next = now;
            }
        }
    }
}

/// Write a whole frame on a non-blocking socket (a frame is small; a full send buffer is
/// waited out for at most 50 ms, then the connection counts as broken).
fn write_all(stream: &mut TcpStream, mut bytes: &[u8]) -> std::io::Result<()> {
    let until = Instant::now() + Duration::from_millis(50);
    while !bytes.is_empty() {
        match stream.write(bytes) {
            Ok(0) => return Err(ErrorKind::WriteZero.into()),
            Ok(n) => bytes = &bytes[n..],
            Err(e) if matches!(e.kind(), ErrorKind::WouldBlock | ErrorKind::Interrupted) => {
                if Instant::now() > until {
                    return Err(ErrorKind::TimedOut.into());
                }
                std::thread::sleep(Duration::from_micros(200));
            }
            Err(e) => return Err(e),
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(t_s: f64, q0: f64) -> StateSample {
        let mut q = [0.0; MAX_JOINTS];
        q[0] = q0;
        StateSample { t_s, q }
    }

    #[test]
    fn bunched_state_messages_keep_the_samples_apart() {
        let mut samples = [sample(0.0, 0.0); 2];
        let mut n = 0;
        push_sample(&mut samples, &mut n, sample(0.0, 0.0));
        push_sample(&mut samples, &mut n, sample(0.020, 0.002));
        assert_eq!((n, samples[0].t_s, samples[1].t_s), (2, 0.0, 0.020));
        // A stall, then two messages 40 µs apart: the second replaces the first, and the pair
        // spans 40 ms, not 40 µs.
        push_sample(&mut samples, &mut n, sample(0.060, 0.006));
        push_sample(&mut samples, &mut n, sample(0.06004, 0.0061));
        assert_eq!((samples[0].t_s, samples[1].t_s), (0.020, 0.06004));
        let v = (samples[1].q[0] - samples[0].q[0]) / (samples[1].t_s - samples[0].t_s);
        assert!((v - 0.1).abs() < 0.01, "{v} rad/s");
        // The first message after a reconnect counts alone, and one right after it replaces it.
        let mut n = 0;
        push_sample(&mut samples, &mut n, sample(1.0, 0.0));
        push_sample(&mut samples, &mut n, sample(1.001, 0.0));
        assert_eq!((n, samples[1].t_s), (1, 1.001));
    }
}
