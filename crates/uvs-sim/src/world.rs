//! The simulated cell: the arm as a rapier multibody built from a [`RobotModel`], a fixed table
//! and base column, the human as kinematic capsules, and the target marker in the human's hand.
//!
//! * **Arm.** One rapier body per moving segment (links joined by URDF fixed joints are merged
//!   into their parent's body), joined by reduced-coordinate multibody joints whose frames are the
//!   URDF joint origins and axes, so a body's frame *is* its URDF link frame. Each body carries the
//!   link's mass, centre of mass and inertia tensor (principal axes by parry's symmetric eigen
//!   decomposition); colliders carry no mass. A link with no mass (or a segment made only of
//!   massless links) gets [`MIN_MASS_KG`] and a tiny inertia so the multibody stays invertible.
//! * **Motors.** Every joint is a position motor tracking the commanded `q` (clamped into the
//!   URDF limits), rapier's acceleration-based PD with the configured stiffness and damping, its
//!   torque bounded by the URDF `effort`. Gravity acts on the links, so the arm sags and lags the
//!   command as a real one does (TX90, defaults: ~4 mrad static sag at a bent pose, ~16 mrad
//!   following 0.2 rad / 0.5 Hz sinusoids). Joint limits are rapier joint limits as well, set one
//!   substep of travel at the velocity limit inside the URDF ones because rapier's multibody
//!   limit only acts once a joint is past it. Rapier's default joint damping (0.1) is replaced by
//!   [`WorldConfig::joint_damping`], and every joint gets a rotor armature
//!   ([`WorldConfig::joint_armature`], a stated approximation: the TX90's is not published).
//!   The bodies cannot sleep and are woken every tick (a sleeping multibody ignores new motor
//!   targets).
//! * **Human.** [`WorldConfig::max_human_capsules`] kinematic capsules, moved with
//!   `set_next_kinematic_position` and interpolated across the substeps of a tick, so they push
//!   the arm at the human's speed. The target marker is a pose the scenario places in the hand
//!   ([`World::set_target_pose`]); it has no collider.
//! * **Contacts.** Link colliders are the model's capsules. Links closer than
//!   [`WorldConfig::self_min_joint_gap`] joints along the chain never collide (collision groups),
//!   like uvs-core's distance module; the links whose height never changes
//!   ([`RobotModel::height_fixed_links`]) stand on the table and do not collide with it. Every
//!   contact of a link with the table, the column, a human capsule or another link is reported
//!   per tick by [`World::contacts`].
//!
//! Outside rapier's own buffers, [`World::step`] allocates only when more than 64 contact pairs
//! occur in a tick, and [`World::set_human_capsules`] only when a capsule changes its length or
//! radius (rapier shapes are shared, so the collider gets a new one).
//!
//! Frames: the world frame is the robot base frame (`base`), z up. Time advances by exactly 1 ms
//! per [`World::step`], split into [`WorldConfig::substeps`] rapier steps.

use nalgebra::{Isometry3, Matrix3, Quaternion, Translation3, UnitQuaternion, Vector3};
use rapier3d_f64::math::{Pose, Rotation, Vector};
use rapier3d_f64::prelude::*;
use serde::Deserialize;
use thiserror::Error;
use uvs_core::robot::{Capsule, JointKind, RobotModel};

/// Length of one world tick (s).
pub const TICK_S: f64 = 1e-3;

/// Mass given to a moving body whose links have no mass in the URDF (kg).
pub const MIN_MASS_KG: f64 = 1e-3;

/// Most robot links the collision-group scheme supports (one group bit per link).
pub const MAX_LINKS: usize = 29;

const TABLE_BIT: u32 = 1 << 29;
const HUMAN_BIT: u32 = 1 << 30;

