//! The filter's work: building the QPs once ([`SafetyFilter::new`]) and, every tick, the rows
//! of each pair and margin, the QP in the smallest size that holds them, its polish, and the
//! least-violation fallback ([`SafetyFilter::filter`]).

use clarabel::algebra::CscMatrix;
use clarabel::solver::{IPSolver, NonnegativeConeT};

use super::polish::Polish;
use super::tiers::{QpRows, qp_pattern, solver_settings, write_rows};
use super::*;

impl SafetyFilter {
    /// A filter for `model` with `config` (validated). Builds the clarabel problems once (kind
    /// `Qp`): 6 variables for the TX90 and `2·dof + max_dampers` rows, plus one per enabled
    /// margin, the same with 4 and 8 damper slots where that is fewer, and the least-violation
    /// fallback.
    pub fn new(model: &RobotModel, config: SafetyFilterConfig) -> Result<Self, SafetyError> {
        config.validate()?;
        let n = model.dof();
        for (m, keys) in [
            (config.elbow_margin, ELBOW_KEYS),
            (config.wrist_margin, WRIST_KEYS),
        ] {
            if let Some(m) = m
                && m.joint >= n
            {
                return Err(SafetyError::BadSetting {
                    key: keys[0],
                    value: m.joint as f64,
                    expected: "the index of one of the model's joint coordinates",
                });
            }
        }
        if config.singular_margin.is_some() && n < 6 {
            return Err(SafetyError::BadSetting {
                key: "singular_margin",
                value: n as f64,
                expected: "an arm of at least 6 joints (the tip Jacobian is 6 × dof)",
            });
        }
        let margins = usize::from(config.elbow_margin.is_some())
            + usize::from(config.wrist_margin.is_some())
            + usize::from(config.base_column.is_some())
            + usize::from(config.singular_margin.is_some());
        let md = config.max_dampers + margins;
        let m = 2 * n + md;
        let per_col = 2 + md;
        let tiers = match config.kind {
            SafetyFilterKind::None => Vec::new(),
            SafetyFilterKind::Qp => QP_TIER_SLOTS
                .iter()
                .copied()
                .filter(|&slots| slots < md)
                .chain(std::iter::once(md))
                .map(|slots| Tier::new(n, slots, config.max_iterations))
                .collect::<Result<Vec<_>, _>>()?,
        };
        // The fallback: variables [q̇; t_1..t_md], rows as the largest QP's plus `−t_k ≤ 0`;
        // damper row `k` gets `−t_k` (so `a_k·q̇ + t_k ≥ b_k`), or 0 where it is hard or unused.
        // Columns: the q̇ columns of the QP's pattern, then per shortfall its damper row and its
        // sign row.
        let fm = m + md;
        let (mut fcolptr, mut frowval, mut fallback_a) = qp_pattern(n, md);
        for k in 0..md {
            frowval.push(2 * n + k);
            frowval.push(m + k);
            fallback_a.extend([0.0, -1.0]);
            fcolptr.push(n * per_col + 2 * (k + 1));
        }
        let fallback_b = {
            let mut b = vec![1.0; fm];
            b[m..].fill(0.0);
            b
        };
        let fallback_q = vec![0.0; n + md];
        let fallback_p = vec![1.0; n + md];
        let fallback = match config.kind {
            SafetyFilterKind::None => None,
            SafetyFilterKind::Qp => {
                let p = CscMatrix::new(
                    n + md,
                    n + md,
                    (0..=n + md).collect(),
                    (0..n + md).collect(),
                    fallback_p.clone(),
                );
                let a = CscMatrix::new(fm, n + md, fcolptr, frowval, fallback_a.clone());
                let settings = solver_settings(config.max_iterations, true)?;
                let cones = [NonnegativeConeT(fm)];
                let solver = DefaultSolver::new(&p, &fallback_q, &a, &fallback_b, &cones, settings)
                    .map_err(|e| SafetyError::SolverSetup(e.to_string()))?;
                Some(solver)
            }
        };
        Ok(Self {
            config,
            dof: n,
            tiers,
            rows: m,
            q_lin: vec![0.0; n],
            lo: vec![0.0; n],
            hi: vec![0.0; n],
            jac: Matrix6xX::zeros(n),
            row: vec![0.0; n],
            singular_v: vec![0.0; n],
            polished: vec![0.0; n],
            damper_a: vec![0.0; md * n],
            damper_b: vec![0.0; md],
            selected: Vec::with_capacity(config.max_dampers),
            slots: md,
            slot_class: vec![RowClass::Fixed; md],
            slot_norm: vec![1.0; md],
            fallback,
            fallback_a,
            fallback_b,
            fallback_q,
            fallback_p,
            active_set: DenseQp::new(n + md, md),
            lv_w: vec![1.0; n + md],
            lv_c: vec![0.0; n + md],
            lv_lo: vec![0.0; n + md],
            lv_hi: vec![0.0; n + md],
            lv_rows: vec![0.0; md * (n + md)],
            lv_x: vec![0.0; n + md],
        })
    }

