//! The immutable robot model: a serial chain read from URDF text.
//!
//! A [`RobotModel`] holds what never changes while the robot runs: the chain of joints from a base
//! link to a tip link (fixed joints included, so every link of the chain has a pose), each joint's
//! placement in its parent link, axis, limits, and each link's mass and collision capsules. The
//! mutable results of an algorithm live in a workspace such as [`crate::kinematics::Kinematics`].
//!
//! Reading the file is the caller's job (uvs-core does no I/O): [`RobotModel::from_urdf_str`] takes
//! the text and the name of its source, and every error names that source and the joint or link.

use nalgebra::{Isometry3, Matrix3, Translation3, Unit, UnitQuaternion, Vector3};
use std::collections::HashMap;
use thiserror::Error;

/// The TX90 description shipped with uvs (`data/robots/tx90.urdf`).
pub const TX90_URDF: &str = include_str!("../../../data/robots/tx90.urdf");

/// Why a URDF could not become a [`RobotModel`]. Every variant names the source (file name or
/// whatever the caller passed) and the offending joint or link.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum RobotError {
    /// The text is not a URDF the parser understands (malformed XML, missing attribute…).
    #[error("{source_name}: not a valid URDF: {reason}")]
    Parse {
        /// Source the text came from.
        source_name: String,
        /// The parser's explanation.
        reason: String,
    },
    /// A link named as base or tip does not exist.
    #[error("{source_name}: no link named '{link}' (links: {available})")]
    NoSuchLink {
        /// Source the text came from.
        source_name: String,
        /// The missing link.
        link: String,
        /// Comma-separated list of the links that exist.
        available: String,
    },
    /// The tip cannot be reached from the base by following joints from parent to child.
    #[error("{source_name}: tip link '{tip}' is not reachable from base link '{base}'")]
    TipNotReachable {
        /// Source the text came from.
        source_name: String,
        /// Base link.
        base: String,
        /// Tip link.
        tip: String,
    },
    /// No tip was given and the tree below the base branches, so the chain is ambiguous.
    #[error(
        "{source_name}: the tree branches at link '{link}'; choose a tip link among: {candidates}"
    )]
    AmbiguousTip {
        /// Source the text came from.
        source_name: String,
        /// First link (from the base) with more than one child.
        link: String,
        /// Comma-separated leaf links below the base.
        candidates: String,
    },
    /// No base was given and the URDF has several root links.
    #[error("{source_name}: several root links ({roots}); choose a base link")]
    AmbiguousBase {
        /// Source the text came from.
        source_name: String,
        /// Comma-separated root links.
        roots: String,
    },
    /// The joint graph is not a tree (a link with two parents, or no root at all).
    #[error("{source_name}: not a tree: {reason}")]
    NotATree {
        /// Source the text came from.
        source_name: String,
        /// What is wrong.
        reason: String,
    },
    /// A joint's axis is zero or not finite.
    #[error(
        "{source_name}: joint '{joint}' has an invalid axis {axis:?} (must be finite and non-zero)"
    )]
    BadAxis {
        /// Source the text came from.
        source_name: String,
        /// Offending joint.
        joint: String,
        /// The axis as written.
        axis: [f64; 3],
    },
    /// A joint's limits are not usable.
    #[error("{source_name}: joint '{joint}' has invalid limits: {reason}")]
    BadLimits {
        /// Source the text came from.
        source_name: String,
        /// Offending joint.
        joint: String,
        /// What is wrong (e.g. "lower 1.2 > upper 0.5").
        reason: String,
    },
    /// A number in a joint's origin is not finite.
    #[error("{source_name}: joint '{joint}' has a non-finite origin")]
    BadOrigin {
        /// Source the text came from.
        source_name: String,
        /// Offending joint.
        joint: String,
    },
    /// A joint type uvs does not support on a serial chain (floating, planar, spherical, mimic).
    #[error("{source_name}: joint '{joint}' is of unsupported type {kind}")]
    UnsupportedJoint {
        /// Source the text came from.
        source_name: String,
        /// Offending joint.
        joint: String,
        /// Its type.
        kind: String,
    },
    /// A link's collision geometry is not usable: a negative, zero-size or non-finite
    /// dimension, or a non-finite placement. Refused rather than skipped: a link left out of the
    /// distance checks is a link uvs could not keep away from anything.
    #[error("{source_name}: link '{link}' has invalid collision geometry: {reason}")]
    BadGeometry {
        /// Source the text came from.
        source_name: String,
        /// Offending link.
        link: String,
        /// What is wrong, with the value (e.g. "cylinder radius -0.05 m: must be positive and finite").
        reason: String,
    },
    /// The chain from base to tip has no moving joint.
    #[error("{source_name}: the chain from '{base}' to '{tip}' has no moving joint")]
    NoMovingJoint {
        /// Source the text came from.
        source_name: String,
        /// Base link.
        base: String,
        /// Tip link.
        tip: String,
    },
}

