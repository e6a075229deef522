//! Calibration pairs and the bounded, well-spread set the estimation works on.

use nalgebra::{Isometry3, Matrix3, Point3, SymmetricEigen, Vector3};

use super::CalibrationError;
use super::history::JointHistory;
use super::marker::{MarkerModel, MarkerObservation};
use crate::kinematics::Kinematics;
use crate::robot::RobotModel;

/// One calibration pair: the flange pose from forward kinematics at a frame's capture time and
/// the marker corners seen in that frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CalibrationPair {
    base_T_flange: Isometry3<f64>,
    observation: MarkerObservation,
}

impl CalibrationPair {
    /// A pair from a flange pose (`base_T_flange`, at the observation's capture time) and an
    /// observation.
    ///
    /// # Errors
    /// [`CalibrationError::NonFinitePose`] for a non-finite pose.
    pub fn new(
        base_T_flange: Isometry3<f64>,
        observation: MarkerObservation,
    ) -> Result<Self, CalibrationError> {
        super::check_pose("base_T_flange", &base_T_flange)?;
        Ok(Self {
            base_T_flange,
            observation,
        })
    }

    /// A pair whose flange pose is the forward kinematics (tip link of `model`) of the joint
    /// state interpolated from `history` at the observation's capture time. `kinematics` is the
    /// workspace of `model`, `q_scratch` a buffer of `model.dof()` entries. Allocation-free.
    ///
    /// # Errors
    /// As [`JointHistory::sample`] (e.g. [`CalibrationError::OutsideHistory`] if the capture
    /// time is not covered) and [`crate::kinematics::Kinematics::forward`].
    pub fn from_history(
        model: &RobotModel,
        kinematics: &mut Kinematics,
        history: &JointHistory,
        q_scratch: &mut [f64],
        observation: MarkerObservation,
    ) -> Result<Self, CalibrationError> {
        history.sample(observation.t_capture_s(), q_scratch)?;
        kinematics.forward(model, q_scratch)?;
        Self::new(*kinematics.tip_pose(), observation)
    }

    /// Capture time of the observation (s).
    pub fn t_s(&self) -> f64 {
        self.observation.t_capture_s()
    }

    /// The flange pose at the capture time.
    pub fn base_T_flange(&self) -> &Isometry3<f64> {
        &self.base_T_flange
    }

    /// The observation.
    pub fn observation(&self) -> &MarkerObservation {
        &self.observation
    }
}

/// Settings of a [`PairSet`]; defaults in [`Default`], checked by [`PairSetConfig::validate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairSetConfig {
    /// Most pairs kept (memory is allocated for this many at construction). Default 100.
    pub capacity: usize,
    /// A new pair whose marker lies closer than this (m) to a kept pair's… Default 0.03 m.
    pub min_pair_distance_m: f64,
    /// …and whose flange orientation differs from that pair's by less than this (rad) is a
    /// near-duplicate and rejected. Default 0.05 rad (≈ 3°).
    pub min_pair_angle_rad: f64,
    /// Fewest pairs for the set to count as well conditioned. Default 20.
    pub min_pairs: usize,
    /// Smallest RMS spread (m) of the marker positions along their thinnest principal axis for
    /// the set to count as well conditioned. Default 0.05 m: a floor under which no estimate is
    /// tried. Whether an estimate is good enough is the online calibrator's precision check
    /// ([`crate::calibration::CalibratorConfig::max_predicted_error_m`]); as the only criterion,
    /// 0.08 m was out of reach for some moved rigs (0.06–0.076 m after 20 s of exploring) and
    /// let others through with estimates 2.3–2.8 mm off.
    pub min_spread_m: f64,
    /// Smallest [`Conditioning::rotation_spread_rad`] of the flange orientations for the set to
    /// count as well conditioned, so that the marker offset is observable. Default 0.2 rad;
    /// set 0 when the offset is not estimated. Does not apply to points given in base.
    pub min_rotation_spread_rad: f64,
}

impl Default for PairSetConfig {
    fn default() -> Self {
        Self {
            capacity: 100,
            min_pair_distance_m: 0.03,
            min_pair_angle_rad: 0.05,
            min_pairs: 20,
            min_spread_m: 0.05,
            min_rotation_spread_rad: 0.2,
        }
    }
}