    /// The configuration in use.
    pub fn config(&self) -> &SafetyFilterConfig {
        &self.config
    }

    /// Rows of the QP (`2·dof + max_dampers`, plus one per enabled margin), fixed at
    /// construction.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Lower bounds of the joint box of the last tick (rad/s).
    pub fn lower_bounds(&self) -> &[f64] {
        &self.lo
    }

    /// Upper bounds of the joint box of the last tick (rad/s).
    pub fn upper_bounds(&self) -> &[f64] {
        &self.hi
    }

    /// Filter one tick's command into `qdot_out` (rad/s). `kin` must hold the forward
    /// kinematics at `input.q` (the pairs' points are mapped into their links with its poses).
    /// `obstacle_velocity` gives the velocity (base frame, m/s) of the obstacle's point
    /// `p_other` of a pair; it is called only for obstacle pairs that get a damper. Use
    /// [`static_obstacles`] when nothing moves. Allocation-free in our code (see the module docs
    /// for clarabel).
    ///
    /// On `Err` (bad input), `qdot_out`, if it has the right length, holds the safe stop
    /// computed from whatever of `q`, `qdot_prev` and `dt` is usable (non-finite entries give
    /// 0), so a caller that drops the error still commands nothing unsafe.
    pub fn filter(
        &mut self,
        model: &RobotModel,
        kin: &Kinematics,
        input: &FilterInput<'_>,
        obstacle_velocity: impl Fn(&PairDistance) -> Vector3<f64>,
        qdot_out: &mut [f64],
    ) -> Result<FilterReport, SafetyError> {
        let result = self.run(model, kin, input, &obstacle_velocity, qdot_out);
        if result.is_err() && qdot_out.len() == self.dof {
            let a = self.config.joint_acceleration_limit_radps2;
            for (j, out) in qdot_out.iter_mut().enumerate() {
                let q = input.q.get(j).copied().unwrap_or(f64::NAN);
                let v = input.qdot_prev.get(j).copied().unwrap_or(0.0);
                *out = safe_stop_joint(model, j, q, v, a, input.dt);
            }
        }
        result
    }

    fn check_input(
        &self,
        model: &RobotModel,
        kin: &Kinematics,
        input: &FilterInput<'_>,
        qdot_out: &[f64],
    ) -> Result<(), SafetyError> {
        let n = self.dof;
        if model.dof() != n {
            return Err(SafetyError::ModelMismatch {
                filter: n,
                model: model.dof(),
            });
        }
        let links = model.links().len();
        if kin.link_poses().len() != links {
            return Err(SafetyError::KinematicsMismatch {
                got: kin.link_poses().len(),
                expected: links,
            });
        }
        for (what, v) in [
            ("q", input.q),
            ("measured.q", input.measured.map_or(input.q, |m| m.q)),
            ("measured.qdot", input.measured.map_or(input.q, |m| m.qdot)),
            ("qdot_prev", input.qdot_prev),
            ("qdot_desired", input.qdot_desired),
            ("qdot_out", qdot_out),
        ] {
            if v.len() != n {
                return Err(SafetyError::WrongLength {
                    what,
                    got: v.len(),
                    expected: n,
                });
            }
            if what != "qdot_out"
                && let Some(index) = v.iter().position(|x| !x.is_finite())
            {
                return Err(SafetyError::NonFinite {
                    what,
                    index,
                    value: v[index],
                });
            }
        }
        if !(input.dt.is_finite() && input.dt > 0.0) {
            return Err(SafetyError::BadTimeStep(input.dt));
        }
        for (pair, p) in input.pairs.iter().enumerate() {
            if p.link >= links {
                return Err(SafetyError::BadPairIndex {
                    pair,
                    what: "link",
                    index: p.link,
                    available: links,
                });
            }
            match p.other {
                PairOther::Link(index) if index >= links => {
                    return Err(SafetyError::BadPairIndex {
                        pair,
                        what: "link",
                        index,
                        available: links,
                    });
                }
                PairOther::Obstacle(index) if index >= input.obstacles.len() => {
                    return Err(SafetyError::BadPairIndex {
                        pair,
                        what: "obstacle",
                        index,
                        available: input.obstacles.len(),
                    });
                }
                _ => {}
            }
            let finite = |v: &Vector3<f64>| v.iter().all(|x| x.is_finite());
            let field = if !p.distance_m.is_finite() {
                Some("distance_m")
            } else if !finite(&p.p_robot) {
                Some("p_robot")
            } else if !finite(&p.p_other) {
                Some("p_other")
            } else if !finite(&p.normal) {
                Some("normal")
            } else {
                None
            };
            if let Some(field) = field {
                return Err(SafetyError::NonFinitePair { pair, field });
            }
        }
        Ok(())
    }