/// How a joint moves its child link relative to its parent.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation about the axis (URDF `revolute` and `continuous`), coordinate in rad.
    Revolute,
    /// Translation along the axis (URDF `prismatic`), coordinate in m.
    Prismatic,
    /// No motion (URDF `fixed`); has no coordinate.
    Fixed,
}

/// Limits of one moving joint, in the joint's unit (rad or m, per s, N·m or N).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointLimits {
    /// Lowest position; `-inf` for a continuous joint.
    pub lower: f64,
    /// Highest position; `+inf` for a continuous joint.
    pub upper: f64,
    /// Largest speed (> 0). A URDF velocity of 0 means "not given" and becomes `+inf`.
    pub velocity: f64,
    /// Largest effort (≥ 0); 0 if not given.
    pub effort: f64,
}

/// One URDF joint on the chain (fixed joints included).
#[derive(Debug, Clone)]
pub struct Joint {
    /// The joint's name in the URDF.
    pub name: String,
    /// How it moves.
    pub kind: JointKind,
    /// `parent_T_joint`: the joint frame in the parent link's frame at zero coordinate
    /// (URDF `<origin>`). The child link's frame is the joint frame moved by the coordinate.
    pub origin: Isometry3<f64>,
    /// Unit axis in the joint frame (URDF `<axis>`, normalised).
    pub axis: Unit<Vector3<f64>>,
    /// Index of this joint's coordinate in `q`, `None` for a fixed joint.
    pub q_index: Option<usize>,
    /// Limits (meaningful for moving joints only).
    pub limits: JointLimits,
}

/// A capsule: the points within `radius` of the segment `a`–`b`, in its link's frame (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Capsule {
    /// One end of the segment, in the link frame (m).
    pub a: Vector3<f64>,
    /// The other end, in the link frame (m).
    pub b: Vector3<f64>,
    /// Radius (m).
    pub radius: f64,
}

/// The most capsules [`Capsule::fit_mesh`] fits to one mesh.
pub const MAX_CAPSULES_PER_MESH: usize = 3;

/// A capsule's volume (m³).
fn capsule_volume(c: &Capsule) -> f64 {
    let r = c.radius;
    std::f64::consts::PI * r * r * ((c.b - c.a).norm() + 4.0 / 3.0 * r)
}

impl Capsule {
    /// A capsule that contains every point of `points` (a mesh's vertices): of the capsules
    /// along each principal axis of the points and along the frame's x, y and z (a housing
    /// about a joint axis), the one of least volume. Along an axis, the radius is the points'
    /// largest distance from it and the ends are pulled in as far as the end spheres still
    /// hold every point. `None` for no points or a point that is not finite.
    pub fn enclosing(points: &[Vector3<f64>]) -> Option<Self> {
        if points.is_empty() || !points.iter().all(|p| p.iter().all(|v| v.is_finite())) {
            return None;
        }
        let n = points.len() as f64;
        let centre = points.iter().sum::<Vector3<f64>>() / n;
        let scatter = points
            .iter()
            .map(|p| (p - centre) * (p - centre).transpose())
            .sum::<Matrix3<f64>>();
        let eig = scatter.symmetric_eigen();
        (0..3)
            .map(|k| eig.eigenvectors.column(k).into_owned())
            .chain([Vector3::x(), Vector3::y(), Vector3::z()])
            .filter(|axis| axis.norm() > 0.0)
            .map(|axis| Self::enclosing_along(points, &centre, &axis.normalize()))
            .min_by(|a, b| capsule_volume(a).total_cmp(&capsule_volume(b)))
    }

    /// The capsule along the unit `axis` through `centre` that holds every point.
    fn enclosing_along(
        points: &[Vector3<f64>],
        centre: &Vector3<f64>,
        axis: &Vector3<f64>,
    ) -> Self {
        // Axial coordinate and distance from the axis of every point.
        let along = |p: &Vector3<f64>| (p - centre).dot(axis);
        let off = |p: &Vector3<f64>| ((p - centre) - axis * along(p)).norm();
        let radius = points.iter().map(off).fold(0.0, f64::max);
        // Point i is inside when its axial coordinate lies within the segment stretched by
        // the end sphere's half-chord at its distance: lo ≤ t_i + s_i, hi ≥ t_i − s_i.
        let chord = |p: &Vector3<f64>| (radius * radius - off(p).powi(2)).max(0.0).sqrt();
        let lo = points
            .iter()
            .map(|p| along(p) + chord(p))
            .fold(f64::INFINITY, f64::min);
        let hi = points
            .iter()
            .map(|p| along(p) - chord(p))
            .fold(f64::NEG_INFINITY, f64::max);
        if lo <= hi {
            return Self {
                a: centre + axis * lo,
                b: centre + axis * hi,
                radius,
            };
        }
        // Short and wide: a sphere about the middle of the points' extent.
        let mid = centre + axis * (0.5 * (lo + hi));
        let radius = points.iter().map(|p| (p - mid).norm()).fold(0.0, f64::max);
        Self {
            a: mid,
            b: mid,
            radius,
        }
    }

