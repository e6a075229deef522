//! Chi-square quantiles for the filter's gates, for integer degrees of freedom (see
//! [`chi_square_quantile`]).

use super::{EkfError, MAX_CHI_SQUARE_DOF};

/// Quantile of the chi-square distribution with `dof` degrees of freedom: the `x` with
/// `P(χ²_dof ≤ x) = probability`.
///
/// For 2 dof it is the closed form `x = −2 ln(1 − p)`. Otherwise Newton's method (safeguarded
/// by bisection on a bracket) solves `F(x) = p`, with the CDF
/// `F(x) = P(k/2, x/2)` (regularised lower incomplete gamma function) computed exactly for even
/// `k` as `1 − e^{−y} Σ_{j<k/2} y^j/j!` (`y = x/2`; for 4 dof, `1 − (1 + x/2)e^{−x/2}`), and for
/// odd `k` (or very large `y`) from the series `P(a, y) = y^a e^{−y}/Γ(a+1) · Σ_n yⁿ/((a+1)…(a+n))`,
/// whose terms are all positive. Accurate to about 1e-12 relative.
///
/// # Errors
/// [`EkfError::InvalidProbability`] unless `0 < probability < 1`;
/// [`EkfError::InvalidDegreesOfFreedom`] unless `1 ≤ dof ≤ MAX_CHI_SQUARE_DOF`.
pub fn chi_square_quantile(probability: f64, dof: u32) -> Result<f64, EkfError> {
    if !(probability > 0.0 && probability < 1.0) {
        return Err(EkfError::InvalidProbability { probability });
    }
    if dof == 0 || dof > MAX_CHI_SQUARE_DOF {
        return Err(EkfError::InvalidDegreesOfFreedom { dof });
    }
    if dof == 2 {
        return Ok(-2.0 * (-probability).ln_1p());
    }
    // Bracket: F(lo) ≤ p ≤ F(hi). F(x) → 1, so doubling terminates (x stays far below overflow
    // for any p < 1 representable in f64 and dof ≤ MAX_CHI_SQUARE_DOF).
    let mut lo = 0.0_f64;
    let mut hi = f64::from(dof).max(1.0);
    while chi_square_cdf(hi, dof) < probability && hi < 1e12 {
        lo = hi;
        hi *= 2.0;
    }
    let mut x = 0.5 * (lo + hi);
    for _ in 0..500 {
        let residual = chi_square_cdf(x, dof) - probability;
        if residual < 0.0 {
            lo = x;
        } else {
            hi = x;
        }
        let pdf = chi_square_pdf(x, dof);
        let newton = x - residual / pdf;
        let next = if pdf > 0.0 && newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
        if (next - x).abs() <= 1e-14 * x || hi - lo <= 1e-15 * hi {
            return Ok(next);
        }
        x = next;
    }
    Ok(x)
}

/// CDF of the chi-square distribution (see [`chi_square_quantile`]).
fn chi_square_cdf(x: f64, dof: u32) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    let y = 0.5 * x;
    if dof % 2 == 0 && y < 700.0 {
        // Poisson tail: Q(k/2, y) = e^{−y} Σ_{j<k/2} y^j/j!, exact for integer k/2.
        let mut term = (-y).exp();
        let mut survival = term;
        for j in 1..dof / 2 {
            term *= y / f64::from(j);
            survival += term;
        }
        return (1.0 - survival).clamp(0.0, 1.0);
    }
    let a = 0.5 * f64::from(dof);
    let mut term = 1.0_f64;
    let mut sum = 1.0_f64;
    let mut n = 1.0_f64;
    // Terms grow while y > a + n, then decay geometrically; this bound covers every y the
    // quantile search can reach.
    while n < 1e6 {
        term *= y / (a + n);
        sum += term;
        if term <= sum * 1e-17 {
            break;
        }
        n += 1.0;
    }
    let log_p = a * y.ln() - y - ln_gamma_half_integer(a + 1.0) + sum.ln();
    log_p.exp().clamp(0.0, 1.0)
}

/// Density of the chi-square distribution, `½ y^{a−1} e^{−y} / Γ(a)` with `y = x/2`, `a = k/2`.
fn chi_square_pdf(x: f64, dof: u32) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    let a = 0.5 * f64::from(dof);
    let y = 0.5 * x;
    0.5 * ((a - 1.0) * y.ln() - y - ln_gamma_half_integer(a)).exp()
}

/// `ln Γ(a)` for `a` a positive multiple of ½, by `Γ(z + 1) = z·Γ(z)` down to `Γ(1) = 1` or
/// `Γ(½) = √π` (exact in f64 for every `a` used here).
pub(super) fn ln_gamma_half_integer(a: f64) -> f64 {
    let mut z = a;
    let mut ln_gamma = 0.0;
    while z > 1.0 {
        z -= 1.0;
        ln_gamma += z.ln();
    }
    if z < 0.75 {
        ln_gamma += 0.5 * std::f64::consts::PI.ln();
    }
    ln_gamma
}
