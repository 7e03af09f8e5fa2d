//! The closed forms of the planar convected wave's integral over one sphere (the
//! paper's Friedlander and any decay b, with the waveform's end), their series
//! branches free of cancellation, and the bounds the peak search uses.

use super::{planar_phase, Phase};
use crate::model::exp::exp;

/// Coefficients of (sinh k - k cosh k) / k^2 = -sum_{n>=1} 2n k^(2n-1) / (2n+1)!, as a
/// polynomial in k^2 after factoring k out (n = 1..10; enough for k < 0.5).
pub(super) const SINH_SERIES: [f64; 10] = {
    let mut c = [0.0; 10];
    let mut n = 1;
    while n <= 10 {
        // (2n+1)!
        let mut f = 1.0;
        let mut j = 2;
        while j <= 2 * n + 1 {
            f *= j as f64;
            j += 1;
        }
        c[n - 1] = -2.0 * n as f64 / f;
        n += 1;
    }
    c
};

/// Coefficients of 1 - (1 + L) e^(-L) = sum_{m>=2} (-1)^m (m-1) L^m / m!, as a polynomial
/// in L after factoring L^2 out (m = 2..21; enough for |L| < 0.5).
pub(super) const GAMMA2_SERIES: [f64; 20] = {
    let mut c = [0.0; 20];
    let mut m = 2;
    let mut fact = 2.0;
    while m <= 21 {
        let sign = if m % 2 == 0 { 1.0 } else { -1.0 };
        c[m - 2] = sign * (m - 1) as f64 / fact;
        m += 1;
        fact *= m as f64;
    }
    c
};

/// sinh k by its Taylor series for k < 0.5 (k + k^3/3! + ... + k^17/17!), else libm.
#[inline]
pub(super) fn sinh(k: f64) -> f64 {
    const C: [f64; 9] = {
        let mut c = [0.0; 9];
        let mut i = 0;
        let mut f = 1.0;
        while i < 9 {
            c[i] = 1.0 / f;
            f *= ((2 * i + 2) * (2 * i + 3)) as f64;
            i += 1;
        }
        c
    };
    // Below 1/8 (every sphere of the default vehicle) the terms past k^11/11! are below
    // 1e-21 relative.
    if k.abs() < 0.125 {
        k * horner(&C[..6], k * k)
    } else if k.abs() < 0.5 {
        k * horner(&C, k * k)
    } else {
        k.sinh()
    }
}

#[inline]
pub(super) fn horner(c: &[f64], x: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &ci| acc * x + ci)
}

/// (sinh k - k cosh k) / k^2, by its series for small k (no cancellation).
#[inline]
pub(super) fn sinh_minus_kcosh_over_k2(k: f64) -> f64 {
    // Below 1/8 the terms past n = 6 are below 1e-21 relative.
    if k < 0.125 {
        k * horner(&SINH_SERIES[..6], k * k)
    } else if k < 0.5 {
        k * horner(&SINH_SERIES, k * k)
    } else {
        (k.sinh() - k * k.cosh()) / (k * k)
    }
}

/// 1 - (1 + L) e^(-L), the lower incomplete gamma function gamma(2, L), by series for small L.
#[inline]
pub(super) fn gamma2(l: f64) -> f64 {
    // Below 1/4 the terms past L^15 are below 1e-20 relative.
    if l.abs() < 0.25 {
        l * l * horner(&GAMMA2_SERIES[..14], l)
    } else if l.abs() < 0.5 {
        l * l * horner(&GAMMA2_SERIES, l)
    } else {
        1.0 - (1.0 + l) * exp(-l)
    }
}