    /// Up to `max_capsules` capsules whose union contains the surface of the triangle mesh
    /// (`vertices`, `triangles` as vertex indices): one capsule about every vertex
    /// ([`Self::enclosing`]), or the mesh cut into 2, 3, … slabs across its principal axis,
    /// each triangle going whole into the slab of its centroid and each slab getting the
    /// capsule that holds its triangles' vertices (so every triangle lies in one convex
    /// capsule). The cut with the least volume wins, each extra capsule counted 15 % dearer.
    /// A link's housing at a joint and its tube then get capsules of their own, instead of
    /// one fat capsule round both (a UR5's upper arm: one capsule of radius 0.100 m reached
    /// 11 mm into the table at its shoulder; its fitted capsules keep clear).
    /// Vertices no triangle uses go by their own position. `None` for no vertices, a vertex
    /// that is not finite, or a triangle that names a vertex that is not there.
    pub fn fit_mesh(
        vertices: &[Vector3<f64>],
        triangles: &[[usize; 3]],
        max_capsules: usize,
    ) -> Option<Vec<Self>> {
        let whole = Self::enclosing(vertices)?;
        if triangles.iter().flatten().any(|&i| i >= vertices.len()) {
            return None;
        }
        let length = (whole.b - whole.a).norm();
        // A bare point cloud has no surface to cut: only one convex capsule is sure to hold it.
        if max_capsules <= 1 || length <= 0.0 || triangles.is_empty() {
            return Some(vec![whole]);
        }
        let axis = (whole.b - whole.a) / length;
        let along = |p: &Vector3<f64>| (p - whole.a).dot(&axis);
        let (lo, hi) = vertices
            .iter()
            .map(along)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), t| {
                (lo.min(t), hi.max(t))
            });
        let mut used = vec![false; vertices.len()];
        for &i in triangles.iter().flatten() {
            used[i] = true;
        }
        // Each extra capsule must save 15 % of the volume to be worth its distance queries.
        let cost = |capsules: &[Self]| {
            capsules.iter().map(capsule_volume).sum::<f64>() * 1.15f64.powi(capsules.len() as i32)
        };
        let mut best = vec![whole];
        for slabs in 2..=max_capsules {
            let slab_of = |t: f64| {
                let s = ((t - lo) / (hi - lo) * slabs as f64).floor();
                (s.max(0.0) as usize).min(slabs - 1)
            };
            let mut groups = vec![Vec::new(); slabs];
            for tri in triangles {
                let t = tri.map(|i| vertices[i]);
                let centroid = (t[0] + t[1] + t[2]) / 3.0;
                groups[slab_of(along(&centroid))].extend_from_slice(&t);
            }
            for (v, _) in vertices.iter().zip(&used).filter(|(_, u)| !**u) {
                groups[slab_of(along(v))].push(*v);
            }
            let capsules: Vec<Self> = groups
                .iter()
                .filter(|g| !g.is_empty())
                .filter_map(|g| Self::enclosing(g))
                .collect();
            if cost(&capsules) < cost(&best) {
                best = capsules;
            }
        }
        Some(best)
    }
}

/// A collision mesh, as a [`MeshSource`] hands it to [`RobotModel::from_urdf_str_with_meshes`]:
/// in the mesh file's own units and frame (the URDF's `scale` and `origin` are applied by the
/// model).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Mesh {
    /// The vertices (mesh units).
    pub vertices: Vec<Vector3<f64>>,
    /// The triangles, as indices into `vertices`; empty for a bare point cloud (then one
    /// capsule holds every vertex).
    pub triangles: Vec<[usize; 3]>,
}

/// Reads the collision meshes a URDF names (`uvs-core` does no I/O: the caller resolves
/// `package://` and relative paths and reads the file): `Ok(Some(mesh))`, `Ok(None)` to
/// skip a mesh it cannot read (a format it does not know; counted in [`Link::skipped_meshes`]),
/// or `Err(reason)` for a file that should be there and is not.
pub type MeshSource<'a> = dyn FnMut(&str) -> Result<Option<Mesh>, String> + 'a;

/// One link of the chain.
#[derive(Debug, Clone)]
pub struct Link {
    /// The link's name in the URDF.
    pub name: String,
    /// Mass (kg), 0 if the URDF gives none.
    pub mass: f64,
    /// Centre of mass in the link frame (m).
    pub com: Vector3<f64>,
    /// Inertia tensor about the centre of mass, in the link frame's axes (kg·m²).
    pub inertia: Matrix3<f64>,
    /// Collision geometry as capsules in the link frame. A URDF `<capsule>` is itself; a
    /// `<cylinder>` becomes the capsule of the same axis, radius and segment length (which
    /// contains it); a `<sphere>` a capsule of zero length; a `<box>` the capsule along its longest
    /// side that contains it; a `<mesh>` up to [`MAX_CAPSULES_PER_MESH`] capsules that contain
    /// its surface ([`Capsule::fit_mesh`]), where the model was built with a [`MeshSource`]
    /// that read it.
    pub capsules: Vec<Capsule>,
    /// Of those, the capsules fitted to meshes.
    pub mesh_capsules: usize,
    /// Number of collision meshes that were not turned into capsules.
    pub skipped_meshes: usize,
    /// The last this many of `capsules` are a tool mounted on the link
    /// ([`RobotModel::with_tip_capsules`]); 0 for the URDF's own.
    pub tool_capsules: usize,
}