    /// Fill `lo`/`hi`; `false` when some joint's box is empty. Without `acceleration`, the
    /// bound `|q̇ − q̇_prev| ≤ a_max·dt` is widened by [`EMERGENCY_ACCELERATION_FACTOR`] (the
    /// braking envelope of the position limits keeps `a_max`).
    fn compute_box(
        &mut self,
        model: &RobotModel,
        input: &FilterInput<'_>,
        acceleration: bool,
    ) -> bool {
        let a = self.config.joint_acceleration_limit_radps2;
        let dt = input.dt;
        let dv = if acceleration {
            a * dt
        } else {
            EMERGENCY_ACCELERATION_FACTOR * a * dt
        };
        let mut ok = true;
        for j in 0..self.dof {
            let (q, v_prev) = (input.q[j], input.qdot_prev[j]);
            let vmax = model.velocity_limits()[j] * self.config.velocity_limit_fraction;
            let up = braking_speed(model.upper_limits()[j] - q, a, dt);
            let down = braking_speed(q - model.lower_limits()[j], a, dt);
            let mut hi = vmax.min(up).min(v_prev + dv);
            let mut lo = (-vmax).max(-down).max(v_prev - dv);
            if lo > hi {
                // A rounding-level overlap (the braking envelope against the acceleration bound
                // after a tick on the envelope) is resolved towards the position limit.
                if lo - hi <= 1e-9 * (1.0 + hi.abs()) {
                    lo = hi;
                } else {
                    ok = false;
                }
            }
            if let (Some(w), Some(m)) = (self.config.following_window_rad, input.measured) {
                // The following error brakes like a position at a limit, relative to the arm;
                // the window yields to the bounds above rather than empty the box (the arm,
                // not the command, may have moved it).
                let (e, v) = (q - m.q[j], m.qdot[j]);
                hi = hi.min(v + braking_speed(w - e, a, dt)).max(lo);
                lo = lo.max(v - braking_speed(w + e, a, dt)).min(hi);
            }
            self.lo[j] = lo;
            self.hi[j] = hi;
        }
        ok
    }

    fn safe_stop(&self, model: &RobotModel, input: &FilterInput<'_>, out: &mut [f64]) {
        let a = self.config.joint_acceleration_limit_radps2;
        for (j, o) in out.iter_mut().enumerate() {
            *o = safe_stop_joint(model, j, input.q[j], input.qdot_prev[j], a, input.dt);
        }
    }

    /// `nᵀ·J_p` of a pair (m/rad) into `self.row`; for a self pair `nᵀ(J_p − J_p,other)`.
    fn damper_gradient(
        &mut self,
        model: &RobotModel,
        kin: &Kinematics,
        pair: &PairDistance,
    ) -> Result<(), SafetyError> {
        let poses = kin.link_poses();
        let p_link = poses[pair.link]
            .inverse_transform_point(&Point3::from(pair.p_robot))
            .coords;
        kin.point_jacobian(model, pair.link, &p_link, &mut self.jac)?;
        for (r, col) in self.row.iter_mut().zip(self.jac.column_iter()) {
            *r = pair.normal.dot(&col.fixed_rows::<3>(0));
        }
        if let PairOther::Link(other) = pair.other {
            let p_link = poses[other]
                .inverse_transform_point(&Point3::from(pair.p_other))
                .coords;
            kin.point_jacobian(model, other, &p_link, &mut self.jac)?;
            for (r, col) in self.row.iter_mut().zip(self.jac.column_iter()) {
                *r -= pair.normal.dot(&col.fixed_rows::<3>(0));
            }
        }
        Ok(())
    }

    fn distances_of(&self, pair: &PairDistance, obstacles: &[Obstacle]) -> DamperDistances {
        match pair.other {
            PairOther::Link(_) => self.config.self_collision,
            PairOther::Obstacle(i) => obstacles.get(i).map_or(self.config.static_obstacle, |o| {
                self.config.distances_for(o.kind)
            }),
        }
    }

