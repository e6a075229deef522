//! A small exploratory motion that gives the calibration well-spread pairs.
//!
//! The waypoints are the eight vertices of an axis-aligned cube (base frame) of half-size
//! `half_size_m` around the flange position at the start, visited in Gray-code order (each move
//! runs along one cube edge, so the pairs taken on the way span all three axes after four
//! moves), then the centre again. The flange orientation is the starting one tilted by
//! `tilt_rad` about the flange's x or y axis, alternating in sign and axis from waypoint to
//! waypoint, and rolled by `±roll_rad` about the flange's z axis (the marker normal, so the
//! marker stays in view): without orientation changes about at least two axes the marker's
//! offset on the flange could not be told from a camera translation (see
//! [`crate::calibration::Conditioning::rotation_spread_rad`]).
//! Waypoints inside a keep-out box (inflated by `clearance_m`), or whose straight path from the
//! previous waypoint crosses one, are skipped.
//!
//! [`Exploration::next`] returns the waypoint to head for, and `None` as soon as the calibration
//! needs no more pairs (or when every waypoint has been visited). The controller that follows
//! the waypoints is not part of this module.

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

use super::CalibrationError;

/// Most keep-out boxes an [`ExplorationConfig`] may hold.
pub const MAX_KEEP_OUT_BOXES: usize = 8;

/// Number of waypoints of the pattern (8 cube vertices and the centre).
pub const PATTERN_WAYPOINTS: usize = 9;

/// An axis-aligned box in the base frame the flange must stay out of (e.g. the table).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KeepOutBox {
    /// Lower corner (m, base).
    pub min_base: Vector3<f64>,
    /// Upper corner (m, base).
    pub max_base: Vector3<f64>,
}

impl KeepOutBox {
    /// Whether `p_base` lies inside the box inflated by `margin_m`.
    pub fn contains(&self, p_base: &Vector3<f64>, margin_m: f64) -> bool {
        (0..3).all(|i| {
            p_base[i] >= self.min_base[i] - margin_m && p_base[i] <= self.max_base[i] + margin_m
        })
    }

    /// Whether the segment `a`–`b` (m, base) meets the box inflated by `margin_m` (slab test).
    pub fn intersects_segment(&self, a: &Vector3<f64>, b: &Vector3<f64>, margin_m: f64) -> bool {
        let d = b - a;
        let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
        for i in 0..3 {
            let (lo, hi) = (self.min_base[i] - margin_m, self.max_base[i] + margin_m);
            if d[i].abs() < 1e-15 {
                if a[i] < lo || a[i] > hi {
                    return false;
                }
                continue;
            }
            let (mut ta, mut tb) = ((lo - a[i]) / d[i], (hi - a[i]) / d[i]);
            if ta > tb {
                std::mem::swap(&mut ta, &mut tb);
            }
            t0 = t0.max(ta);
            t1 = t1.min(tb);
            if t0 > t1 {
                return false;
            }
        }
        true
    }
}

/// Settings of an [`Exploration`]; defaults in [`Default`], checked by
/// [`ExplorationConfig::validate`].
#[derive(Debug, Clone, PartialEq)]
pub struct ExplorationConfig {
    /// Half the side of the cube of waypoints (m). Default 0.18 m.
    pub half_size_m: f64,
    /// Tilt of the flange about its x or y axis at the waypoints (rad). Default 0.3 rad
    /// (≈ 17°); 0 (with `roll_rad` 0) keeps the orientation, and then the marker offset is not
    /// observable. On a kinematic arm larger tilts estimate the offset, and so the workspace
    /// mapping, better (90th-percentile workspace error 1.04 mm at 0.3 rad / 0.5 rad roll,
    /// 0.77 mm at 0.4 / 0.8); on the simulated TX90 with its dynamics and safety filter, 0.4 /
    /// 0.6 left waypoints unreached and a recalibration unfinished after 25 s.
    pub tilt_rad: f64,
    /// Roll of the flange about its z axis at the waypoints (rad), alternating in sign.
    /// Default 0.4 rad (≈ 23°).
    pub roll_rad: f64,
    /// A waypoint counts as reached within this distance (m)… Default 0.02 m.
    pub position_tolerance_m: f64,
    /// …and this rotation (rad). Default 0.05 rad.
    pub rotation_tolerance_rad: f64,
    /// Margin around the keep-out boxes (m). Default 0.05 m.
    pub clearance_m: f64,
    /// Boxes the flange must stay out of (base frame), at most [`MAX_KEEP_OUT_BOXES`].
    pub keep_out: Vec<KeepOutBox>,
}