/// An immutable serial-chain robot model.
///
/// `links[0]` is the base; joint `i` (`joints[i]`) connects `links[i]` (parent) to `links[i + 1]`
/// (child); the last link is the tip. Moving joints own one coordinate each, in chain order.
#[derive(Debug, Clone)]
pub struct RobotModel {
    name: String,
    links: Vec<Link>,
    joints: Vec<Joint>,
    /// `moving[k]` = index in `joints` of the joint that owns coordinate `k`.
    moving: Vec<usize>,
    lower: Vec<f64>,
    upper: Vec<f64>,
    velocity: Vec<f64>,
}

fn pose_of(origin: &urdf_rs::Pose) -> Isometry3<f64> {
    let xyz = origin.xyz.0;
    let rpy = origin.rpy.0;
    Isometry3::from_parts(
        Translation3::new(xyz[0], xyz[1], xyz[2]),
        UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]),
    )
}

fn finite_pose(origin: &urdf_rs::Pose) -> bool {
    origin
        .xyz
        .0
        .iter()
        .chain(origin.rpy.0.iter())
        .all(|v| v.is_finite())
}

/// The capsules of a link's collision elements, how many came from meshes, and the number of
/// meshes skipped.
///
/// # Errors
/// A dimension that is negative, non-finite, or a zero radius (a `<box>` may be flat in one
/// direction, not in two), a non-finite placement or mesh scale, a mesh the source could not
/// read or without vertices: the reason names the element and value.
fn capsules_of(
    link: &urdf_rs::Link,
    meshes: &mut MeshSource<'_>,
) -> Result<(Vec<Capsule>, usize, usize), String> {
    let mut capsules = Vec::new();
    let (mut skipped, mut from_meshes) = (0, 0);
    let dimension = |what: &str, value: f64, zero_ok: bool| {
        if value.is_finite() && (value > 0.0 || (zero_ok && value == 0.0)) {
            Ok(())
        } else {
            let expected = if zero_ok { ">= 0" } else { "> 0" };
            Err(format!("{what} {value} m: must be finite and {expected}"))
        }
    };
    for (k, c) in link.collision.iter().enumerate() {
        if !finite_pose(&c.origin) {
            return Err(format!("collision {k}: non-finite origin"));
        }
        let placement = pose_of(&c.origin);
        let element = |name: &str| format!("collision {k} {name}");
        // (half length along the local axis, radius, axis in the geometry's frame)
        let (half, radius, axis) = match &c.geometry {
            urdf_rs::Geometry::Capsule { radius, length }
            | urdf_rs::Geometry::Cylinder { radius, length } => {
                let kind = if matches!(c.geometry, urdf_rs::Geometry::Capsule { .. }) {
                    "capsule"
                } else {
                    "cylinder"
                };
                dimension(&element(&format!("{kind} radius")), *radius, false)?;
                dimension(&element(&format!("{kind} length")), *length, true)?;
                (0.5 * length, *radius, Vector3::z())
            }
            urdf_rs::Geometry::Sphere { radius } => {
                dimension(&element("sphere radius"), *radius, false)?;
                (0.0, *radius, Vector3::z())
            }
            urdf_rs::Geometry::Box { size } => {
                for (axis, v) in ["x", "y", "z"].iter().zip(size.0) {
                    dimension(&element(&format!("box size {axis}")), v, true)?;
                }
                if size.0.iter().filter(|v| **v > 0.0).count() < 2 {
                    return Err(format!(
                        "{}: {:?} m has no extent in two directions",
                        element("box size"),
                        size.0
                    ));
                }
                let h = [0.5 * size.0[0], 0.5 * size.0[1], 0.5 * size.0[2]];
                let longest = (0..3).max_by(|&i, &j| h[i].total_cmp(&h[j])).unwrap_or(2);
                let others: f64 = (0..3).filter(|&i| i != longest).map(|i| h[i] * h[i]).sum();
                let mut axis = Vector3::zeros();
                axis[longest] = 1.0;
                (h[longest], others.sqrt(), axis)
            }
            urdf_rs::Geometry::Mesh { filename, scale } => {
                let Some(mesh) = meshes(filename)
                    .map_err(|e| format!("{}: `{filename}`: {e}", element("mesh")))?
                else {
                    skipped += 1;
                    continue;
                };
                let scale = scale.as_ref().map_or([1.0; 3], |s| s.0);
                if !scale.iter().all(|v| v.is_finite()) {
                    return Err(format!(
                        "{}: `{filename}`: non-finite scale",
                        element("mesh")
                    ));
                }
                let placed: Vec<Vector3<f64>> = mesh
                    .vertices
                    .iter()
                    .map(|v| {
                        let scaled = Vector3::new(v.x * scale[0], v.y * scale[1], v.z * scale[2]);
                        (placement * nalgebra::Point3::from(scaled)).coords
                    })
                    .collect();
                let fitted = Capsule::fit_mesh(&placed, &mesh.triangles, MAX_CAPSULES_PER_MESH)
                    .ok_or_else(|| {
                        format!(
                            "{}: `{filename}`: no vertices, one not finite, or a triangle \
                             naming a vertex that is not there",
                            element("mesh")
                        )
                    })?;
                from_meshes += fitted.len();
                capsules.extend(fitted);
                continue;
            }
        };
        capsules.push(Capsule {
            a: (placement * nalgebra::Point3::from(-axis * half)).coords,
            b: (placement * nalgebra::Point3::from(axis * half)).coords,
            radius,
        });
    }
    Ok((capsules, from_meshes, skipped))
}

