//! The robot link as the arm of an episode ([`uvs_sim::episode::Arm`]): the tick waits for
//! its wall time, reads the joints the robot reported (extrapolated to the tick), and says when
//! the robot cannot be moved; the command goes to the streamer. The loop's timing is measured
//! here: period, lateness, deadline misses.

use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use uvs_core::controller::Halt;
use uvs_sim::episode::Arm;

use crate::client::{Blocked, RobotLink};
use crate::message::{MAX_JOINTS, StatusRefusal};

/// A tick that starts more than this late (s) missed its deadline.
pub const DEADLINE_S: f64 = 0.001;
/// This many missed deadlines in a row halt the arm (until a tick is on time again): the
/// loop has been behind for 20 ms, and its joints are older than the controller assumes. A
/// single slow tick (a few ms) makes the next few late while the loop catches up; halting
/// for those would freeze the arm where it should give way, so they are only counted.
pub const OVERRUNS_TO_HALT: u32 = 20;

/// Histogram bins of 10 µs up to 100 ms (the last bin holds everything longer).
const BINS: usize = 10_001;

/// A fixed histogram (no allocation after it is made), for percentiles of durations.
#[derive(Debug, Clone)]
pub struct Histogram {
    counts: Vec<u32>,
    n: u64,
    max_s: f64,
}

impl Default for Histogram {
    fn default() -> Self {
        Self {
            counts: vec![0; BINS],
            n: 0,
            max_s: 0.0,
        }
    }
}

impl Histogram {
    /// Count a duration (s).
    pub fn add(&mut self, s: f64) {
        let bin = ((s.max(0.0) * 1e5) as usize).min(BINS - 1);
        self.counts[bin] += 1;
        self.n += 1;
        self.max_s = self.max_s.max(s);
    }

    /// Durations counted.
    pub fn len(&self) -> u64 {
        self.n
    }

    /// Whether nothing was counted.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// The `p`-quantile (0–1) to the bin's upper edge (s); 0 when empty.
    pub fn quantile(&self, p: f64) -> f64 {
        if self.n == 0 {
            return 0.0;
        }
        let rank = ((p.clamp(0.0, 1.0) * self.n as f64).ceil() as u64).max(1);
        let mut seen = 0u64;
        for (k, c) in self.counts.iter().enumerate() {
            seen += u64::from(*c);
            if seen >= rank {
                return (k + 1) as f64 * 1e-5;
            }
        }
        self.max_s
    }

    /// The largest duration counted (s).
    pub fn max(&self) -> f64 {
        self.max_s
    }
}

/// The loop's timing and the link's state age, as measured at every tick.
#[derive(Debug, Clone, Default)]
pub struct LoopStats {
    /// Time between the starts of successive ticks (s).
    pub period: Histogram,
    /// How late each tick started against its deadline (s).
    pub lateness: Histogram,
    /// Age of the joint state at each tick (s).
    pub state_age: Histogram,
    /// Ticks that started more than [`DEADLINE_S`] late.
    pub deadline_misses: u64,
    /// Ticks halted, by any reason.
    pub halted_ticks: u64,
    /// Ticks halted because the loop was behind.
    pub overrun_halts: u64,
}

/// The link as an episode's arm. Build with [`LinkArm::connect`].
pub struct LinkArm {
    link: Arc<RobotLink>,
    stats: Arc<Mutex<LoopStats>>,
    /// Wall time of the episode's t = 0, and the link's clock then.
    epoch: Instant,
    epoch_link_s: f64,
    /// The last joints reported (given while the link has none).
    q_last: [f64; MAX_JOINTS],
    last_start: Option<Instant>,
    streak: u32,
    /// The reason of the last halted tick: the first tick after it clears is still halted,
    /// with the fresh joints, so the command restarts where the robot now is.
    last_halt: Option<Halt>,
}

impl std::fmt::Debug for LinkArm {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LinkArm")
            .field("streak", &self.streak)
            .finish_non_exhaustive()
    }
}

