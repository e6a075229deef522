//! Whether the true tracking goal can be reached at all: the truth behind the steady tracking
//! metrics ([`crate::metrics`]).
//!
//! A goal is reachable when the arm has a configuration that puts the flange at it and breaks
//! none of the controller's hard bounds there: the inverse kinematics converges from the
//! previous answer or from the true joints, within the joint limits; the elbow joint keeps the
//! safety filter's security margin from its singularity and the flange its distance from the
//! base column; and the arm at that configuration keeps the filter's security distance from every
//! person, the table, the static obstacles and itself. Only the hard bounds count, never the
//! softer repulsive fields: an arm the fields hold off a reachable goal is a following error, and
//! the metrics must show it as one.

use nalgebra::Isometry3;
use uvs_core::distance::{DistanceQuery, DistanceSettings, Obstacle, ObstacleKind, PairOther};
use uvs_core::ik::{IkSettings, IkSolver, IkStatus};
use uvs_core::kinematics::Kinematics;
use uvs_core::robot::RobotModel;
use uvs_core::safety::SafetyFilterConfig;

/// Seconds between two judgements (the answer holds in between): a goal moves a few millimetres
/// in that time.
pub const REACH_PERIOD_S: f64 = 0.01;

/// The judge of [`crate::reach`]; allocation-free after [`GoalReach::new`].
pub struct GoalReach {
    ik: IkSolver,
    kin: Kinematics,
    query: DistanceQuery,
    safety: SafetyFilterConfig,
    table_ignored_links: usize,
    /// The last configuration found for a goal (the next solve starts there).
    q_warm: Vec<f64>,
    warm: bool,
    q_out: Vec<f64>,
    next_t_s: f64,
    last: bool,
}

impl std::fmt::Debug for GoalReach {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("GoalReach")
            .field("last", &self.last)
            .finish_non_exhaustive()
    }
}

impl GoalReach {
    /// A judge for `model` (with its tool capsules) among up to `max_obstacles` obstacles, with
    /// the controller's IK settings, safety bounds and the number of links the table ignores.
    ///
    /// # Errors
    /// When the IK or the distance query refuses the model.
    pub fn new(
        model: &RobotModel,
        ik: IkSettings,
        safety: SafetyFilterConfig,
        table_ignored_links: usize,
        max_obstacles: usize,
        self_min_joint_gap: usize,
    ) -> Result<Self, crate::episode::EpisodeError> {
        let query = DistanceQuery::new(
            model,
            max_obstacles,
            DistanceSettings {
                influence_m: 1e3,
                self_collision: true,
                self_min_joint_gap,
                tool_self_collision: false,
            },
        )?;
        let dof = model.dof();
        // A judge needs "can be reached", not the last micrometre: 0.1 mm and 1 mrad.
        let ik = IkSettings {
            max_iterations: 100,
            position_tolerance_m: 1e-4,
            rotation_tolerance_rad: 1e-3,
            ..ik
        };
        Ok(Self {
            ik: IkSolver::new(model, ik)?,
            kin: Kinematics::new(model),
            query,
            safety,
            table_ignored_links,
            q_warm: vec![0.0; dof],
            warm: false,
            q_out: vec![0.0; dof],
            next_t_s: f64::NEG_INFINITY,
            last: true,
        })
    }

    /// The judgement at `t_s`: recomputed every [`REACH_PERIOD_S`], held in between. `goal` is
    /// the true flange goal, `q_true` the true joints, `obstacles` the true obstacles of this
    /// tick (people included).
    pub fn judge(
        &mut self,
        model: &RobotModel,
        t_s: f64,
        goal: &Isometry3<f64>,
        q_true: &[f64],
        obstacles: &[Obstacle],
    ) -> bool {
        if t_s < self.next_t_s {
            return self.last;
        }
        self.next_t_s = t_s + REACH_PERIOD_S - 1e-9;
        self.last = self.reachable(model, goal, q_true, obstacles);
        self.last
    }

    /// Forget the warm start (a new acquisition: the goal jumped).
    pub fn reset(&mut self) {
        self.warm = false;
        self.next_t_s = f64::NEG_INFINITY;
    }

    /// The judgement now, without the period.
    pub fn reachable(
        &mut self,
        model: &RobotModel,
        goal: &Isometry3<f64>,
        q_true: &[f64],
        obstacles: &[Obstacle],
    ) -> bool {
        let mut converged = false;
        for seed_from_warm in [true, false] {
            if seed_from_warm && !self.warm {
                continue;
            }
            let seed = if seed_from_warm {
                &self.q_warm[..]
            } else {
                q_true
            };
            match self.ik.solve(model, goal, seed, &mut self.q_out) {
                Ok(r) if r.status == IkStatus::Converged => {
                    converged = true;
                    break;
                }
                _ => {}
            }
        }
        if !converged {
            self.warm = false;
            return false;
        }
        self.q_warm.copy_from_slice(&self.q_out);
        self.warm = true;
        self.within_bounds(model, obstacles)
    }

    /// Whether the configuration in `q_out` keeps the filter's hard bounds.
    fn within_bounds(&mut self, model: &RobotModel, obstacles: &[Obstacle]) -> bool {
        let s = &self.safety;
        if let Some(m) = s.elbow_margin
            && self
                .q_out
                .get(m.joint)
                .is_some_and(|q| q.abs() < m.security_rad)
        {
            return false;
        }
        self.kin.forward_unchecked(model, &self.q_out);
        if let Some(c) = s.base_column {
            let tip = self.kin.tip_pose().translation.vector;
            if tip.xy().norm() - c.radius_m < c.distances.security_m {
                return false;
            }
        }
        let Ok(pairs) = self.query.compute(self.kin.link_poses(), obstacles) else {
            return false;
        };
        pairs.iter().all(|p| {
            let security = match p.other {
                PairOther::Link(_) => s.self_collision.security_m,
                PairOther::Obstacle(i) => match obstacles[i].kind {
                    ObstacleKind::Human => s.human.security_m,
                    ObstacleKind::Table if p.link >= self.table_ignored_links => s.table.security_m,
                    ObstacleKind::Table => return true,
                    ObstacleKind::Static => s.static_obstacle.security_m,
                },
            };
            p.distance_m >= security
        })
    }
}
