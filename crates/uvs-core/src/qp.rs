//! A small dense QP solved exactly, for the safety filter's problems:
//!
//! ```text
//! minimise   ½ Σ_j w_j (x_j − c_j)²          (w_j > 0)
//! subject to lo ≤ x ≤ hi                     (either side may be infinite)
//!            g_k · x ≥ h_k                   (k = 0 … m−1)
//! ```
//!
//! The method is Goldfarb and Idnani's dual active-set method ("A numerically stable dual method
//! for solving strictly convex quadratic programs", Math. Programming 27, 1983): it starts from
//! the unconstrained minimiser and adds the most violated constraint at each step, dropping a
//! constraint from the active set when its multiplier would turn negative, so every iterate is
//! the exact minimiser over its active set and the result is the QP's solution to rounding, in a
//! finite number of steps (no interior-point tolerance). In the variables `y_j = √w_j · x_j` the
//! cost is a plain distance, so the active set's normals need only an orthonormal basis (a QR by
//! modified Gram–Schmidt, rebuilt at each step: at most `n` vectors of `n`, a few µs for the
//! filter's 6 to 24 variables) and no Cholesky factor of the Hessian.
//!
//! Everything is sized at construction: a solve allocates nothing and never panics. It reports
//! infeasibility when a violated constraint lies in the span of the active ones and no active
//! multiplier can give way (exact, up to the tolerances below), and stops after
//! [`DenseQp::max_steps`] steps (degenerate cycling), leaving the caller to try another solver.

/// A violation smaller than this (in the scaled variables, along a unit normal) counts as met.
const FEASIBILITY_TOLERANCE: f64 = 1e-10;

/// A step direction shorter than this (unit normals) is taken as zero: the violated constraint
/// is in the span of the active ones.
const DIRECTION_TOLERANCE: f64 = 1e-12;

/// What a solve found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum QpOutcome {
    /// `x` is the solution.
    Solved {
        /// Steps taken (constraints added or dropped).
        steps: usize,
    },
    /// No `x` meets every constraint.
    Infeasible,
    /// The step limit was reached (degenerate cycling); `x` is not a solution.
    StepLimit,
    /// The data do not fit the solver or are not finite (wrong sizes, a weight ≤ 0, NaN).
    BadInput,
}

/// One problem, borrowed: `n = target.len()` variables and `m = rhs.len()` rows.
#[derive(Debug, Clone, Copy)]
pub struct QpProblem<'a> {
    /// `w`, one per variable, all > 0.
    pub weights: &'a [f64],
    /// `c`, the unconstrained minimiser.
    pub target: &'a [f64],
    /// Lower bounds (`-inf`: none).
    pub lo: &'a [f64],
    /// Upper bounds (`+inf`: none).
    pub hi: &'a [f64],
    /// `g_k`, row-major, `m × n`.
    pub rows: &'a [f64],
    /// `h_k`.
    pub rhs: &'a [f64],
}

/// The solver and its work buffers, for up to `n_max` variables and `m_max` rows.
#[derive(Debug, Clone)]
pub struct DenseQp {
    n_max: usize,
    m_max: usize,
    /// Unit normals of every constraint in the scaled variables (`2·n` bounds, then the rows),
    /// row-major with stride `n_max`, and their right-hand sides.
    normals: Vec<f64>,
    bound: Vec<f64>,
    /// Whether constraint `i` exists (a bound that is infinite does not).
    exists: Vec<bool>,
    in_active: Vec<bool>,
    /// The active set, its multipliers, and an orthonormal basis `Q` (columns, stride `n_max`)
    /// with `R` (upper triangular, stride `n_max`) of its normals.
    active: Vec<usize>,
    u: Vec<f64>,
    q: Vec<f64>,
    r: Vec<f64>,
    y: Vec<f64>,
    z: Vec<f64>,
    d: Vec<f64>,
    step: Vec<f64>,
    scale: Vec<f64>,
    /// The scaled target `√w ∘ c`.
    target: Vec<f64>,
}

