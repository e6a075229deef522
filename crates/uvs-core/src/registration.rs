//! Rigid registration of corresponding point pairs: the paper's SVD method, eqs. (9)–(12).
//!
//! Given pairs `(a_i, b_i)` with `b_i ≈ R·a_i + t` (eq. 9), [`rigid_transform`] returns the
//! least-squares `b_T_a = (R, t)`: it centres both sets, forms the cross-covariance
//! `M = Σ w_i (a_i − ā)(b_i − b̄)ᵀ` (eq. 10), takes its SVD `M = U S Vᵀ`, builds the rotation with a
//! reflection guard (eq. 11, corrected: see below) and sets `t = b̄ − R·ā` (eq. 12).
//!
//! **Convention.** The rotation printed as eq. (11) in the paper, `R = U diag(1, 1, det(UVᵀ)) Vᵀ`,
//! maps B onto A (it is the inverse). With `M` as in eq. (10), the rotation mapping A onto B is
//! `R = V diag(1, 1, det(VUᵀ)) Uᵀ`, and that is what this module computes; the integration tests
//! pin the convention (and show that the printed formula yields `Rᵀ`).
//!
//! **Why not nalgebra's SVD.** `Matrix3::svd` goes through an eigen-decomposition of `MᵀM`, which
//! squares the condition number: since the singular values of `M` already scale with the *square*
//! of the point spreads, a set that is merely thin (spread ratio 1e-3) loses the rotation
//! completely. The general Golub–Kahan path has a known defect when singular vectors are requested
//! (dimforge/nalgebra#1172). So the 3×3 SVD here is a small one-sided (Hestenes) Jacobi iteration
//! on the stack, which works on `M`'s columns directly and is accurate to rounding in `M`.
//!
//! **Degeneracy.** The spreads of the two centred sets are measured as singular values of the
//! (weighted) centred data, accumulated by Givens rotations into a 3×3 triangular factor, so they
//! are not squared either and stay accurate down to about `1e-15·σ₁`. A set whose second spread is
//! below [`RegistrationSettings::min_spread_ratio`] times its first (collinear or coincident
//! points) leaves the rotation about its line undetermined and is refused as
//! [`RegistrationError::Degenerate`]; coplanar sets (rank 2) determine the rotation fully and are
//! accepted. Pairs whose cross-covariance has rank < 2 although both sets are spread out (they do
//! not correspond) are refused as [`RegistrationError::RotationUndetermined`].
//!
//! **Accuracy.** Forming `M` squares the spreads, so its rounding alone would limit the rotation
//! to about `ε/(σ₂/σ₁)²` rad for a thin set (1e-4 rad near the default threshold). The SVD answer is
//! therefore polished by up to three Newton steps on the residuals themselves, which brings the
//! error down to the data's own conditioning, about `ε/(σ₂/σ₁)`. The polish corrects rounding only;
//! it never moves the answer by more than that rounding bound.
//!
//! Nothing here allocates: the inputs are borrowed slices, everything else is fixed-size.

use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};
use thiserror::Error;

/// Tuning of [`rigid_transform_with`]. Defaults live in [`Default`]; check with
/// [`RegistrationSettings::validate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RegistrationSettings {
    /// Smallest accepted ratio σ₂/σ₁ of the RMS spreads (dimensionless) of either centred point
    /// set; below it the set counts as collinear or coincident and the fit is refused as
    /// [`RegistrationError::Degenerate`]. Must be in `[1e-7, 1)`. Default `1e-6`.
    /// The floor is numerical: the singular values of `M` (eq. 10) are the *squared* spreads, so
    /// below a ratio of about 1e-7 the SVD starting point carries a rounding error of order
    /// `ε / ratio²` ≳ 0.02 rad, more than the Newton polish is allowed to correct, and a wrong
    /// rotation could get through.
    pub min_spread_ratio: f64,
}

impl Default for RegistrationSettings {
    fn default() -> Self {
        Self {
            min_spread_ratio: 1e-6,
        }
    }
}