/// Settings of a [`World`] (TOML: the field names, every one optional). Defaults: 4 substeps,
/// stiffness 1e4 s⁻², damping 200 s⁻¹, gravity −9.81 m/s² along z, table top at z = 0 (the base
/// stands on it), column down to z = −0.75 m, 16 human capsules, armature 0.05 kg·m².
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WorldConfig {
    /// Rapier steps per 1 ms tick (≥ 1).
    pub substeps: usize,
    /// Rapier's solver iterations per step (≥ 1; its `num_solver_iterations`, default 4). Each
    /// is an internal substep, and each recomputes the arm's mass matrix: most of the physics
    /// time.
    pub solver_iterations: usize,
    /// Motor stiffness (acceleration-based: s⁻², ≥ 0, finite).
    pub motor_stiffness: f64,
    /// Motor damping (acceleration-based: s⁻¹, ≥ 0, finite).
    pub motor_damping: f64,
    /// Gravity in the base frame (m/s²).
    pub gravity: [f64; 3],
    /// Height of the table top in the base frame (m).
    pub table_height_m: f64,
    /// Centre of the table top in x and y (base frame, m).
    pub table_center_xy_m: [f64; 2],
    /// Half extents of the table top in x and y (m, > 0).
    pub table_half_extents_xy_m: [f64; 2],
    /// Thickness of the table slab (m, > 0).
    pub table_thickness_m: f64,
    /// Radius of the column the base stands on (m); 0: no column.
    pub column_radius_m: f64,
    /// Height of the floor the column stands on (base frame, m, < 0).
    pub floor_height_m: f64,
    /// Number of kinematic human capsules (fixed capacity).
    pub max_human_capsules: usize,
    /// Links fewer than this many joints apart never collide with each other (≥ 1).
    pub self_min_joint_gap: usize,
    /// A pair counts as touching when its closest contact points are at most this far apart
    /// (m, ≥ 0). Rapier's speculative contacts stop a pushed body just short of penetrating,
    /// so a contact can be real at a small positive gap.
    pub contact_tolerance_m: f64,
    /// Viscous friction of every joint (N·m·s/rad, ≥ 0); replaces rapier's default of 0.1,
    /// which would dominate the light wrist.
    pub joint_damping: f64,
    /// Armature of every joint: the motor rotor's inertia reflected through the gearbox
    /// (kg·m², ≥ 0), added to the joint's diagonal of the mass matrix. Not published for the
    /// TX90; the default 0.05 is a judgement (a rotor of ~1e-5 kg·m² behind a ~70:1 gear). It
    /// keeps the 31 g wrist-roll link from being flung by contact impulses.
    pub joint_armature: f64,
    /// Initial joint angles; empty: all zero (clamped into the limits).
    pub q0: Vec<f64>,
}

impl Default for WorldConfig {
    fn default() -> Self {
        Self {
            substeps: 4,
            solver_iterations: 4,
            motor_stiffness: 1e4,
            motor_damping: 200.0,
            gravity: [0.0, 0.0, -9.81],
            table_height_m: 0.0,
            table_center_xy_m: [0.4, 0.0],
            table_half_extents_xy_m: [1.0, 1.0],
            table_thickness_m: 0.05,
            column_radius_m: 0.16,
            floor_height_m: -0.75,
            max_human_capsules: 16,
            self_min_joint_gap: 3,
            joint_damping: 0.0,
            joint_armature: 0.05,
            contact_tolerance_m: 1e-3,
            q0: Vec::new(),
        }
    }
}

/// Why a [`World`] could not be built.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum WorldError {
    /// A setting is out of range; names the key.
    #[error("world config: {key}: {reason}")]
    BadSetting {
        /// The offending key.
        key: &'static str,
        /// What is wrong.
        reason: String,
    },
    /// The model has more links than the collision groups can tell apart.
    #[error("the robot has {links} links, the world supports at most {MAX_LINKS}")]
    TooManyLinks {
        /// Links in the model.
        links: usize,
    },
    /// Rapier refused a joint (it would close a loop: not expected on a serial chain).
    #[error("rapier refused the multibody joint '{joint}'")]
    JointRefused {
        /// The URDF joint.
        joint: String,
    },
}