/// The dimensionless integral I = integral over the loaded part of
/// f(s0 - kappa u) u du, u in [-1, 1], for the planar convected wave in `phase`.
/// The diffractive force is F = -2 pi R^2 Ps I e.
///
/// Closed forms (with L = s0 + kappa, the loaded length in s):
/// - Inside: I = [gamma2(L) - kappa L e^(-L)] / kappa^2
/// - Passed: I = 2 e^(-s0) [(1 + s0) (sinh k - k cosh k) / k^2 + sinh k]
///
/// both free of cancellation for small kappa (series branches).
#[inline]
pub fn planar_integral(s0: f64, kappa: f64, phase: Phase) -> f64 {
    match phase {
        Phase::Ahead => 0.0,
        Phase::Inside => {
            let l = s0 + kappa;
            (gamma2(l) - kappa * l * exp(-l)) / (kappa * kappa)
        }
        Phase::Passed => 2.0 * exp(-s0) * ((1.0 + s0) * sinh_minus_kcosh_over_k2(kappa) + sinh(kappa)),
    }
}

/// Terms of the series below (enough for |x| < 2 to 1e-25).
const TERMS: usize = 30;

/// c[m] = sign^m * num(m) / den(m)!, built at compile time: the coefficients of the
/// series of the general planar integral's functions.
const fn series(alternating: bool, num_mul: f64, num_add: f64, den_offset: usize, extra_den: [f64; 2]) -> [f64; TERMS] {
    let mut c = [0.0; TERMS];
    let mut m = 0;
    while m < TERMS {
        // (m + den_offset)!
        let mut f = 1.0;
        let mut j = 2;
        while j <= m + den_offset {
            f *= j as f64;
            j += 1;
        }
        let sign = if alternating && m % 2 == 1 { -1.0 } else { 1.0 };
        // extra_den: a factor (m + extra_den[0]) when extra_den[1] > 0.
        let extra = if extra_den[1] > 0.0 { m as f64 + extra_den[0] } else { 1.0 };
        c[m] = sign * (num_mul * m as f64 + num_add) / (f * extra);
        m += 1;
    }
    c
}

/// p(x) = (x - 1 + e^(-x)) / x^2 = sum (-x)^m / (m+2)!
const P_SERIES: [f64; TERMS] = series(true, 0.0, 1.0, 2, [0.0, 0.0]);
/// q(x) = (2 - x - (x + 2) e^(-x)) / x^3 = -sum (m+1) (-x)^m / (m+3)!
const Q_SERIES: [f64; TERMS] = series(true, -1.0, -1.0, 3, [0.0, 0.0]);
/// r1(x) = (1 - e^(-x)) / x = sum (-x)^m / (m+1)!
const R1_SERIES: [f64; TERMS] = series(true, 0.0, 1.0, 1, [0.0, 0.0]);
/// r2(x) = (1 - (1 + x) e^(-x)) / x^2 = sum (m+1) (-x)^m / (m+2)!
const R2_SERIES: [f64; TERMS] = series(true, 1.0, 1.0, 2, [0.0, 0.0]);
/// k_n(y) = integral_0^1 t^n e^(y t) dt = sum y^m / (m! (m+n+1)), n = 1, 2.
const K1_SERIES: [f64; TERMS] = series(false, 0.0, 1.0, 0, [2.0, 1.0]);
const K2_SERIES: [f64; TERMS] = series(false, 0.0, 1.0, 0, [3.0, 1.0]);
/// m_n(b) = integral_0^1 s^n e^(-b s) ds = sum (-b)^m / (m! (m+n+1)), n = 0, 1, 2.
const M0_SERIES: [f64; TERMS] = series(true, 0.0, 1.0, 0, [1.0, 1.0]);
const M1_SERIES: [f64; TERMS] = series(true, 0.0, 1.0, 0, [2.0, 1.0]);
const M2_SERIES: [f64; TERMS] = series(true, 0.0, 1.0, 0, [3.0, 1.0]);

/// Below this |argument| the functions come from their series, above from their closed
/// forms (which no longer cancel there).
const SERIES_BELOW: f64 = 2.0;

/// The series' value where |x| < SERIES_BELOW (as many terms as |x| needs for 1e-18
/// relative: the m-th term is at most |x|^m / (m + 1)!), else the closed form.
#[inline]
fn by_series_or(c: &[f64; TERMS], x: f64, closed: impl FnOnce() -> f64) -> f64 {
    let a = x.abs();
    if a < 0.125 {
        horner(&c[..11], x)
    } else if a < 0.5 {
        horner(&c[..17], x)
    } else if a < SERIES_BELOW {
        horner(c, x)
    } else {
        closed()
    }
}