impl RegistrationSettings {
    /// Smallest allowed [`RegistrationSettings::min_spread_ratio`] (see there for why).
    pub const MIN_SPREAD_RATIO_FLOOR: f64 = 1e-7;

    /// Checks every field; `Err(RegistrationError::InvalidSetting)` names the first bad one.
    pub fn validate(&self) -> Result<(), RegistrationError> {
        let r = self.min_spread_ratio;
        if !(Self::MIN_SPREAD_RATIO_FLOOR..1.0).contains(&r) {
            return Err(RegistrationError::InvalidSetting {
                name: "min_spread_ratio",
                value: r,
                requirement: "in [1e-7, 1)",
            });
        }
        Ok(())
    }
}

/// The result of a rigid registration.
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(non_snake_case)] // `b_T_a`: the project's transform naming (the README's Conventions).
pub struct RigidFit {
    /// Maps a point of the `a` frame to the `b` frame: `b_i ≈ b_T_a * a_i` (eq. 9). Its rotation
    /// is proper (det +1) and orthonormal to rounding.
    pub b_T_a: Isometry3<f64>,
    /// RMS residual in metres: `sqrt(Σ w_i |b_i − b_T_a·a_i|² / Σ w_i)`, with `w_i = 1` for an
    /// unweighted fit.
    pub rms_residual: f64,
    /// RMS spreads of the centred `a` set along its principal axes, in metres, descending:
    /// the square roots of the eigenvalues of `Σ w_i (a_i − ā)(a_i − ā)ᵀ / Σ w_i` (ā the weighted
    /// centroid), i.e. the singular values of the weighted centred data divided by `sqrt(Σ w_i)`.
    pub singular_values_a: Vector3<f64>,
    /// The same for the `b` set, in metres, descending.
    pub singular_values_b: Vector3<f64>,
}

impl RigidFit {
    /// The rotation part of [`RigidFit::b_T_a`] as a rotation matrix.
    pub fn rotation(&self) -> Rotation3<f64> {
        self.b_T_a.rotation.to_rotation_matrix()
    }

    /// The translation part of [`RigidFit::b_T_a`] in metres, expressed in the `b` frame.
    pub fn translation(&self) -> Vector3<f64> {
        self.b_T_a.translation.vector
    }
}