impl PairSetConfig {
    /// Checks every field; the error names the first bad one.
    ///
    /// # Errors
    /// [`CalibrationError::InvalidSetting`].
    pub fn validate(&self) -> Result<(), CalibrationError> {
        super::check_count("pairs.capacity", self.capacity, 3, "at least 3")?;
        super::check_count("pairs.min_pairs", self.min_pairs, 3, "at least 3")?;
        if self.min_pairs > self.capacity {
            return Err(CalibrationError::InvalidSetting {
                name: "pairs.min_pairs",
                value: self.min_pairs as f64,
                requirement: "at most pairs.capacity",
            });
        }
        for (name, value) in [
            ("pairs.min_pair_distance_m", self.min_pair_distance_m),
            ("pairs.min_pair_angle_rad", self.min_pair_angle_rad),
            (
                "pairs.min_rotation_spread_rad",
                self.min_rotation_spread_rad,
            ),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(CalibrationError::InvalidSetting {
                    name,
                    value,
                    requirement: "finite and >= 0",
                });
            }
        }
        super::check_positive("pairs.min_spread_m", self.min_spread_m)
    }
}

/// How well a set of pairs determines `base_T_cam`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Conditioning {
    /// Number of pairs (or of points, for the batch function on points).
    pub pairs: usize,
    /// RMS spreads (m) of the centred marker positions along their principal axes, descending:
    /// the singular values of the centred position matrix divided by `√pairs`. The last one is
    /// the spread along the thinnest axis; near zero means the positions are (nearly) coplanar.
    pub spread_m: Vector3<f64>,
    /// RMS spread of the flange orientations (rad) about their least varied axis: the square
    /// root of the smallest eigenvalue of `mean((R_i − R̄)ᵀ(R_i − R̄))`. The marker's offset on the
    /// flange is observable only when this is well above zero (otherwise it is indistinguishable
    /// from a camera translation). Zero for points given in base.
    pub rotation_spread_rad: f64,
    /// `pairs ≥ min_pairs`, `spread_m.z ≥ min_spread_m` and (for pairs)
    /// `rotation_spread_rad ≥ min_rotation_spread_rad`.
    pub well_conditioned: bool,
}

impl Conditioning {
    /// The conditioning of an empty set.
    pub fn empty() -> Self {
        Self {
            pairs: 0,
            spread_m: Vector3::zeros(),
            rotation_spread_rad: 0.0,
            well_conditioned: false,
        }
    }
}

/// What [`PairSet::offer`] did with a pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PairOutcome {
    /// Appended (the set was not full).
    Added,
    /// The set was full: the pair replaced the kept pair nearest to it (index given).
    Replaced {
        /// Index of the replaced pair in [`PairSet::pairs`].
        index: usize,
    },
    /// Too close (in position and orientation) to a kept pair.
    NearDuplicate {
        /// Distance to that pair's marker position (m).
        distance_m: f64,
    },
    /// The set was full and well conditioned, and replacing the nearest pair would have made it
    /// ill conditioned.
    WouldLoseSpread,
    /// The observation holds no corner.
    NoCorners,
    /// Not offered (the frame was inconsistent with the current estimate, or no state needed it).
    NotOffered,
}

impl PairOutcome {
    /// Whether the pair entered the set.
    pub fn entered(&self) -> bool {
        matches!(self, Self::Added | Self::Replaced { .. })
    }
}

/// A bounded set of calibration pairs that keeps its spatial spread.
///
/// Near-duplicates (closer than `min_pair_distance_m` *and* `min_pair_angle_rad` to a kept
/// pair) are rejected. When full, a new pair replaces the kept pair whose loss costs the least
/// information, D-optimally: the replacement that leaves the largest
/// `log det(S_p) + log det(S_R)`, where `S_p` is the scatter of the marker positions and
/// `S_R = mean((R − R̄)ᵀ(R − R̄))` that of the flange orientations (the parts of the
/// registration's information matrix that the pairs' placement controls: the translation and
/// rotation of `base_T_cam` are pinned by the positions' spread in every direction, the marker's
/// offset on the flange by the orientations'). It is taken if that value does not decrease, or
/// if it raises the conditioning score — the thinnest position spread and the orientation
/// spread, each relative to its threshold, whichever is worse — and never if it would lower the
/// score below the thresholds (or below the current score, under them): a well-conditioned set
/// stays so. Otherwise the pair is rejected ([`PairOutcome::WouldLoseSpread`]). So a full set
/// keeps gaining information along every axis the motion offers, not only along its thinnest:
/// with the score alone, a set of 100 pairs that filled up 0.16 × 0.06 × 0.05 m wide refused
/// every pair that did not widen its thinnest axis, and a recalibration never finished.
/// (Replacing the *nearest* pair, the simplest policy, cannot grow at all: a new pair at the
/// edge replaces the old edge pair next to it.) Storage is allocated once for `capacity` pairs.
#[derive(Debug, Clone)]
pub struct PairSet {
    config: PairSetConfig,
    centre_flange: Vector3<f64>,
    pairs: Vec<CalibrationPair>,
    /// Marker centre of each pair (m, base), same order as `pairs`.
    positions: Vec<Vector3<f64>>,
    /// Flange rotation matrix of each pair, same order.
    rotations: Vec<Matrix3<f64>>,
    conditioning: Conditioning,
    /// The last pair refused as [`PairOutcome::WouldLoseSpread`] (marker position, flange
    /// rotation) since the set last changed: a near-duplicate of it is refused without repeating
    /// the O(len) search, which a still arm would otherwise run on every frame.
    last_refused: Option<(Vector3<f64>, nalgebra::UnitQuaternion<f64>)>,
}

