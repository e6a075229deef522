//! Distances between the robot's link capsules and the obstacles around it, and between its own
//! non-adjacent links, with closest points and normals, for the potential fields and the QP
//! safety filter.
//!
//! Convention, written once: for every pair, `distance_m` is signed (negative = penetration
//! depth); `p_robot` lies on the robot link's surface and `p_other` on the other shape's;
//! `normal` is the unit vector **from the other shape towards the robot**, so moving `p_robot`
//! along `normal` increases the distance, and `ḋ = normalᵀ·J_p(p_robot)·q̇` for a static obstacle.
//! All in the base frame.
//!
//! Capsule–capsule pairs use parry's segment–segment closest points, capsule–box pairs parry's
//! contact query (GJK), capsule–plane pairs the exact closed form. Pairs whose bounding spheres
//! are farther apart than the influence distance are skipped before any of that.

use crate::robot::{Capsule, RobotModel};
use nalgebra::{Isometry3, Point3, Unit, Vector3};
use parry3d_f64::math::{Pose, Vector as PVector};
use parry3d_f64::query::{self, details::closest_points_segment_segment_with_locations_nD};
use parry3d_f64::shape::{Capsule as PCapsule, Cuboid as PCuboid};
use thiserror::Error;

/// Bad input to a distance query.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum DistanceError {
    /// More obstacles than the workspace was sized for (it never reallocates).
    #[error("{got} obstacles, the distance workspace holds at most {capacity}")]
    TooManyObstacles {
        /// Obstacles given.
        got: usize,
        /// Capacity.
        capacity: usize,
    },
    /// The link poses do not fit the model.
    #[error("{got} link poses, the model has {expected} links")]
    WrongLinkCount {
        /// Poses given.
        got: usize,
        /// Links of the model.
        expected: usize,
    },
    /// An obstacle or pose holds NaN/inf, or a non-positive size.
    #[error("obstacle {index}: {reason}")]
    BadObstacle {
        /// Index of the obstacle.
        index: usize,
        /// What is wrong.
        reason: &'static str,
    },
    /// A setting is out of range.
    #[error("distance setting `{key}` = {value} is invalid: {expected}")]
    BadSetting {
        /// Setting name.
        key: &'static str,
        /// Its value.
        value: f64,
        /// What it must be.
        expected: &'static str,
    },
}

/// Geometry of an obstacle, in the base frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ObstacleShape {
    /// The solid half-space below a plane: points with `(p − point)·normal < 0` are inside.
    /// A table top is `point` on its surface and `normal` up.
    HalfSpace {
        /// A point on the plane (m).
        point: Vector3<f64>,
        /// Unit normal pointing out of the solid.
        normal: Unit<Vector3<f64>>,
    },
    /// A box.
    Cuboid {
        /// Pose of the box centre.
        base_T_box: Isometry3<f64>,
        /// Half extents along the box axes (m, > 0).
        half_extents: Vector3<f64>,
    },
    /// A capsule (a human body segment, a pole).
    Capsule(Capsule),
}

/// What an obstacle is, for the force that answers it and for reporting.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ObstacleKind {
    /// The table the robot stands on.
    Table,
    /// A part of a person.
    Human,
    /// Anything else fixed in the cell.
    Static,
}

/// An obstacle: its shape and kind.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Obstacle {
    /// Geometry, base frame.
    pub shape: ObstacleShape,
    /// Kind.
    pub kind: ObstacleKind,
}

/// The other side of a pair.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PairOther {
    /// Index into the obstacle slice.
    Obstacle(usize),
    /// Index of another robot link (self-collision).
    Link(usize),
}

/// Distance of one robot capsule to one obstacle or to another link (see the module docs for
/// signs and frames).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairDistance {
    /// Index of the robot link (into `RobotModel::links()`).
    pub link: usize,
    /// The obstacle or other link.
    pub other: PairOther,
    /// Signed distance (m); negative when the shapes overlap.
    pub distance_m: f64,
    /// Closest point on the robot link's surface (base frame).
    pub p_robot: Vector3<f64>,
    /// Closest point on the other shape's surface (base frame).
    pub p_other: Vector3<f64>,
    /// Unit normal from the other shape towards the robot (base frame).
    pub normal: Vector3<f64>,
}