fn link_of(
    link: &urdf_rs::Link,
    source_name: &str,
    meshes: &mut MeshSource<'_>,
) -> Result<Link, RobotError> {
    let inertial = &link.inertial;
    let placement = pose_of(&inertial.origin);
    let i = &inertial.inertia;
    let local = Matrix3::new(
        i.ixx, i.ixy, i.ixz, //
        i.ixy, i.iyy, i.iyz, //
        i.ixz, i.iyz, i.izz,
    );
    let r = placement.rotation.to_rotation_matrix();
    let (capsules, mesh_capsules, skipped_meshes) =
        capsules_of(link, meshes).map_err(|reason| RobotError::BadGeometry {
            source_name: source_name.to_string(),
            link: link.name.clone(),
            reason,
        })?;
    Ok(Link {
        name: link.name.clone(),
        mass: inertial.mass.value,
        com: placement.translation.vector,
        inertia: r.matrix() * local * r.matrix().transpose(),
        capsules,
        mesh_capsules,
        skipped_meshes,
        tool_capsules: 0,
    })
}

impl RobotModel {
    /// The Stäubli TX90 shipped with uvs (base `base_link`, tip `flange`).
    pub fn tx90() -> Self {
        // The embedded file is checked by this crate's tests, so this cannot fail at run time.
        #[allow(clippy::expect_used)]
        Self::from_urdf_str(TX90_URDF, "tx90.urdf", Some("base_link"), Some("flange"))
            .expect("the embedded TX90 URDF is valid")
    }

    /// Build the chain from `base` to `tip` out of URDF text.
    ///
    /// `source_name` only labels errors (pass the file name). With `base = None` the root above
    /// the tip is used (or the unique root link when no tip is given either); with `tip = None` the chain follows the only child of each link down to a
    /// leaf, and it is an error if the tree branches on the way.
    pub fn from_urdf_str(
        urdf: &str,
        source_name: &str,
        base: Option<&str>,
        tip: Option<&str>,
    ) -> Result<Self, RobotError> {
        Self::from_urdf_str_with_meshes(urdf, source_name, base, tip, &mut |_| Ok(None))
    }

