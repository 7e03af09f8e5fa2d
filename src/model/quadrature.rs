//! Gauss-Legendre rules, computed once from the Legendre recurrence (Newton on
//! the roots), to full double precision; and the 7-point Gauss / 15-point Kronrod pair
//! for adaptive integration with an error estimate.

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


/// Nodes of the 15-point Kronrod rule on [-1, 1], the non-negative half, descending:
/// the odd entries (1, 3, 5, 7) are the nodes of the 7-point Gauss rule.
pub const KRONROD15_NODES: [f64; 8] = [
    0.991_455_371_120_812_639_206_854_697_526_329,
    0.949_107_912_342_758_524_526_189_684_047_851,
    0.864_864_423_359_769_072_789_712_788_640_926,
    0.741_531_185_599_394_439_863_864_773_280_788,
    0.586_087_235_467_691_130_294_144_845_693_013,
    0.405_845_151_377_397_166_906_606_412_076_961,
    0.207_784_955_007_898_467_600_689_403_773_245,
    0.0,
];
/// Weights of the 15-point Kronrod rule for [`KRONROD15_NODES`].
pub const KRONROD15_WEIGHTS: [f64; 8] = [
    0.022_935_322_010_529_224_963_732_008_058_970,
    0.063_092_092_629_978_553_290_700_663_189_204,
    0.104_790_010_322_250_183_839_876_322_541_518,
    0.140_653_259_715_525_918_745_189_590_510_238,
    0.169_004_726_639_267_902_826_583_426_598_550,
    0.190_350_578_064_785_409_913_256_402_421_014,
    0.204_432_940_075_298_892_414_161_999_234_649,
    0.209_482_141_084_727_828_012_999_174_891_714,
];
/// Weights of the 7-point Gauss rule for the nodes KRONROD15_NODES[1], [3], [5], [7].
pub const GAUSS7_WEIGHTS: [f64; 4] = [
    0.129_484_966_168_869_693_270_611_432_679_082,
    0.279_705_391_489_276_667_901_467_771_423_780,
    0.381_830_050_505_118_944_950_369_775_488_975,
    0.417_959_183_673_469_387_755_102_040_816_327,
];

/// The 15 nodes of the Kronrod rule on [a, b], ascending, with their Kronrod weights and
/// the 7-point Gauss weights (0 where the node is not a Gauss node), both scaled to
/// [a, b]: integral ~ sum w_k f(x_k), error estimate |sum (w_k - g_k) f(x_k)|.
pub fn kronrod15_on(a: f64, b: f64) -> [(f64, f64, f64); 15] {
    let (half, mid) = (0.5 * (b - a), 0.5 * (b + a));
    let mut out = [(0.0, 0.0, 0.0); 15];
    for j in 0..8 {
        let g = if j % 2 == 1 { GAUSS7_WEIGHTS[j / 2] } else { 0.0 };
        let (x, w) = (KRONROD15_NODES[j], KRONROD15_WEIGHTS[j]);
        // j = 0 is the node nearest b; j = 7 the centre.
        out[j] = (mid - half * x, half * w, half * g);
        out[14 - j] = (mid + half * x, half * w, half * g);
    }
    out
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

    #[test]
    fn kronrod_pair_is_exact_to_its_degrees() {
        // The Gauss nodes are the project's own 7-point rule's.
        let (x7, w7) = gauss_legendre(7);
        for (k, j) in [1usize, 3, 5, 7].iter().enumerate() {
            assert!((KRONROD15_NODES[*j] - x7[6 - k]).abs() < 1e-15, "Gauss node {j}");
            assert!((GAUSS7_WEIGHTS[k] - w7[6 - k]).abs() < 1e-15, "Gauss weight {j}");
        }
        // Kronrod: exact for x^k up to k = 23 (3n + 2, n = 7: the rule is symmetric); Gauss up
        // to 13; on [a, b].
        let on_unit: f64 = kronrod15_on(-1.0, 1.0).iter().map(|(x, w, _)| w * x.powi(24)).sum();
        assert!((on_unit - 2.0 / 25.0).abs() > 1e-9, "the Kronrod rule is not exact for x^24");
        let (a, b) = (-0.3, 1.7);
        let rule = kronrod15_on(a, b);
        assert!(rule.windows(2).all(|w| w[1].0 > w[0].0), "ascending");
        for k in 0..=23i32 {
            let exact = (b.powi(k + 1) - a.powi(k + 1)) / f64::from(k + 1);
            let kron: f64 = rule.iter().map(|(x, w, _)| w * x.powi(k)).sum();
            let gauss: f64 = rule.iter().map(|(x, _, g)| g * x.powi(k)).sum();
            let scale = exact.abs().max(1.0);
            if k <= 23 {
                assert!((kron - exact).abs() < 1e-13 * scale, "Kronrod x^{k}: {kron} vs {exact}");
            }
            if k <= 13 {
                assert!((gauss - exact).abs() < 1e-13 * scale, "Gauss x^{k}: {gauss} vs {exact}");
            }
        }
    }
}