/// Which pairs a [`DistanceQuery`] reports.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DistanceSettings {
    /// Pairs farther apart than this are not reported (m, > 0).
    pub influence_m: f64,
    /// Report link–link pairs at all.
    pub self_collision: bool,
    /// Link pairs closer than this many joints along the chain are never checked, because their
    /// capsules touch by construction. Default 3: on the TX90 the capsules of links two joints
    /// apart overlap at every configuration (base and upper arm around the shoulder, upper arm
    /// and forearm around the elbow), while every pair three or more joints apart is free at
    /// most configurations. At least 1.
    pub self_min_joint_gap: usize,
    /// Check a tool's capsules (the ones [`RobotModel::with_tip_capsules`] added) against the
    /// arm's other links. Default false for the controller: the default marker block reaches
    /// the TX90's forearm only with the wrist bent beyond about 115°, and its pairs, within
    /// influence at every exploration tilt, drove the filtered arm round its base (joint 1
    /// through 180° in 2 s) instead of letting it tilt.
    pub tool_self_collision: bool,
}

impl Default for DistanceSettings {
    fn default() -> Self {
        Self {
            influence_m: 0.3,
            self_collision: true,
            self_min_joint_gap: 3,
            tool_self_collision: false,
        }
    }
}

impl DistanceSettings {
    /// Check the settings; the error names the bad one.
    pub fn validate(&self) -> Result<(), DistanceError> {
        if !(self.influence_m.is_finite() && self.influence_m > 0.0) {
            return Err(DistanceError::BadSetting {
                key: "influence_m",
                value: self.influence_m,
                expected: "a positive finite distance",
            });
        }
        if self.self_min_joint_gap == 0 {
            return Err(DistanceError::BadSetting {
                key: "self_min_joint_gap",
                value: 0.0,
                expected: "at least 1",
            });
        }
        Ok(())
    }
}

/// Workspace of the distance queries for one robot model: robot capsules, the self pairs to
/// check and the result buffer, all sized once.
#[derive(Debug, Clone)]
pub struct DistanceQuery {
    settings: DistanceSettings,
    /// (link index, capsule in the link frame) for every collision capsule of the chain.
    local: Vec<(usize, Capsule)>,
    /// The same capsules in the base frame, refreshed by [`Self::compute`].
    world: Vec<Capsule>,
    /// Index pairs into `local` of the link–link pairs to check.
    self_pairs: Vec<(usize, usize)>,
    /// Per capsule of `local`: its table distance is structural and never reported
    /// ([`RobotModel::table_exempt_capsules`]).
    table_exempt: Vec<bool>,
    max_obstacles: usize,
    pairs: Vec<PairDistance>,
}

fn to_pvec(v: &Vector3<f64>) -> PVector {
    PVector::new(v.x, v.y, v.z)
}

fn from_pvec(v: PVector) -> Vector3<f64> {
    Vector3::new(v.x, v.y, v.z)
}

fn finite3(v: &Vector3<f64>) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// Bounding sphere (centre, radius) of a capsule.
fn sphere(c: &Capsule) -> (Vector3<f64>, f64) {
    ((c.a + c.b) * 0.5, (c.b - c.a).norm() * 0.5 + c.radius)
}

/// One pair's answer: (signed distance, point on the robot, point on the other, normal from the
/// other towards the robot).
type Closest = (f64, Vector3<f64>, Vector3<f64>, Vector3<f64>);

/// The closest approach of two capsules.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CapsuleDistance {
    /// Signed distance (m): the surfaces' gap, negative when they overlap (the depth along
    /// the axes' closest points).
    pub distance_m: f64,
    /// Closest point on the first capsule's surface.
    pub point_a: Vector3<f64>,
    /// Closest point on the second capsule's surface.
    pub point_b: Vector3<f64>,
    /// Unit normal from the second capsule towards the first (when the axes cross: normal to
    /// both axes; when they are also parallel: +z).
    pub normal: Vector3<f64>,
}

/// The distance of capsule `a` to capsule `b`, exactly as the distance query computes every
/// capsule pair (robot–person, link–link): parry's segment–segment closest points, minus the
/// radii. The inputs must be finite (the query checks its obstacles; NaN in gives NaN out).
pub fn capsule_distance(a: &Capsule, b: &Capsule) -> CapsuleDistance {
    let (distance_m, point_a, point_b, normal) = capsule_capsule(a, b);
    CapsuleDistance {
        distance_m,
        point_a,
        point_b,
        normal,
    }
}