    /// [`Self::from_urdf_str`], with the collision meshes read by `meshes` and each turned into
    /// capsules that contain its surface ([`Capsule::fit_mesh`]).
    ///
    /// # Errors
    /// As [`Self::from_urdf_str`], and [`RobotError::BadGeometry`] for a mesh `meshes` could
    /// not read (its reason, the link and the file named) or one without vertices.
    pub fn from_urdf_str_with_meshes(
        urdf: &str,
        source_name: &str,
        base: Option<&str>,
        tip: Option<&str>,
        meshes: &mut MeshSource<'_>,
    ) -> Result<Self, RobotError> {
        let src = || source_name.to_string();
        let robot = urdf_rs::read_from_string(urdf).map_err(|e| RobotError::Parse {
            source_name: src(),
            reason: e.to_string(),
        })?;
        let link_names: Vec<&str> = robot.links.iter().map(|l| l.name.as_str()).collect();
        let available = || link_names.join(", ");
        let link_by_name: HashMap<&str, &urdf_rs::Link> =
            robot.links.iter().map(|l| (l.name.as_str(), l)).collect();

        // Parent joint of every child link; children of every link.
        let mut parent_joint: HashMap<&str, &urdf_rs::Joint> = HashMap::new();
        let mut children: HashMap<&str, Vec<&urdf_rs::Joint>> = HashMap::new();
        for j in &robot.joints {
            for l in [&j.parent.link, &j.child.link] {
                if !link_by_name.contains_key(l.as_str()) {
                    return Err(RobotError::NotATree {
                        source_name: src(),
                        reason: format!("joint '{}' refers to a missing link '{}'", j.name, l),
                    });
                }
            }
            if let Some(other) = parent_joint.insert(j.child.link.as_str(), j) {
                return Err(RobotError::NotATree {
                    source_name: src(),
                    reason: format!(
                        "link '{}' is the child of both '{}' and '{}'",
                        j.child.link, other.name, j.name
                    ),
                });
            }
            children.entry(j.parent.link.as_str()).or_default().push(j);
        }

        let check_link = |name: &str| -> Result<(), RobotError> {
            if link_by_name.contains_key(name) {
                Ok(())
            } else {
                Err(RobotError::NoSuchLink {
                    source_name: src(),
                    link: name.to_string(),
                    available: available(),
                })
            }
        };

        let base_name: &str = match base {
            Some(b) => {
                check_link(b)?;
                b
            }
            None if tip.is_some() => {
                // Walk up from the tip: its root is the only base that can reach it.
                let mut at = tip.unwrap_or_default();
                check_link(at)?;
                let mut steps = 0;
                while let Some(j) = parent_joint.get(at) {
                    at = j.parent.link.as_str();
                    steps += 1;
                    if steps > robot.joints.len() {
                        return Err(RobotError::NotATree {
                            source_name: src(),
                            reason: format!("a cycle of joints passes through link '{at}'"),
                        });
                    }
                }
                at
            }
            None => {
                let roots: Vec<&str> = link_names
                    .iter()
                    .copied()
                    .filter(|l| !parent_joint.contains_key(l))
                    .collect();
                match roots.as_slice() {
                    [one] => one,
                    [] => {
                        return Err(RobotError::NotATree {
                            source_name: src(),
                            reason: "no root link (the joints form a cycle)".into(),
                        });
                    }
                    many => {
                        return Err(RobotError::AmbiguousBase {
                            source_name: src(),
                            roots: many.join(", "),
                        });
                    }
                }
            }
        };

        // The joints from base to tip, in chain order.
        let mut chain: Vec<&urdf_rs::Joint> = Vec::new();
        match tip {
            Some(t) => {
                check_link(t)?;
                let mut at = t;
                while at != base_name {
                    match parent_joint.get(at) {
                        Some(j) => {
                            chain.push(j);
                            at = j.parent.link.as_str();
                        }
                        None => {
                            return Err(RobotError::TipNotReachable {
                                source_name: src(),
                                base: base_name.to_string(),
                                tip: t.to_string(),
                            });
                        }
                    }
                    if chain.len() > robot.joints.len() {
                        return Err(RobotError::NotATree {
                            source_name: src(),
                            reason: format!("a cycle of joints passes through link '{at}'"),
                        });
                    }
                }
                chain.reverse();
            }
            None => {
                let mut at = base_name;
                loop {
                    let kids = children.get(at).map(Vec::as_slice).unwrap_or(&[]);
                    match kids {
                        [] => break,
                        [j] => {
                            chain.push(j);
                            at = j.child.link.as_str();
                        }
                        _ => {
                            let mut leaves = Vec::new();
                            let mut stack = vec![base_name];
                            while let Some(l) = stack.pop() {
                                match children.get(l) {
                                    Some(ks) if !ks.is_empty() => {
                                        stack.extend(ks.iter().map(|k| k.child.link.as_str()))
                                    }
                                    _ => leaves.push(l),
                                }
                            }
                            leaves.sort_unstable();
                            return Err(RobotError::AmbiguousTip {
                                source_name: src(),
                                link: at.to_string(),
                                candidates: leaves.join(", "),
                            });
                        }
                    }
                    if chain.len() > robot.joints.len() {
                        return Err(RobotError::NotATree {
                            source_name: src(),
                            reason: format!("a cycle of joints passes through link '{at}'"),
                        });
                    }
                }
            }
        }
        let tip_name = chain.last().map_or(base_name, |j| j.child.link.as_str());

        let mut links = vec![link_of(link_by_name[base_name], source_name, meshes)?];
        let mut joints = Vec::with_capacity(chain.len());
        let mut moving = Vec::new();
        let (mut lower, mut upper, mut velocity) = (Vec::new(), Vec::new(), Vec::new());
        for j in chain {
            let joint_err = |reason: String| RobotError::BadLimits {
                source_name: src(),
                joint: j.name.clone(),
                reason,
            };
            if !finite_pose(&j.origin) {
                return Err(RobotError::BadOrigin {
                    source_name: src(),
                    joint: j.name.clone(),
                });
            }
            if j.mimic.is_some() {
                return Err(RobotError::UnsupportedJoint {
                    source_name: src(),
                    joint: j.name.clone(),
                    kind: "mimic".into(),
                });
            }
            let (kind, continuous) = match j.joint_type {
                urdf_rs::JointType::Revolute => (JointKind::Revolute, false),
                urdf_rs::JointType::Continuous => (JointKind::Revolute, true),
                urdf_rs::JointType::Prismatic => (JointKind::Prismatic, false),
                urdf_rs::JointType::Fixed => (JointKind::Fixed, false),
                ref other => {
                    return Err(RobotError::UnsupportedJoint {
                        source_name: src(),
                        joint: j.name.clone(),
                        kind: format!("{other:?}").to_lowercase(),
                    });
                }
            };
            let raw_axis = j.axis.xyz.0;
            let axis_v = Vector3::from(raw_axis);
            let axis = if kind == JointKind::Fixed {
                Vector3::z_axis()
            } else {
                let n = axis_v.norm();
                if !n.is_finite() || n < 1e-9 {
                    return Err(RobotError::BadAxis {
                        source_name: src(),
                        joint: j.name.clone(),
                        axis: raw_axis,
                    });
                }
                Unit::new_normalize(axis_v)
            };
            let l = &j.limit;
            let limits = if kind == JointKind::Fixed {
                JointLimits {
                    lower: 0.0,
                    upper: 0.0,
                    velocity: 0.0,
                    effort: 0.0,
                }
            } else {
                for (what, v) in [
                    ("lower", l.lower),
                    ("upper", l.upper),
                    ("velocity", l.velocity),
                    ("effort", l.effort),
                ] {
                    if v.is_nan() {
                        return Err(joint_err(format!("{what} is NaN")));
                    }
                }
                if l.velocity < 0.0 {
                    return Err(joint_err(format!("velocity {} < 0", l.velocity)));
                }
                if l.effort < 0.0 {
                    return Err(joint_err(format!("effort {} < 0", l.effort)));
                }
                let (lo, hi) = if continuous {
                    (f64::NEG_INFINITY, f64::INFINITY)
                } else {
                    if l.lower > l.upper {
                        return Err(joint_err(format!("lower {} > upper {}", l.lower, l.upper)));
                    }
                    (l.lower, l.upper)
                };
                JointLimits {
                    lower: lo,
                    upper: hi,
                    velocity: if l.velocity == 0.0 {
                        f64::INFINITY
                    } else {
                        l.velocity
                    },
                    effort: l.effort,
                }
            };
            let q_index = if kind == JointKind::Fixed {
                None
            } else {
                moving.push(joints.len());
                lower.push(limits.lower);
                upper.push(limits.upper);
                velocity.push(limits.velocity);
                Some(moving.len() - 1)
            };
            joints.push(Joint {
                name: j.name.clone(),
                kind,
                origin: pose_of(&j.origin),
                axis,
                q_index,
                limits,
            });
            links.push(link_of(
                link_by_name[j.child.link.as_str()],
                source_name,
                meshes,
            )?);
        }
        if moving.is_empty() {
            return Err(RobotError::NoMovingJoint {
                source_name: src(),
                base: base_name.to_string(),
                tip: tip_name.to_string(),
            });
        }
        Ok(Self {
            name: robot.name.clone(),
            links,
            joints,
            moving,
            lower,
            upper,
            velocity,
        })
    }