impl Default for ExplorationConfig {
    fn default() -> Self {
        Self {
            // Measured on the rapier TX90 (uvs-sim's rig-move scenario): with a 0.15 m cube,
            // 0.4 / 0.6 rad and 1 cm / 0.02 rad a recalibration had not reached the spread
            // after 25 s; with these it recalibrates.
            half_size_m: 0.18,
            tilt_rad: 0.3,
            roll_rad: 0.4,
            position_tolerance_m: 0.02,
            rotation_tolerance_rad: 0.05,
            clearance_m: 0.05,
            keep_out: Vec::new(),
        }
    }
}

impl ExplorationConfig {
    /// Checks every field; the error names the first bad one.
    ///
    /// # Errors
    /// [`CalibrationError::InvalidSetting`], [`CalibrationError::InvalidKeepOutBox`].
    pub fn validate(&self) -> Result<(), CalibrationError> {
        super::check_positive("exploration.half_size_m", self.half_size_m)?;
        super::check_positive(
            "exploration.position_tolerance_m",
            self.position_tolerance_m,
        )?;
        super::check_positive(
            "exploration.rotation_tolerance_rad",
            self.rotation_tolerance_rad,
        )?;
        if !(self.tilt_rad.is_finite() && (0.0..=0.5).contains(&self.tilt_rad)) {
            return Err(CalibrationError::InvalidSetting {
                name: "exploration.tilt_rad",
                value: self.tilt_rad,
                requirement: "in [0, 0.5] rad (the marker must stay visible)",
            });
        }
        if !(self.roll_rad.is_finite() && (0.0..=1.6).contains(&self.roll_rad)) {
            return Err(CalibrationError::InvalidSetting {
                name: "exploration.roll_rad",
                value: self.roll_rad,
                requirement: "in [0, 1.6] rad",
            });
        }
        if !(self.clearance_m.is_finite() && self.clearance_m >= 0.0) {
            return Err(CalibrationError::InvalidSetting {
                name: "exploration.clearance_m",
                value: self.clearance_m,
                requirement: "finite and >= 0",
            });
        }
        if self.keep_out.len() > MAX_KEEP_OUT_BOXES {
            return Err(CalibrationError::InvalidSetting {
                name: "exploration.keep_out (number of boxes)",
                value: self.keep_out.len() as f64,
                requirement: "at most MAX_KEEP_OUT_BOXES (8)",
            });
        }
        for (index, b) in self.keep_out.iter().enumerate() {
            if !super::is_box(&b.min_base, &b.max_base) {
                return Err(CalibrationError::InvalidKeepOutBox {
                    index,
                    min_base: [b.min_base.x, b.min_base.y, b.min_base.z],
                    max_base: [b.max_base.x, b.max_base.y, b.max_base.z],
                });
            }
        }
        Ok(())
    }
}

/// Where an exploration stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ExplorationStatus {
    /// Heading for a waypoint.
    Exploring,
    /// Paused: the pair set is well conditioned. If the calibration needs pairs again (it dropped
    /// pairs that disagreed, or refused an imprecise candidate), the exploration resumes where it
    /// paused.
    WellConditioned,
    /// Stopped: every feasible waypoint was visited and the set is still not well conditioned
    /// (start a larger exploration elsewhere).
    Exhausted,
}

/// The exploratory motion; see the module docs. Fixed size, no allocation after construction.
#[derive(Debug, Clone)]
pub struct Exploration {
    waypoints: [Isometry3<f64>; PATTERN_WAYPOINTS],
    count: usize,
    skipped: usize,
    index: usize,
    status: ExplorationStatus,
    position_tolerance_m: f64,
    rotation_tolerance_rad: f64,
}

impl Exploration {
    /// The waypoints around `base_T_flange_start` (the flange pose when the exploration begins).
    ///
    /// # Errors
    /// As [`ExplorationConfig::validate`]; [`CalibrationError::NonFinitePose`].
    pub fn new(
        config: &ExplorationConfig,
        base_T_flange_start: &Isometry3<f64>,
    ) -> Result<Self, CalibrationError> {
        Self::scaled(config, base_T_flange_start, 1.0)
    }