impl PairSet {
    /// An empty set for `marker`.
    ///
    /// # Errors
    /// As [`PairSetConfig::validate`].
    pub fn new(config: PairSetConfig, marker: &MarkerModel) -> Result<Self, CalibrationError> {
        config.validate()?;
        Ok(Self {
            config,
            centre_flange: marker.centre_flange(),
            pairs: Vec::with_capacity(config.capacity),
            positions: Vec::with_capacity(config.capacity),
            rotations: Vec::with_capacity(config.capacity),
            conditioning: Conditioning::empty(),
            last_refused: None,
        })
    }

    /// The settings.
    pub fn config(&self) -> &PairSetConfig {
        &self.config
    }

    /// The kept pairs (in no particular order; see [`CalibrationPair::t_s`]).
    pub fn pairs(&self) -> &[CalibrationPair] {
        &self.pairs
    }

    /// Number of kept pairs.
    pub fn len(&self) -> usize {
        self.pairs.len()
    }

    /// Whether the set is empty.
    pub fn is_empty(&self) -> bool {
        self.pairs.is_empty()
    }

    /// The conditioning of the kept pairs (updated on every change).
    pub fn conditioning(&self) -> &Conditioning {
        &self.conditioning
    }

    /// Drops every pair.
    pub fn clear(&mut self) {
        self.pairs.clear();
        self.positions.clear();
        self.rotations.clear();
        self.conditioning = Conditioning::empty();
        self.last_refused = None;
    }

    /// Keeps only the pairs captured after `t_s`.
    pub fn retain_after(&mut self, t_s: f64) {
        self.pairs.retain(|p| p.t_s() > t_s);
        self.positions.clear();
        self.rotations.clear();
        for pair in &self.pairs {
            self.positions
                .push(marker_position(pair.base_T_flange(), &self.centre_flange));
            self.rotations.push(
                pair.base_T_flange()
                    .rotation
                    .to_rotation_matrix()
                    .into_inner(),
            );
        }
        self.update_conditioning();
    }

    /// Offers a pair; see the type's docs for the policy. Allocation-free, O(len).
    pub fn offer(&mut self, pair: CalibrationPair) -> PairOutcome {
        if pair.observation().corner_count() == 0 {
            return PairOutcome::NoCorners;
        }
        let position = marker_position(pair.base_T_flange(), &self.centre_flange);
        let rotation = pair.base_T_flange().rotation;
        for (kept, p) in self.pairs.iter().zip(&self.positions) {
            let distance_m = (p - position).norm();
            if distance_m < self.config.min_pair_distance_m
                && kept.base_T_flange().rotation.angle_to(&rotation)
                    < self.config.min_pair_angle_rad
            {
                return PairOutcome::NearDuplicate { distance_m };
            }
        }
        let matrix = rotation.to_rotation_matrix().into_inner();
        if self.pairs.len() < self.config.capacity {
            self.pairs.push(pair);
            self.positions.push(position);
            self.rotations.push(matrix);
            self.update_conditioning();
            return PairOutcome::Added;
        }
        if let Some((p, r)) = &self.last_refused {
            if (p - position).norm() < self.config.min_pair_distance_m
                && r.angle_to(&rotation) < self.config.min_pair_angle_rad
            {
                return PairOutcome::WouldLoseSpread;
            }
        }
        let Some(index) = self.least_costly_replacement(&position, &matrix) else {
            self.last_refused = Some((position, rotation));
            return PairOutcome::WouldLoseSpread;
        };
        if let (Some(slot), Some(p), Some(r)) = (
            self.pairs.get_mut(index),
            self.positions.get_mut(index),
            self.rotations.get_mut(index),
        ) {
            *slot = pair;
            *p = position;
            *r = matrix;
        }
        self.update_conditioning();
        PairOutcome::Replaced { index }
    }

