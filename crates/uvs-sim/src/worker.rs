//! The calibration worker: the controller's re-estimations (about a millisecond each) run on a
//! thread of their own, so that the 1 kHz tick does not carry them (see
//! [`uvs_core::calibration::online`], "Re-estimation off the tick").
//!
//! After a tick hands out a job, the worker runs it; the result is adopted before the tick
//! [`ADOPT_AFTER_TICKS`] later. How it is adopted decides what an episode promises:
//! - [`Adopt::AtTick`] (the simulation): exactly at that tick, waiting for the worker if it is
//!   late, so that a scenario, a seed and a build give the same episode however busy the
//!   machine is;
//! - [`Adopt::WhenReady`] (an arm on the wall clock, `uvs-cli run`): at that tick or the first
//!   later one at which the result is there, never waiting: a real-time loop must not block on
//!   a thread it does not control.

use std::sync::mpsc::{self, Receiver, SyncSender, TryRecvError, TrySendError};
use std::thread::JoinHandle;

use uvs_core::calibration::{Adoption, ReestimationJob};
use uvs_core::controller::Controller;

/// Ticks (ms) between the tick that hands a job out and the one before which its result is
/// adopted: ten times a re-estimation at 100 pairs on this project's reference machine, and
/// well inside a camera period (33 ms), so the next frame is judged with the new estimate.
pub const ADOPT_AFTER_TICKS: usize = 10;

/// When results are adopted (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Adopt {
    /// Exactly [`ADOPT_AFTER_TICKS`] after the job was handed out, waiting if needed.
    AtTick,
    /// From then on, as soon as the result is there.
    WhenReady,
}

/// Counters of a worker.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct WorkerStats {
    /// Jobs handed to the worker.
    pub jobs: usize,
    /// Results applied by the calibrator.
    pub applied: usize,
    /// Results the calibrator discarded (it dropped pairs or changed state meanwhile).
    pub stale: usize,
    /// [`Adopt::AtTick`]: adoptions that had to wait for the worker.
    pub waited: usize,
    /// [`Adopt::WhenReady`]: ticks past the due one at which the result was not there yet.
    pub late_ticks: usize,
}

/// A thread that runs one controller's re-estimation jobs.
pub struct CalibrationWorker {
    adopt: Adopt,
    to_worker: Option<SyncSender<Box<ReestimationJob>>>,
    from_worker: Receiver<Box<ReestimationJob>>,
    thread: Option<JoinHandle<()>>,
    /// The tick before which the job out is due.
    due_tick: Option<usize>,
    /// The due result, collected (`Err`: the worker is gone).
    ready: Option<Result<Box<ReestimationJob>, ()>>,
    stats: WorkerStats,
}

impl std::fmt::Debug for CalibrationWorker {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CalibrationWorker")
            .field("adopt", &self.adopt)
            .field("due_tick", &self.due_tick)
            .field("stats", &self.stats)
            .finish_non_exhaustive()
    }
}

impl CalibrationWorker {
    /// Starts the thread.
    ///
    /// # Errors
    /// The operating system refused a thread.
    pub fn spawn(adopt: Adopt) -> std::io::Result<Self> {
        // One job is out at a time: channels of one slot never block the sender.
        let (to_worker, jobs) = mpsc::sync_channel::<Box<ReestimationJob>>(1);
        let (done, from_worker) = mpsc::sync_channel(1);
        let thread = std::thread::Builder::new()
            .name("uvs-calibration".into())
            .spawn(move || {
                while let Ok(mut job) = jobs.recv() {
                    job.run();
                    if done.send(job).is_err() {
                        break;
                    }
                }
            })?;
        Ok(Self {
            adopt,
            to_worker: Some(to_worker),
            from_worker,
            thread: Some(thread),
            due_tick: None,
            ready: None,
            stats: WorkerStats::default(),
        })
    }

    /// Changes how results are adopted from now on.
    pub fn set_adopt(&mut self, adopt: Adopt) {
        self.adopt = adopt;
    }

    /// The counters.
    pub fn stats(&self) -> WorkerStats {
        self.stats
    }

    /// Before the step of tick `tick`, outside its timing: collects the result that is due —
    /// [`Adopt::AtTick`] waits for it, [`Adopt::WhenReady`] takes it if it is there.
    pub fn collect(&mut self, tick: usize) {
        if self.ready.is_some() || self.due_tick.is_none_or(|due| tick < due) {
            return;
        }
        self.ready = match self.from_worker.try_recv() {
            Ok(job) => Some(Ok(job)),
            Err(TryRecvError::Empty) if self.adopt == Adopt::WhenReady => {
                self.stats.late_ticks += 1;
                None
            }
            Err(TryRecvError::Empty) => {
                self.stats.waited += 1;
                Some(self.from_worker.recv().map_err(|_| ()))
            }
            Err(TryRecvError::Disconnected) => Some(Err(())),
        };
    }

    /// Before the step, after [`Self::collect`], inside its timing: adopts what it collected.
    /// Returns what the calibrator did with it, if anything was adopted.
    pub fn adopt(&mut self, controller: &mut Controller) -> Option<Adoption> {
        let collected = self.ready.take()?;
        self.due_tick = None;
        // A worker that died took the job with it: the calibrator then estimates inline again
        // rather than never again.
        let Ok(job) = collected else {
            controller.defer_calibration(false);
            return None;
        };
        let adoption = controller.adopt_calibration_job(job);
        match adoption {
            Adoption::Applied(_) => self.stats.applied += 1,
            Adoption::Stale => self.stats.stale += 1,
            Adoption::NotRun | Adoption::Foreign => {}
        }
        Some(adoption)
    }

    /// After the step of tick `tick`: hands the job the step asked for, if any, to the worker.
    pub fn after_step(&mut self, tick: usize, controller: &mut Controller) {
        if self.due_tick.is_some() {
            return;
        }
        let Some(job) = controller.take_calibration_job() else {
            return;
        };
        let refused = match self.to_worker.as_ref() {
            Some(tx) => tx.try_send(job).err().map(|e| match e {
                TrySendError::Full(job) | TrySendError::Disconnected(job) => job,
            }),
            None => Some(job),
        };
        match refused {
            None => {
                self.stats.jobs += 1;
                self.due_tick = Some(tick + ADOPT_AFTER_TICKS);
            }
            // The worker is gone: this job runs here, and the next ones inline.
            Some(mut job) => {
                job.run();
                controller.adopt_calibration_job(job);
                controller.defer_calibration(false);
            }
        }
    }
}

impl Drop for CalibrationWorker {
    fn drop(&mut self) {
        // Closing the channel ends the thread's loop.
        self.to_worker = None;
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}
