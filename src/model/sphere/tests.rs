//! The sphere loads against quadrature, their series branches, continuity across
//! phases, and the reference figures of SPEC 4.

use super::planar::{gamma2, horner, sinh, sinh_minus_kcosh_over_k2, GAMMA2_SERIES, SINH_SERIES};
use super::*;

/// The planar integral by brute force: Gauss-Legendre on the loaded part of [-1, 1],
/// split at the front, with the cut Friedlander.
fn planar_integral_quadrature(s0: f64, kappa: f64) -> f64 {
    let rule = Rule::new(40);
    let u1 = (s0 / kappa).min(1.0);
    if u1 <= -1.0 {
        return 0.0;
    }
    let f = |u: f64| crate::model::blast::friedlander(s0 - kappa * u) * u;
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

/// The general planar integral by brute force: Gauss-Legendre on the loaded part of
/// [-1, 1] (s = s0 - kappa u in [0, end]), split at its ends.
fn general_quadrature(s0: f64, kappa: f64, b: f64, end: f64) -> f64 {
    let rule = Rule::new(40);
    // s >= 0 <=> u <= s0 / kappa; s <= end <=> u >= (s0 - end) / kappa.
    let hi = (s0 / kappa).min(1.0);
    let lo = ((s0 - end) / kappa).max(-1.0);
    if hi <= lo {
        return 0.0;
    }
    let f = |u: f64| {
        let s = s0 - kappa * u;
        (1.0 - s) * (-b * s).exp() * u
    };
    let m = 0.5 * (lo + hi);
    rule.integrate(lo, m, f) + rule.integrate(m, hi, f)
}

#[test]
fn general_closed_form_matches_quadrature_for_any_decay_and_end() {
    for &b in &[0.0, 1e-9, 1e-3, 0.46, 1.0, 2.34, 8.6, 40.0] {
        for &kappa in &[1e-4, 1e-2, 0.13, 0.45, 0.6, 2.0] {
            for (ends, end) in [(false, f64::INFINITY), (true, 1.0)] {
                let (mut max_f, mut max_diff): (f64, f64) = (0.0, 0.0);
                let n = 1500;
                for i in 0..=n {
                    let s0 = -1.5 * kappa + (4.0 + 3.0 * kappa) * i as f64 / n as f64;
                    let tail = if ends { planar_tail_phase(s0, kappa) } else { Phase::Ahead };
                    let exact = planar_integral_general(s0, kappa, b, planar_phase(s0, kappa), tail);
                    let quad = general_quadrature(s0, kappa, b, end);
                    max_f = max_f.max(exact.abs());
                    max_diff = max_diff.max((exact - quad).abs());
                }
                assert!(max_diff <= 1e-10 * max_f, "b {b}, kappa {kappa}, ends {ends}: diff {max_diff:e} of max {max_f:e}");
            }
        }
    }
}

#[test]
fn general_closed_form_is_the_paper_s_at_decay_one() {
    for &kappa in &[1e-4, 0.01, 0.13, 0.45] {
        for i in 0..=400 {
            let s0 = -kappa + (6.0 + 2.0 * kappa) * i as f64 / 400.0;
            let phase = planar_phase(s0, kappa);
            let (a, g) = (planar_integral(s0, kappa, phase), planar_integral_general(s0, kappa, 1.0, phase, Phase::Ahead));
            assert!((a - g).abs() <= 1e-13 * a.abs().max(kappa), "kappa {kappa}, s0 {s0}: {a:e} vs {g:e}");
        }
    }
}

#[test]
fn general_closed_form_is_continuous_where_the_tail_crosses() {
    for &b in &[0.0, 0.46, 2.34, 8.6] {
        for &kappa in &[1e-3, 0.13, 0.45, 0.7] {
            // The tail reaches the near side at s0 = 1 - kappa and leaves the far side at
            // s0 = 1 + kappa; the front leaves at s0 = kappa.
            for s in [1.0 - kappa, 1.0 + kappa] {
                let phase = planar_phase(s, kappa);
                let below = planar_integral_general(s, kappa, b, phase, if s < 1.0 { Phase::Ahead } else { Phase::Inside });
                let above = planar_integral_general(s, kappa, b, phase, if s < 1.0 { Phase::Inside } else { Phase::Passed });
                assert!((below - above).abs() < 1e-13 * (1.0 + above.abs()), "b {b}, kappa {kappa} at {s}: {below} {above}");
            }
        }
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
                let p = 1e4 * crate::model::blast::friedlander((t - r / c * (1.0 + u)) / 1e-3);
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
    use crate::model::blast::Blast;
    use crate::model::params::{BlastModel, Parameters};
    let rule = Rule::new(16);
    let d = 5.0;
    let peaks = |radius: f64, params: &Parameters| {
        let blast = Blast::new(params);
        let (ps, tau, _, ta) = blast.waveform_at(d);
        let c = blast.arrival.front.speed(d);
        let b = CentreBlast::new(ps, tau, c, ta);
        let planar = |t: f64| planar_force(radius, &b, t, planar_phase((t - ta) / tau, radius / (c * tau)));
        let t_near = blast.arrival.at(d - radius);
        let t_far = blast.arrival.at(d + radius);
        let spherical = |t: f64| spherical_force(d, radius, t, spherical_phase(t, t_near, t_far), Phase::Ahead, &blast, &rule);
        let t0 = ta - radius / c;
        let span = 2.0 * radius / c;
        let (_, pp) = extremum(planar, t0, t0 + span, true);
        let (_, sp) = extremum(spherical, t_near, t_near + span * 1.2, true);
        (pp, sp)
    };
    let params = Parameters::default();
    for (ratio, want, tol) in [(0.001, 0.0, 0.003), (0.01, 0.015, 0.002), (0.05, 0.074, 0.003), (0.1, 0.15, 0.006)] {
        let (pp, sp) = peaks(ratio * d, &params);
        let excess = sp / pp - 1.0;
        assert!((excess - want).abs() < tol, "R/d = {ratio}: spherical exceeds planar by {excess}");
    }
    // Front curvature alone (constant Ps and tau): about -0.6% at R/d = 0.1.
    let (ps, tau, _, _) = Blast::new(&params).waveform_at(d);
    let constant = Parameters { blast_model: BlastModel::Constant, constant_peak_overpressure: ps, constant_duration: tau, ..params };
    let (pp, sp) = peaks(0.5, &constant);
    let excess = sp / pp - 1.0;
    assert!((excess - -0.006).abs() < 0.002, "curvature alone: {excess}");
}

/// The spherical force with the model's own rule against a 60-point rule, over the
/// crossing and after, for the paper's waveform and for the Kingery-Bulmash waveform,
/// which ends with its positive phase.
#[test]
fn spherical_quadrature_converges() {
    use crate::model::blast::Blast;
    use crate::model::params::{BlastModel, BurstType, Parameters, WaveGeometry};
    let fine = Rule::new(60);
    let (d, radius) = (5.0, 0.5);
    for blast_model in [BlastModel::Sadovskiy, BlastModel::KingeryBulmash] {
        let params = Parameters { blast_model, burst_type: BurstType::Surface, wave_geometry: WaveGeometry::Spherical, ..Parameters::default() };
        let blast = Blast::new(&params);
        let t_near = blast.arrival.at(d - radius);
        let t_far = blast.arrival.at(d + radius);
        let (end_near, end_far) = if blast.positive_phase_only {
            let e = |r: f64| {
                let (_, tau, _, ta) = blast.waveform_at(r);
                ta + tau
            };
            (e(d - radius), e(d + radius))
        } else {
            (f64::INFINITY, f64::INFINITY)
        };
        let (mut max_f, mut max_diff): (f64, f64) = (0.0, 0.0);
        let n = 600;
        let span = (end_far.min(t_far + 0.01) - t_near) * 1.1;
        for i in 0..n {
            let t = t_near + span * i as f64 / n as f64;
            let ph = spherical_phase(t, t_near, t_far);
            let tail = if blast.positive_phase_only { spherical_phase(t, end_near, end_far) } else { Phase::Ahead };
            let a = spherical_force(d, radius, t, ph, tail, &blast, &blast.rule);
            let b = spherical_force(d, radius, t, ph, tail, &blast, &fine);
            max_f = max_f.max(b.abs());
            max_diff = max_diff.max((a - b).abs());
        }
        assert!(max_f > 0.0);
        assert!(max_diff <= 1e-9 * max_f, "{blast_model:?}: {max_diff:e} of {max_f:e}");
    }
}