    /// As [`Self::new`] with the cube `scale` times as large (a wider pattern after one that
    /// ended short).
    ///
    /// # Errors
    /// As [`Self::new`]; [`CalibrationError::InvalidSetting`] for a scale that is not finite
    /// and positive.
    pub fn scaled(
        config: &ExplorationConfig,
        base_T_flange_start: &Isometry3<f64>,
        scale: f64,
    ) -> Result<Self, CalibrationError> {
        config.validate()?;
        super::check_positive("exploration scale", scale)?;
        super::check_pose("base_T_flange_start", base_T_flange_start)?;
        // Gray-code order of the cube's vertices, then the centre.
        const SIGNS: [[f64; 3]; PATTERN_WAYPOINTS] = [
            [-1.0, -1.0, -1.0],
            [1.0, -1.0, -1.0],
            [1.0, 1.0, -1.0],
            [-1.0, 1.0, -1.0],
            [-1.0, 1.0, 1.0],
            [1.0, 1.0, 1.0],
            [1.0, -1.0, 1.0],
            [-1.0, -1.0, 1.0],
            [0.0, 0.0, 0.0],
        ];
        let tilt_axes = [Vector3::x(), Vector3::y(), -Vector3::x(), -Vector3::y()];
        let centre = base_T_flange_start.translation.vector;
        let rotation = base_T_flange_start.rotation;
        let mut waypoints = [*base_T_flange_start; PATTERN_WAYPOINTS];
        let mut count = 0;
        let mut skipped = 0;
        let mut previous = centre;
        for (i, s) in SIGNS.iter().enumerate() {
            let p = centre + Vector3::new(s[0], s[1], s[2]) * (config.half_size_m * scale);
            let blocked = config.keep_out.iter().any(|b| {
                b.contains(&p, config.clearance_m)
                    || b.intersects_segment(&previous, &p, config.clearance_m)
            });
            if blocked {
                skipped += 1;
                continue;
            }
            let tilt = if i + 1 == PATTERN_WAYPOINTS {
                UnitQuaternion::identity()
            } else {
                let roll = if i % 2 == 0 { 1.0 } else { -1.0 } * config.roll_rad;
                UnitQuaternion::from_scaled_axis(
                    tilt_axes[i % 4] * config.tilt_rad + Vector3::z() * roll,
                )
            };
            if let Some(slot) = waypoints.get_mut(count) {
                *slot = Isometry3::from_parts(Translation3::from(p), rotation * tilt);
                count += 1;
            }
            previous = p;
        }
        Ok(Self {
            waypoints,
            count,
            skipped,
            index: 0,
            status: if count == 0 {
                ExplorationStatus::Exhausted
            } else {
                ExplorationStatus::Exploring
            },
            position_tolerance_m: config.position_tolerance_m,
            rotation_tolerance_rad: config.rotation_tolerance_rad,
        })
    }

    /// The feasible waypoints, in visiting order.
    pub fn waypoints(&self) -> &[Isometry3<f64>] {
        self.waypoints.get(..self.count).unwrap_or(&[])
    }

    /// Waypoints of the pattern skipped for the keep-out boxes or by [`Self::skip_waypoint`].
    pub fn skipped(&self) -> usize {
        self.skipped
    }

    /// Index (in [`Self::waypoints`]) of the waypoint being headed for.
    pub fn current_index(&self) -> usize {
        self.index
    }

    /// Where the exploration stands.
    pub fn status(&self) -> ExplorationStatus {
        self.status
    }

    /// Gives up the waypoint being headed for (the controller found it unreachable, or a person
    /// is in the way) and moves on to the next one.
    pub fn skip_waypoint(&mut self) {
        if self.index < self.count {
            self.index += 1;
            self.skipped += 1;
        }
    }

    /// The flange pose to head for, given the current flange pose and whether the calibration
    /// needs more pairs ([`crate::calibration::OnlineCalibrator::needs_exploration`]): `None`
    /// while it does not (status [`ExplorationStatus::WellConditioned`], left again when it
    /// does) or once every waypoint was reached ([`ExplorationStatus::Exhausted`]). A waypoint
    /// within the tolerances of `base_T_flange` counts as reached and the next one is returned.
    pub fn next(
        &mut self,
        base_T_flange: &Isometry3<f64>,
        needs_pairs: bool,
    ) -> Option<Isometry3<f64>> {
        if !needs_pairs {
            self.status = ExplorationStatus::WellConditioned;
            return None;
        }
        // A set that was well conditioned and no longer is lost pairs (a fit that disagreed,
        // a candidate the next frames refuted), or its candidate was refused as imprecise: the
        // arm must move on, not hold where it paused.
        if self.status == ExplorationStatus::WellConditioned {
            self.status = ExplorationStatus::Exploring;
        }
        if self.status != ExplorationStatus::Exploring {
            return None;
        }
        while let Some(w) = self
            .waypoints
            .get(self.index)
            .filter(|_| self.index < self.count)
        {
            let reached = (w.translation.vector - base_T_flange.translation.vector).norm()
                <= self.position_tolerance_m
                && w.rotation.angle_to(&base_T_flange.rotation) <= self.rotation_tolerance_rad;
            if !reached {
                return Some(*w);
            }
            self.index += 1;
        }
        self.status = ExplorationStatus::Exhausted;
        None
    }
}
