//! Loads on one sphere (SPEC section 4): the diffractive force of the planar
//! convected wave in closed form, the spherical-wave force by quadrature split at
//! the front, and drag.

use super::blast::{ArrivalTime, PeakLaw};
use super::exp::exp;
use super::quadrature::Rule;

/// Where the front is relative to one sphere. Within an integration step the phase
/// is frozen and the formula of that phase is used (continued analytically a little
/// past its boundary), so the right-hand side is smooth within every step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
pub enum Phase {
    /// The front has not reached the sphere: no load.
    Ahead = 0,
    /// The front is crossing the sphere.
    Inside = 1,
    /// The sphere is engulfed.
    Passed = 2,
}

impl Phase {
    pub fn from_u8(v: u8) -> Option<Phase> {
        match v {
            0 => Some(Phase::Ahead),
            1 => Some(Phase::Inside),
            2 => Some(Phase::Passed),
            _ => None,
        }
    }
}

/// The phase of the planar wave given s0 = (t - t_a(d)) / tau and kappa = R / (c tau).
#[inline]
pub fn planar_phase(s0: f64, kappa: f64) -> Phase {
    if s0 < -kappa {
        Phase::Ahead
    } else if s0 < kappa {
        Phase::Inside
    } else {
        Phase::Passed
    }
}