impl WorldConfig {
    /// Check every setting; the error names the key.
    pub fn validate(&self) -> Result<(), WorldError> {
        let bad = |key: &'static str, reason: &str| {
            Err(WorldError::BadSetting {
                key,
                reason: reason.to_string(),
            })
        };
        let nonneg = |v: f64| v.is_finite() && v >= 0.0;
        let pos = |v: f64| v.is_finite() && v > 0.0;
        if self.substeps == 0 {
            return bad("substeps", "must be at least 1");
        }
        if self.solver_iterations == 0 {
            return bad("solver_iterations", "must be at least 1");
        }
        if !nonneg(self.motor_stiffness) {
            return bad("motor_stiffness", "must be finite and >= 0");
        }
        if !nonneg(self.motor_damping) {
            return bad("motor_damping", "must be finite and >= 0");
        }
        if !self.gravity.iter().all(|g| g.is_finite()) {
            return bad("gravity", "must be finite");
        }
        if !(self.table_height_m.is_finite()
            && self.table_center_xy_m.iter().all(|v| v.is_finite()))
        {
            return bad("table_height_m / table_center_xy_m", "must be finite");
        }
        if !self.table_half_extents_xy_m.iter().all(|&v| pos(v)) {
            return bad("table_half_extents_xy_m", "must be finite and > 0");
        }
        if !pos(self.table_thickness_m) {
            return bad("table_thickness_m", "must be finite and > 0");
        }
        if !nonneg(self.column_radius_m) {
            return bad("column_radius_m", "must be finite and >= 0");
        }
        if !(self.floor_height_m.is_finite() && self.floor_height_m < 0.0) {
            return bad("floor_height_m", "must be finite and < 0");
        }
        if self.self_min_joint_gap == 0 {
            return bad("self_min_joint_gap", "must be at least 1");
        }
        if !nonneg(self.contact_tolerance_m) {
            return bad("contact_tolerance_m", "must be finite and >= 0");
        }
        if !nonneg(self.joint_armature) {
            return bad("joint_armature", "must be finite and >= 0");
        }
        if !nonneg(self.joint_damping) {
            return bad("joint_damping", "must be finite and >= 0");
        }
        if !self.q0.iter().all(|v| v.is_finite()) {
            return bad("q0", "must be finite");
        }
        Ok(())
    }
}

/// What a robot link touched.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ContactOther {
    /// The table top.
    Table,
    /// Human capsule `i` (index into the last [`World::set_human_capsules`] slice).
    Human(usize),
    /// Robot link `j` (index into [`RobotModel::links`]); the base column counts as link 0.
    Link(usize),
}

/// One contact of a robot link during a tick.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactEvent {
    /// Simulated time at the end of the tick (s).
    pub time_s: f64,
    /// The robot link (index into [`RobotModel::links`]); for a link–link contact the lower index.
    pub link: usize,
    /// What it touched.
    pub other: ContactOther,
    /// Deepest penetration seen during the tick (m, ≥ 0; 0 for a touch within
    /// [`WorldConfig::contact_tolerance_m`]).
    pub depth_m: f64,
    /// Whether the pair was not in contact during the previous tick.
    pub started: bool,
}

/// What a collider is, stored in its `user_data`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Tag {
    Link(usize),
    Table,
    Human(usize),
}

fn encode(tag: Tag) -> u128 {
    match tag {
        Tag::Link(i) => (1u128 << 64) | i as u128,
        Tag::Table => 2u128 << 64,
        Tag::Human(i) => (3u128 << 64) | i as u128,
    }
}

fn decode(data: u128) -> Option<Tag> {
    let i = (data & u128::from(u64::MAX)) as usize;
    match data >> 64 {
        1 => Some(Tag::Link(i)),
        2 => Some(Tag::Table),
        3 => Some(Tag::Human(i)),
        _ => None,
    }
}

fn v(x: &Vector3<f64>) -> Vector {
    Vector::new(x.x, x.y, x.z)
}

fn pose(iso: &Isometry3<f64>) -> Pose {
    let q = iso.rotation.quaternion();
    Pose::from_parts(
        v(&iso.translation.vector),
        Rotation::from_xyzw(q.i, q.j, q.k, q.w).normalize(),
    )
}

fn iso(p: &Pose) -> Isometry3<f64> {
    let r = p.rotation;
    Isometry3::from_parts(
        Translation3::new(p.translation.x, p.translation.y, p.translation.z),
        UnitQuaternion::from_quaternion(Quaternion::new(r.w, r.x, r.y, r.z)),
    )
}

/// Pose of a capsule's body (segment centre, z along the segment) and its half length.
fn capsule_pose(c: &Capsule) -> (Pose, f64) {
    let a = v(&c.a);
    let b = v(&c.b);
    let d = b - a;
    let len = d.length();
    let rot = if len > 1e-12 {
        Rotation::from_rotation_arc(Vector::Z, d / len)
    } else {
        Rotation::IDENTITY
    };
    (Pose::from_parts((a + b) * 0.5, rot), 0.5 * len)
}

/// One moving joint of the arm in rapier.
#[derive(Debug, Clone)]
struct Axis {
    handle: MultibodyJointHandle,
    body: RigidBodyHandle,
    lower: f64,
    upper: f64,
}

