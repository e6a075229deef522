//! Forward kinematics and geometric Jacobians of a [`RobotModel`], in a reusable workspace.
//!
//! [`Kinematics`] is the mutable half of the model/data split: it is sized once from the model
//! and then filled by [`Kinematics::forward`] (the pose of every link) and
//! [`Kinematics::tip_jacobian`] / [`Kinematics::point_jacobian`], none of which allocates.
//!
//! Jacobian convention (everywhere in uvs): a 6 × dof matrix whose rows 0–2 are the linear
//! velocity of the chosen point and rows 3–5 the angular velocity of its link, both expressed in
//! the base frame, so that `[v; ω] = J · q̇`. (Pinocchio calls this `LOCAL_WORLD_ALIGNED`.)

use crate::robot::{JointKind, RobotModel};
use nalgebra::{
    Isometry3, Matrix6, Matrix6xX, Point3, Translation3, UnitQuaternion, Vector3, Vector6,
};
use thiserror::Error;

/// Bad input to a kinematics function.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum KinematicsError {
    /// `q` has the wrong length.
    #[error("q has {got} coordinates, the model has {expected}")]
    WrongLength {
        /// Length given.
        got: usize,
        /// The model's dof.
        expected: usize,
    },
    /// A coordinate is NaN or infinite.
    #[error("q[{index}] = {value} is not finite")]
    NonFinite {
        /// Offending coordinate.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// A link index past the chain.
    #[error("link index {index} out of range (the chain has {links} links)")]
    NoSuchLink {
        /// Index given.
        index: usize,
        /// Number of links.
        links: usize,
    },
    /// An output buffer of the wrong shape.
    #[error("output has {got} columns, the model has {expected} coordinates")]
    WrongOutputShape {
        /// Columns given.
        got: usize,
        /// The model's dof.
        expected: usize,
    },
}

/// Check that `q` fits `model` and is finite.
pub fn check_q(model: &RobotModel, q: &[f64]) -> Result<(), KinematicsError> {
    if q.len() != model.dof() {
        return Err(KinematicsError::WrongLength {
            got: q.len(),
            expected: model.dof(),
        });
    }
    match q.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(KinematicsError::NonFinite {
            index,
            value: q[index],
        }),
        None => Ok(()),
    }
}

/// Workspace of forward kinematics: link poses and the tip Jacobian for one model.
#[derive(Debug, Clone)]
pub struct Kinematics {
    /// `base_T_link` for every link of the chain, filled by [`Kinematics::forward`].
    link_poses: Vec<Isometry3<f64>>,
    tip_jacobian: Matrix6xX<f64>,
}

impl Kinematics {
    /// A workspace sized for `model` (the only allocation).
    pub fn new(model: &RobotModel) -> Self {
        Self {
            link_poses: vec![Isometry3::identity(); model.links().len()],
            tip_jacobian: Matrix6xX::zeros(model.dof()),
        }
    }

    /// Compute `base_T_link` for every link at configuration `q`. Allocation-free.
    pub fn forward(&mut self, model: &RobotModel, q: &[f64]) -> Result<(), KinematicsError> {
        check_q(model, q)?;
        self.forward_unchecked(model, q);
        Ok(())
    }

    /// [`Self::forward`] without the input checks, for callers that validated `q` already.
    /// A `q` of the wrong length gives wrong poses, never a panic.
    pub fn forward_unchecked(&mut self, model: &RobotModel, q: &[f64]) {
        let mut pose = Isometry3::identity();
        if let Some(first) = self.link_poses.first_mut() {
            *first = pose;
        }
        for (joint, out) in model
            .joints()
            .iter()
            .zip(self.link_poses.iter_mut().skip(1))
        {
            pose *= joint.origin;
            let coord = joint.q_index.and_then(|k| q.get(k)).copied().unwrap_or(0.0);
            match joint.kind {
                JointKind::Revolute => {
                    pose.rotation *= UnitQuaternion::from_axis_angle(&joint.axis, coord);
                }
                JointKind::Prismatic => {
                    pose.translation.vector += pose.rotation * (joint.axis.into_inner() * coord);
                }
                JointKind::Fixed => {}
            }
            *out = pose;
        }
    }

    /// `base_T_link` of every link (after [`Self::forward`]); index 0 is the base.
    pub fn link_poses(&self) -> &[Isometry3<f64>] {
        &self.link_poses
    }

    /// `base_T_tip` (after [`Self::forward`]).
    pub fn tip_pose(&self) -> &Isometry3<f64> {
        // link_poses is never empty: a model has at least its base link.
        &self.link_poses[self.link_poses.len() - 1]
    }

    /// Geometric Jacobian of the tip origin (after [`Self::forward`]); see the module docs for
    /// the convention. Allocation-free.
    pub fn tip_jacobian(&mut self, model: &RobotModel) -> &Matrix6xX<f64> {
        let tip = self.link_poses.len() - 1;
        let p = self.tip_pose().translation.vector;
        fill_jacobian(model, &self.link_poses, tip, &p, &mut self.tip_jacobian);
        &self.tip_jacobian
    }

    /// Geometric Jacobian of a point fixed to link `link` (given in that link's frame, m),
    /// written into `out` (6 × dof). Columns of joints that do not move the link are zero.
    /// Allocation-free. Needs [`Self::forward`] first.
    pub fn point_jacobian(
        &self,
        model: &RobotModel,
        link: usize,
        p_link: &Vector3<f64>,
        out: &mut Matrix6xX<f64>,
    ) -> Result<(), KinematicsError> {
        if link >= self.link_poses.len() {
            return Err(KinematicsError::NoSuchLink {
                index: link,
                links: self.link_poses.len(),
            });
        }
        if out.ncols() != model.dof() {
            return Err(KinematicsError::WrongOutputShape {
                got: out.ncols(),
                expected: model.dof(),
            });
        }
        let p_base = (self.link_poses[link] * Point3::from(*p_link)).coords;
        fill_jacobian(model, &self.link_poses, link, &p_base, out);
        Ok(())
    }
}