/// Why a registration could not be computed. Every variant names the offending value or index.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum RegistrationError {
    /// Fewer than three point pairs.
    #[error("too few point pairs: got {got}, need at least 3")]
    TooFewPoints {
        /// Number of pairs given.
        got: usize,
    },
    /// The two point sets have different lengths.
    #[error("point sets differ in length: a has {a} points, b has {b}")]
    LengthMismatch {
        /// Number of points in `a`.
        a: usize,
        /// Number of points in `b`.
        b: usize,
    },
    /// The weight slice does not have one weight per pair.
    #[error("got {weights} weights for {points} point pairs")]
    WeightCountMismatch {
        /// Number of weights given.
        weights: usize,
        /// Number of point pairs.
        points: usize,
    },
    /// A point has a NaN or infinite coordinate.
    #[error("point {set}[{index}] is not finite: {point:?}")]
    NonFinite {
        /// Which set: `'a'` or `'b'`.
        set: char,
        /// Index of the point in its set.
        index: usize,
        /// The offending coordinates.
        point: [f64; 3],
    },
    /// A weight is negative, NaN or infinite.
    #[error("weight {index} is {value}; weights must be finite and >= 0")]
    InvalidWeight {
        /// Index of the weight.
        index: usize,
        /// The offending value.
        value: f64,
    },
    /// Every weight is zero, so no point takes part in the fit.
    #[error(
        "all {count} weights are zero; at least three non-collinear pairs need a positive weight"
    )]
    AllWeightsZero {
        /// Number of weights given.
        count: usize,
    },
    /// A setting is out of range.
    #[error("setting {name} = {value} is invalid: must be {requirement}")]
    InvalidSetting {
        /// Name of the field.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What the field must satisfy.
        requirement: &'static str,
    },
    /// A centred point set is collinear or coincident (σ₂ < `min_spread_ratio`·σ₁ in either set),
    /// so the rotation about its line is not determined.
    #[error(
        "degenerate point sets (collinear or coincident): RMS spreads of a = {} m, of b = {} m; \
         need sigma2/sigma1 >= {min_spread_ratio:e} in both",
        fmt3(.singular_values_a),
        fmt3(.singular_values_b)
    )]
    Degenerate {
        /// RMS spreads of the centred `a` set, metres, descending (see [`RigidFit`]).
        singular_values_a: Vector3<f64>,
        /// RMS spreads of the centred `b` set, metres, descending.
        singular_values_b: Vector3<f64>,
        /// The threshold that was applied.
        min_spread_ratio: f64,
    },
    /// Both sets are spread out, but their cross-covariance `M` (eq. 10) has fewer than two
    /// significant singular values: the pairs do not correspond (e.g. mismatched order), and the
    /// rotation is not determined.
    #[error(
        "rotation undetermined: cross-covariance singular values {} (relative to the largest) have \
         fewer than two above {threshold:.1e}; are the pairs matched?",
        fmt3(.relative_cross_singular_values)
    )]
    RotationUndetermined {
        /// Singular values of `M` divided by the largest one, descending.
        relative_cross_singular_values: Vector3<f64>,
        /// The threshold that was applied (`min_spread_ratio²`).
        threshold: f64,
    },
    /// An intermediate or the result overflowed, or an iteration did not converge (only for
    /// coordinates near the limit of f64, about 1e307 m).
    #[error("numerical failure while computing the {stage}")]
    NumericalFailure {
        /// Which stage failed.
        stage: &'static str,
    },
}

/// Formats a 3-vector on one line for error messages (without allocating).
fn fmt3(v: &Vector3<f64>) -> Fmt3<'_> {
    Fmt3(v)
}

/// A 3-vector displayed as `[x, y, z]` in scientific notation.
struct Fmt3<'a>(&'a Vector3<f64>);

impl std::fmt::Display for Fmt3<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "[{:.3e}, {:.3e}, {:.3e}]", self.0.x, self.0.y, self.0.z)
    }
}

/// Least-squares rigid transform `b_T_a` with `b_i ≈ b_T_a * a_i`, all pairs weighted equally,
/// default [`RegistrationSettings`]. See the module docs for the method and conventions.
pub fn rigid_transform(
    a: &[Vector3<f64>],
    b: &[Vector3<f64>],
) -> Result<RigidFit, RegistrationError> {
    rigid_transform_with(a, b, None, &RegistrationSettings::default())
}

/// Weighted least-squares rigid transform: minimises `Σ w_i |b_i − (R a_i + t)|²` using weighted
/// centroids and the weighted `M` of eq. (10). Weights must be finite, `>= 0`, and not all zero;
/// only their ratios matter. Default [`RegistrationSettings`].
pub fn rigid_transform_weighted(
    a: &[Vector3<f64>],
    b: &[Vector3<f64>],
    weights: &[f64],
) -> Result<RigidFit, RegistrationError> {
    rigid_transform_with(a, b, Some(weights), &RegistrationSettings::default())
}

