//! The maximum of a smooth function on a bracket, by Brent's method: what the running
//! peaks of the blast loads need (the flight's internal steps, the loads' communication
//! steps).

/// Maximum (time, value) of f on [a, b] (unimodal near its maximum) by Brent's method:
/// parabolic steps with golden-section safeguards, to a bracket of 1e-6 of the initial
/// width. The value is then exact to far better than 1e-9 relative: the sharpest
/// maximum (the default force peak, 1.3e-4 lower 1 us either side, i.e. f''/f of about
/// 2.6e8 s^-2) searched on a bracket of at most 2.5e-4 s is missed by at most
/// 2.5e-10 s in time, 1e-11 relative in value.
///
/// `start`, three known (time, value) points (the bracket's ends and an interior point
/// at least as large as both), starts the search from them; otherwise it starts at the
/// golden-section point.
pub(crate) fn brent_max(f: impl Fn(f64) -> f64, a: f64, b: f64, start: Option<[(f64, f64); 3]>) -> (f64, f64) {
    let g = 0.5 * (3.0 - 5f64.sqrt());
    let (mut a, mut b) = (a, b);
    let tol = 1e-6 * (b - a);
    let (mut x, mut fx, mut w, mut fw, mut v, mut fv, mut e);
    match start {
        Some([lo, mid, hi]) => {
            // x the best point, w the next best, v the other (values negated: Brent
            // minimises); e the bracket, so that the first parabolic step is allowed.
            let (second, third) = if lo.1 >= hi.1 { (lo, hi) } else { (hi, lo) };
            (x, fx, w, fw, v, fv) = (mid.0, -mid.1, second.0, -second.1, third.0, -third.1);
            e = b - a;
        }
        None => {
            x = a + g * (b - a);
            fx = -f(x);
            (w, fw, v, fv) = (x, fx, x, fx);
            e = 0.0;
        }
    }
    let mut best = (x, -fx);
    let mut d: f64 = 0.0;
    for _ in 0..100 {
        let m = 0.5 * (a + b);
        if (x - m).abs() <= 2.0 * tol - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        if e.abs() > tol {
            let r = (x - w) * (fx - fv);
            let mut q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            if p.abs() < (0.5 * q * e).abs() && p > q * (a - x) && p < q * (b - x) {
                e = d;
                d = p / q;
                let u = x + d;
                if u - a < 2.0 * tol || b - u < 2.0 * tol {
                    d = if x < m { tol } else { -tol };
                }
                golden = false;
            }
        }
        if golden {
            e = if x < m { b - x } else { a - x };
            d = g * e;
        }
        let u = if d.abs() >= tol { x + d } else { x + tol.copysign(d) };
        let fu = -f(u);
        if -fu > best.1 {
            best = (u, -fu);
        }
        if fu <= fx {
            if u < x {
                b = x;
            } else {
                a = x;
            }
            (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::brent_max;
    use std::cell::Cell;

    #[test]
    fn brent_finds_a_sharp_maximum_and_a_warm_start_saves_evaluations() {
        // The shape of the default force peak: f''/f of about 2.6e8 s^-2 (1.3e-4 lower
        // 1 us either side), on a bracket of two sample spacings (SAMPLES = 4) of a 70-us
        // step.
        let (peak, at) = (3328.69, 5.0703e-3);
        let calls = Cell::new(0);
        let f = |t: f64| {
            calls.set(calls.get() + 1);
            peak * (-1.3e8 * (t - at).powi(2)).exp()
        };
        let (a, b) = (5.0550e-3, 5.0900e-3);
        let (t_cold, v_cold) = brent_max(f, a, b, None);
        let cold = calls.replace(0);
        // (The sample nearest the maximum, at least as large as both ends.)
        let mid = at - 1.5e-6;
        let start = [(a, f(a)), (mid, f(mid)), (b, f(b))];
        assert!(start[1].1 >= start[0].1 && start[1].1 >= start[2].1);
        calls.set(0);
        let (t_warm, v_warm) = brent_max(f, a, b, Some(start));
        let warm = calls.get();
        for (t, v) in [(t_cold, v_cold), (t_warm, v_warm)] {
            assert!(((v - peak) / peak).abs() < 1e-11, "{v} at {t}");
            assert!((t - at).abs() < 1e-9, "{t}");
        }
        assert!(warm < cold, "warm start {warm} evaluations, cold {cold}");
    }
}