/// The simulated cell (see the module docs).
pub struct World {
    physics: PhysicsWorld,
    config: WorldConfig,
    axes: Vec<Axis>,
    /// For every model link: the body it is fixed to and `body_T_link`.
    link_bodies: Vec<(RigidBodyHandle, Isometry3<f64>)>,
    humans: Vec<(RigidBodyHandle, ColliderHandle)>,
    human_active: Vec<bool>,
    /// Per human slot: the pose at the start of the tick and the pose to reach at its end.
    human_motion: Vec<(Pose, Pose)>,
    q_cmd: Vec<f64>,
    q: Vec<f64>,
    link_poses: Vec<Isometry3<f64>>,
    target: Option<Isometry3<f64>>,
    contacts: Vec<ContactEvent>,
    previous: Vec<ContactEvent>,
    time_s: f64,
}

impl std::fmt::Debug for World {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("World")
            .field("time_s", &self.time_s)
            .field("q", &self.q)
            .field("q_cmd", &self.q_cmd)
            .finish_non_exhaustive()
    }
}

impl World {
    /// Build the cell for `model`, the arm at `config.q0` (at rest, motors holding it there).
    pub fn new(model: &RobotModel, config: WorldConfig) -> Result<Self, WorldError> {
        config.validate()?;
        let n_links = model.links().len();
        if n_links > MAX_LINKS {
            return Err(WorldError::TooManyLinks { links: n_links });
        }
        let dof = model.dof();
        if !config.q0.is_empty() && config.q0.len() != dof {
            return Err(WorldError::BadSetting {
                key: "q0",
                reason: format!("has {} values, the robot has {dof} joints", config.q0.len()),
            });
        }
        let mut q0 = if config.q0.is_empty() {
            vec![0.0; dof]
        } else {
            config.q0.clone()
        };
        model.clamp_to_limits(&mut q0);

        let mut physics = PhysicsWorld::new();
        physics.gravity = Vector::new(config.gravity[0], config.gravity[1], config.gravity[2]);
        physics.integration_parameters.dt = TICK_S / config.substeps as f64;
        physics.integration_parameters.num_solver_iterations = config.solver_iterations;

        // Collision groups: link i is bit i and sees the table, people and the links at least
        // `gap` joints away (the capsules that stand on the table lose the table below).
        let gap = config.self_min_joint_gap;
        let link_groups = |i: usize| {
            let mut filter = TABLE_BIT | HUMAN_BIT;
            for j in 0..n_links {
                if j.abs_diff(i) >= gap {
                    filter |= 1 << j;
                }
            }
            InteractionGroups::new(
                Group::from_bits_retain(1 << i),
                Group::from_bits_retain(filter),
                InteractionTestMode::And,
            )
        };

        // Forward kinematics at q0 place the bodies.
        let mut kin = uvs_core::kinematics::Kinematics::new(model);
        kin.forward_unchecked(model, &q0);
        let poses0 = kin.link_poses().to_vec();

        // Group the links into bodies: a new body starts at every moving joint.
        let mut link_bodies: Vec<(RigidBodyHandle, Isometry3<f64>)> = Vec::with_capacity(n_links);
        let base = physics.insert_body(RigidBodyBuilder::fixed());
        link_bodies.push((base, Isometry3::identity()));
        // Per body: (handle, owning link index, accumulated mass properties).
        let mut bodies: Vec<(RigidBodyHandle, usize, MassProperties)> =
            vec![(base, 0, MassProperties::default())];
        let mut axes = Vec::with_capacity(dof);
        let mut parent_of_link: Vec<usize> = vec![0]; // body index of each link
        for (i, joint) in model.joints().iter().enumerate() {
            let child = i + 1;
            let parent_body = parent_of_link[i];
            if joint.kind == JointKind::Fixed {
                let (h, off) = link_bodies[i];
                link_bodies.push((h, off * joint.origin));
                parent_of_link.push(parent_body);
                continue;
            }
            let body = physics.insert_body(
                RigidBodyBuilder::dynamic()
                    .pose(pose(&poses0[child]))
                    .can_sleep(false),
            );
            // The joint frame in the parent body: body_T_parentlink * origin, x along the axis.
            let (_, body_T_parent) = link_bodies[i];
            let align = Rotation::from_rotation_arc(Vector::X, v(&joint.axis.into_inner()));
            let frame1 = pose(&(body_T_parent * joint.origin)) * Pose::from_rotation(align);
            let frame2 = Pose::from_rotation(align);
            let (locked, jaxis) = match joint.kind {
                JointKind::Prismatic => (JointAxesMask::LOCKED_PRISMATIC_AXES, JointAxis::LinX),
                _ => (JointAxesMask::LOCKED_REVOLUTE_AXES, JointAxis::AngX),
            };
            let k = joint.q_index.unwrap_or(axes.len());
            // Rapier's multibody limit acts once a joint is past it, so a joint moving at speed
            // v overshoots by up to v·dt in one substep: the rapier limits (and the clamp of the
            // command) sit that far inside the URDF ones, with v the URDF velocity limit.
            let dt = TICK_S / config.substeps as f64;
            let speed = if joint.limits.velocity.is_finite() {
                joint.limits.velocity
            } else {
                20.0
            };
            let margin = speed * dt;
            let (mut lo, mut hi) = (joint.limits.lower, joint.limits.upper);
            if hi - lo > 4.0 * margin {
                lo += margin;
                hi -= margin;
            }
            let mut builder = GenericJointBuilder::new(locked)
                .local_frame1(frame1)
                .local_frame2(frame2)
                .contacts_enabled(false)
                .motor_position(jaxis, q0[k], config.motor_stiffness, config.motor_damping)
                .motor_max_force(jaxis, joint.limits.effort);
            if lo.is_finite() && hi.is_finite() {
                builder = builder.limits(jaxis, [lo, hi]);
            }
            let parent_handle = bodies[parent_body].0;
            let handle = physics
                .insert_multibody_joint(parent_handle, body, builder.build())
                .ok_or_else(|| WorldError::JointRefused {
                    joint: joint.name.clone(),
                })?;
            axes.push(Axis {
                handle,
                body,
                lower: lo,
                upper: hi,
            });
            bodies.push((body, child, MassProperties::default()));
            parent_of_link.push(bodies.len() - 1);
            link_bodies.push((body, Isometry3::identity()));
        }

        // Start the multibody at q0 (its coordinates start at zero).
        if let Some(first) = axes.first()
            && let Some((mb, _)) = physics.multibody_joints.get_mut(first.handle)
        {
            let mut disp = vec![0.0; mb.ndofs()];
            for (k, ax) in axes.iter().enumerate() {
                let link_id = mb
                    .links()
                    .find(|l| l.rigid_body_handle() == ax.body)
                    .map(|l| l.assembly_id());
                if let Some(slot) = link_id.and_then(|i| disp.get_mut(i)) {
                    *slot = q0[k];
                }
            }
            mb.apply_displacements(&disp);
            // Rapier's default joint damping (0.1 N·m·s/rad) would dominate the light wrist; the
            // configured viscous friction replaces it.
            mb.damping_mut().fill(config.joint_damping);
            mb.armature_mut().fill(config.joint_armature);
            mb.forward_kinematics(&physics.bodies, true);
            mb.update_rigid_bodies(&mut physics.bodies, true);
        }

        // Mass properties and colliders, link by link. A capsule whose table distance is
        // structural (a link whose height never changes, a housing about the first tilting
        // joint fitted a little loose: `RobotModel::table_exempt_capsules`) meets neither the
        // table nor the column under it.
        let mut exempt = model.table_exempt_capsules().into_iter();
        for (li, link) in model.links().iter().enumerate() {
            let (handle, body_T_link) = link_bodies[li];
            let bi = parent_of_link[li];
            if link.mass > 0.0 && link.mass.is_finite() {
                let m = &link.inertia;
                let inertia = glam_mat(m);
                let mp = MassProperties::with_inertia_matrix(v(&link.com), link.mass, inertia)
                    .transform_by(&pose(&body_T_link));
                bodies[bi].2 += mp;
            }
            let own = link.capsules.len().saturating_sub(link.tool_capsules);
            for (k, c) in link.capsules.iter().enumerate() {
                let structural = exempt.next() == Some(true);
                let a = body_T_link * nalgebra::Point3::from(c.a);
                let b = body_T_link * nalgebra::Point3::from(c.b);
                // A tool (the marker block) meets the table and people, not the arm itself
                // (`DistanceSettings::tool_self_collision`).
                let groups = if k >= own {
                    InteractionGroups::new(
                        Group::from_bits_retain(1 << li),
                        Group::from_bits_retain(TABLE_BIT | HUMAN_BIT),
                        InteractionTestMode::And,
                    )
                } else if structural {
                    let g = link_groups(li);
                    InteractionGroups::new(
                        g.memberships,
                        g.filter & !Group::from_bits_retain(TABLE_BIT | 1),
                        InteractionTestMode::And,
                    )
                } else {
                    link_groups(li)
                };
                let collider =
                    ColliderBuilder::capsule_from_endpoints(v(&a.coords), v(&b.coords), c.radius)
                        .density(0.0)
                        .collision_groups(groups)
                        .user_data(encode(Tag::Link(li)));
                physics.insert_collider(collider, Some(handle));
            }
        }
        for (bi, (handle, _, mp)) in bodies.iter().enumerate() {
            if bi == 0 {
                continue;
            }
            let mp = if mp.mass() > 0.0 {
                *mp
            } else {
                MassProperties::new(Vector::ZERO, MIN_MASS_KG, Vector::splat(1e-6))
            };
            if let Some(rb) = physics.bodies.get_mut(*handle) {
                rb.set_additional_mass_properties(mp, true);
            }
        }

        // The column under the base belongs to the base link (link 0).
        if config.column_radius_m > 0.0 {
            let half = -0.5 * config.floor_height_m;
            let collider = ColliderBuilder::cylinder(half, config.column_radius_m)
                .position(Pose::from_parts(
                    Vector::new(0.0, 0.0, -half),
                    Rotation::from_rotation_x(std::f64::consts::FRAC_PI_2),
                ))
                .collision_groups(link_groups(0))
                .user_data(encode(Tag::Link(0)));
            physics.insert_collider(collider, Some(base));
        }
        // The table.
        let [cx, cy] = config.table_center_xy_m;
        let [hx, hy] = config.table_half_extents_xy_m;
        let ht = 0.5 * config.table_thickness_m;
        let table = physics.insert_body(RigidBodyBuilder::fixed().translation(Vector::new(
            cx,
            cy,
            config.table_height_m - ht,
        )));
        physics.insert_collider(
            ColliderBuilder::cuboid(hx, hy, ht)
                .collision_groups(InteractionGroups::new(
                    Group::from_bits_retain(TABLE_BIT),
                    Group::ALL,
                    InteractionTestMode::And,
                ))
                .user_data(encode(Tag::Table)),
            Some(table),
        );
        // The human capsules, parked and disabled until given.
        let mut humans = Vec::with_capacity(config.max_human_capsules);
        for i in 0..config.max_human_capsules {
            let body = physics.insert_body(
                RigidBodyBuilder::kinematic_position_based().translation(Vector::new(
                    0.0,
                    0.0,
                    -100.0 - i as f64,
                )),
            );
            let collider = physics.insert_collider(
                ColliderBuilder::capsule_z(0.1, 0.05)
                    .density(0.0)
                    .enabled(false)
                    .collision_groups(InteractionGroups::new(
                        Group::from_bits_retain(HUMAN_BIT),
                        Group::ALL,
                        InteractionTestMode::And,
                    ))
                    .user_data(encode(Tag::Human(i))),
                Some(body),
            );
            humans.push((body, collider));
        }

        let mut world = Self {
            physics,
            axes,
            link_bodies,
            human_active: vec![false; config.max_human_capsules],
            human_motion: vec![(Pose::IDENTITY, Pose::IDENTITY); config.max_human_capsules],
            humans,
            q_cmd: q0.clone(),
            q: q0,
            link_poses: poses0,
            target: None,
            contacts: Vec::with_capacity(64),
            previous: Vec::with_capacity(64),
            time_s: 0.0,
            config,
        };
        world.read_state();
        Ok(world)
    }