/// The general entry point: optional weights (one per pair, as in [`rigid_transform_weighted`])
/// and explicit settings. Every point must be finite, including those of weight zero. Weights are
/// used relative to the largest one; a weight below `1e-300` times the largest counts as zero.
pub fn rigid_transform_with(
    a: &[Vector3<f64>],
    b: &[Vector3<f64>],
    weights: Option<&[f64]>,
    settings: &RegistrationSettings,
) -> Result<RigidFit, RegistrationError> {
    let n = a.len();
    if b.len() != n {
        return Err(RegistrationError::LengthMismatch { a: n, b: b.len() });
    }
    if n < 3 {
        return Err(RegistrationError::TooFewPoints { got: n });
    }
    if let Some(w) = weights {
        if w.len() != n {
            return Err(RegistrationError::WeightCountMismatch {
                weights: w.len(),
                points: n,
            });
        }
    }
    settings.validate()?;
    check_finite(a, 'a')?;
    check_finite(b, 'b')?;

    // Weights are normalised by their maximum so that neither their sum nor any product below
    // can overflow: w̃_i ∈ [0, 1] and Σ w̃_i ∈ [1, n].
    let w_max = match weights {
        None => 1.0,
        Some(w) => {
            let mut max = 0.0_f64;
            for (index, &value) in w.iter().enumerate() {
                if !(value.is_finite() && value >= 0.0) {
                    return Err(RegistrationError::InvalidWeight { index, value });
                }
                max = max.max(value);
            }
            if max == 0.0 {
                return Err(RegistrationError::AllWeightsZero { count: w.len() });
            }
            max
        }
    };
    let weight = |i: usize| -> f64 {
        let w = weights
            .and_then(|w| w.get(i))
            .map_or(1.0, |&value| value / w_max);
        // Below this, products with w̃ would be subnormal and lose their precision.
        if w < MIN_RELATIVE_WEIGHT { 0.0 } else { w }
    };
    let w_sum: f64 = (0..n).map(weight).sum();

    // Weighted centroids, computed relative to the first point: exact for coincident points, and
    // a convex combination of differences, so no overflow from summing.
    let (Some(&a0), Some(&b0)) = (a.first(), b.first()) else {
        return Err(RegistrationError::TooFewPoints { got: n });
    };
    let mut a_mean = Vector3::zeros();
    let mut b_mean = Vector3::zeros();
    for (i, (pa, pb)) in a.iter().zip(b).enumerate() {
        let f = weight(i) / w_sum;
        a_mean += (pa - a0) * f;
        b_mean += (pb - b0) * f;
    }
    let a_mean = a0 + a_mean;
    let b_mean = b0 + b_mean;

    // Scales of the centred sets, so that the accumulations below work on numbers <= 1 and can
    // neither overflow nor underflow.
    let mut scale_a = 0.0_f64;
    let mut scale_b = 0.0_f64;
    for (pa, pb) in a.iter().zip(b) {
        scale_a = scale_a.max((pa - a_mean).amax());
        scale_b = scale_b.max((pb - b_mean).amax());
    }
    if !(scale_a.is_finite() && scale_b.is_finite()) {
        return Err(RegistrationError::NumericalFailure {
            stage: "centred points",
        });
    }
    let inv = |s: f64| if s > 0.0 { 1.0 / s } else { 0.0 };
    let (inv_a, inv_b) = (inv(scale_a), inv(scale_b));

    // One pass: eq. (10)'s M (scaled), and the triangular factors of the weighted centred data.
    let mut m = Matrix3::zeros();
    let mut tri_a = Matrix3::zeros();
    let mut tri_b = Matrix3::zeros();
    for (i, (pa, pb)) in a.iter().zip(b).enumerate() {
        let w = weight(i);
        let da = (pa - a_mean) * inv_a;
        let db = (pb - b_mean) * inv_b;
        m += (da * w) * db.transpose();
        let sw = w.sqrt();
        givens_add_row(&mut tri_a, da * sw);
        givens_add_row(&mut tri_b, db * sw);
    }

    // Spreads (reported in metres) and their ratio σ₂/σ₁ (taken before rescaling, on numbers of
    // order one, so that the test cannot underflow).
    let spread = |tri: &Matrix3<f64>, scale: f64| -> Option<(Vector3<f64>, f64)> {
        let s = Svd3::new(tri)?.singular_values;
        let ratio = if s.x > 0.0 { s.y / s.x } else { 0.0 };
        Some((s * (scale / w_sum.sqrt()), ratio))
    };
    let (Some((singular_values_a, ratio_a)), Some((singular_values_b, ratio_b))) =
        (spread(&tri_a, scale_a), spread(&tri_b, scale_b))
    else {
        return Err(RegistrationError::NumericalFailure {
            stage: "point-set spreads",
        });
    };
    let min_ratio = settings.min_spread_ratio;
    if !(ratio_a >= min_ratio && ratio_b >= min_ratio) {
        return Err(RegistrationError::Degenerate {
            singular_values_a,
            singular_values_b,
            min_spread_ratio: min_ratio,
        });
    }

    let Some(svd) = Svd3::new(&m) else {
        return Err(RegistrationError::NumericalFailure {
            stage: "SVD of the cross-covariance",
        });
    };
    let s = svd.singular_values;
    // For exact data the singular values of M are the squared spreads of a (times Σw), so a
    // ratio below min_spread_ratio² can only come from pairs that do not correspond.
    let threshold = min_ratio * min_ratio;
    let relative = if s.x > 0.0 { s / s.x } else { s };
    if !(s.x > 0.0 && relative.y > threshold) {
        return Err(RegistrationError::RotationUndetermined {
            relative_cross_singular_values: relative,
            threshold,
        });
    }

    // eq. (11) corrected: R = V diag(1, 1, det(VUᵀ)) Uᵀ (the printed U diag(1, 1, det(UVᵀ)) Vᵀ is
    // the inverse, mapping B onto A). Written as v₁u₁ᵀ + v₂u₂ᵀ + (v₁×v₂)(u₁×u₂)ᵀ, which is the same
    // matrix for any SVD (u₁×u₂ = det(U)·u₃, v₁×v₂ = det(V)·v₃), is a proper rotation by
    // construction, and needs no third singular vector, so a coplanar set (σ₃ = 0) is fine.
    let (u1, u2) = orthonormal_pair(svd.u.column(0).into(), svd.u.column(1).into());
    let (v1, v2) = orthonormal_pair(svd.v.column(0).into(), svd.v.column(1).into());
    let r = v1 * u1.transpose() + v2 * u2.transpose() + v1.cross(&v2) * u1.cross(&u2).transpose();
    // Re-orthonormalised through the unit quaternion.
    let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r));

    // Polish against rounding: M's singular values are the squared spreads, so rounding in M
    // costs about ε/(σ₂/σ₁)² rad; Newton steps on the residuals themselves bring that down to
    // about ε/(σ₂/σ₁), the conditioning of the data. The steps are capped at a multiple of the
    // former bound, as they only correct rounding: the SVD answer already is the optimum.
    let thinness = ratio_a.min(ratio_b);
    let max_step = (1e3 * f64::EPSILON / (thinness * thinness)).min(0.1);
    let inv_ab = inv(scale_a.max(scale_b));
    let centred = |i: usize| -> Option<(f64, Vector3<f64>, Vector3<f64>)> {
        let (pa, pb) = (a.get(i)?, b.get(i)?);
        Some((weight(i), (pa - a_mean) * inv_ab, (pb - b_mean) * inv_ab))
    };
    let rotation = polish_rotation(rotation, n, centred, max_step);

    // eq. (12): t = b̄ − R ā, with the final rotation.
    let t = b_mean - rotation * a_mean;
    if !(t.iter().all(|x| x.is_finite()) && rotation.coords.iter().all(|x| x.is_finite())) {
        return Err(RegistrationError::NumericalFailure { stage: "transform" });
    }

    // Weighted RMS residual, scaled by the largest residual component against overflow.
    let residual = |pa: &Vector3<f64>, pb: &Vector3<f64>| (pb - b_mean) - rotation * (pa - a_mean);
    let e_max = a
        .iter()
        .zip(b)
        .fold(0.0_f64, |acc, (pa, pb)| acc.max(residual(pa, pb).amax()));
    let rms_residual = if e_max > 0.0 && e_max.is_finite() {
        let sum: f64 = a
            .iter()
            .zip(b)
            .enumerate()
            .map(|(i, (pa, pb))| weight(i) * (residual(pa, pb) / e_max).norm_squared())
            .sum();
        e_max * (sum / w_sum).sqrt()
    } else {
        e_max
    };
    if !rms_residual.is_finite() {
        return Err(RegistrationError::NumericalFailure { stage: "residual" });
    }

    Ok(RigidFit {
        b_T_a: Isometry3::from_parts(Translation3::from(t), rotation),
        rms_residual,
        singular_values_a,
        singular_values_b,
    })
}