/// Capsule–capsule by parry's segment–segment closest points; `robot` is the first.
fn capsule_capsule(robot: &Capsule, other: &Capsule) -> Closest {
    let (ra, rb, oa, ob) = (
        to_pvec(&robot.a),
        to_pvec(&robot.b),
        to_pvec(&other.a),
        to_pvec(&other.b),
    );
    let (l1, l2) = closest_points_segment_segment_with_locations_nD((&ra, &rb), (&oa, &ob));
    let at = |loc: parry3d_f64::shape::SegmentPointLocation, a: PVector, b: PVector| match loc {
        parry3d_f64::shape::SegmentPointLocation::OnVertex(0) => a,
        parry3d_f64::shape::SegmentPointLocation::OnVertex(_) => b,
        parry3d_f64::shape::SegmentPointLocation::OnEdge(w) => a * w[0] + b * w[1],
    };
    let c1 = from_pvec(at(l1, ra, rb));
    let c2 = from_pvec(at(l2, oa, ob));
    let gap = c1 - c2;
    let d = gap.norm();
    let normal = if d > 1e-12 {
        gap / d
    } else {
        // The segments cross: any direction normal to both separates them locally.
        let cross = (robot.b - robot.a).cross(&(other.b - other.a));
        if cross.norm() > 1e-12 {
            cross.normalize()
        } else {
            Vector3::z()
        }
    };
    (
        d - robot.radius - other.radius,
        c1 - normal * robot.radius,
        c2 + normal * other.radius,
        normal,
    )
}

/// Capsule against the solid below a plane, in closed form: the deeper end point decides.
fn capsule_halfspace(
    robot: &Capsule,
    point: &Vector3<f64>,
    normal: &Unit<Vector3<f64>>,
) -> Closest {
    let (ha, hb) = ((robot.a - point).dot(normal), (robot.b - point).dot(normal));
    let c = if (ha - hb).abs() < 1e-12 {
        (robot.a + robot.b) * 0.5
    } else if ha < hb {
        robot.a
    } else {
        robot.b
    };
    let h = ha.min(hb);
    let n = normal.into_inner();
    (h - robot.radius, c - n * robot.radius, c - n * h, n)
}

impl DistanceQuery {
    /// A workspace for `model` that accepts up to `max_obstacles` obstacles per query.
    pub fn new(
        model: &RobotModel,
        max_obstacles: usize,
        settings: DistanceSettings,
    ) -> Result<Self, DistanceError> {
        settings.validate()?;
        let local: Vec<(usize, Capsule)> = model
            .links()
            .iter()
            .enumerate()
            .flat_map(|(i, l)| l.capsules.iter().map(move |c| (i, *c)))
            .collect();
        // Which capsules are a tool's (the last ones of their link).
        let tool: Vec<bool> = model
            .links()
            .iter()
            .flat_map(|l| {
                let own = l.capsules.len().saturating_sub(l.tool_capsules);
                (0..l.capsules.len()).map(move |k| k >= own)
            })
            .collect();
        let mut self_pairs = Vec::new();
        if settings.self_collision {
            for i in 0..local.len() {
                for j in i + 1..local.len() {
                    let with_tool = tool[i] || tool[j];
                    if local[j].0.abs_diff(local[i].0) >= settings.self_min_joint_gap
                        && (settings.tool_self_collision || !with_tool)
                    {
                        self_pairs.push((i, j));
                    }
                }
            }
        }
        let capacity = local.len() * max_obstacles + self_pairs.len();
        Ok(Self {
            settings,
            world: local.iter().map(|(_, c)| *c).collect(),
            local,
            self_pairs,
            table_exempt: model.table_exempt_capsules(),
            max_obstacles,
            pairs: Vec::with_capacity(capacity),
        })
    }

    /// The settings in use.
    pub fn settings(&self) -> &DistanceSettings {
        &self.settings
    }

    /// The robot's capsules in the base frame at the last [`Self::compute`], with their links.
    pub fn robot_capsules(&self) -> impl Iterator<Item = (usize, &Capsule)> {
        self.local.iter().map(|(l, _)| *l).zip(self.world.iter())
    }

    /// The link–link pairs that are checked (link indices).
    pub fn self_pairs(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        self.self_pairs
            .iter()
            .map(|&(i, j)| (self.local[i].0, self.local[j].0))
    }