/// B(k) = integral_{-1}^{1} v^2 e^(-k v) dv = sum 2 k^(2n) / ((2n)! (2n+3)), even in k.
#[inline]
fn b_integral(k: f64) -> f64 {
    const C: [f64; 15] = {
        let mut c = [0.0; 15];
        let mut n = 0;
        let mut f = 1.0; // (2n)!
        while n < 15 {
            c[n] = 2.0 / (f * (2 * n + 3) as f64);
            f *= ((2 * n + 1) * (2 * n + 2)) as f64;
            n += 1;
        }
        c
    };
    if k.abs() < 1.0 {
        horner(&C, k * k)
    } else {
        2.0 * ((k * k + 2.0) * k.sinh() - 2.0 * k * k.cosh()) / (k * k * k)
    }
}

/// The dimensionless integral I of [`planar_integral`] for the waveform
/// f_b(s) = (1 - s) e^(-b s) of decay b >= 0, ending at s = 1 where `tail` says so
/// (`tail` is where the end of the positive phase is relative to the sphere; Ahead for
/// a waveform without end). With the loaded interval [a, c] of s,
/// I = (1 / kappa^2) integral_a^c (1 - s) (s0 - s) e^(-b s) ds, in closed form:
///
/// - front inside, tail ahead (a = 0, c = L = s0 + kappa):
///   I = (G - kappa H) / kappa^2, G = L^2 p(bL) + L^3 q(bL), H = L r1(bL) - L^2 r2(bL);
/// - engulfed, tail ahead (a = s0 - kappa, c = s0 + kappa), with k = b kappa:
///   I = e^(-b s0) [kappa B(k) - 2 (1 - s0) A(k)], A = (sinh k - k cosh k) / k^2;
/// - engulfed, tail inside (a = s0 - kappa, c = 1), with N = 1 - a:
///   I = e^(-b) [N^3 k2(bN) + (kappa - N) N^2 k1(bN)] / kappa^2;
/// - front and tail inside (a sphere longer than the positive phase, a = 0, c = 1):
///   I = [s0 m0(b) - (1 + s0) m1(b) + m2(b)] / kappa^2;
/// - tail passed: 0.
///
/// Each function of b times a length comes from its series where its closed form would
/// cancel, so the result keeps its precision for small kappa and for b down to 0.
pub fn planar_integral_general(s0: f64, kappa: f64, b: f64, phase: Phase, tail: Phase) -> f64 {
    match (phase, tail) {
        (Phase::Ahead, _) | (_, Phase::Passed) => 0.0,
        (Phase::Inside, Phase::Ahead) => {
            let l = s0 + kappa;
            let x = b * l;
            let e = || (-x).exp();
            let p = by_series_or(&P_SERIES, x, || (x - 1.0 + e()) / (x * x));
            let q = by_series_or(&Q_SERIES, x, || (2.0 - x - (x + 2.0) * e()) / (x * x * x));
            let r1 = by_series_or(&R1_SERIES, x, || (1.0 - e()) / x);
            let r2 = by_series_or(&R2_SERIES, x, || (1.0 - (1.0 + x) * e()) / (x * x));
            let g = l * l * (p + l * q);
            let h = l * (r1 - l * r2);
            (g - kappa * h) / (kappa * kappa)
        }
        (Phase::Passed, Phase::Ahead) => {
            let k = b * kappa;
            (-b * s0).exp() * (kappa * b_integral(k) - 2.0 * (1.0 - s0) * sinh_minus_kcosh_over_k2(k))
        }
        (Phase::Passed, Phase::Inside) => {
            let n = 1.0 - (s0 - kappa);
            let y = b * n;
            let k1 = by_series_or(&K1_SERIES, y, || (y.exp() * (y - 1.0) + 1.0) / (y * y));
            let k2 = by_series_or(&K2_SERIES, y, || (y.exp() * (y * y - 2.0 * y + 2.0) - 2.0) / (y * y * y));
            (-b).exp() * n * n * (n * k2 + (kappa - n) * k1) / (kappa * kappa)
        }
        (Phase::Inside, Phase::Inside) => {
            let e = || (-b).exp();
            let m0 = by_series_or(&M0_SERIES, b, || (1.0 - e()) / b);
            let m1 = by_series_or(&M1_SERIES, b, || (1.0 - (1.0 + b) * e()) / (b * b));
            let m2 = by_series_or(&M2_SERIES, b, || (2.0 - (b * b + 2.0 * b + 2.0) * e()) / (b * b * b));
            (s0 * m0 - (1.0 + s0) * m1 + m2) / (kappa * kappa)
        }
    }
}