    /// The settings the world was built with.
    pub fn config(&self) -> &WorldConfig {
        &self.config
    }

    /// Command joint angles (rad or m), clamped into the joint limits (less the overshoot
    /// margin of one substep at the joint's velocity limit, a few mrad). A command of the wrong
    /// length or with a non-finite value is ignored (the motors keep the previous command); the
    /// return value says whether it was accepted.
    pub fn set_command(&mut self, q_cmd: &[f64]) -> bool {
        if q_cmd.len() != self.axes.len() || !q_cmd.iter().all(|x| x.is_finite()) {
            return false;
        }
        for ((dst, src), ax) in self.q_cmd.iter_mut().zip(q_cmd).zip(&self.axes) {
            *dst = src.clamp(ax.lower, ax.upper);
        }
        true
    }

    /// The command the motors track (after clamping).
    pub fn command(&self) -> &[f64] {
        &self.q_cmd
    }

    /// Place the human capsules (base frame) for the next tick. Capsules past the configured
    /// capacity are ignored, and capsule slots not given are disabled; returns how many were
    /// taken. A capsule that appears is placed directly; one that was already there moves
    /// kinematically (so it pushes what it meets).
    pub fn set_human_capsules(&mut self, capsules: &[Capsule]) -> usize {
        let mut taken = 0;
        for (slot, &(body, collider)) in self.humans.iter().enumerate() {
            let c = capsules.get(slot).filter(|c| {
                c.a.iter().chain(c.b.iter()).all(|x| x.is_finite())
                    && c.radius.is_finite()
                    && c.radius > 0.0
            });
            match c {
                Some(c) => {
                    taken += 1;
                    let (p, half) = capsule_pose(c);
                    if let Some(col) = self.physics.colliders.get_mut(collider) {
                        let changed = col.shape().as_capsule().is_none_or(|cap| {
                            (cap.half_height() - half).abs() > 1e-12
                                || (cap.radius - c.radius).abs() > 1e-12
                        });
                        if changed {
                            col.set_shape(SharedShape::capsule_z(half, c.radius));
                        }
                        col.set_enabled(true);
                    }
                    if let Some(rb) = self.physics.bodies.get_mut(body) {
                        if self.human_active[slot] {
                            self.human_motion[slot] = (*rb.position(), p);
                        } else {
                            rb.set_position(p, true);
                            self.human_motion[slot] = (p, p);
                        }
                    }
                    self.human_active[slot] = true;
                }
                None => {
                    if let Some(col) = self.physics.colliders.get_mut(collider) {
                        col.set_enabled(false);
                    }
                    self.human_active[slot] = false;
                }
            }
        }
        taken
    }