    /// The kept pair whose replacement by the new one leaves the most information (see the
    /// type's docs), if the replacement is acceptable. O(len): the scatter and rotation sums are
    /// downdated and updated per candidate, and only determinants and the smallest eigenvalue of
    /// 3×3 matrices are needed (closed form).
    fn least_costly_replacement(
        &self,
        position: &Vector3<f64>,
        r_new: &Matrix3<f64>,
    ) -> Option<usize> {
        let n = self.pairs.len();
        if n == 0 {
            return None;
        }
        let nf = n as f64;
        // Sums about the current mean, so that the scatter suffers no cancellation.
        let c = self.positions.iter().sum::<Vector3<f64>>() / nf;
        let mut sum_d = Vector3::zeros();
        let mut sum_dd = Matrix3::zeros();
        let mut sum_r = Matrix3::zeros();
        for (r, p) in self.rotations.iter().zip(&self.positions) {
            let d = p - c;
            sum_d += d;
            sum_dd += d * d.transpose();
            sum_r += r;
        }
        let (score, information) = self.score(&sum_d, &sum_dd, &sum_r, nf);
        // Never below the thresholds (score 1), nor below the current score under them.
        let floor = score.min(1.0);
        let d_new = position - c;
        let dd_new = d_new * d_new.transpose();
        let mut best: Option<(usize, f64, f64)> = None;
        for (j, (r, p)) in self.rotations.iter().zip(&self.positions).enumerate() {
            let d = p - c;
            let (s, i) = self.score(
                &(sum_d - d + d_new),
                &(sum_dd - d * d.transpose() + dd_new),
                &(sum_r - r + r_new),
                nf,
            );
            if s >= floor && best.is_none_or(|(_, _, bi)| i > bi) {
                best = Some((j, s, i));
            }
        }
        best.filter(|(_, s, i)| *i >= information || *s > score)
            .map(|(j, _, _)| j)
    }

    /// Conditioning score and information of `n` pairs from their sums. The score is the
    /// smaller of the thinnest position spread and the orientation spread, each relative to its
    /// threshold (the orientation term only when `min_rotation_spread_rad > 0`); the
    /// information is `log det(S_p) + log det(S_R)` (the latter under the same condition; −∞
    /// for a degenerate set). Uses `S_R = mean((R − R̄)ᵀ(R − R̄)) = I − R̄ᵀR̄`.
    fn score(
        &self,
        sum_d: &Vector3<f64>,
        sum_dd: &Matrix3<f64>,
        sum_r: &Matrix3<f64>,
        n: f64,
    ) -> (f64, f64) {
        let log_det = |m: &Matrix3<f64>| {
            let d = m.determinant();
            if d > 0.0 { d.ln() } else { f64::NEG_INFINITY }
        };
        let mean = sum_d / n;
        let scatter = sum_dd / n - mean * mean.transpose();
        let position = smallest_eigenvalue(&scatter).max(0.0).sqrt() / self.config.min_spread_m;
        let information = log_det(&scatter);
        if self.config.min_rotation_spread_rad <= 0.0 {
            return (position, information);
        }
        let r_bar = sum_r / n;
        let s_r = Matrix3::identity() - r_bar.transpose() * r_bar;
        let rotation =
            smallest_eigenvalue(&s_r).max(0.0).sqrt() / self.config.min_rotation_spread_rad;
        (position.min(rotation), information + log_det(&s_r))
    }

    fn update_conditioning(&mut self) {
        self.last_refused = None;
        self.conditioning = pair_conditioning(
            &self.config,
            &self.positions,
            self.pairs.iter().map(|p| p.base_T_flange().rotation),
        );
    }
}