    /// The robot's name in the URDF.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Number of coordinates (moving joints).
    pub fn dof(&self) -> usize {
        self.moving.len()
    }

    /// Links of the chain, base first, tip last.
    pub fn links(&self) -> &[Link] {
        &self.links
    }

    /// The same model with `capsules` (in the tip link's frame) added to the tip link's
    /// collision geometry: what is mounted on the flange (a tool, a marker block) is part of the
    /// arm that must keep clear of people, the table and itself.
    ///
    /// # Errors
    /// [`RobotError::BadGeometry`] for a capsule with a non-finite point or a radius that is not
    /// positive and finite.
    pub fn with_tip_capsules(&self, capsules: &[Capsule]) -> Result<Self, RobotError> {
        let mut model = self.clone();
        let Some(tip) = model.links.last_mut() else {
            return Ok(model);
        };
        for (k, c) in capsules.iter().enumerate() {
            let finite = c.a.iter().chain(c.b.iter()).all(|v| v.is_finite());
            if !(finite && c.radius.is_finite() && c.radius > 0.0) {
                return Err(RobotError::BadGeometry {
                    source_name: model.name.clone(),
                    link: tip.name.clone(),
                    reason: format!("tool capsule {k}: {c:?} (finite ends, radius > 0)"),
                });
            }
            tip.capsules.push(*c);
            tip.tool_capsules += 1;
        }
        Ok(model)
    }