impl DenseQp {
    /// A solver for up to `n_max` variables and `m_max` rows.
    pub fn new(n_max: usize, m_max: usize) -> Self {
        let c = 2 * n_max + m_max;
        Self {
            n_max,
            m_max,
            normals: vec![0.0; c * n_max],
            bound: vec![0.0; c],
            exists: vec![false; c],
            in_active: vec![false; c],
            active: Vec::with_capacity(n_max),
            u: Vec::with_capacity(n_max),
            q: vec![0.0; n_max * n_max],
            r: vec![0.0; n_max * n_max],
            y: vec![0.0; n_max],
            z: vec![0.0; n_max],
            d: vec![0.0; n_max],
            step: vec![0.0; n_max],
            scale: vec![0.0; n_max],
            target: vec![0.0; n_max],
        }
    }

    /// Most steps a solve of `n` variables and `m` rows takes before it gives up.
    pub fn max_steps(n: usize, m: usize) -> usize {
        8 * (2 * n + m) + 32
    }

    /// Solve `problem`, writing the solution to `x` (`n` long). On any outcome but `Solved`,
    /// `x` holds the last iterate (or is untouched for `BadInput`).
    pub fn solve(&mut self, problem: &QpProblem<'_>, x: &mut [f64]) -> QpOutcome {
        let n = problem.target.len();
        let m = problem.rhs.len();
        let sizes_ok = n <= self.n_max
            && m <= self.m_max
            && problem.weights.len() == n
            && problem.lo.len() == n
            && problem.hi.len() == n
            && problem.rows.len() == m * n
            && x.len() == n;
        let finite = problem.weights.iter().all(|w| w.is_finite() && *w > 0.0)
            && problem.target.iter().all(|v| v.is_finite())
            && problem
                .lo
                .iter()
                .all(|v| !v.is_nan() && *v != f64::INFINITY)
            && problem
                .hi
                .iter()
                .all(|v| !v.is_nan() && *v != f64::NEG_INFINITY)
            && problem.rows.iter().all(|v| v.is_finite())
            && problem.rhs.iter().all(|v| v.is_finite());
        if !(sizes_ok && finite) {
            return QpOutcome::BadInput;
        }
        self.setup(problem, n, m);
        let outcome = self.iterate(n, 2 * n + m);
        for ((x, y), s) in x.iter_mut().zip(&self.y).zip(&self.scale) {
            *x = y / s;
        }
        outcome
    }

    /// The scaled problem: `y = √w ∘ x`, every constraint `ν_i · y ≥ β_i` with `‖ν_i‖ = 1`.
    fn setup(&mut self, p: &QpProblem<'_>, n: usize, m: usize) {
        let stride = self.n_max;
        for j in 0..n {
            self.scale[j] = p.weights[j].sqrt();
            self.target[j] = self.scale[j] * p.target[j];
            self.y[j] = self.target[j];
        }
        let c = 2 * n + m;
        for i in 0..c {
            self.in_active[i] = false;
            let row = &mut self.normals[i * stride..i * stride + n];
            row.iter_mut().for_each(|v| *v = 0.0);
            if i < n {
                // y_i ≥ √w_i · lo_i
                row[i] = 1.0;
                self.exists[i] = p.lo[i].is_finite();
                self.bound[i] = self.scale[i] * p.lo[i];
            } else if i < 2 * n {
                // −y_j ≥ −√w_j · hi_j
                let j = i - n;
                row[j] = -1.0;
                self.exists[i] = p.hi[j].is_finite();
                self.bound[i] = -self.scale[j] * p.hi[j];
            } else {
                let k = i - 2 * n;
                let g = &p.rows[k * n..(k + 1) * n];
                let mut norm = 0.0;
                for j in 0..n {
                    row[j] = g[j] / self.scale[j];
                    norm += row[j] * row[j];
                }
                let norm = norm.sqrt();
                // A zero row is met or violated by its right-hand side alone.
                if norm > 0.0 && norm.is_finite() {
                    row.iter_mut().for_each(|v| *v /= norm);
                    self.bound[i] = p.rhs[k] / norm;
                    self.exists[i] = true;
                } else {
                    self.bound[i] = p.rhs[k];
                    self.exists[i] = p.rhs[k] > 0.0;
                }
            }
        }
        self.active.clear();
        self.u.clear();
    }

