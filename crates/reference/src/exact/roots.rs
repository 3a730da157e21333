//! Real roots of small polynomials on an interval, isolated by the roots of the derivative and refined by
//! bisection to the last bit: no closed-form cubic or quartic formula, so no cancellation to lose roots to.

/// Most coefficients handled (degree 4: the torus quartic).
const MAX_COEFFICIENTS: usize = 5;

/// A polynomial `Σ c[k]·x^k`, `c` from the constant term up.
fn evaluate(c: &[f64], x: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &ck| acc * x + ck)
}

/// The real roots of `Σ c[k]·x^k` (constant term first, at most degree 4) in `[lo, hi]`, ascending, each to
/// about one ulp. Roots of even multiplicity that never change sign are found only where the polynomial is
/// exactly zero; for ray casting they are tangent grazes, a set of measure zero.
pub(crate) fn real_roots(c: &[f64], lo: f64, hi: f64) -> Vec<f64> {
    let mut c = &c[..c.len().min(MAX_COEFFICIENTS)];
    while let Some((&last, rest)) = c.split_last() {
        if last != 0.0 {
            break;
        }
        c = rest;
    }
    if lo.partial_cmp(&hi).is_none_or(|o| o.is_gt()) || c.len() < 2 {
        return Vec::new();
    }
    if c.len() == 2 {
        let x = -c[0] / c[1];
        return if (lo..=hi).contains(&x) { vec![x] } else { Vec::new() };
    }
    // Between consecutive roots of the derivative the polynomial is monotone: at most one root each.
    let derivative: Vec<f64> = c.iter().enumerate().skip(1).map(|(k, &ck)| k as f64 * ck).collect();
    let mut knots = vec![lo];
    knots.extend(real_roots(&derivative, lo, hi));
    knots.push(hi);
    let mut roots: Vec<f64> = Vec::new();
    for pair in knots.windows(2) {
        if let Some(x) = monotone_root(c, pair[0], pair[1])
            && roots.last().is_none_or(|&last| x > last)
        {
            roots.push(x);
        }
    }
    roots
}

/// The root of `c` in `[a, b]`, where `c` is monotone, if it changes sign there (or is zero at an end).
fn monotone_root(c: &[f64], mut a: f64, mut b: f64) -> Option<f64> {
    let (fa, fb) = (evaluate(c, a), evaluate(c, b));
    if fa == 0.0 {
        return Some(a);
    }
    if fb == 0.0 {
        return Some(b);
    }
    if fa.signum() == fb.signum() || !fa.is_finite() || !fb.is_finite() {
        return None;
    }
    let rising = fb > 0.0;
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            break;
        }
        let fm = evaluate(c, m);
        if fm == 0.0 {
            return Some(m);
        }
        if (fm > 0.0) == rising {
            b = m;
        } else {
            a = m;
        }
    }
    Some(0.5 * (a + b))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The coefficients of `Π (x − r)`, constant term first.
    fn from_roots(roots: &[f64]) -> Vec<f64> {
        let mut c = vec![1.0];
        for &r in roots {
            let mut next = vec![0.0; c.len() + 1];
            for (k, &ck) in c.iter().enumerate() {
                next[k + 1] += ck;
                next[k] -= r * ck;
            }
            c = next;
        }
        c
    }

    #[test]
    fn quartic_with_four_close_roots_gives_all_four_to_rounding() {
        let expected = [0.5, 0.5001, 2.0, 3.75];
        let found = real_roots(&from_roots(&expected), 0.0, 10.0);
        assert_eq!(found.len(), 4, "{found:?}");
        for (f, e) in found.iter().zip(expected) {
            assert!((f - e).abs() < 1e-9, "{found:?}");
        }
    }

    #[test]
    fn only_roots_inside_the_interval_are_returned() {
        let c = from_roots(&[-1.0, 0.25, 4.0]);
        assert_eq!(real_roots(&c, 0.0, 1.0).len(), 1);
        assert!(real_roots(&c, 5.0, 6.0).is_empty());
        // x² + 1: no real roots; a zero polynomial and a constant: none either.
        assert!(real_roots(&[1.0, 0.0, 1.0], -10.0, 10.0).is_empty());
        assert!(real_roots(&[0.0, 0.0, 0.0], -1.0, 1.0).is_empty());
        assert!(real_roots(&[2.0], -1.0, 1.0).is_empty());
    }

    #[test]
    fn trailing_zero_coefficients_lower_the_degree() {
        let found = real_roots(&[-2.0, 1.0, 0.0, 0.0], 0.0, 5.0);
        assert_eq!(found, vec![2.0]);
    }
}