/// Relative weights below this count as zero (see [`rigid_transform_with`]).
const MIN_RELATIVE_WEIGHT: f64 = 1e-300;

/// Newton steps on `E(ω) = Σ w_i |d_b,i − exp([ω]ₓ)·R·d_a,i|²` (left perturbation), starting at
/// `rotation`. `centred(i)` gives `(w_i, d_a,i, d_b,i)`, both sets in one common unit. With
/// `p = R d_a` and `e = d_b − p`: gradient `−2 Σ w p×e` (computed from the residual `e`, hence
/// free of the cancellation that limits M), Hessian `Σ w [2(|p|² + p·e) I − 2 p pᵀ − (e pᵀ + p eᵀ)]`.
/// Stops when a step is below rounding, the Hessian is not positive definite, or a step would
/// exceed `max_step` rad.
fn polish_rotation(
    mut rotation: UnitQuaternion<f64>,
    n: usize,
    centred: impl Fn(usize) -> Option<(f64, Vector3<f64>, Vector3<f64>)>,
    max_step: f64,
) -> UnitQuaternion<f64> {
    const MAX_STEPS: usize = 3;
    for _ in 0..MAX_STEPS {
        let mut torque = Vector3::zeros();
        let mut hessian = Matrix3::zeros();
        for (w, da, db) in (0..n).filter_map(&centred) {
            let p = rotation * da;
            let e = db - p;
            torque += p.cross(&e) * w;
            let pe = p * e.transpose();
            hessian += (Matrix3::identity() * (2.0 * (p.norm_squared() + p.dot(&e)))
                - p * p.transpose() * 2.0
                - pe
                - pe.transpose())
                * w;
        }
        let Some(chol) = hessian.cholesky() else {
            break;
        };
        let step = chol.solve(&(torque * 2.0));
        let size = step.norm();
        if size.is_nan() || size > max_step {
            break;
        }
        rotation =
            UnitQuaternion::new_normalize((UnitQuaternion::new(step) * rotation).into_inner());
        if size <= 4.0 * f64::EPSILON {
            break;
        }
    }
    rotation
}

