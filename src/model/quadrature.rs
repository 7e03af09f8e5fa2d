//! Gauss-Legendre rules, computed once from the Legendre recurrence (Newton on
//! the roots), to full double precision.

/// Nodes and weights of the n-point Gauss-Legendre rule on [-1, 1], nodes ascending.
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    assert!(n >= 1);
    let mut x = vec![0.0; n];
    let mut w = vec![0.0; n];
    let m = n.div_ceil(2);
    for i in 0..m {
        // Tricomi's initial guess for the i-th root (descending), then Newton.
        let mut z = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 0.0;
        for _ in 0..100 {
            let (p, d) = legendre(n, z);
            dp = d;
            let dz = p / d;
            z -= dz;
            if dz.abs() <= 1e-16 * z.abs().max(1.0) {
                break;
            }
        }
        let (_, d) = legendre(n, z);
        if d != 0.0 {
            dp = d;
        }
        let wi = 2.0 / ((1.0 - z * z) * dp * dp);
        x[i] = -z;
        x[n - 1 - i] = z;
        w[i] = wi;
        w[n - 1 - i] = wi;
    }
    if n % 2 == 1 {
        x[n / 2] = 0.0;
    }
    (x, w)
}

/// P_n(z) and P_n'(z).
fn legendre(n: usize, z: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, z);
    if n == 0 {
        return (1.0, 0.0);
    }
    for k in 2..=n {
        let kf = k as f64;
        let p2 = ((2.0 * kf - 1.0) * z * p1 - (kf - 1.0) * p0) / kf;
        p0 = p1;
        p1 = p2;
    }
    let d = n as f64 * (z * p1 - p0) / (z * z - 1.0);
    (p1, d)
}

/// A fixed rule kept as arrays, for hot loops.
#[derive(Debug, Clone)]
pub struct Rule {
    pub x: Vec<f64>,
    pub w: Vec<f64>,
}

/// Rules computed so far (n < 64), process-wide: every simulation builds the same few,
/// and the Newton iterations cost more than a short run's first steps.
static RULES: [std::sync::OnceLock<Rule>; 64] = [const { std::sync::OnceLock::new() }; 64];

impl Rule {
    pub fn new(n: usize) -> Rule {
        let compute = || {
            let (x, w) = gauss_legendre(n);
            Rule { x, w }
        };
        match RULES.get(n) {
            Some(cell) => cell.get_or_init(compute).clone(),
            None => compute(),
        }
    }

    /// Integral of f over [a, b].
    #[inline]
    pub fn integrate(&self, a: f64, b: f64, mut f: impl FnMut(f64) -> f64) -> f64 {
        let half = 0.5 * (b - a);
        let mid = 0.5 * (b + a);
        let mut s = 0.0;
        for (xi, wi) in self.x.iter().zip(&self.w) {
            s += wi * f(mid + half * xi);
        }
        s * half
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integrates_polynomials_exactly() {
        for n in [1usize, 2, 5, 10, 15, 24] {
            let r = Rule::new(n);
            for k in 0..(2 * n) {
                let exact = (1.0 - (-1f64).powi(k as i32 + 1)) / (k as f64 + 1.0);
                let got = r.integrate(-1.0, 1.0, |x| x.powi(k as i32));
                assert!((got - exact).abs() < 1e-14, "n={n} k={k} got={got} exact={exact}");
            }
            let wsum: f64 = r.w.iter().sum();
            assert!((wsum - 2.0).abs() < 1e-14);
        }
    }

    #[test]
    fn exponential() {
        let r = Rule::new(12);
        let got = r.integrate(0.0, 3.0, |x| (-x).exp());
        assert!((got - (1.0 - (-3f64).exp())).abs() < 1e-15);
    }
}