    /// Put the target marker at `base_T_target` (in the human's hand: the scenario places it at
    /// the hand each tick), or remove it with `None`. The marker has no collider.
    pub fn set_target_pose(&mut self, base_T_target: Option<Isometry3<f64>>) {
        self.target = base_T_target;
    }

    /// The target marker's pose, if there is one.
    pub fn target_pose(&self) -> Option<&Isometry3<f64>> {
        self.target.as_ref()
    }

    /// Advance the world by one 1 ms tick ([`WorldConfig::substeps`] rapier steps), then read
    /// the joint angles, link poses and contacts of the tick.
    pub fn step(&mut self) {
        for (ax, &target) in self.axes.iter().zip(&self.q_cmd) {
            if let Some((mb, id)) = self.physics.multibody_joints.get_mut(ax.handle)
                && let Some(link) = mb.link_mut(id)
            {
                let jaxis = if link.joint.data.locked_axes == JointAxesMask::LOCKED_PRISMATIC_AXES {
                    JointAxis::LinX
                } else {
                    JointAxis::AngX
                };
                link.joint.data.set_motor_position(
                    jaxis,
                    target,
                    self.config.motor_stiffness,
                    self.config.motor_damping,
                );
            }
        }
        for ax in &self.axes {
            self.physics.wake_up(ax.body, true);
        }
        std::mem::swap(&mut self.previous, &mut self.contacts);
        self.contacts.clear();
        let n = self.config.substeps;
        for s in 0..n {
            // The human moves smoothly through the tick, not in one jump at its first substep
            // (a jump would hit the arm at `substeps` times the human's speed).
            let frac = (s + 1) as f64 / n as f64;
            for (slot, &(body, _)) in self.humans.iter().enumerate() {
                if !self.human_active[slot] {
                    continue;
                }
                let (from, to) = self.human_motion[slot];
                if let Some(rb) = self.physics.bodies.get_mut(body) {
                    rb.set_next_kinematic_position(Pose::from_parts(
                        from.translation.lerp(to.translation, frac),
                        from.rotation.slerp(to.rotation, frac),
                    ));
                }
            }
            self.physics.step();
            self.collect_contacts();
        }
        self.time_s += TICK_S;
        let prev = &self.previous;
        for c in &mut self.contacts {
            c.time_s = self.time_s;
            c.started = !prev.iter().any(|p| p.link == c.link && p.other == c.other);
        }
        self.read_state();
    }