    /// Fill the margin rows (elbow, base column, singular value) that are inside their
    /// influence, from row 0.
    /// Returns their number.
    fn build_margins(
        &mut self,
        model: &RobotModel,
        kin: &Kinematics,
        input: &FilterInput<'_>,
    ) -> Result<usize, SafetyError> {
        let n = self.dof;
        let mut k = 0;
        for m in [self.config.elbow_margin, self.config.wrist_margin]
            .into_iter()
            .flatten()
        {
            let q = input.q[m.joint];
            if q.abs() < m.influence_rad {
                let sign = if q < 0.0 { -1.0 } else { 1.0 };
                let row = &mut self.damper_a[k * n..(k + 1) * n];
                row.fill(0.0);
                row[m.joint] = sign;
                let damper =
                    -m.gain_radps * (q.abs() - m.security_rad) / (m.influence_rad - m.security_rad);
                // Entering the influence margin faster than ξ_q, the damper alone would ask for
                // more than one tick's deceleration: ease it to what a_max reaches this tick,
                // but never below the braking envelope of the security margin (as for the
                // position limits), which a joint that obeyed it last tick can always obey.
                let a = self.config.joint_acceleration_limit_radps2;
                let reachable = sign * input.qdot_prev[m.joint] + a * input.dt;
                let envelope = -braking_speed(q.abs() - m.security_rad, a, input.dt);
                self.damper_b[k] = damper.min(reachable).max(envelope);
                self.slot_class[k] = RowClass::Margin;
                self.slot_norm[k] = 1.0;
                k += 1;
            }
        }
        if let Some(c) = self.config.base_column {
            let p = kin.tip_pose().translation.vector;
            let radial = Vector3::new(p.x, p.y, 0.0);
            let r = radial.norm();
            let d = c.distances;
            let margin = r - c.radius_m;
            if margin < d.influence_m {
                let u = if r > 1e-9 { radial / r } else { Vector3::x() };
                let tip = kin.link_poses().len() - 1;
                kin.point_jacobian(model, tip, &Vector3::zeros(), &mut self.jac)?;
                for (g, col) in self.row.iter_mut().zip(self.jac.column_iter()) {
                    *g = u.dot(&col.fixed_rows::<3>(0));
                }
                let norm = self.row.iter().map(|v| v * v).sum::<f64>().sqrt();
                if norm >= MIN_DAMPER_GRADIENT {
                    let bound = -self.config.damper_gain_mps * (margin - d.security_m)
                        / (d.influence_m - d.security_m);
                    for (dst, src) in self.damper_a[k * n..(k + 1) * n].iter_mut().zip(&self.row) {
                        *dst = src / norm;
                    }
                    self.damper_b[k] = bound / norm;
                    self.slot_class[k] = RowClass::Margin;
                    self.slot_norm[k] = norm;
                    k += 1;
                }
            }
        }
        if let Some(m) = self.config.singular_margin {
            let tip = kin.link_poses().len() - 1;
            kin.point_jacobian(model, tip, &Vector3::zeros(), &mut self.jac)?;
            if let Some((sigma, u)) = smallest_singular_value(&self.jac)
                && sigma < m.influence
            {
                smallest_singular_value_gradient(
                    &self.jac,
                    sigma,
                    &u,
                    &mut self.singular_v,
                    &mut self.row,
                );
                let norm = self.row.iter().map(|v| v * v).sum::<f64>().sqrt();
                if sigma > 0.0 && norm >= MIN_DAMPER_GRADIENT {
                    let bound = -m.gain_per_s * (sigma - m.security) / (m.influence - m.security);
                    for (dst, src) in self.damper_a[k * n..(k + 1) * n].iter_mut().zip(&self.row) {
                        *dst = src / norm;
                    }
                    self.damper_b[k] = bound / norm;
                    self.slot_class[k] = RowClass::Margin;
                    self.slot_norm[k] = norm;
                    k += 1;
                }
            }
        }
        Ok(k)
    }