/// Columns for the joints above `link`: revolute `[z × (p − o); z]`, prismatic `[z; 0]`,
/// with `z` the joint axis and `o` the joint origin in the base frame.
fn fill_jacobian(
    model: &RobotModel,
    link_poses: &[Isometry3<f64>],
    link: usize,
    p_base: &Vector3<f64>,
    out: &mut Matrix6xX<f64>,
) {
    out.fill(0.0);
    // Joint i moves link i + 1; the joint frame's axis and origin are those of the child
    // link frame, since the joint's own motion leaves both unchanged.
    for (i, joint) in model.joints().iter().enumerate().take(link) {
        let Some(k) = joint.q_index else { continue };
        if k >= out.ncols() {
            continue;
        }
        let Some(child) = link_poses.get(i + 1) else {
            break;
        };
        let z = child.rotation * joint.axis.into_inner();
        let mut col = out.column_mut(k);
        match joint.kind {
            JointKind::Revolute => {
                let v = z.cross(&(p_base - child.translation.vector));
                col.fixed_rows_mut::<3>(0).copy_from(&v);
                col.fixed_rows_mut::<3>(3).copy_from(&z);
            }
            JointKind::Prismatic => col.fixed_rows_mut::<3>(0).copy_from(&z),
            JointKind::Fixed => {}
        }
    }
}

/// A point in a link frame moved to the base frame by a pose (convenience).
pub fn transform_point(base_T_link: &Isometry3<f64>, p_link: &Vector3<f64>) -> Vector3<f64> {
    (base_T_link * Point3::from(*p_link)).coords
}

/// Pose from a translation and a unit quaternion (convenience for callers and tests).
pub fn pose(translation: Vector3<f64>, rotation: UnitQuaternion<f64>) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::from(translation), rotation)
}

/// The smallest singular value σ of a tip Jacobian (6 × n, n ≥ 6; this module's convention:
/// linear rows in m/rad, angular rows in rad/rad) and its left singular vector `u`, from the
/// eigen-decomposition of the 6 × 6 `J·Jᵀ` (stack-allocated). σ = 0 exactly where the arm
/// cannot move its tip in some direction: the stretched elbow, the aligned wrist, the wrist
/// centre on the first axis. `None` for n < 6 (σ of `J·Jᵀ` is then always 0) or a Jacobian
/// that is not finite.
pub fn smallest_singular_value(jac: &Matrix6xX<f64>) -> Option<(f64, Vector6<f64>)> {
    if jac.ncols() < 6 || !jac.iter().all(|v| v.is_finite()) {
        return None;
    }
    // Column by column: `jac.transpose()` would be a heap matrix.
    let mut jjt = Matrix6::<f64>::zeros();
    for col in jac.column_iter() {
        jjt.ger(1.0, &col, &col, 1.0);
    }
    let eig = jjt.symmetric_eigen();
    let (k, lambda) = eig
        .eigenvalues
        .iter()
        .copied()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(&b.1))?;
    Some((
        lambda.max(0.0).sqrt(),
        eig.eigenvectors.column(k).into_owned(),
    ))
}

/// The gradient `∂σ/∂q` (per coordinate) of the smallest singular value of the tip Jacobian
/// `jac` (σ and `u` from [`smallest_singular_value`]) into `grad`, with `v` (length n) as
/// scratch; allocation-free. `∂σ/∂q_k = uᵀ·(∂J/∂q_k)·v`, `v = Jᵀu/σ` (the right singular
/// vector), and the Jacobian's own derivative is exact for revolute and prismatic joints alike
/// from its columns `J_i = [w_i; z_i]` (linear, angular): `∂J_i/∂q_k = [z_k × w_i; z_k × z_i]`
/// for `k ≤ i`, `[z_i × w_k; 0]` for `k > i`. Where σ is repeated the gradient is that of
/// one branch. Does nothing to `grad` when σ is 0 or the lengths do not match.
pub fn smallest_singular_value_gradient(
    jac: &Matrix6xX<f64>,
    sigma: f64,
    u: &Vector6<f64>,
    v: &mut [f64],
    grad: &mut [f64],
) {
    let n = jac.ncols();
    if sigma <= 0.0 || v.len() != n || grad.len() != n {
        return;
    }
    for (vi, col) in v.iter_mut().zip(jac.column_iter()) {
        *vi = col.dot(u) / sigma;
    }
    let uv: Vector3<f64> = u.fixed_rows::<3>(0).into_owned();
    let uw: Vector3<f64> = u.fixed_rows::<3>(3).into_owned();
    let w = |i: usize| -> Vector3<f64> { jac.fixed_view::<3, 1>(0, i).into_owned() };
    let z = |i: usize| -> Vector3<f64> { jac.fixed_view::<3, 1>(3, i).into_owned() };
    for (k, g) in grad.iter_mut().enumerate() {
        let (wk, zk) = (w(k), z(k));
        let mut sum = 0.0;
        for (i, vi) in v.iter().enumerate() {
            sum += vi
                * if k <= i {
                    uv.dot(&zk.cross(&w(i))) + uw.dot(&zk.cross(&z(i)))
                } else {
                    uv.dot(&z(i).cross(&wk))
                };
        }
        *g = sum;
    }
}