/// Coefficients of (sinh k - k cosh k) / k^2 = -sum_{n>=1} 2n k^(2n-1) / (2n+1)!, as a
/// polynomial in k^2 after factoring k out (n = 1..10; enough for k < 0.5).
const SINH_SERIES: [f64; 10] = {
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
const GAMMA2_SERIES: [f64; 20] = {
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
fn sinh(k: f64) -> f64 {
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
fn horner(c: &[f64], x: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &ci| acc * x + ci)
}

/// (sinh k - k cosh k) / k^2, by its series for small k (no cancellation).
#[inline]
fn sinh_minus_kcosh_over_k2(k: f64) -> f64 {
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
fn gamma2(l: f64) -> f64 {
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

/// What the planar force needs of the blast at the sphere's centre. It holds the
/// reciprocals of the duration and of the front speed (the interpolant gives dt_a/dr
/// itself), so that s0 and kappa take no division.
#[derive(Debug, Clone, Copy)]
pub struct CentreBlast {
    pub ps: f64,
    /// 1 / tau.
    pub inv_tau: f64,
    /// 1 / c: the front's slowness dt_a/dr at the centre distance.
    pub slowness: f64,
    /// Absolute arrival time at the centre.
    pub ta: f64,
}

impl CentreBlast {
    /// From Ps, tau, the front speed c and the arrival time.
    pub fn new(ps: f64, tau: f64, c: f64, ta: f64) -> CentreBlast {
        CentreBlast { ps, inv_tau: 1.0 / tau, slowness: 1.0 / c, ta }
    }

    /// s0 = (t - t_a) / tau, the time since arrival in units of tau.
    #[inline]
    pub fn s0(&self, t: f64) -> f64 {
        (t - self.ta) * self.inv_tau
    }

    /// kappa = R / (c tau), the sphere's crossing half-time in units of tau.
    #[inline]
    pub fn kappa(&self, radius: f64) -> f64 {
        radius * self.slowness * self.inv_tau
    }
}

/// Magnitude along e (positive = away from the charge) of the planar diffractive force.
#[inline]
pub fn planar_force(radius: f64, b: &CentreBlast, t: f64, phase: Phase) -> f64 {
    -2.0 * std::f64::consts::PI * radius * radius * b.ps * planar_integral(b.s0(t), b.kappa(radius), phase)
}

/// Spherical-wave force (SPEC 4.2): each surface ring at u = cos(gamma) sits at
/// xi(u) = sqrt(d^2 + R^2 + 2 d R u) with its own Ps, tau and arrival time. The loaded
/// part u <= u_f (the front at xi = r_f(t)) is smooth, so a Gauss-Legendre rule on
/// [-1, u_f] (two panels) converges fast. In phase `Inside` u_f comes from the front
/// radius and may stray slightly outside [-1, 1] (analytic continuation within a step).
pub fn spherical_force(d: f64, radius: f64, t: f64, phase: Phase, law: &PeakLaw, arrival: &ArrivalTime, rule: &Rule) -> f64 {
    let u_f = match phase {
        Phase::Ahead => return 0.0,
        Phase::Passed => 1.0,
        Phase::Inside => {
            let r_f = arrival.front_radius(t, d);
            (r_f * r_f - d * d - radius * radius) / (2.0 * d * radius)
        }
    };
    let a = -1.0;
    if u_f <= a {
        return 0.0;
    }
    let pressure_u = |u: f64| {
        let xi = (d * d + radius * radius + 2.0 * d * radius * u).sqrt();
        let (ps, tau) = law.at(xi);
        let s = (t - arrival.at(xi)) / tau;
        // Analytic Friedlander (no cut at s = 0: the rule's nodes lie in the loaded part,
        // and within a frozen phase the formula continues smoothly).
        ps * (1.0 - s) * (-s).exp() * u
    };
    let m = 0.5 * (a + u_f);
    let integral = rule.integrate(a, m, pressure_u) + rule.integrate(m, u_f, pressure_u);
    -2.0 * std::f64::consts::PI * radius * radius * integral
}

/// The spherical-wave phase from the arrival times at the near and far points.
#[inline]
pub fn spherical_phase(t: f64, t_near: f64, t_far: f64) -> Phase {
    if t < t_near {
        Phase::Ahead
    } else if t < t_far {
        Phase::Inside
    } else {
        Phase::Passed
    }
}

/// Drag coefficient times frontal area times rho / 2: F_D = -k |v_rel| v_rel.
#[inline]
pub fn drag_factor(rho: f64, cd: f64, radius: f64) -> f64 {
    0.5 * rho * cd * std::f64::consts::PI * radius * radius
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::blast::FrontSpeed;

    /// The planar integral by brute force: Gauss-Legendre on the loaded part of [-1, 1],
    /// split at the front, with the cut Friedlander.
    fn planar_integral_quadrature(s0: f64, kappa: f64) -> f64 {
        let rule = Rule::new(40);
        let u1 = (s0 / kappa).min(1.0);
        if u1 <= -1.0 {
            return 0.0;
        }
        let f = |u: f64| super::super::blast::friedlander(s0 - kappa * u) * u;
        let m = 0.5 * (u1 - 1.0);
        rule.integrate(-1.0, m, f) + rule.integrate(m, u1, f)
    }

    #[test]
    fn closed_form_matches_quadrature_over_times_and_kappas() {
        for &kappa in &[1e-4, 1e-3, 0.01, 0.1, 0.3, 0.437, 0.499, 0.5, 0.501, 1.0, 3.0] {
            let mut max_f: f64 = 0.0;
            let mut max_diff: f64 = 0.0;
            // s0 from before the front to long after.
            let n = 4000;
            for i in 0..=n {
                let s0 = -1.5 * kappa + (12.0 + 3.0 * kappa) * i as f64 / n as f64;
                let exact = planar_integral(s0, kappa, planar_phase(s0, kappa));
                let quad = planar_integral_quadrature(s0, kappa);
                max_f = max_f.max(exact.abs());
                max_diff = max_diff.max((exact - quad).abs());
            }
            assert!(max_diff <= 1e-9 * max_f, "kappa {kappa}: diff {max_diff:e} of max {max_f:e}");
        }
    }

    #[test]
    fn passed_bound_is_the_maximum_ahead() {
        // Against a fine scan of the closed form over [s0, s0 + 40].
        for &kappa in &[1e-4, 0.01, 0.13, 0.45, 0.6, 2.0] {
            for i in 0..60 {
                let s0 = kappa + 0.1 * i as f64;
                let scan = (0..=40_000).map(|j| planar_integral(s0 + 1e-3 * j as f64, kappa, Phase::Passed).abs()).fold(0.0, f64::max);
                let bound = planar_passed_bound(s0, kappa);
                assert!(bound >= scan * (1.0 - 1e-12) && bound <= scan * (1.0 + 1e-6), "kappa {kappa}, s0 {s0}: bound {bound:e}, scan {scan:e}");
            }
        }
    }

    #[test]
    fn closed_form_is_continuous_across_phases() {
        for &kappa in &[1e-4, 0.05, 0.437, 2.0] {
            for s in [-kappa, kappa] {
                let below = planar_integral(s, kappa, if s < 0.0 { Phase::Ahead } else { Phase::Inside });
                let above = planar_integral(s, kappa, if s < 0.0 { Phase::Inside } else { Phase::Passed });
                assert!((below - above).abs() < 1e-14 * (1.0 + above.abs()) + 1e-13 * kappa, "kappa {kappa} at {s}: {below} {above}");
            }
        }
    }

    #[test]
    fn series_branches_match_direct_forms() {
        for k in [0.0, 1e-5, 0.1, 0.3, 0.4999, 0.7] {
            assert!((sinh(k) - f64::sinh(k)).abs() <= 2e-16 * f64::sinh(k).max(1e-300), "sinh {k}");
        }
        for k in [0.49, 0.499_999, 0.3] {
            let direct = (f64::sinh(k) - k * f64::cosh(k)) / (k * k);
            assert!((sinh_minus_kcosh_over_k2(k) - direct).abs() < 1e-14);
        }
        for l in [0.49, -0.3, 0.2] {
            let direct = 1.0 - (1.0 + l) * f64::exp(-l);
            assert!((gamma2(l) - direct).abs() < 1e-15);
        }
        // The shortened series below 1/8 (1/4 for gamma2) against the full ones.
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
        for k in [0.124_999, 0.1, 0.03, 1e-3] {
            assert!(rel(sinh_minus_kcosh_over_k2(k), k * horner(&SINH_SERIES, k * k)) <= 2.5e-16, "{k}");
            assert!(rel(sinh(k), f64::sinh(k)) <= 2.5e-16, "{k}");
        }
        for l in [0.249_999, -0.249_999, 0.1, -0.05, 1e-3] {
            assert!(rel(gamma2(l), l * l * horner(&GAMMA2_SERIES, l)) <= 2.5e-16, "{l}");
        }
    }

    /// Peak and minimum of the SPEC 4.1 reference case by golden-section refinement.
    fn extremum(f: impl Fn(f64) -> f64, a: f64, b: f64, max: bool) -> (f64, f64) {
        let sign = if max { 1.0 } else { -1.0 };
        let (mut a, mut b) = (a, b);
        let g = 0.5 * (5f64.sqrt() - 1.0);
        for _ in 0..200 {
            let x1 = b - g * (b - a);
            let x2 = a + g * (b - a);
            if sign * f(x1) > sign * f(x2) {
                b = x2;
            } else {
                a = x1;
            }
        }
        let x = 0.5 * (a + b);
        (x, f(x))
    }

    #[test]
    fn spec_reference_sphere_force() {
        // Ps = 10 kPa, tau = 1 ms, c = 343 m/s, R = 0.15 m (SPEC 4.1 and 9).
        let r = 0.15;
        let c = 343.0;
        let b = CentreBlast::new(1e4, 1e-3, c, r / c);
        let force = |t: f64| planar_force(r, &b, t, planar_phase(b.s0(t), b.kappa(r)));
        let (t_max, f_max) = extremum(force, 0.0, 0.6e-3, true);
        assert!((f_max - 445.487).abs() < 5e-4, "peak {f_max}");
        assert!((t_max - 0.3043e-3).abs() < 0.5e-7, "at {t_max}");
        let (t_min, f_min) = extremum(force, 0.6e-3, 1.5e-3, false);
        assert!((f_min - -434.253).abs() < 5e-4, "min {f_min}");
        assert!((t_min - 0.8746e-3).abs() < 0.5e-7, "at {t_min}");
        // The paper's method: trapezoid over 100 nodes uniform in gamma, read every 0.01 ms.
        let trapezoid = |t: f64| {
            let nodes = 100;
            let n = nodes - 1;
            let mut s = 0.0;
            for i in 0..n {
                let g0 = std::f64::consts::PI * i as f64 / n as f64;
                let g1 = std::f64::consts::PI * (i + 1) as f64 / n as f64;
                let h = |g: f64| {
                    let u = -g.cos(); // gamma from the point facing the charge
                    let p = 1e4 * super::super::blast::friedlander((t - r / c * (1.0 + u)) / 1e-3);
                    // dF along e: -2 pi R^2 P cos(gamma') sin(gamma') dgamma with u = cos
                    p * u * g.sin()
                };
                s += 0.5 * (h(g0) + h(g1)) * (g1 - g0);
            }
            -2.0 * std::f64::consts::PI * r * r * s
        };
        let mut best: f64 = 0.0;
        for i in 0..200 {
            best = best.max(trapezoid(i as f64 * 1e-5));
        }
        assert!((best - 449.16).abs() < 0.005, "trapezoid peak {best}");
        assert!((best / f_max - 1.0 - 0.0082).abs() < 0.0001);
    }

    #[test]
    fn spherical_tends_to_planar_and_spec_differences() {
        // d = 5 m, W = 10 kg (SPEC 4.2): the peak over time of the spherical force exceeds
        // the planar peak by about 1.5% at R/d = 0.01, 7.4% at 0.05, 15% at 0.1.
        let params = crate::model::params::Parameters::default();
        let law = PeakLaw::new(&params);
        let front = FrontSpeed { a: 1943.0, b: -1.397, c_inf: 343.0 };
        let arrival = ArrivalTime::new(front, 0.0);
        let rule = Rule::new(16);
        let d = 5.0;
        let peaks = |radius: f64, law: &PeakLaw| {
            let (ps, tau) = law.at(d);
            let c = front.speed(d);
            let ta = arrival.at(d);
            let b = CentreBlast::new(ps, tau, c, ta);
            let planar = |t: f64| planar_force(radius, &b, t, planar_phase((t - ta) / tau, radius / (c * tau)));
            let t_near = arrival.at(d - radius);
            let t_far = arrival.at(d + radius);
            let spherical = |t: f64| spherical_force(d, radius, t, spherical_phase(t, t_near, t_far), law, &arrival, &rule);
            let t0 = ta - radius / c;
            let span = 2.0 * radius / c;
            let (_, pp) = extremum(planar, t0, t0 + span, true);
            let (_, sp) = extremum(spherical, t_near, t_near + span * 1.2, true);
            (pp, sp)
        };
        for (ratio, want, tol) in [(0.001, 0.0, 0.003), (0.01, 0.015, 0.002), (0.05, 0.074, 0.003), (0.1, 0.15, 0.006)] {
            let (pp, sp) = peaks(ratio * d, &law);
            let excess = sp / pp - 1.0;
            assert!((excess - want).abs() < tol, "R/d = {ratio}: spherical exceeds planar by {excess}");
        }
        // Front curvature alone (constant Ps and tau): about -0.6% at R/d = 0.1.
        let (ps, tau) = law.at(d);
        let constant = PeakLaw::Constant { ps, tau };
        let (pp, sp) = peaks(0.5, &constant);
        let excess = sp / pp - 1.0;
        assert!((excess - -0.006).abs() < 0.002, "curvature alone: {excess}");
    }

    #[test]
    fn spherical_quadrature_converges() {
        let params = crate::model::params::Parameters::default();
        let law = PeakLaw::new(&params);
        let front = FrontSpeed { a: 1943.0, b: -1.397, c_inf: 343.0 };
        let arrival = ArrivalTime::new(front, 0.0);
        let fine = Rule::new(60);
        let rule = Rule::new(16);
        let (d, radius) = (5.0, 0.5);
        let t_near = arrival.at(d - radius);
        let t_far = arrival.at(d + radius);
        let mut max_f: f64 = 0.0;
        let mut max_diff: f64 = 0.0;
        for i in 0..400 {
            let t = t_near + (t_far - t_near) * 1.5 * i as f64 / 400.0;
            let ph = spherical_phase(t, t_near, t_far);
            let a = spherical_force(d, radius, t, ph, &law, &arrival, &rule);
            let b = spherical_force(d, radius, t, ph, &law, &arrival, &fine);
            max_f = max_f.max(b.abs());
            max_diff = max_diff.max((a - b).abs());
        }
        assert!(max_diff <= 1e-9 * max_f, "{max_diff:e} of {max_f:e}");
    }
}