    /// Choose the damper pairs (most urgent first) and fill their rows from row `offset`.
    /// Returns (rows, dropped, uncontrollable).
    fn build_dampers(
        &mut self,
        model: &RobotModel,
        kin: &Kinematics,
        input: &FilterInput<'_>,
        obstacle_velocity: &impl Fn(&PairDistance) -> Vector3<f64>,
        offset: usize,
    ) -> Result<(usize, usize, usize), SafetyError> {
        let cap = self.config.max_dampers;
        self.selected.clear();
        let (mut candidates, mut uncontrollable) = (0, 0);
        for (i, pair) in input.pairs.iter().enumerate() {
            let d = self.distances_of(pair, input.obstacles);
            if pair.distance_m >= d.influence_m {
                continue;
            }
            self.damper_gradient(model, kin, pair)?;
            if self.row.iter().map(|v| v * v).sum::<f64>().sqrt() < MIN_DAMPER_GRADIENT {
                uncontrollable += 1;
                continue;
            }
            candidates += 1;
            let score = (pair.distance_m - d.security_m) / (d.influence_m - d.security_m);
            // Keep the `cap` lowest scores, sorted, without reallocating.
            let at = self.selected.partition_point(|(s, _)| *s <= score);
            if at < cap {
                if self.selected.len() == cap {
                    self.selected.pop();
                }
                self.selected.insert(at, (score, i));
            }
        }
        let n = self.dof;
        let rows = self.selected.len();
        for k in 0..rows {
            let (_, i) = self.selected[k];
            let pair = &input.pairs[i];
            let d = self.distances_of(pair, input.obstacles);
            self.damper_gradient(model, kin, pair)?;
            // eq.: ḋ = nᵀ(J q̇ − v_obs) ≥ −ξ (d − d_s)/(d_i − d_s)
            let mut bound = -self.config.damper_gain_mps * (pair.distance_m - d.security_m)
                / (d.influence_m - d.security_m);
            if let PairOther::Obstacle(_) = pair.other {
                let v = obstacle_velocity(pair);
                if !v.iter().all(|x| x.is_finite()) {
                    return Err(SafetyError::NonFinitePair {
                        pair: i,
                        field: "obstacle_velocity",
                    });
                }
                // An obstacle coming closer asks the arm to give way; one moving away never
                // lets the arm approach faster than the damper allows of a still one (the
                // arm's own motion must not close the gap: speed and separation monitoring).
                bound += pair.normal.dot(&v).max(0.0);
            }
            let norm = self.row.iter().map(|v| v * v).sum::<f64>().sqrt();
            let slot = offset + k;
            for (dst, src) in self.damper_a[slot * n..(slot + 1) * n]
                .iter_mut()
                .zip(&self.row)
            {
                *dst = src / norm;
            }
            self.damper_b[slot] = bound / norm;
            self.slot_norm[slot] = norm;
            self.slot_class[slot] = match pair.other {
                PairOther::Obstacle(i)
                    if input
                        .obstacles
                        .get(i)
                        .is_some_and(|o| o.kind == ObstacleKind::Human) =>
                {
                    RowClass::Human
                }
                _ => RowClass::Fixed,
            };
        }
        Ok((rows, candidates - rows, uncontrollable))
    }

    fn damper_slack(&self, k: usize, x: &[f64]) -> f64 {
        let n = self.dof;
        let a = &self.damper_a[k * n..(k + 1) * n];
        a.iter().zip(x).map(|(a, x)| a * x).sum::<f64>() - self.damper_b[k]
    }

