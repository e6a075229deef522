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

/// The shortest time to move one joint `distance` (rad) from rest to rest with speed at most
/// `v_max` (rad/s) and acceleration at most `a_max` (rad/s²): accelerate, coast, brake
/// (`d/v + v/a` when `d ≥ v²/a`), or accelerate and brake (`2√(d/a)`) when the speed limit is
/// never reached. 0 for a limit that is not positive.
pub fn bang_bang_s(distance: f64, v_max: f64, a_max: f64) -> f64 {
    if !(v_max > 0.0 && a_max > 0.0) {
        return 0.0;
    }
    if distance >= v_max * v_max / a_max {
        distance / v_max + v_max / a_max
    } else {
        2.0 * (distance / a_max).sqrt()
    }
}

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

    /// The time floor of a move from `q_from` to the configuration the last judgement found
    /// (`None` when it found none): every joint moving at once, from rest to rest, at its
    /// speed limit and `acceleration_radps2` ([`bang_bang_s`]), the slowest joint deciding.
    pub fn move_floor_s(
        &self,
        model: &RobotModel,
        q_from: &[f64],
        acceleration_radps2: f64,
    ) -> Option<f64> {
        self.warm.then(|| {
            self.q_warm
                .iter()
                .zip(q_from)
                .zip(model.velocity_limits())
                .map(|((q, q0), v)| bang_bang_s((q - q0).abs(), *v, acceleration_radps2))
                .fold(0.0, f64::max)
        })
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
        for m in [s.elbow_margin, s.wrist_margin].into_iter().flatten() {
            if self
                .q_out
                .get(m.joint)
                .is_some_and(|q| q.abs() < m.security_rad)
            {
                return false;
            }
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

#[cfg(test)]
mod tests {
    use nalgebra::{Translation3, Unit, Vector3};
    use uvs_core::controller::ControllerConfig;
    use uvs_core::distance::ObstacleShape;
    use uvs_core::robot::Capsule;

    use super::*;

    fn judge() -> (RobotModel, GoalReach, Vec<Obstacle>) {
        let model = RobotModel::tx90();
        let c = ControllerConfig::default();
        let gap = c.distance.self_min_joint_gap;
        let reach = GoalReach::new(&model, c.ik, c.safety, c.table_ignored_links, 4, gap)
            .expect("a judge for the TX90");
        let table = Obstacle {
            shape: ObstacleShape::HalfSpace {
                point: Vector3::zeros(),
                normal: Unit::new_normalize(Vector3::z()),
            },
            kind: ObstacleKind::Table,
        };
        (model, reach, vec![table])
    }

    /// The bang-bang time against the closed forms: 1 rad at 2 rad/s and 10 rad/s² coasts
    /// (0.5 + 0.2 s); 0.1 rad never reaches the speed (2√0.01 = 0.2 s); the two meet at v²/a.
    #[test]
    fn bang_bang_time_of_a_joint_move() {
        assert!((bang_bang_s(1.0, 2.0, 10.0) - 0.7).abs() < 1e-12);
        assert!((bang_bang_s(0.1, 2.0, 10.0) - 0.2).abs() < 1e-12);
        let at = 4.0 / 10.0;
        let (below, above) = (
            bang_bang_s(at - 1e-9, 2.0, 10.0),
            bang_bang_s(at, 2.0, 10.0),
        );
        assert!((below - above).abs() < 1e-6, "{below} {above}");
        assert_eq!(bang_bang_s(0.0, 2.0, 10.0), 0.0);
        assert_eq!(bang_bang_s(1.0, 0.0, 10.0), 0.0);
    }

    /// A pose the arm itself takes is reachable; the same point moved beyond the arm's reach,
    /// under the table top, or into a person is not; and the period holds the answer.
    #[test]
    fn reachable_goals_and_the_bounds_that_make_them_unreachable() {
        let (model, mut reach, mut obstacles) = judge();
        let q = [0.3, 0.4, 1.4, 0.2, 0.9, -0.5];
        let mut kin = Kinematics::new(&model);
        kin.forward_unchecked(&model, &q);
        let pose = *kin.tip_pose();
        assert!(pose.translation.z > 0.2, "{pose}");
        let q0 = [0.0, 0.2, 1.6, 0.0, 0.8, 0.0];
        assert!(reach.reachable(&model, &pose, &q0, &obstacles));

        let moved = |d: Vector3<f64>| {
            Isometry3::from_parts(
                Translation3::from(pose.translation.vector + d),
                pose.rotation,
            )
        };
        assert!(!reach.reachable(&model, &moved(Vector3::new(3.0, 0.0, 0.0)), &q0, &obstacles));
        let under = moved(Vector3::new(0.0, 0.0, -pose.translation.z - 0.05));
        assert!(!reach.reachable(&model, &under, &q0, &obstacles));

        // A person's forearm 5 cm from the flange: inside the 0.10 m protective distance.
        let p = pose.translation.vector + Vector3::new(0.0, 0.0, 0.05 + 0.05);
        obstacles.push(Obstacle {
            shape: ObstacleShape::Capsule(Capsule {
                a: p - Vector3::new(0.2, 0.0, 0.0),
                b: p + Vector3::new(0.2, 0.0, 0.0),
                radius: 0.05,
            }),
            kind: ObstacleKind::Human,
        });
        assert!(!reach.reachable(&model, &pose, &q0, &obstacles));
        obstacles.pop();
        assert!(reach.reachable(&model, &pose, &q0, &obstacles));

        // The floor of the move from q0 to the solution: the slowest joint's bang-bang time.
        let floor = reach.move_floor_s(&model, &q0, 10.0).expect("a solution");
        assert!(floor > 0.0 && floor < 3.0, "{floor}");

        // The judgement holds for REACH_PERIOD_S, then is made again.
        assert!(reach.judge(&model, 1.0, &pose, &q0, &obstacles));
        let far = moved(Vector3::new(3.0, 0.0, 0.0));
        assert!(reach.judge(&model, 1.005, &far, &q0, &obstacles));
        assert!(!reach.judge(&model, 1.0 + REACH_PERIOD_S, &far, &q0, &obstacles));
    }
}