    /// Joints of the chain (fixed ones included); joint `i` moves `links[i + 1]`.
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }

    /// Index in [`Self::joints`] of the joint that owns coordinate `k`.
    pub fn moving_joint(&self, k: usize) -> Option<&Joint> {
        self.moving.get(k).map(|&i| &self.joints[i])
    }

    /// Names of the moving joints, in coordinate order.
    pub fn joint_names(&self) -> impl Iterator<Item = &str> {
        self.moving.iter().map(|&i| self.joints[i].name.as_str())
    }

    /// Index of a link by name.
    pub fn link_index(&self, name: &str) -> Option<usize> {
        self.links.iter().position(|l| l.name == name)
    }

    /// Index of the tip link (the last one).
    pub fn tip_index(&self) -> usize {
        self.links.len() - 1
    }

    /// Lower position limits, per coordinate.
    pub fn lower_limits(&self) -> &[f64] {
        &self.lower
    }

    /// Upper position limits, per coordinate.
    pub fn upper_limits(&self) -> &[f64] {
        &self.upper
    }

    /// Velocity limits (> 0, possibly `+inf`), per coordinate.
    pub fn velocity_limits(&self) -> &[f64] {
        &self.velocity
    }

    /// Whether every coordinate of `q` is finite and within its limits.
    pub fn within_limits(&self, q: &[f64]) -> bool {
        q.len() == self.dof()
            && q.iter()
                .zip(self.lower.iter().zip(&self.upper))
                .all(|(v, (lo, hi))| v.is_finite() && *v >= *lo && *v <= *hi)
    }

    /// Clamp each coordinate into its limits (in place). NaN stays NaN: check finiteness first.
    pub fn clamp_to_limits(&self, q: &mut [f64]) {
        for (v, (lo, hi)) in q.iter_mut().zip(self.lower.iter().zip(&self.upper)) {
            *v = v.clamp(*lo, *hi);
        }
    }

    /// The number of leading links whose height above the base never changes: the base and
    /// every link after it that only fixed joints and revolute joints about the vertical (the
    /// base z axis) separate from it (the TX90's base and shoulder, 2; a UR5 from `world`: 3).
    /// They stand on the table by construction, so the table is no obstacle for them. Such
    /// axes stay vertical whatever the joints before them do, so the zero configuration
    /// decides.
    pub fn height_fixed_links(&self) -> usize {
        self.height_fixed_at(&self.zero_poses())
    }

    /// `base_T_link` of every link at the zero configuration.
    fn zero_poses(&self) -> Vec<Isometry3<f64>> {
        let mut kin = crate::kinematics::Kinematics::new(self);
        kin.forward_unchecked(self, &vec![0.0; self.dof()]);
        kin.link_poses().to_vec()
    }

    /// [`Self::height_fixed_links`] from the zero-configuration `poses`.
    fn height_fixed_at(&self, poses: &[Isometry3<f64>]) -> usize {
        1 + self
            .joints
            .iter()
            .enumerate()
            .take_while(|(i, j)| match j.kind {
                JointKind::Fixed => true,
                JointKind::Revolute => {
                    let axis = poses[i + 1].rotation * j.axis.into_inner();
                    axis.z.abs() > 1.0 - 1e-9
                }
                JointKind::Prismatic => false,
            })
            .count()
    }

    /// Per collision capsule (links in chain order, each link's capsules in order): whether
    /// its distance to the table below the base is structural, so that no joint can widen it
    /// and no field or damper should push on it. True for the capsules of the links that keep
    /// their height ([`Self::height_fixed_links`]), and for a housing about the first joint
    /// that tilts: a capsule of the link that joint moves whose segment lies within its radius
    /// of the joint's axis (a UR5's shoulder housing, a few millimetres above the table it is
    /// mounted on, turns about its own axis; the tube and the elbow housing of the same link
    /// are not exempt, nor is a TX90's upper arm, whose capsule runs from the shoulder to the
    /// elbow).
    pub fn table_exempt_capsules(&self) -> Vec<bool> {
        let poses = self.zero_poses();
        let fixed = self.height_fixed_at(&poses);
        // The first tilting joint moves link `fixed`; its axis line in the base frame.
        let axis = self.joints.get(fixed - 1).and_then(|j| {
            (j.kind == JointKind::Revolute).then(|| {
                let pose = &poses[fixed];
                (pose.translation.vector, pose.rotation * j.axis.into_inner())
            })
        });
        self.links
            .iter()
            .enumerate()
            .flat_map(|(i, link)| {
                let pose = poses[i];
                link.capsules.iter().map(move |c| {
                    if i < fixed {
                        return true;
                    }
                    match axis {
                        Some((o, z)) if i == fixed => [c.a, c.b].iter().all(|p| {
                            let r = (pose * nalgebra::Point3::from(*p)).coords - o;
                            (r - z * r.dot(&z)).norm() <= c.radius
                        }),
                        _ => false,
                    }
                })
            })
            .collect()
    }

    /// An upper bound on the distance from the first moving joint to the tip (m): the sum of the
    /// joint offsets below it plus the prismatic strokes. Targets farther than this are out of
    /// reach whatever the joints do.
    pub fn reach_bound(&self) -> f64 {
        let first = self.moving.first().copied().unwrap_or(0);
        self.joints
            .iter()
            .enumerate()
            .skip(first + 1)
            .map(|(_, j)| j.origin.translation.vector.norm())
            .sum::<f64>()
            + self
                .moving
                .iter()
                .map(|&i| &self.joints[i])
                .filter(|j| j.kind == JointKind::Prismatic)
                .map(|j| j.limits.lower.abs().max(j.limits.upper.abs()))
                .sum::<f64>()
    }
}