    fn run(
        &mut self,
        model: &RobotModel,
        kin: &Kinematics,
        input: &FilterInput<'_>,
        obstacle_velocity: &impl Fn(&PairDistance) -> Vector3<f64>,
        out: &mut [f64],
    ) -> Result<FilterReport, SafetyError> {
        self.check_input(model, kin, input, out)?;
        let des = input.qdot_desired;
        let mut report = FilterReport {
            status: FilterStatus::Passed,
            active_dampers: 0,
            dropped_dampers: 0,
            uncontrollable_pairs: 0,
            min_distance_m: input
                .pairs
                .iter()
                .map(|p| p.distance_m)
                .fold(f64::INFINITY, f64::min),
            correction_norm: 0.0,
            iterations: 0,
            solver_status: None,
            polished: false,
            relaxed_acceleration: false,
            margin_rows: 0,
            damper_shortfall: 0.0,
            margin_shortfall: 0.0,
            solves: 0,
            clarabel_solves: 0,
            active_set: false,
        };
        let finish = |mut report: FilterReport, out: &mut [f64]| {
            report.correction_norm = out
                .iter()
                .zip(des)
                .map(|(o, d)| (o - d) * (o - d))
                .sum::<f64>()
                .sqrt();
            Ok(report)
        };
        if !self.compute_box(model, input, true) {
            self.safe_stop(model, input, out);
            report.status = FilterStatus::SafeStop(SafeStopReason::InconsistentLimits);
            return finish(report, out);
        }
        let in_box = |lo: &[f64], hi: &[f64]| {
            des.iter()
                .zip(lo.iter().zip(hi))
                .all(|(d, (l, h))| d >= l && d <= h)
        };
        let clamp = |lo: &[f64], hi: &[f64], out: &mut [f64]| {
            for ((o, d), (l, h)) in out.iter_mut().zip(des).zip(lo.iter().zip(hi)) {
                *o = d.clamp(*l, *h);
            }
        };
        if self.config.kind == SafetyFilterKind::None {
            clamp(&self.lo, &self.hi, out);
            report.status = FilterStatus::Unfiltered;
            return finish(report, out);
        }
        let margins = self.build_margins(model, kin, input)?;
        let (pair_rows, dropped, uncontrollable) =
            self.build_dampers(model, kin, input, obstacle_velocity, margins)?;
        let rows = margins + pair_rows;
        report.active_dampers = pair_rows;
        report.margin_rows = margins;
        report.dropped_dampers = dropped;
        report.uncontrollable_pairs = uncontrollable;
        let mut relaxed = false;
        let outcome = loop {
            let box_ok = in_box(&self.lo, &self.hi);
            if box_ok && (0..rows).all(|k| self.damper_slack(k, des) >= 0.0) {
                // The unconstrained minimiser is feasible: it is the QP's solution.
                out.copy_from_slice(des);
                report.status = FilterStatus::Passed;
                return finish(report, out);
            }
            // The clamp into the box minimises the cost over the box; when it meets every
            // row too (always when there is none), it is the QP's solution.
            clamp(&self.lo, &self.hi, out);
            if (0..rows).all(|k| self.damper_slack(k, out) >= 0.0) {
                report.status = FilterStatus::Filtered;
                return finish(report, out);
            }

            // Per-tick data of the fixed-pattern QP: A q̇ ≤ b, in the smallest size that
            // holds this tick's rows.
            let n = self.dof;
            let tol = self.config.constraint_tolerance;
            let exact = match self.config.solver {
                QpSolver::ActiveSet => self.solve_active_set(des, rows, out, &mut report),
                QpSolver::Clarabel => None,
            };
            let outcome =
                if let Some(outcome) = exact {
                    outcome
                } else {
                    match self.tiers.iter_mut().find(|t| t.slots >= rows) {
                        // Unreachable: kind Qp always has a tier of every slot. Stop rather than
                        // pass the command.
                        None => Err(SafeStopReason::SolverFailed),
                        Some(tier) => {
                            write_rows(
                                &QpRows {
                                    des,
                                    lo: &self.lo,
                                    hi: &self.hi,
                                    damper_a: &self.damper_a,
                                    damper_b: &self.damper_b,
                                    rows,
                                    slots: tier.slots,
                                },
                                &mut self.q_lin,
                                &mut tier.a_values,
                                &mut tier.b,
                            );
                            let solver = &mut tier.solver;
                            let updated = solver.update_q(&self.q_lin).is_ok()
                                && solver.update_A(&tier.a_values).is_ok()
                                && solver.update_b(&tier.b).is_ok();
                            if updated {
                                report.solves += 1;
                                report.clarabel_solves += 1;
                                solver.solve();
                                let status = solver.solution.status;
                                report.iterations = solver.solution.iterations;
                                report.solver_status = Some(status);
                                match status {
                                    SolverStatus::Solved | SolverStatus::AlmostSolved => {
                                        let sol = &solver.solution;
                                        let polished = Polish {
                                            n,
                                            lo: &self.lo,
                                            hi: &self.hi,
                                            damper_a: &self.damper_a,
                                            damper_b: &self.damper_b,
                                            rows,
                                        }
                                        .run(des, &sol.s, &sol.z, &mut self.polished);
                                        report.polished = polished;
                                        let x = if polished { &self.polished } else { &sol.x };
                                        let mut within =
                                            x.len() == n && x.iter().all(|v| v.is_finite());
                                        if within {
                                            for (j, o) in out.iter_mut().enumerate() {
                                                let v = x[j];
                                                within &=
                                                    v >= self.lo[j] - tol && v <= self.hi[j] + tol;
                                                // Interior-point points are feasible only to the solver's
                                                // tolerance: clamp, so that the limits hold exactly.
                                                *o = v.clamp(self.lo[j], self.hi[j]);
                                            }
                                        }
                                        if within {
                                            Ok(())
                                        } else {
                                            Err(SafeStopReason::InaccurateSolution)
                                        }
                                    }
                                    SolverStatus::PrimalInfeasible
                                    | SolverStatus::AlmostPrimalInfeasible => {
                                        Err(SafeStopReason::Infeasible)
                                    }
                                    _ => Err(SafeStopReason::SolverFailed),
                                }
                            } else {
                                Err(SafeStopReason::SolverFailed)
                            }
                        }
                    }
                };
            let outcome = outcome.and_then(|()| {
                if (0..rows).all(|k| self.damper_slack(k, out) >= -tol) {
                    Ok(())
                } else {
                    Err(SafeStopReason::InaccurateSolution)
                }
            });
            match outcome {
                // Distances before smoothness: when the dampers cannot be met within the
                // acceleration bound (the arm is too fast to brake in one tick), drop that bound
                // and solve again before falling back to the safe stop.
                Err(SafeStopReason::Infeasible) if !relaxed => {
                    relaxed = true;
                    report.relaxed_acceleration = true;
                    if !self.compute_box(model, input, false) {
                        break outcome;
                    }
                }
                other => break other,
            }
        };
        let outcome = match outcome {
            // Even the widened acceleration bound cannot meet every damper (typically a
            // person closing in faster than the arm can back off). Braking to a stop would
            // let them walk into a frozen arm: command the motion that falls short of the
            // dampers the least instead, inside the same joint box.
            Err(SafeStopReason::Infeasible) => {
                // The margins (elbow, base column) stay hard unless keeping them would leave
                // the arm well short of backing off from an obstacle: then they yield too.
                let mut solved = self.least_violation(des, margins, rows, out, &mut report);
                if margins > 0
                    && solved
                        .is_none_or(|()| self.shortfall(rows, out, false) > MARGIN_YIELD_SHORTFALL)
                {
                    solved = self.least_violation(des, 0, rows, out, &mut report);
                }
                match solved {
                    Some(()) => {
                        report.damper_shortfall = self.shortfall(rows, out, false);
                        report.margin_shortfall = self.shortfall(rows, out, true);
                        Ok(())
                    }
                    None => Err(SafeStopReason::Infeasible),
                }
            }
            other => other,
        };
        if let Err(reason) = outcome {
            self.safe_stop(model, input, out);
            report.status = FilterStatus::SafeStop(reason);
            return finish(report, out);
        }
        report.status = FilterStatus::Filtered;
        finish(report, out)
    }