    /// `ν_i · y − β_i`.
    fn slack(&self, i: usize, n: usize) -> f64 {
        let row = &self.normals[i * self.n_max..i * self.n_max + n];
        row.iter()
            .zip(&self.y[..n])
            .map(|(a, b)| a * b)
            .sum::<f64>()
            - self.bound[i]
    }

    /// QR of the active normals by modified Gram–Schmidt: `Q` columns and `R`.
    fn factor(&mut self, n: usize) {
        let s = self.n_max;
        for (col, &i) in self.active.iter().enumerate() {
            let (q, r) = (&mut self.q, &mut self.r);
            q[col * s..col * s + n].copy_from_slice(&self.normals[i * s..i * s + n]);
            for prev in 0..col {
                r[prev * s + col] = 0.0;
            }
            // Twice ("twice is enough"): one pass loses orthogonality in proportion to the
            // condition of the normals, which weights over eight decades make large.
            for _ in 0..2 {
                for prev in 0..col {
                    let dot: f64 = (0..n).map(|j| q[prev * s + j] * q[col * s + j]).sum();
                    r[prev * s + col] += dot;
                    for j in 0..n {
                        q[col * s + j] -= dot * q[prev * s + j];
                    }
                }
            }
            let norm = (0..n)
                .map(|j| q[col * s + j] * q[col * s + j])
                .sum::<f64>()
                .sqrt();
            r[col * s + col] = norm;
            if norm > 0.0 {
                for j in 0..n {
                    q[col * s + j] /= norm;
                }
            }
        }
    }

    /// For the violated constraint `p`: the primal direction `z` (its normal less its part in
    /// the active span) and the dual one `step = R⁻¹ Qᵀ ν_p`.
    fn directions(&mut self, p: usize, n: usize) {
        let s = self.n_max;
        let k = self.active.len();
        let normal = &self.normals[p * s..p * s + n];
        self.z[..n].copy_from_slice(normal);
        for col in 0..k {
            let dot: f64 = (0..n).map(|j| self.q[col * s + j] * normal[j]).sum();
            self.d[col] = dot;
            for j in 0..n {
                self.z[j] -= dot * self.q[col * s + j];
            }
        }
        for row in (0..k).rev() {
            let mut v = self.d[row];
            for col in row + 1..k {
                v -= self.r[row * s + col] * self.step[col];
            }
            let diag = self.r[row * s + row];
            self.step[row] = if diag != 0.0 { v / diag } else { 0.0 };
        }
    }

    /// `y` recomputed from the target as the projection onto the active constraints held as
    /// equalities, `y = ŷ − Q Qᵀ ŷ + Q R⁻ᵀ β_A` (with the active normals `N = Q R`): the steps
    /// that led here add rounding, this removes it.
    fn refine(&mut self, n: usize) {
        self.factor(n);
        let s = self.n_max;
        let k = self.active.len();
        // d = R⁻ᵀ β_A − Qᵀ ŷ (forward substitution for the first part).
        for row in 0..k {
            let mut v = self.bound[self.active[row]];
            for col in 0..row {
                v -= self.r[col * s + row] * self.d[col];
            }
            let diag = self.r[row * s + row];
            self.d[row] = if diag != 0.0 { v / diag } else { 0.0 };
        }
        for col in 0..k {
            let dot: f64 = (0..n).map(|j| self.q[col * s + j] * self.target[j]).sum();
            self.d[col] -= dot;
        }
        self.y[..n].copy_from_slice(&self.target[..n]);
        for col in 0..k {
            for j in 0..n {
                self.y[j] += self.d[col] * self.q[col * s + j];
            }
        }
    }

    fn drop_active(&mut self, at: usize) {
        let i = self.active.remove(at);
        self.u.remove(at);
        self.in_active[i] = false;
    }