    fn collect_contacts(&mut self) {
        // A pair touches during a substep if the solver exchanged an impulse across it (the
        // bodies pushed each other; rapier's speculative contacts can do so just short of
        // touching), or if an exact query at the poses after the step finds them within the
        // tolerance. The depth comes from that exact query (rapier's manifold points are
        // computed before the step and lag a moving body).
        let tolerance = self.config.contact_tolerance_m;
        for pair in self.physics.narrow_phase.contact_pairs() {
            let (Some(c1), Some(c2)) = (
                self.physics.colliders.get(pair.collider1),
                self.physics.colliders.get(pair.collider2),
            ) else {
                continue;
            };
            let dynamic = |c: &Collider| {
                c.parent()
                    .and_then(|h| self.physics.bodies.get(h))
                    .is_some_and(|b| b.is_dynamic())
            };
            if !(c1.is_enabled()
                && c2.is_enabled()
                && c1.collision_groups().test(c2.collision_groups())
                && (dynamic(c1) || dynamic(c2)))
            {
                continue;
            }
            let exact = rapier3d_f64::parry::query::contact(
                c1.position(),
                c1.shape(),
                c2.position(),
                c2.shape(),
                tolerance,
            )
            .ok()
            .flatten();
            let pushed = pair.has_any_active_contact() && pair.total_impulse_magnitude() > 0.0;
            let deepest_dist = match exact {
                Some(c) => c.dist,
                None if pushed => 0.0,
                None => continue,
            };
            let tag = |h: ColliderHandle| {
                self.physics
                    .colliders
                    .get(h)
                    .and_then(|c| decode(c.user_data))
            };
            let (Some(t1), Some(t2)) = (tag(pair.collider1), tag(pair.collider2)) else {
                continue;
            };
            let (link, other) = match (t1, t2) {
                (Tag::Link(i), Tag::Link(j)) => (i.min(j), ContactOther::Link(i.max(j))),
                (Tag::Link(i), Tag::Table) | (Tag::Table, Tag::Link(i)) => (i, ContactOther::Table),
                (Tag::Link(i), Tag::Human(h)) | (Tag::Human(h), Tag::Link(i)) => {
                    (i, ContactOther::Human(h))
                }
                _ => continue,
            };
            let depth = (-deepest_dist).max(0.0);
            match self
                .contacts
                .iter_mut()
                .find(|c| c.link == link && c.other == other)
            {
                Some(c) => c.depth_m = c.depth_m.max(depth),
                None => self.contacts.push(ContactEvent {
                    time_s: self.time_s,
                    link,
                    other,
                    depth_m: depth,
                    started: false,
                }),
            }
        }
    }

