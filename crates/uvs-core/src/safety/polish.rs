//! The active-set polish of an interior-point solution.

use nalgebra::{Matrix6, Vector6};

/// Active-set polish of an interior-point solution (as OSQP does): the constraints the solver
/// found active (dual above slack) are solved as equalities, `x = q̇_des − A_actᵀ·μ` with
/// `(A_act·A_actᵀ)·μ = A_act·q̇_des − b_act`. Accepted only if `μ ≥ 0` and every constraint
/// holds, which makes `x` the QP's exact solution (KKT), to rounding instead of to the solver's
/// tolerance (≈ 1e-6 in `x`).
pub(super) struct Polish<'a> {
    pub(super) n: usize,
    pub(super) lo: &'a [f64],
    pub(super) hi: &'a [f64],
    pub(super) damper_a: &'a [f64],
    pub(super) damper_b: &'a [f64],
    pub(super) rows: usize,
}

/// Most constraints the polish handles at once (the Gram matrix is a `Matrix6`).
const POLISH_MAX: usize = 6;

impl Polish<'_> {
    /// Entry `j` of row `i` of `A` in `A·q̇ ≤ b` (rows: `+e_j`, `−e_j`, `−a_k`).
    fn a(&self, i: usize, j: usize) -> f64 {
        let n = self.n;
        if i < n {
            if i == j { 1.0 } else { 0.0 }
        } else if i < 2 * n {
            if i - n == j { -1.0 } else { 0.0 }
        } else {
            -self.damper_a[(i - 2 * n) * n + j]
        }
    }

    fn b(&self, i: usize) -> f64 {
        let n = self.n;
        if i < n {
            self.hi[i]
        } else if i < 2 * n {
            -self.lo[i - n]
        } else {
            -self.damper_b[i - 2 * n]
        }
    }

    pub(super) fn run(&self, des: &[f64], s: &[f64], z: &[f64], x: &mut [f64]) -> bool {
        let n = self.n;
        let m = 2 * n + self.rows;
        if s.len() < m || z.len() < m || x.len() != n {
            return false;
        }
        let mut active = [0usize; POLISH_MAX];
        let mut k = 0;
        for i in 0..m {
            if z[i] > s[i] {
                if k == POLISH_MAX.min(n) {
                    return false;
                }
                active[k] = i;
                k += 1;
            }
        }
        let mut gram = Matrix6::<f64>::identity();
        let mut rhs = Vector6::<f64>::zeros();
        for p in 0..k {
            for r in 0..k {
                gram[(p, r)] = (0..n)
                    .map(|j| self.a(active[p], j) * self.a(active[r], j))
                    .sum();
            }
            rhs[p] = (0..n).map(|j| self.a(active[p], j) * des[j]).sum::<f64>() - self.b(active[p]);
        }
        let Some(chol) = gram.cholesky() else {
            return false;
        };
        let mu = chol.solve(&rhs);
        if mu.iter().take(k).any(|v| !(v.is_finite() && *v >= -1e-12)) {
            return false;
        }
        for (j, xj) in x.iter_mut().enumerate() {
            *xj = des[j] - (0..k).map(|p| mu[p] * self.a(active[p], j)).sum::<f64>();
        }
        (0..m).all(|i| {
            let ax: f64 = (0..n).map(|j| self.a(i, j) * x[j]).sum();
            ax <= self.b(i) + 1e-10 * (1.0 + self.b(i).abs())
        })
    }
}