/// Smallest eigenvalue of a symmetric 3×3 matrix, in closed form (trigonometric solution of the
/// characteristic cubic); accurate to rounding relative to the largest eigenvalue.
pub(crate) fn smallest_eigenvalue(m: &Matrix3<f64>) -> f64 {
    let off = m[(0, 1)].powi(2) + m[(0, 2)].powi(2) + m[(1, 2)].powi(2);
    let q = m.trace() / 3.0;
    let diag = (m[(0, 0)] - q).powi(2) + (m[(1, 1)] - q).powi(2) + (m[(2, 2)] - q).powi(2);
    let p = ((diag + 2.0 * off) / 6.0).sqrt();
    if p <= 0.0 {
        // A multiple of the identity. (NaN falls through and propagates.)
        return q;
    }
    let b = (m - Matrix3::identity() * q) / p;
    let r = (0.5 * b.determinant()).clamp(-1.0, 1.0);
    let phi = r.acos() / 3.0;
    q + 2.0 * p * (phi + 2.0 * std::f64::consts::FRAC_PI_3).cos()
}

/// The conditioning of pairs at `positions` (marker centres, m, base) with flange `rotations`.
pub(crate) fn pair_conditioning(
    config: &PairSetConfig,
    positions: &[Vector3<f64>],
    rotations: impl Iterator<Item = nalgebra::UnitQuaternion<f64>> + Clone,
) -> Conditioning {
    let spread_m = spreads(positions);
    let rotation_spread_rad = rotation_spread_rad(rotations);
    let n = positions.len();
    Conditioning {
        pairs: n,
        spread_m,
        rotation_spread_rad,
        well_conditioned: n >= config.min_pairs
            && spread_m.z >= config.min_spread_m
            && rotation_spread_rad >= config.min_rotation_spread_rad,
    }
}

/// The marker centre of a pair (m, base).
pub(crate) fn marker_position(
    base_T_flange: &Isometry3<f64>,
    centre_flange: &Vector3<f64>,
) -> Vector3<f64> {
    (base_T_flange * Point3::from(*centre_flange)).coords
}

/// RMS spreads (m) of `positions` along their principal axes, descending. Two passes (mean,
/// then centred scatter), so no cancellation.
pub(crate) fn spreads(positions: &[Vector3<f64>]) -> Vector3<f64> {
    let n = positions.len();
    if n < 2 {
        return Vector3::zeros();
    }
    let mean = positions.iter().sum::<Vector3<f64>>() / n as f64;
    let mut scatter = Matrix3::zeros();
    for p in positions {
        let d = p - mean;
        scatter += d * d.transpose();
    }
    sorted_sqrt_eigenvalues(&(scatter / n as f64))
}

/// Square roots of the eigenvalues of a symmetric positive semi-definite 3×3 matrix,
/// descending (negative rounding clamped to zero).
pub(crate) fn sorted_sqrt_eigenvalues(m: &Matrix3<f64>) -> Vector3<f64> {
    if !m.iter().all(|v| v.is_finite()) {
        return Vector3::zeros();
    }
    let eig = SymmetricEigen::new(*m).eigenvalues;
    let mut values = [eig.x, eig.y, eig.z].map(|v| v.max(0.0).sqrt());
    values.sort_unstable_by(|a, b| b.total_cmp(a));
    Vector3::new(values[0], values[1], values[2])
}

/// RMS spread (rad) of a set of rotations about their least varied axis (see
/// [`Conditioning::rotation_spread_rad`]).
pub(crate) fn rotation_spread_rad(
    rotations: impl Iterator<Item = nalgebra::UnitQuaternion<f64>> + Clone,
) -> f64 {
    let mut n = 0usize;
    let mut mean = Matrix3::zeros();
    for r in rotations.clone() {
        mean += r.to_rotation_matrix().into_inner();
        n += 1;
    }
    if n < 2 {
        return 0.0;
    }
    mean /= n as f64;
    let mut s = Matrix3::zeros();
    for r in rotations {
        let d = r.to_rotation_matrix().into_inner() - mean;
        s += d.transpose() * d;
    }
    sorted_sqrt_eigenvalues(&(s / n as f64)).z
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closed_form_smallest_eigenvalue_matches_the_iterative_one() {
        let cases = [
            Matrix3::new(2.0, 0.3, -0.1, 0.3, 1.0, 0.2, -0.1, 0.2, 0.5),
            Matrix3::new(1e-4, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 2.0),
            Matrix3::identity() * 3.0,
            Matrix3::new(1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0),
        ];
        for m in cases {
            let expected = SymmetricEigen::new(m).eigenvalues.min();
            let got = smallest_eigenvalue(&m);
            assert!(
                (got - expected).abs() < 1e-12 * m.norm(),
                "{got} vs {expected}"
            );
        }
    }
}