    /// The worst shortfall of `x` below the first `rows` rows, in the rows' own units (m/s;
    /// rad/s for the elbow): over the margin rows if `margins`, else over the pair rows.
    fn shortfall(&self, rows: usize, x: &[f64], margins: bool) -> f64 {
        (0..rows)
            .filter(|&k| (self.slot_class[k] == RowClass::Margin) == margins)
            .map(|k| (-self.damper_slack(k, x)).max(0.0) * self.slot_norm[k])
            .fold(0.0, f64::max)
    }

    /// Solve the least-violation problem for this tick's rows (already in `damper_a/b`, box in
    /// `lo/hi`): `min ‖q̇ − q̇_des‖² + Σ w_k·(‖g_k‖·t_k)²` s.t. the box, the first `hard` rows
    /// (the margins, or none) as they are, `a_k·q̇ + t_k ≥ b_k` for the others, and `t ≥ 0`
    /// (`w_k` the weight of the row's class, `‖g_k‖·t_k` its shortfall in m/s or rad/s).
    /// Writes `q̇` (clamped into the box) to `out`; `None` if it did not solve. The active-set
    /// method first; clarabel if that gives up.
    fn least_violation(
        &mut self,
        des: &[f64],
        hard: usize,
        rows: usize,
        out: &mut [f64],
        report: &mut FilterReport,
    ) -> Option<()> {
        report.solves += 1;
        if self.config.solver == QpSolver::Clarabel {
            report.clarabel_solves += 1;
            return self.least_violation_clarabel(des, hard, rows, out);
        }
        let n = self.dof;
        let md = self.slots;
        let vars = n + md;
        // Variables [q̇; t_0..t_md]: t_k ≥ 0 for a soft row, fixed at 0 otherwise. The joints'
        // weights `lv_w[..n]` are 1, set once at construction.
        self.lv_c[..n].copy_from_slice(des);
        self.lv_lo[..n].copy_from_slice(&self.lo);
        self.lv_hi[..n].copy_from_slice(&self.hi);
        for k in 0..md {
            let soft = k >= hard && k < rows;
            let norm = self.slot_norm[k];
            self.lv_w[n + k] = if soft {
                self.slot_class[k].weight() * norm * norm
            } else {
                1.0
            };
            self.lv_c[n + k] = 0.0;
            self.lv_lo[n + k] = 0.0;
            self.lv_hi[n + k] = if soft { f64::INFINITY } else { 0.0 };
        }
        for k in 0..rows {
            let row = &mut self.lv_rows[k * vars..(k + 1) * vars];
            row[..n].copy_from_slice(&self.damper_a[k * n..(k + 1) * n]);
            row[n..].fill(0.0);
            if k >= hard {
                row[n + k] = 1.0;
            }
        }
        let outcome = self.active_set.solve(
            &QpProblem {
                weights: &self.lv_w,
                target: &self.lv_c,
                lo: &self.lv_lo,
                hi: &self.lv_hi,
                rows: &self.lv_rows[..rows * vars],
                rhs: &self.damper_b[..rows],
            },
            &mut self.lv_x,
        );
        match outcome {
            QpOutcome::Solved { steps } => {
                report.active_set = true;
                report.iterations = u32::try_from(steps).unwrap_or(u32::MAX);
                for (j, o) in out.iter_mut().enumerate() {
                    *o = self.lv_x[j].clamp(self.lo[j], self.hi[j]);
                }
                self.hard_rows_hold(hard, rows, out)
            }
            // The hard rows cannot be met inside the box.
            QpOutcome::Infeasible => None,
            QpOutcome::StepLimit | QpOutcome::BadInput => {
                report.active_set = false;
                report.clarabel_solves += 1;
                self.least_violation_clarabel(des, hard, rows, out)
            }
        }
    }