/// The phase of the end of the positive phase (s = 1) relative to a sphere, for the
/// planar wave: like [`planar_phase`] with s0 - 1.
#[inline]
pub fn planar_tail_phase(s0: f64, kappa: f64) -> Phase {
    planar_phase(s0 - 1.0, kappa)
}

/// The largest |I| the engulfed sphere sees from s0 on (planar wave, fixed kappa):
/// max over s >= s0 of |planar_integral(s, kappa, Passed)|.
///
/// In the passed phase I(s) = 2 e^(-s) (alpha + A s) with A = (sinh k - k cosh k) / k^2 < 0
/// and alpha = A + sinh k > 0. Its magnitude falls until the zero s_z = -alpha / A
/// (about 2), rises to the local maximum at s* = s_z + 1 (about 3), where
/// |I| = 2 |A| e^(-s*), and falls for ever after. So the bound is |I(s0)| or, before s*,
/// the larger of |I(s0)| and |I(s*)|.
#[inline]
pub fn planar_passed_bound(s0: f64, kappa: f64) -> f64 {
    let (alpha, a) = planar_passed_coefficients(kappa);
    planar_passed_bound_with(s0, alpha, a, (-s0).exp())
}

/// [`planar_passed_bound`] from the coefficients of [`planar_passed_coefficients`] and
/// e^(-s0), for callers that have them.
#[inline]
pub fn planar_passed_bound_with(s0: f64, alpha: f64, a: f64, exp_minus_s0: f64) -> f64 {
    let now = (2.0 * exp_minus_s0 * (alpha + a * s0)).abs();
    let s_star = 1.0 - alpha / a;
    if s0 >= s_star {
        now
    } else {
        now.max(2.0 * a.abs() * (-s_star).exp())
    }
}

/// (alpha, A) of the passed phase, I(s) = 2 e^(-s) (alpha + A s): A = (sinh k - k cosh k) / k^2
/// and alpha = A + sinh k.
#[inline]
pub fn planar_passed_coefficients(kappa: f64) -> (f64, f64) {
    let a = sinh_minus_kcosh_over_k2(kappa);
    (a + sinh(kappa), a)
}

/// The largest value over u >= 0 of e^(-r u) (a0 + a1 u + a2 u^2), for r > 0 and
/// a0, a1, a2 >= 0: at u = 0 or where the derivative vanishes,
/// -(a2 r) u^2 + (2 a2 - a1 r) u + (a1 - a0 r) = 0.
pub fn decaying_quadratic_max(r: f64, a0: f64, a1: f64, a2: f64) -> f64 {
    let g = |u: f64| (-r * u).exp() * (a0 + u * (a1 + u * a2));
    let mut best = a0;
    let (qa, qb, qc) = (-a2 * r, 2.0 * a2 - a1 * r, a1 - a0 * r);
    let mut roots = [f64::NAN; 2];
    if qa != 0.0 {
        let disc = qb * qb - 4.0 * qa * qc;
        if disc >= 0.0 {
            let sq = disc.sqrt();
            roots = [(-qb + sq) / (2.0 * qa), (-qb - sq) / (2.0 * qa)];
        }
    } else if qb != 0.0 {
        roots[0] = -qc / qb;
    }
    for u in roots {
        if u > 0.0 && u.is_finite() {
            best = best.max(g(u));
        }
    }
    best
}