    fn read_state(&mut self) {
        for (q, ax) in self.q.iter_mut().zip(&self.axes) {
            if let Some((mb, id)) = self.physics.multibody_joints.get(ax.handle)
                && let Some(link) = mb.link(id)
            {
                let coords = link.joint().coords();
                *q = if link.joint().data.locked_axes == JointAxesMask::LOCKED_PRISMATIC_AXES {
                    coords[0]
                } else {
                    coords[3]
                };
            }
        }
        for (out, (h, body_T_link)) in self.link_poses.iter_mut().zip(&self.link_bodies) {
            if let Some(rb) = self.physics.bodies.get(*h) {
                *out = iso(rb.position()) * body_T_link;
            }
        }
    }

    /// Joint coordinates read from the multibody (rad or m), in the model's order.
    pub fn q(&self) -> &[f64] {
        &self.q
    }

    /// Joint velocities read from the multibody (rad/s or m/s), written into `out`.
    pub fn qd(&self, out: &mut [f64]) {
        for (o, ax) in out.iter_mut().zip(&self.axes) {
            if let Some((mb, id)) = self.physics.multibody_joints.get(ax.handle)
                && let Some(link) = mb.link(id)
            {
                *o = mb.joint_velocity(link).get(0).copied().unwrap_or(0.0);
            }
        }
    }

    /// `base_T_link` of every model link (index as in [`RobotModel::links`]).
    pub fn link_poses(&self) -> &[Isometry3<f64>] {
        &self.link_poses
    }

    /// The contacts of the last tick, one per (link, other) pair, deepest penetration over the
    /// substeps; `started` marks those that were not in contact the tick before.
    pub fn contacts(&self) -> &[ContactEvent] {
        &self.contacts
    }

    /// Simulated time (s): 1 ms per [`Self::step`].
    pub fn time_s(&self) -> f64 {
        self.time_s
    }
}

fn glam_mat(m: &Matrix3<f64>) -> rapier3d_f64::math::Matrix {
    rapier3d_f64::math::Matrix::from_cols(
        Vector::new(m[(0, 0)], m[(1, 0)], m[(2, 0)]),
        Vector::new(m[(0, 1)], m[(1, 1)], m[(2, 1)]),
        Vector::new(m[(0, 2)], m[(1, 2)], m[(2, 2)]),
    )
}
