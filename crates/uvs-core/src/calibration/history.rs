//! A bounded history of joint states, to read the joint state at a camera frame's capture time.
//!
//! Camera frames arrive tens of milliseconds after they were captured while the arm keeps
//! moving (at 0.5 m/s and 50 ms that is 25 mm). Pairing an image with the *latest* joint state
//! therefore pairs it with the wrong flange pose; [`JointHistory::sample`] instead interpolates
//! the joint state at the frame's capture time.

use super::CalibrationError;

/// Fixed-capacity ring buffer of time-stamped joint states `(t_s, q)`, pushed every control tick.
///
/// Memory is allocated once, in [`JointHistory::new`]; [`JointHistory::push`] overwrites the
/// oldest state when full, and [`JointHistory::sample`] interpolates linearly between the two
/// states around the requested time. Neither allocates. Joint coordinates are interpolated
/// component-wise (rad or m), which is exact for a joint moving at constant speed between ticks
/// and needs no angle wrapping (encoders report continuous coordinates).
#[derive(Debug, Clone)]
pub struct JointHistory {
    dof: usize,
    capacity: usize,
    /// Time stamps (s), `capacity` slots, logical order starting at `head`.
    times_s: Vec<f64>,
    /// Joint states, `capacity × dof`, slot-major.
    q: Vec<f64>,
    /// Slot of the oldest state.
    head: usize,
    /// Number of stored states.
    len: usize,
}

impl JointHistory {
    /// An empty history for `dof` joint coordinates holding at most `capacity` states (e.g. one
    /// second of a 1 kHz loop: 1000). The only allocation.
    ///
    /// # Errors
    /// [`CalibrationError::InvalidSetting`] if `dof` is 0 or `capacity` below 2.
    pub fn new(dof: usize, capacity: usize) -> Result<Self, CalibrationError> {
        super::check_count("dof", dof, 1, "at least 1")?;
        super::check_count("history capacity", capacity, 2, "at least 2")?;
        Ok(Self {
            dof,
            capacity,
            times_s: vec![0.0; capacity],
            q: vec![0.0; capacity * dof],
            head: 0,
            len: 0,
        })
    }

    /// Number of joint coordinates per state.
    pub fn dof(&self) -> usize {
        self.dof
    }

    /// Most states the history holds.
    pub fn capacity(&self) -> usize {
        self.capacity
    }

    /// Number of stored states.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether no state is stored.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Forgets every stored state.
    pub fn clear(&mut self) {
        self.head = 0;
        self.len = 0;
    }

    /// `(oldest_s, newest_s)`: the span of time [`Self::sample`] can answer, `None` when empty.
    pub fn span_s(&self) -> Option<(f64, f64)> {
        if self.len == 0 {
            return None;
        }
        Some((self.time_at(0), self.time_at(self.len - 1)))
    }

    /// Appends the joint state `q` at time `t_s`, overwriting the oldest one when full.
    /// Allocation-free.
    ///
    /// # Errors
    /// [`CalibrationError::NonFiniteTime`], [`CalibrationError::LengthMismatch`] if `q` does not
    /// have [`Self::dof`] entries, [`CalibrationError::NonFinite`] naming the first non-finite
    /// coordinate, [`CalibrationError::NonIncreasingTime`] unless `t_s` is after the newest
    /// stored time. The history is unchanged on error.
    pub fn push(&mut self, t_s: f64, q: &[f64]) -> Result<(), CalibrationError> {
        if !t_s.is_finite() {
            return Err(CalibrationError::NonFiniteTime { t_s });
        }
        if q.len() != self.dof {
            return Err(CalibrationError::LengthMismatch {
                what: "joint state q",
                got: q.len(),
                expected: self.dof,
            });
        }
        if let Some((index, &value)) = q.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(CalibrationError::NonFinite {
                what: "joint state q",
                index,
                value,
            });
        }
        if let Some((_, newest_s)) = self.span_s() {
            if t_s <= newest_s {
                return Err(CalibrationError::NonIncreasingTime { t_s, newest_s });
            }
        }
        let slot = if self.len < self.capacity {
            self.len += 1;
            (self.head + self.len - 1) % self.capacity
        } else {
            let slot = self.head;
            self.head = (self.head + 1) % self.capacity;
            slot
        };
        // `slot < capacity` by construction, so both lookups succeed.
        if let Some(t) = self.times_s.get_mut(slot) {
            *t = t_s;
        }
        if let Some(dst) = self.q.get_mut(slot * self.dof..(slot + 1) * self.dof) {
            dst.copy_from_slice(q);
        }
        Ok(())
    }

    /// Writes into `out` the joint state at `t_s`, linearly interpolated between the stored
    /// states just before and just after it (exactly a stored state at its own time).
    /// Allocation-free, O(log len).
    ///
    /// # Errors
    /// [`CalibrationError::NonFiniteTime`], [`CalibrationError::LengthMismatch`] if `out` does
    /// not have [`Self::dof`] entries, [`CalibrationError::EmptyHistory`], and
    /// [`CalibrationError::OutsideHistory`] naming the stored span if `t_s` is before the oldest
    /// or after the newest state (no extrapolation: the caller waits for the next tick, or the
    /// history is too short for the camera latency).
    pub fn sample(&self, t_s: f64, out: &mut [f64]) -> Result<(), CalibrationError> {
        if !t_s.is_finite() {
            return Err(CalibrationError::NonFiniteTime { t_s });
        }
        if out.len() != self.dof {
            return Err(CalibrationError::LengthMismatch {
                what: "joint state output",
                got: out.len(),
                expected: self.dof,
            });
        }
        let Some((oldest_s, newest_s)) = self.span_s() else {
            return Err(CalibrationError::EmptyHistory { t_s });
        };
        if !(oldest_s..=newest_s).contains(&t_s) {
            return Err(CalibrationError::OutsideHistory {
                t_s,
                oldest_s,
                newest_s,
            });
        }
        // Largest logical index `lo` with time(lo) ≤ t_s (binary search; times increase).
        let (mut lo, mut hi) = (0, self.len - 1);
        while lo < hi {
            let mid = (lo + hi).div_ceil(2);
            if self.time_at(mid) <= t_s {
                lo = mid;
            } else {
                hi = mid - 1;
            }
        }
        let a = self.state_at(lo);
        if lo + 1 >= self.len {
            for (o, qa) in out.iter_mut().zip(a) {
                *o = *qa;
            }
            return Ok(());
        }
        let (t0, t1) = (self.time_at(lo), self.time_at(lo + 1));
        let s = (t_s - t0) / (t1 - t0);
        let b = self.state_at(lo + 1);
        for ((o, qa), qb) in out.iter_mut().zip(a).zip(b) {
            *o = qa + s * (qb - qa);
        }
        Ok(())
    }

    fn slot(&self, logical: usize) -> usize {
        (self.head + logical) % self.capacity
    }

    fn time_at(&self, logical: usize) -> f64 {
        self.times_s
            .get(self.slot(logical))
            .copied()
            .unwrap_or(f64::NAN)
    }

    fn state_at(&self, logical: usize) -> &[f64] {
        let slot = self.slot(logical);
        self.q
            .get(slot * self.dof..(slot + 1) * self.dof)
            .unwrap_or(&[])
    }
}