/// First non-finite point of `points`, as an error naming `set` and the index.
fn check_finite(points: &[Vector3<f64>], set: char) -> Result<(), RegistrationError> {
    match points.iter().position(|p| !p.iter().all(|x| x.is_finite())) {
        None => Ok(()),
        Some(index) => {
            let p = points.get(index).copied().unwrap_or_else(Vector3::zeros);
            Err(RegistrationError::NonFinite {
                set,
                index,
                point: [p.x, p.y, p.z],
            })
        }
    }
}

/// Updates the upper-triangular `r` so that `rᵀr` gains `x xᵀ` (one Givens rotation per
/// column): the singular values of `r` are then those of the stacked rows, never squared.
fn givens_add_row(r: &mut Matrix3<f64>, mut x: Vector3<f64>) {
    for k in 0..3 {
        let (rkk, xk) = (r[(k, k)], x[k]);
        if xk == 0.0 {
            continue;
        }
        let h = rkk.hypot(xk);
        let (c, s) = (rkk / h, xk / h);
        for j in k..3 {
            let (rkj, xj) = (r[(k, j)], x[j]);
            r[(k, j)] = c * rkj + s * xj;
            x[j] = c * xj - s * rkj;
        }
    }
}

/// Orthonormalises a pair of nearly orthonormal vectors (Gram–Schmidt).
fn orthonormal_pair(p: Vector3<f64>, q: Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let p = p.normalize();
    let q = (q - p * p.dot(&q)).normalize();
    (p, q)
}