    /// The hard rows hold to the tolerance at `out` (after the clamp into the box too).
    fn hard_rows_hold(&self, hard: usize, rows: usize, out: &[f64]) -> Option<()> {
        let tol = self.config.constraint_tolerance;
        if (0..hard.min(rows)).any(|k| self.damper_slack(k, out) < -tol) {
            return None;
        }
        Some(())
    }

    /// The main QP by the active-set method: `Some` when it decided (solved, `out` the solution
    /// clamped into the box; or infeasible), `None` when it gave up (clarabel then solves).
    fn solve_active_set(
        &mut self,
        des: &[f64],
        rows: usize,
        out: &mut [f64],
        report: &mut FilterReport,
    ) -> Option<Result<(), SafeStopReason>> {
        let n = self.dof;
        report.solves += 1;
        let outcome = self.active_set.solve(
            &QpProblem {
                weights: &self.lv_w[..n],
                target: des,
                lo: &self.lo,
                hi: &self.hi,
                rows: &self.damper_a[..rows * n],
                rhs: &self.damper_b[..rows],
            },
            &mut self.lv_x[..n],
        );
        let tol = self.config.constraint_tolerance;
        match outcome {
            QpOutcome::Solved { steps } => {
                let x = &self.lv_x[..n];
                let within = x
                    .iter()
                    .zip(self.lo.iter().zip(&self.hi))
                    .all(|(v, (l, h))| *v >= l - tol && *v <= h + tol);
                if !within {
                    return None;
                }
                for (o, (v, (l, h))) in out
                    .iter_mut()
                    .zip(x.iter().zip(self.lo.iter().zip(&self.hi)))
                {
                    *o = v.clamp(*l, *h);
                }
                report.active_set = true;
                report.iterations = u32::try_from(steps).unwrap_or(u32::MAX);
                Some(Ok(()))
            }
            QpOutcome::Infeasible => {
                report.active_set = false;
                Some(Err(SafeStopReason::Infeasible))
            }
            QpOutcome::StepLimit | QpOutcome::BadInput => None,
        }
    }

    /// [`Self::least_violation`] by clarabel.
    fn least_violation_clarabel(
        &mut self,
        des: &[f64],
        hard: usize,
        rows: usize,
        out: &mut [f64],
    ) -> Option<()> {
        let n = self.dof;
        let md = self.slots;
        let per_col = 2 + md;
        let solver = self.fallback.as_mut()?;
        // The q̇ part is the main problem's; the shortfall columns follow the q̇ columns.
        write_rows(
            &QpRows {
                des,
                lo: &self.lo,
                hi: &self.hi,
                damper_a: &self.damper_a,
                damper_b: &self.damper_b,
                rows,
                slots: md,
            },
            &mut self.fallback_q,
            &mut self.fallback_a,
            &mut self.fallback_b,
        );
        for k in 0..md {
            let soft = k >= hard && k < rows;
            self.fallback_a[n * per_col + 2 * k] = if soft { -1.0 } else { 0.0 };
            self.fallback_p[n + k] = if soft {
                let norm = self.slot_norm[k];
                self.slot_class[k].weight() * norm * norm
            } else {
                1.0
            };
        }
        let updated = solver.update_P(&self.fallback_p).is_ok()
            && solver.update_q(&self.fallback_q).is_ok()
            && solver.update_A(&self.fallback_a).is_ok()
            && solver.update_b(&self.fallback_b).is_ok();
        if !updated {
            return None;
        }
        solver.solve();
        let sol = &solver.solution;
        if !matches!(
            sol.status,
            SolverStatus::Solved | SolverStatus::AlmostSolved
        ) || sol.x.len() != n + md
            || !sol.x.iter().all(|v| v.is_finite())
        {
            return None;
        }
        for (j, o) in out.iter_mut().enumerate() {
            *o = sol.x[j].clamp(self.lo[j], self.hi[j]);
        }
        // The hard rows must hold to the tolerance, after the clamp too (the problem mixes
        // weights up to 1e8 with equilibration off: do not take the solver's word for it).
        self.hard_rows_hold(hard, rows, out)
    }
}