    /// Every pair within the influence distance, for the robot at `link_poses` (from
    /// [`crate::kinematics::Kinematics::link_poses`]) among `obstacles`, but the table pairs of
    /// the capsules that stand on it by construction
    /// ([`RobotModel::table_exempt_capsules`]). Allocation-free.
    pub fn compute(
        &mut self,
        link_poses: &[Isometry3<f64>],
        obstacles: &[Obstacle],
    ) -> Result<&[PairDistance], DistanceError> {
        if obstacles.len() > self.max_obstacles {
            return Err(DistanceError::TooManyObstacles {
                got: obstacles.len(),
                capacity: self.max_obstacles,
            });
        }
        for (index, o) in obstacles.iter().enumerate() {
            validate_obstacle(index, o)?;
        }
        let needed = self.local.iter().map(|(l, _)| *l + 1).max().unwrap_or(0);
        if link_poses.len() < needed {
            return Err(DistanceError::WrongLinkCount {
                got: link_poses.len(),
                expected: needed,
            });
        }
        for ((link, c), w) in self.local.iter().zip(self.world.iter_mut()) {
            let pose = &link_poses[*link];
            *w = Capsule {
                a: (pose * Point3::from(c.a)).coords,
                b: (pose * Point3::from(c.b)).coords,
                radius: c.radius,
            };
        }
        self.pairs.clear();
        let influence = self.settings.influence_m;
        for (k, robot) in self.world.iter().enumerate() {
            let link = self.local[k].0;
            let (rc, rr) = sphere(robot);
            let exempt = self.table_exempt.get(k).copied().unwrap_or(false);
            for (index, obstacle) in obstacles.iter().enumerate() {
                if exempt && obstacle.kind == ObstacleKind::Table {
                    continue;
                }
                let found = match &obstacle.shape {
                    ObstacleShape::Capsule(other) => {
                        let (oc, or) = sphere(other);
                        if (rc - oc).norm() - rr - or > influence {
                            continue;
                        }
                        Some(capsule_capsule(robot, other))
                    }
                    ObstacleShape::HalfSpace { point, normal } => {
                        if (rc - point).dot(normal) - rr > influence {
                            continue;
                        }
                        Some(capsule_halfspace(robot, point, normal))
                    }
                    ObstacleShape::Cuboid {
                        base_T_box,
                        half_extents,
                    } => {
                        let bc = base_T_box.translation.vector;
                        if (rc - bc).norm() - rr - half_extents.norm() > influence {
                            continue;
                        }
                        capsule_cuboid(robot, base_T_box, half_extents, influence)
                    }
                };
                if let Some((distance_m, p_robot, p_other, normal)) = found
                    && distance_m <= influence
                {
                    self.pairs.push(PairDistance {
                        link,
                        other: PairOther::Obstacle(index),
                        distance_m,
                        p_robot,
                        p_other,
                        normal,
                    });
                }
            }
        }
        for &(i, j) in &self.self_pairs {
            let (a, b) = (&self.world[i], &self.world[j]);
            let ((ac, ar), (bc, br)) = (sphere(a), sphere(b));
            if (ac - bc).norm() - ar - br > influence {
                continue;
            }
            let (distance_m, p_robot, p_other, normal) = capsule_capsule(a, b);
            if distance_m <= influence {
                self.pairs.push(PairDistance {
                    link: self.local[i].0,
                    other: PairOther::Link(self.local[j].0),
                    distance_m,
                    p_robot,
                    p_other,
                    normal,
                });
            }
        }
        Ok(&self.pairs)
    }

    /// The pairs of the last [`Self::compute`].
    pub fn pairs(&self) -> &[PairDistance] {
        &self.pairs
    }
}

/// Capsule–box through parry's contact query (GJK/EPA), `robot` as shape 1.
fn capsule_cuboid(
    robot: &Capsule,
    base_T_box: &Isometry3<f64>,
    half_extents: &Vector3<f64>,
    influence: f64,
) -> Option<Closest> {
    let capsule = PCapsule::new(to_pvec(&robot.a), to_pvec(&robot.b), robot.radius);
    let cuboid = PCuboid::new(to_pvec(half_extents));
    let q = base_T_box.rotation;
    let box_pose = Pose::from_parts(
        to_pvec(&base_T_box.translation.vector),
        parry3d_f64::math::Rot3::from_xyzw(q.i, q.j, q.k, q.w),
    );
    let contact =
        query::contact(&Pose::IDENTITY, &capsule, &box_pose, &cuboid, influence).ok()??;
    // normal1 is the robot's outward normal towards the box; ours points the other way.
    Some((
        contact.dist,
        from_pvec(contact.point1),
        from_pvec(contact.point2),
        -from_pvec(contact.normal1),
    ))
}

fn validate_obstacle(index: usize, o: &Obstacle) -> Result<(), DistanceError> {
    let bad = |reason| Err(DistanceError::BadObstacle { index, reason });
    match &o.shape {
        ObstacleShape::HalfSpace { point, normal } => {
            if !(finite3(point) && finite3(normal)) {
                return bad("half-space point or normal is not finite");
            }
        }
        ObstacleShape::Cuboid {
            base_T_box,
            half_extents,
        } => {
            if !(finite3(&base_T_box.translation.vector)
                && base_T_box.rotation.coords.iter().all(|v| v.is_finite()))
            {
                return bad("box pose is not finite");
            }
            if !half_extents.iter().all(|v| v.is_finite() && *v > 0.0) {
                return bad("box half extents must be positive and finite");
            }
        }
        ObstacleShape::Capsule(c) => {
            if !(finite3(&c.a) && finite3(&c.b)) {
                return bad("capsule end points are not finite");
            }
            if !(c.radius.is_finite() && c.radius >= 0.0) {
                return bad("capsule radius must be finite and >= 0");
            }
        }
    }
    Ok(())
}