/// SVD of a 3×3 matrix, `m = u · diag(singular_values) · vᵀ`, singular values descending.
/// Columns of `u` whose singular value is zero are zero.
struct Svd3 {
    u: Matrix3<f64>,
    singular_values: Vector3<f64>,
    v: Matrix3<f64>,
}

impl Svd3 {
    /// Sweeps of one-sided Jacobi; convergence is quadratic and 3×3 needs well under ten.
    const MAX_SWEEPS: usize = 60;
    /// Relative orthogonality `|aₚ·a_q| / (|aₚ||a_q|)` at which a pair counts as converged.
    const TOL: f64 = 4.0 * f64::EPSILON;

    /// One-sided (Hestenes) Jacobi: right rotations `v` make the columns of `m·v` orthogonal;
    /// their norms are the singular values. Works on `m` scaled to max-abs 1. `None` if `m` is
    /// not finite or the sweeps did not converge.
    fn new(m: &Matrix3<f64>) -> Option<Self> {
        let scale = m.amax();
        if !scale.is_finite() {
            return None;
        }
        if scale == 0.0 {
            return Some(Self {
                u: Matrix3::zeros(),
                singular_values: Vector3::zeros(),
                v: Matrix3::identity(),
            });
        }
        let mut w = m / scale;
        // ‖w‖_F is invariant under the rotations.
        let negligible = (f64::EPSILON * f64::EPSILON) * w.norm_squared();
        let mut v = Matrix3::identity();
        let mut converged = false;
        for _ in 0..Self::MAX_SWEEPS {
            let mut rotated = false;
            for (p, q) in [(0, 1), (0, 2), (1, 2)] {
                let alpha = w.column(p).norm_squared();
                let beta = w.column(q).norm_squared();
                let gamma = w.column(p).dot(&w.column(q));
                // Converged pair: orthogonal to rounding, or one column at rounding level of the
                // whole matrix (its direction is noise, and its singular value is ~0 either way).
                if alpha.min(beta) <= negligible
                    || gamma.abs() <= Self::TOL * alpha.sqrt() * beta.sqrt()
                {
                    continue;
                }
                rotated = true;
                let zeta = (beta - alpha) / (2.0 * gamma);
                let t = zeta.signum() / (zeta.abs() + zeta.hypot(1.0));
                let c = 1.0 / t.hypot(1.0);
                let s = c * t;
                rotate_columns(&mut w, p, q, c, s);
                rotate_columns(&mut v, p, q, c, s);
            }
            if !rotated {
                converged = true;
                break;
            }
        }
        if !converged {
            return None;
        }
        let norms = Vector3::new(w.column(0).norm(), w.column(1).norm(), w.column(2).norm());
        // Sort descending (three elements).
        let mut order = [0_usize, 1, 2];
        order.sort_unstable_by(|&i, &j| norms[j].total_cmp(&norms[i]));
        let mut u = Matrix3::zeros();
        let mut vs = Matrix3::zeros();
        let mut singular_values = Vector3::zeros();
        for (k, &i) in order.iter().enumerate() {
            let sigma = norms[i];
            singular_values[k] = sigma * scale;
            if sigma > 0.0 {
                u.set_column(k, &(w.column(i) / sigma));
            }
            vs.set_column(k, &v.column(i));
        }
        Some(Self {
            u,
            singular_values,
            v: vs,
        })
    }
}

/// `(col_p, col_q) ← (c·col_p − s·col_q, s·col_p + c·col_q)`.
fn rotate_columns(x: &mut Matrix3<f64>, p: usize, q: usize, c: f64, s: f64) {
    for row in 0..3 {
        let (xp, xq) = (x[(row, p)], x[(row, q)]);
        x[(row, p)] = c * xp - s * xq;
        x[(row, q)] = s * xp + c * xq;
    }
}