/// The controller's reason for what blocks the link.
pub fn halt_of(blocked: Blocked) -> Halt {
    match blocked {
        Blocked::Disconnected => Halt::LinkDown,
        Blocked::NoState | Blocked::StateTimeout => Halt::StaleState,
        Blocked::Status(StatusRefusal::EStopped) => Halt::EStopped,
        Blocked::Status(StatusRefusal::InError(_)) => Halt::RobotError,
        Blocked::Status(StatusRefusal::MotionNotPossible) => Halt::MotionNotPossible,
        Blocked::Feedback(_) => Halt::BadFeedback,
    }
}

impl LinkArm {
    /// Wait (at most `timeout_s`) for the robot's first joint state, then make the arm; the
    /// episode's t = 0 is now. Returns the arm and the statistics it fills.
    ///
    /// # Errors
    /// The reason no state came: what blocks the link at the end of the wait.
    pub fn connect(
        link: Arc<RobotLink>,
        timeout_s: f64,
    ) -> Result<(Self, Arc<Mutex<LoopStats>>), Blocked> {
        let until = Instant::now() + Duration::from_secs_f64(timeout_s.max(0.0));
        let mut q = [0.0; MAX_JOINTS];
        loop {
            let t = link.now_s();
            if link.joints(t, &mut q).is_some() {
                break;
            }
            if Instant::now() >= until {
                return Err(link.blocked(t).unwrap_or(Blocked::NoState));
            }
            std::thread::sleep(Duration::from_millis(2));
        }
        let stats = Arc::new(Mutex::new(LoopStats::default()));
        Ok((
            Self {
                epoch_link_s: link.now_s(),
                link,
                stats: stats.clone(),
                epoch: Instant::now(),
                q_last: q,
                last_start: None,
                streak: 0,
                last_halt: None,
            },
            stats,
        ))
    }

    /// Wall time of the episode's t = 0 (the clock live sensors put their readings on).
    pub fn epoch(&self) -> Instant {
        self.epoch
    }

    /// The link.
    pub fn link(&self) -> &Arc<RobotLink> {
        &self.link
    }

    fn link_time(&self, t_s: f64) -> f64 {
        self.epoch_link_s + t_s
    }
}

impl Arm for LinkArm {
    fn read(&mut self, t_s: f64, q: &mut [f64], qd: &mut [f64]) -> Option<Halt> {
        let deadline = self.epoch + Duration::from_secs_f64(t_s.max(0.0));
        let now = Instant::now();
        if deadline > now {
            std::thread::sleep(deadline - now);
        }
        let start = Instant::now();
        let late = start.saturating_duration_since(deadline).as_secs_f64();
        let t_link = self.link_time(t_s);
        let reading = self.link.joints_and_velocity(t_link, q, qd);
        let blocked = self.link.blocked(t_link);
        let mut stats = self
            .stats
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        if let Some(prev) = self.last_start {
            stats.period.add(start.duration_since(prev).as_secs_f64());
        }
        self.last_start = Some(start);
        stats.lateness.add(late);
        let n = q.len().min(MAX_JOINTS);
        match reading {
            Some(r) => {
                stats.state_age.add(r.age_s);
                self.q_last[..n].copy_from_slice(&q[..n]);
            }
            None => {
                q[..n].copy_from_slice(&self.q_last[..n]);
                qd.iter_mut().for_each(|v| *v = 0.0);
            }
        }
        if late > DEADLINE_S {
            stats.deadline_misses += 1;
            self.streak += 1;
        } else {
            self.streak = 0;
        }
        let now_halt = match blocked {
            Some(b) => Some(halt_of(b)),
            None if self.streak >= OVERRUNS_TO_HALT => {
                stats.overrun_halts += 1;
                Some(Halt::Overruns)
            }
            None => None,
        };
        // Resume only from a hold at fresh joints: one more halted tick once the block clears
        // (a restarted controller may report a pose far from the last one seen).
        let halt = now_halt.or(if reading.is_some() {
            self.last_halt
        } else {
            Some(Halt::StaleState)
        });
        self.last_halt = now_halt;
        if halt.is_some() {
            stats.halted_ticks += 1;
        }
        halt
    }

    fn command(&mut self, t_s: f64, q_cmd: Option<&[f64]>) {
        match q_cmd {
            Some(q) => self.link.command(self.link_time(t_s), q),
            None => self.link.stop(),
        }
    }
}
