//! Chi-square tail probabilities and quantiles for the residual tests.
//!
//! Every test in calibration has an even number of degrees of freedom (4 per stereo corner,
//! 6 for a pose difference), for which the chi-square survival function has a closed form,
//! `P(χ²_{2k} > x) = e^{−x/2} Σ_{i<k} (x/2)^i / i!`. It is evaluated in log space (no overflow or
//! underflow for any `k` used here), and quantiles are found by bisection. No tables, no
//! approximations, no allocation.

/// Largest number of degrees of freedom [`chi2_survival`] and [`chi2_upper_quantile`] accept.
pub const MAX_DOF: usize = 1000;

/// `P(χ²_dof > x)` for an even `dof` in `2..=MAX_DOF`; `None` for an odd, zero or too large `dof`
/// or a NaN `x`. Exact up to rounding.
pub fn chi2_survival(x: f64, dof: usize) -> Option<f64> {
    if dof == 0 || dof % 2 != 0 || dof > MAX_DOF || x.is_nan() {
        return None;
    }
    if x <= 0.0 {
        return Some(1.0);
    }
    if x.is_infinite() {
        return Some(0.0);
    }
    let y = 0.5 * x;
    let ln_y = y.ln();
    // log of the terms (x/2)^i / i!, summed with a running maximum shift.
    let mut ln_term = 0.0_f64;
    let mut ln_max = 0.0_f64;
    let mut sum_scaled = 1.0_f64; // Σ exp(ln_term_i − ln_max)
    for i in 1..dof / 2 {
        ln_term += ln_y - (i as f64).ln();
        if ln_term > ln_max {
            sum_scaled = sum_scaled * (ln_max - ln_term).exp() + 1.0;
            ln_max = ln_term;
        } else {
            sum_scaled += (ln_term - ln_max).exp();
        }
    }
    Some((ln_max + sum_scaled.ln() - y).exp().min(1.0))
}

/// The `x` with `P(χ²_dof > x) = p` (the upper-tail quantile), for an even `dof` in
/// `2..=MAX_DOF` and `0 < p < 1`; `None` otherwise. Bisection to a relative width of 1e-12.
pub fn chi2_upper_quantile(p: f64, dof: usize) -> Option<f64> {
    if !(p > 0.0 && p < 1.0) {
        return None;
    }
    chi2_survival(1.0, dof)?;
    let mut lo = 0.0_f64;
    let mut hi = dof as f64 + 10.0;
    // The survival function decreases; grow the bracket until it holds the quantile.
    while chi2_survival(hi, dof)? > p {
        lo = hi;
        hi *= 2.0;
        if hi > 1e12 {
            return None;
        }
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if chi2_survival(mid, dof)? > p {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo <= 1e-12 * hi {
            break;
        }
    }
    Some(0.5 * (lo + hi))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_dof_is_exponential() {
        for &x in &[0.1, 1.0, 5.0, 40.0] {
            let s = chi2_survival(x, 2).unwrap_or(f64::NAN);
            assert!((s - (-0.5 * x).exp()).abs() < 1e-15 * (1.0 + s));
        }
        let q = chi2_upper_quantile(1e-6, 2).unwrap_or(f64::NAN);
        assert!((q - (-2.0 * 1e-6_f64.ln())).abs() < 1e-9);
    }

    #[test]
    fn matches_published_quantiles() {
        // Standard tables: χ²₄(0.999) = 18.467, χ²₆(0.999) = 22.458, χ²₁₆(0.999) = 39.252,
        // χ²₁₀₀(0.99) = 135.807.
        let cases = [
            (1e-3, 4, 18.467),
            (1e-3, 6, 22.458),
            (1e-3, 16, 39.252),
            (1e-2, 100, 135.807),
        ];
        for (p, dof, expected) in cases {
            let q = chi2_upper_quantile(p, dof).unwrap_or(f64::NAN);
            assert!((q - expected).abs() < 2e-3, "dof {dof}: {q} vs {expected}");
        }
    }

    #[test]
    fn refuses_odd_dof_and_bad_p() {
        assert!(chi2_survival(1.0, 3).is_none());
        assert!(chi2_survival(1.0, 0).is_none());
        assert!(chi2_upper_quantile(0.0, 4).is_none());
        assert!(chi2_upper_quantile(f64::NAN, 4).is_none());
    }
}