    fn iterate(&mut self, n: usize, c: usize) -> QpOutcome {
        let limit = Self::max_steps(n, c - 2 * n);
        let mut steps = 0;
        // Whether `y` was refined since the active set last changed.
        let mut refined = false;
        loop {
            // The most violated constraint not in the active set.
            let mut worst = (-FEASIBILITY_TOLERANCE, usize::MAX);
            for i in 0..c {
                if self.exists[i] && !self.in_active[i] {
                    let s = self.slack(i, n);
                    if s < worst.0 {
                        worst = (s, i);
                    }
                }
            }
            let p = worst.1;
            if p == usize::MAX {
                if refined {
                    return QpOutcome::Solved { steps };
                }
                self.refine(n);
                refined = true;
                continue;
            }
            refined = false;
            // Move towards meeting `p`, dropping active constraints whose multiplier reaches 0
            // on the way, until `p` joins the active set.
            let mut u_p = 0.0;
            loop {
                steps += 1;
                if steps > limit {
                    return QpOutcome::StepLimit;
                }
                self.factor(n);
                self.directions(p, n);
                let k = self.active.len();
                // Dual step: the first active multiplier to reach zero.
                let mut t1 = (f64::INFINITY, usize::MAX);
                for at in 0..k {
                    if self.step[at] > DIRECTION_TOLERANCE {
                        let t = self.u[at] / self.step[at];
                        if t < t1.0 {
                            t1 = (t, at);
                        }
                    }
                }
                let zz: f64 = self.z[..n].iter().map(|v| v * v).sum();
                let s_p = self.slack(p, n);
                let t2 = if zz > DIRECTION_TOLERANCE * DIRECTION_TOLERANCE {
                    (-s_p / zz).max(0.0)
                } else {
                    f64::INFINITY
                };
                let t = t1.0.min(t2);
                if !t.is_finite() {
                    return QpOutcome::Infeasible;
                }
                if t2.is_finite() {
                    for j in 0..n {
                        self.y[j] += t * self.z[j];
                    }
                }
                for at in 0..k {
                    self.u[at] -= t * self.step[at];
                }
                u_p += t;
                if t2 <= t1.0 {
                    if self.active.len() == self.n_max {
                        // More independent normals than dimensions: rounding; give up.
                        return QpOutcome::StepLimit;
                    }
                    self.active.push(p);
                    self.u.push(u_p);
                    self.in_active[p] = true;
                    break;
                }
                self.drop_active(t1.1);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn solve(p: &QpProblem<'_>) -> (QpOutcome, Vec<f64>) {
        let mut qp = DenseQp::new(p.target.len(), p.rhs.len());
        let mut x = vec![0.0; p.target.len()];
        let outcome = qp.solve(p, &mut x);
        (outcome, x)
    }

    #[test]
    fn one_half_plane_is_the_closed_form_projection() {
        // min ½‖x − c‖² s.t. a·x ≥ b: x = c + (b − a·c)/‖a‖² · a.
        let (c, a, b) = ([1.0, -2.0, 0.5], [0.3, 0.4, -1.2], 2.0);
        let inf = [f64::INFINITY; 3];
        let (outcome, x) = solve(&QpProblem {
            weights: &[1.0; 3],
            target: &c,
            lo: &inf.map(|v| -v),
            hi: &inf,
            rows: &a,
            rhs: &[b],
        });
        assert!(
            matches!(outcome, QpOutcome::Solved { steps: 1 }),
            "{outcome:?}"
        );
        let ac: f64 = a.iter().zip(&c).map(|(a, c)| a * c).sum();
        let aa: f64 = a.iter().map(|a| a * a).sum();
        for j in 0..3 {
            assert!((x[j] - (c[j] + (b - ac) / aa * a[j])).abs() < 1e-14);
        }
    }

    #[test]
    fn weights_and_bounds_are_a_weighted_clamp() {
        // Separable: each variable is its target clamped, whatever its weight.
        let (outcome, x) = solve(&QpProblem {
            weights: &[1.0, 1e8, 3.0],
            target: &[2.0, -5.0, 0.5],
            lo: &[-1.0, -1.0, f64::NEG_INFINITY],
            hi: &[1.0, f64::INFINITY, 1.0],
            rows: &[],
            rhs: &[],
        });
        assert!(matches!(outcome, QpOutcome::Solved { .. }));
        assert_eq!(x, vec![1.0, -1.0, 0.5]);
    }

    #[test]
    fn contradictory_rows_are_infeasible() {
        let (outcome, _) = solve(&QpProblem {
            weights: &[1.0, 1.0],
            target: &[0.0, 0.0],
            lo: &[f64::NEG_INFINITY; 2],
            hi: &[f64::INFINITY; 2],
            rows: &[1.0, 1.0, -1.0, -1.0],
            rhs: &[1.0, 0.0],
        });
        assert_eq!(outcome, QpOutcome::Infeasible);
        // A row beyond the box.
        let (outcome, _) = solve(&QpProblem {
            weights: &[1.0, 1.0],
            target: &[0.0, 0.0],
            lo: &[-1.0; 2],
            hi: &[1.0; 2],
            rows: &[1.0, 1.0],
            rhs: &[2.5],
        });
        assert_eq!(outcome, QpOutcome::Infeasible);
    }

    /// clarabel (interior point, an independent solver) on the same problem: `min ½xᵀWx −
    /// (Wc)ᵀx` s.t. the box and the rows as `A x ≤ b`.
    fn clarabel_solution(p: &QpProblem<'_>) -> Option<Vec<f64>> {
        use clarabel::algebra::CscMatrix;
        use clarabel::solver::{
            DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus,
        };
        let n = p.target.len();
        let m = p.rhs.len();
        let mut dense: Vec<Vec<f64>> = Vec::new();
        let mut b = Vec::new();
        for j in 0..n {
            if p.hi[j].is_finite() {
                let mut r = vec![0.0; n];
                r[j] = 1.0;
                dense.push(r);
                b.push(p.hi[j]);
            }
            if p.lo[j].is_finite() {
                let mut r = vec![0.0; n];
                r[j] = -1.0;
                dense.push(r);
                b.push(-p.lo[j]);
            }
        }
        for k in 0..m {
            dense.push(p.rows[k * n..(k + 1) * n].iter().map(|v| -v).collect());
            b.push(-p.rhs[k]);
        }
        let rows = dense.len();
        let (mut colptr, mut rowval, mut nzval) = (vec![0], Vec::new(), Vec::new());
        for j in 0..n {
            for (i, r) in dense.iter().enumerate() {
                if r[j] != 0.0 {
                    rowval.push(i);
                    nzval.push(r[j]);
                }
            }
            colptr.push(rowval.len());
        }
        let a = CscMatrix::new(rows, n, colptr, rowval, nzval);
        let pm = CscMatrix::new(
            n,
            n,
            (0..=n).collect(),
            (0..n).collect(),
            p.weights.to_vec(),
        );
        let q: Vec<f64> = (0..n).map(|j| -p.weights[j] * p.target[j]).collect();
        let settings = DefaultSettingsBuilder::default()
            .verbose(false)
            .tol_gap_abs(1e-12)
            .tol_gap_rel(1e-12)
            .tol_feas(1e-12)
            .build()
            .ok()?;
        let mut solver =
            DefaultSolver::new(&pm, &q, &a, &b, &[NonnegativeConeT(rows)], settings).ok()?;
        solver.solve();
        matches!(solver.solution.status, SolverStatus::Solved).then(|| solver.solution.x.clone())
    }

    #[test]
    fn random_problems_agree_with_clarabel_and_are_exactly_feasible() {
        use rand::{Rng, SeedableRng, rngs::StdRng};
        let mut rng = StdRng::seed_from_u64(7);
        let mut qp = DenseQp::new(24, 20);
        let (mut compared, mut binding) = (0, 0);
        for case in 0..400 {
            let n = rng.random_range(2..=24);
            let m = rng.random_range(0..=20);
            // Weights over eight decades, as the least-violation problem has them.
            let weights: Vec<f64> = (0..n)
                .map(|_| 10f64.powf(rng.random_range(0.0..8.0)))
                .collect();
            let target: Vec<f64> = (0..n).map(|_| rng.random_range(-3.0..3.0)).collect();
            let lo: Vec<f64> = (0..n)
                .map(|_| {
                    if rng.random_bool(0.2) {
                        f64::NEG_INFINITY
                    } else {
                        rng.random_range(-2.0..-0.1)
                    }
                })
                .collect();
            let hi: Vec<f64> = (0..n)
                .map(|_| {
                    if rng.random_bool(0.2) {
                        f64::INFINITY
                    } else {
                        rng.random_range(0.1..2.0)
                    }
                })
                .collect();
            // Rows through a point inside the box, so that the problem is feasible.
            let inside: Vec<f64> = (0..n).map(|_| rng.random_range(-0.1..0.1)).collect();
            let rows: Vec<f64> = (0..m * n).map(|_| rng.random_range(-1.0..1.0)).collect();
            let rhs: Vec<f64> = (0..m)
                .map(|k| {
                    let g = &rows[k * n..(k + 1) * n];
                    g.iter().zip(&inside).map(|(a, b)| a * b).sum::<f64>()
                        - rng.random_range(0.0..0.5)
                })
                .collect();
            let p = QpProblem {
                weights: &weights,
                target: &target,
                lo: &lo,
                hi: &hi,
                rows: &rows,
                rhs: &rhs,
            };
            let mut x = vec![0.0; n];
            let outcome = qp.solve(&p, &mut x);
            assert!(
                matches!(outcome, QpOutcome::Solved { .. }),
                "case {case}: {outcome:?}"
            );
            // Feasible to the solver's tolerance, 1e-10 along a unit normal in the scaled
            // variables (the interior point is only to its own, about 1e-8).
            for j in 0..n {
                assert!(
                    x[j] >= lo[j] - 1e-10 && x[j] <= hi[j] + 1e-10,
                    "case {case}: x {} in [{}, {}], w {}",
                    x[j],
                    lo[j],
                    hi[j],
                    weights[j]
                );
            }
            for k in 0..m {
                let g = &rows[k * n..(k + 1) * n];
                let gx: f64 = g.iter().zip(&x).map(|(a, b)| a * b).sum();
                assert!(
                    gx >= rhs[k] - 1e-9,
                    "case {case}: row {k} short by {}",
                    rhs[k] - gx
                );
                binding += usize::from(gx - rhs[k] < 1e-9);
            }
            let cost = |x: &[f64]| -> f64 {
                (0..n)
                    .map(|j| 0.5 * weights[j] * (x[j] - target[j]).powi(2))
                    .sum()
            };
            if let Some(reference) = clarabel_solution(&p) {
                compared += 1;
                // Its point is feasible only to its tolerance, so compare costs with slack for
                // that, and the points in the metric of the weights.
                let (ours, theirs) = (cost(&x), cost(&reference));
                assert!(
                    ours <= theirs * (1.0 + 1e-6) + 1e-6,
                    "case {case}: {ours} > {theirs}"
                );
                let dist: f64 = (0..n)
                    .map(|j| weights[j] * (x[j] - reference[j]).powi(2))
                    .sum::<f64>()
                    .sqrt();
                assert!(dist <= 1e-3 * (1.0 + theirs.sqrt()), "case {case}: {dist}");
            }
        }
        println!("{compared} of 400 compared with clarabel, {binding} binding rows");
        assert!(compared >= 360 && binding >= 400, "{compared} {binding}");
    }

    #[test]
    fn bad_input_is_refused_without_touching_x() {
        let mut qp = DenseQp::new(2, 1);
        let mut x = [7.0, 7.0];
        let base = QpProblem {
            weights: &[1.0, 1.0],
            target: &[0.0, 0.0],
            lo: &[-1.0; 2],
            hi: &[1.0; 2],
            rows: &[1.0, 0.0],
            rhs: &[0.5],
        };
        for p in [
            QpProblem {
                weights: &[1.0, 0.0],
                ..base
            },
            QpProblem {
                target: &[f64::NAN, 0.0],
                ..base
            },
            QpProblem {
                rows: &[1.0],
                ..base
            },
            QpProblem {
                rhs: &[0.5, 1.0, 2.0],
                rows: &[0.0; 6],
                ..base
            },
        ] {
            assert_eq!(qp.solve(&p, &mut x), QpOutcome::BadInput);
            assert_eq!(x, [7.0, 7.0]);
        }
        assert!(matches!(qp.solve(&base, &mut x), QpOutcome::Solved { .. }));
        assert_eq!(x, [0.5, 0.0]);
    }
}
