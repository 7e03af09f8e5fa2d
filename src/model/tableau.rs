//! Coefficients of DOP853, the Dormand-Prince 8(5,3) pair with its 7th-order dense
//! output (Hairer, Norsett & Wanner, "Solving Ordinary Differential Equations I",
//! 2nd ed., Springer 1993, section II.10). Stages 0..11 make the step, stage 12 is
//! f at the new point, stages 13..15 are the extra stages of the dense output.
//! `tests` checks the row sums and the order of the result.
#![allow(clippy::excessive_precision)] // the coefficients as published

pub const STAGES: usize = 12;
pub const STAGES_EXT: usize = 16;

pub const C: [f64; STAGES_EXT] = [
    0.0,
    0.526001519587677318785587544488e-01,
    0.789002279381515978178381316732e-01,
    0.118350341907227396726757197510,
    0.281649658092772603273242802490,
    0.333333333333333333333333333333,
    0.25,
    0.307692307692307692307692307692,
    0.651282051282051282051282051282,
    0.6,
    0.857142857142857142857142857142,
    1.0,
    1.0,
    0.1,
    0.2,
    0.777777777777777777777777777778,
];

/// Lower-triangular stage matrix, A[i][j] for j < i.
pub const A: [[f64; STAGES_EXT]; STAGES_EXT] = {
    let mut a = [[0.0; STAGES_EXT]; STAGES_EXT];
    a[1][0] = 5.26001519587677318785587544488e-2;
    a[2][0] = 1.97250569845378994544595329183e-2;
    a[2][1] = 5.91751709536136983633785987549e-2;
    a[3][0] = 2.95875854768068491816892993775e-2;
    a[3][2] = 8.87627564304205475450678981324e-2;
    a[4][0] = 2.41365134159266685502369798665e-1;
    a[4][2] = -8.84549479328286085344864962717e-1;
    a[4][3] = 9.24834003261792003115737966543e-1;
    a[5][0] = 3.7037037037037037037037037037e-2;
    a[5][3] = 1.70828608729473871279604482173e-1;
    a[5][4] = 1.25467687566822425016691814123e-1;
    a[6][0] = 3.7109375e-2;
    a[6][3] = 1.70252211019544039314978060272e-1;
    a[6][4] = 6.02165389804559606850219397283e-2;
    a[6][5] = -1.7578125e-2;
    a[7][0] = 3.70920001185047927108779319836e-2;
    a[7][3] = 1.70383925712239993810214054705e-1;
    a[7][4] = 1.07262030446373284651809199168e-1;
    a[7][5] = -1.53194377486244017527936158236e-2;
    a[7][6] = 8.27378916381402288758473766002e-3;
    a[8][0] = 6.24110958716075717114429577812e-1;
    a[8][3] = -3.36089262944694129406857109825;
    a[8][4] = -8.68219346841726006818189891453e-1;
    a[8][5] = 2.75920996994467083049415600797e1;
    a[8][6] = 2.01540675504778934086186788979e1;
    a[8][7] = -4.34898841810699588477366255144e1;
    a[9][0] = 4.77662536438264365890433908527e-1;
    a[9][3] = -2.48811461997166764192642586468;
    a[9][4] = -5.90290826836842996371446475743e-1;
    a[9][5] = 2.12300514481811942347288949897e1;
    a[9][6] = 1.52792336328824235832596922938e1;
    a[9][7] = -3.32882109689848629194453265587e1;
    a[9][8] = -2.03312017085086261358222928593e-2;
    a[10][0] = -9.3714243008598732571704021658e-1;
    a[10][3] = 5.18637242884406370830023853209;
    a[10][4] = 1.09143734899672957818500254654;
    a[10][5] = -8.14978701074692612513997267357;
    a[10][6] = -1.85200656599969598641566180701e1;
    a[10][7] = 2.27394870993505042818970056734e1;
    a[10][8] = 2.49360555267965238987089396762;
    a[10][9] = -3.0467644718982195003823669022;
    a[11][0] = 2.27331014751653820792359768449;
    a[11][3] = -1.05344954667372501984066689879e1;
    a[11][4] = -2.00087205822486249909675718444;
    a[11][5] = -1.79589318631187989172765950534e1;
    a[11][6] = 2.79488845294199600508499808837e1;
    a[11][7] = -2.85899827713502369474065508674;
    a[11][8] = -8.87285693353062954433549289258;
    a[11][9] = 1.23605671757943030647266201528e1;
    a[11][10] = 6.43392746015763530355970484046e-1;
    // Row 12 is the 8th-order solution weights b.
    a[12][0] = 5.42937341165687622380535766363e-2;
    a[12][5] = 4.45031289275240888144113950566;
    a[12][6] = 1.89151789931450038304281599044;
    a[12][7] = -5.8012039600105847814672114227;
    a[12][8] = 3.1116436695781989440891606237e-1;
    a[12][9] = -1.52160949662516078556178806805e-1;
    a[12][10] = 2.01365400804030348374776537501e-1;
    a[12][11] = 4.47106157277725905176885569043e-2;
    a[13][0] = 5.61675022830479523392909219681e-2;
    a[13][6] = 2.53500210216624811088794765333e-1;
    a[13][7] = -2.46239037470802489917441475441e-1;
    a[13][8] = -1.24191423263816360469010140626e-1;
    a[13][9] = 1.5329179827876569731206322685e-1;
    a[13][10] = 8.20105229563468988491666602057e-3;
    a[13][11] = 7.56789766054569976138603589584e-3;
    a[13][12] = -8.298e-3;
    a[14][0] = 3.18346481635021405060768473261e-2;
    a[14][5] = 2.83009096723667755288322961402e-2;
    a[14][6] = 5.35419883074385676223797384372e-2;
    a[14][7] = -5.49237485713909884646569340306e-2;
    a[14][10] = -1.08347328697249322858509316994e-4;
    a[14][11] = 3.82571090835658412954920192323e-4;
    a[14][12] = -3.40465008687404560802977114492e-4;
    a[14][13] = 1.41312443674632500278074618366e-1;
    a[15][0] = -4.28896301583791923408573538692e-1;
    a[15][5] = -4.69762141536116384314449447206;
    a[15][6] = 7.68342119606259904184240953878;
    a[15][7] = 4.06898981839711007970213554331;
    a[15][8] = 3.56727187455281109270669543021e-1;
    a[15][12] = -1.39902416515901462129418009734e-3;
    a[15][13] = 2.9475147891527723389556272149;
    a[15][14] = -9.15095847217987001081870187138;
    a
};

/// 5th-order error estimator weights (stages 0..11).
pub const E5: [f64; STAGES] = [
    0.1312004499419488073250102996e-1,
    0.0,
    0.0,
    0.0,
    0.0,
    -0.1225156446376204440720569753e1,
    -0.4957589496572501915214079952,
    0.1664377182454986536961530415e1,
    -0.3503288487499736816886487290,
    0.3341791187130174790297318841,
    0.8192320648511571246570742613e-1,
    -0.2235530786388629525884427845e-1,
];

/// 3rd-order estimator: b minus these at stages 0, 8, 11.
pub const BHH: [f64; 3] = [0.244094488188976377952755905512, 0.733846688281611857341361741547, 0.220588235294117647058823529412e-1];

/// Dense output coefficients (rows for the 4th..7th interpolation terms), stages 0..15.
pub const D: [[f64; STAGES_EXT]; 4] = {
    let mut d = [[0.0; STAGES_EXT]; 4];
    d[0][0] = -0.84289382761090128651353491142e1;
    d[0][5] = 0.56671495351937776962531783590;
    d[0][6] = -0.30689499459498916912797304727e1;
    d[0][7] = 0.23846676565120698287728149680e1;
    d[0][8] = 0.21170345824450282767155149946e1;
    d[0][9] = -0.87139158377797299206789907490;
    d[0][10] = 0.22404374302607882758541771650e1;
    d[0][11] = 0.63157877876946881815570249290;
    d[0][12] = -0.88990336451333310820698117400e-1;
    d[0][13] = 0.18148505520854727256656404962e2;
    d[0][14] = -0.91946323924783554000451984436e1;
    d[0][15] = -0.44360363875948939664310572000e1;
    d[1][0] = 0.10427508642579134603413151009e2;
    d[1][5] = 0.24228349177525818288430175319e3;
    d[1][6] = 0.16520045171727028198505394887e3;
    d[1][7] = -0.37454675472269020279518312152e3;
    d[1][8] = -0.22113666853125306036270938578e2;
    d[1][9] = 0.77334326684722638389603898808e1;
    d[1][10] = -0.30674084731089398182061213626e2;
    d[1][11] = -0.93321305264302278729567221706e1;
    d[1][12] = 0.15697238121770843886131091075e2;
    d[1][13] = -0.31139403219565177677282850411e2;
    d[1][14] = -0.93529243588444783865713862664e1;
    d[1][15] = 0.35816841486394083752465898540e2;
    d[2][0] = 0.19985053242002433820987653617e2;
    d[2][5] = -0.38703730874935176555105901742e3;
    d[2][6] = -0.18917813819516756882830838328e3;
    d[2][7] = 0.52780815920542364900561016686e3;
    d[2][8] = -0.11573902539959630126141871134e2;
    d[2][9] = 0.68812326946963000169666922661e1;
    d[2][10] = -0.10006050966910838403183860980e1;
    d[2][11] = 0.77771377980534432092869265740;
    d[2][12] = -0.27782057523535084065932004339e1;
    d[2][13] = -0.60196695231264120758267380846e2;
    d[2][14] = 0.84320405506677161018159903784e2;
    d[2][15] = 0.11992291136182789328035130030e2;
    d[3][0] = -0.25693933462703749003312586129e2;
    d[3][5] = -0.15418974869023643374053993627e3;
    d[3][6] = -0.23152937917604549567536039109e3;
    d[3][7] = 0.35763911791061412378285349910e3;
    d[3][8] = 0.93405324183624310003907691704e2;
    d[3][9] = -0.37458323136451633156875139351e2;
    d[3][10] = 0.10409964950896230045147246184e3;
    d[3][11] = 0.29840293426660503123344363579e2;
    d[3][12] = -0.43533456590011143754432175058e2;
    d[3][13] = 0.96324553959188282948394950600e2;
    d[3][14] = -0.39177261675615439165231486172e2;
    d[3][15] = -0.14972683625798562581422125276e3;
    d
};


/// Dormand-Prince 5(4) (DOPRI5; Hairer, Norsett & Wanner, op. cit., section II.5 and
/// the dense output of section II.6): 7 stages, the 7th is f at the new point (first
/// same as last), so a step costs 6 evaluations against DOP853's 12 (+3 for its dense
/// output). The integrator uses it only for steps limited by `max_step` rather than by
/// the error, where its own error estimate still meets the tolerance (see
/// `integrator.rs`). Its 4th-order dense output needs no extra stage.
pub mod dp5 {
    pub const STAGES: usize = 7;
    pub const C: [f64; STAGES] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
    /// A[i][j], j < i; row 6 holds the 5th-order weights b.
    pub const A: [[f64; STAGES]; STAGES] = [
        [0.0; STAGES],
        [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0, 0.0],
        [19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0.0, 0.0, 0.0],
        [9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0.0, 0.0],
        [35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0, 0.0],
    ];
    /// b - b_hat (5th minus embedded 4th order), stages 0..6.
    pub const E: [f64; STAGES] = [71.0 / 57600.0, 0.0, -71.0 / 16695.0, 71.0 / 1920.0, -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0];
    /// Dense output: y0 + x (D0 + (1-x) (D1 + x (D2 + (1-x) D3))) with D0 = y1 - y0,
    /// D1 = h k0 - D0, D2 = 2 D0 - h (k0 + k6), D3 = h sum_j D[j] k_j.
    pub const D: [f64; STAGES] = [
        -12715105075.0 / 11282082432.0,
        0.0,
        87487479700.0 / 32700410799.0,
        -10690763975.0 / 1880347072.0,
        701980252875.0 / 199316789632.0,
        -1453857185.0 / 822651844.0,
        69997945.0 / 29380423.0,
    ];
}

/// The Adams pair of order K on a uniform grid (Adams-Bashforth predictor,
/// Adams-Moulton corrector, both of order K), for the steps of `max_step` after the pulse.
/// Every coefficient is computed here at compile time from its definition: the integral
/// over the step of the polynomial that interpolates the derivatives at the grid points.
pub mod adams {
    /// Order (and number of derivative values each formula uses).
    pub const K: usize = 7;

    /// Monomial coefficients, degree <= 8.
    type Poly = [f64; 9];

    const fn mul_linear(p: Poly, root: f64, scale: f64) -> Poly {
        // p(x) (x - root) * scale
        let mut q = [0.0; 9];
        let mut m = 0;
        while m < 9 {
            if m + 1 < 9 {
                q[m + 1] += p[m] * scale;
            }
            q[m] -= p[m] * root * scale;
            m += 1;
        }
        q
    }

    /// The integral from 0 to x of p (coefficient m+1 from m).
    const fn integral(p: Poly) -> Poly {
        let mut q = [0.0; 9];
        let mut m = 0;
        while m + 1 < 9 {
            q[m + 1] = p[m] / (m + 1) as f64;
            m += 1;
        }
        q
    }

    const fn at_one(p: Poly) -> f64 {
        let mut s = 0.0;
        let mut m = 0;
        while m < 9 {
            s += p[m];
            m += 1;
        }
        s
    }

    /// Integral from 0 to x of the Lagrange basis polynomial of node j among `nodes`
    /// (in steps from t_n).
    const fn basis_integral(nodes: [f64; K], j: usize) -> Poly {
        let mut p = [0.0; 9];
        p[0] = 1.0;
        let mut i = 0;
        while i < K {
            if i != j {
                p = mul_linear(p, nodes[i], 1.0 / (nodes[j] - nodes[i]));
            }
            i += 1;
        }
        integral(p)
    }

    /// Local error constant of the formula on `nodes`: integral from 0 to 1 of
    /// prod (x - node) / K! (the step's error is this times h^(K+1) y^(K+1)).
    const fn error_constant(nodes: [f64; K]) -> f64 {
        let mut p = [0.0; 9];
        p[0] = 1.0;
        let mut i = 0;
        let mut factorial = 1.0;
        while i < K {
            p = mul_linear(p, nodes[i], 1.0);
            factorial *= (i + 1) as f64;
            i += 1;
        }
        at_one(integral(p)) / factorial
    }

    /// Predictor nodes: f at t_n, t_n - h, ..., t_n - (K-1) h.
    const AB_NODES: [f64; K] = {
        let mut n = [0.0; K];
        let mut j = 0;
        while j < K {
            n[j] = -(j as f64);
            j += 1;
        }
        n
    };
    /// Corrector nodes: f at t_n + h (the predicted point), t_n, ..., t_n - (K-2) h.
    const AM_NODES: [f64; K] = {
        let mut n = [0.0; K];
        let mut j = 0;
        while j < K {
            n[j] = 1.0 - j as f64;
            j += 1;
        }
        n
    };

    /// The weights of the formula on `nodes`: the integrals over the step of their
    /// Lagrange basis polynomials.
    const fn weights(nodes: [f64; K]) -> [f64; K] {
        let mut w = [0.0; K];
        let mut j = 0;
        while j < K {
            w[j] = at_one(basis_integral(nodes, j));
            j += 1;
        }
        w
    }

    /// Predictor: `y_p = y_n + h sum_j B[j] f(t_n - j h)`.
    pub const B: [f64; K] = weights(AB_NODES);

    /// Weights of the corrector's interpolant, integrated from 0 to x, in the nested
    /// basis of DOP853's dense output (x, x(1-x), x^2(1-x), ..., x^4(1-x)^3):
    /// `y(t_n + x h) = y_n + h sum_j sum_r DENSE[j][r] b_r(x) F_j`, with F_0 = f at the
    /// predicted point and F_j = f(t_n - (j-1) h).
    pub const DENSE: [[f64; 7]; K] = {
        // The nested basis b_r: b_0 = x, then alternately times (1 - x) and times x.
        let mut basis = [[0.0; 9]; 7];
        basis[0][1] = 1.0;
        let mut r = 1;
        while r < 7 {
            basis[r] = if r % 2 == 1 { mul_linear(basis[r - 1], 1.0, -1.0) } else { mul_linear(basis[r - 1], 0.0, 1.0) };
            r += 1;
        }
        let mut out = [[0.0; 7]; K];
        let mut j = 0;
        while j < K {
            // b_r has degree r + 1: peel the coefficients off from the top.
            let mut rest = basis_integral(AM_NODES, j);
            let mut r = 7;
            while r > 0 {
                r -= 1;
                let c = rest[r + 1] / basis[r][r + 1];
                out[j][r] = c;
                let mut m = 0;
                while m < 9 {
                    rest[m] -= c * basis[r][m];
                    m += 1;
                }
            }
            j += 1;
        }
        out
    };

    /// Corrector: `y_c = y_n + h sum_j M[j] F_j` (F as in [`DENSE`]).
    pub const M: [f64; K] = weights(AM_NODES);

    /// Milne's estimate of the corrector's local error: MILNE (y_c - y_p), from the two
    /// error constants (predictor C_p, corrector C_c: y_c - y_p = (C_p - C_c) h^(K+1) y^(K+1)).
    pub const MILNE: f64 = {
        let (cp, cc) = (error_constant(AB_NODES), error_constant(AM_NODES));
        cc / (cp - cc)
    };

    /// The two error constants, for the tests.
    pub const ERROR_CONSTANTS: (f64, f64) = (error_constant(AB_NODES), error_constant(AM_NODES));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn row_sums_equal_nodes() {
        for i in 1..STAGES_EXT {
            if i == 12 {
                continue; // the weights b sum to 1 = C[12]
            }
            let s: f64 = A[i].iter().sum();
            assert!((s - C[i]).abs() < 1e-13, "row {i}: {s} vs {}", C[i]);
        }
        let b: f64 = A[12].iter().sum();
        assert!((b - 1.0).abs() < 1e-14);
        let e: f64 = E5.iter().sum();
        assert!(e.abs() < 1e-14);
    }

    #[test]
    fn quadrature_order_conditions() {
        // sum b_i c_i^k = 1/(k+1) for k < 8.
        for k in 0..8 {
            let s: f64 = (0..STAGES).map(|i| A[12][i] * C[i].powi(k)).sum();
            assert!((s - 1.0 / (k as f64 + 1.0)).abs() < 1e-13, "k={k}: {s}");
        }
    }

    #[test]
    fn adams_coefficients() {
        use super::adams::{B, DENSE, ERROR_CONSTANTS, K, M, MILNE};
        // The published order-7 values (Hairer, Norsett & Wanner, section III.1): the
        // predictor's first weight 198721/60480, the corrector's first 19087/60480, and
        // the error constants 5257/17280 and -275/24192.
        assert!((B[0] - 198721.0 / 60480.0).abs() < 1e-13, "{}", B[0]);
        assert!((M[0] - 19087.0 / 60480.0).abs() < 1e-14, "{}", M[0]);
        assert!((ERROR_CONSTANTS.0 - 5257.0 / 17280.0).abs() < 1e-14);
        assert!((ERROR_CONSTANTS.1 + 275.0 / 24192.0).abs() < 1e-14);
        assert!((MILNE - (-275.0 / 24192.0) / (5257.0 / 17280.0 + 275.0 / 24192.0)).abs() < 1e-14);
        // Both integrate y' = (t - 1/3)^k exactly for k < K (from t = 0 with h = 1).
        for k in 0..K as i32 {
            let f = |t: f64| (t - 1.0 / 3.0).powi(k);
            let exact = ((2.0f64 / 3.0).powi(k + 1) - (-1.0f64 / 3.0).powi(k + 1)) / (k + 1) as f64;
            let ab: f64 = (0..K).map(|j| B[j] * f(-(j as f64))).sum();
            let am: f64 = (0..K).map(|j| M[j] * f(1.0 - j as f64)).sum();
            // Round-off of the sums: the terms reach 1e4 at k = 6.
            let scale: f64 = (0..K).map(|j| (B[j] * f(-(j as f64))).abs()).sum();
            let scale_m: f64 = (0..K).map(|j| (M[j] * f(1.0 - j as f64)).abs()).sum();
            assert!((ab - exact).abs() < 1e-15 * scale, "AB k={k}: {ab} vs {exact}");
            assert!((am - exact).abs() < 1e-15 * scale_m, "AM k={k}: {am} vs {exact}");
            // The dense output too, inside the step, in the nested form.
            for x in [0.1f64, 0.35, 0.5, 0.8, 1.0] {
                let x1 = 1.0 - x;
                let basis = [x, x * x1, x * x * x1, x * x * x1 * x1, x.powi(3) * x1 * x1, x.powi(3) * x1.powi(3), x.powi(4) * x1.powi(3)];
                let y: f64 = (0..K).map(|j| f(1.0 - j as f64) * (0..7).map(|r| DENSE[j][r] * basis[r]).sum::<f64>()).sum();
                let want = ((x - 1.0 / 3.0).powi(k + 1) - (-1.0f64 / 3.0).powi(k + 1)) / (k + 1) as f64;
                assert!((y - want).abs() < 1e-15 * scale_m.max(1.0) * 4.0, "dense k={k} x={x}: {y} vs {want}");
            }
        }
    }

    #[test]
    fn dp5_order_conditions() {
        use super::dp5;
        for i in 1..dp5::STAGES {
            let s: f64 = dp5::A[i].iter().sum();
            assert!((s - dp5::C[i]).abs() < 1e-15, "row {i}");
        }
        let b = &dp5::A[6];
        let c = &dp5::C;
        let a = &dp5::A;
        let dot = |f: &dyn Fn(usize) -> f64| (0..7).map(|i| b[i] * f(i)).sum::<f64>();
        let ac = |i: usize, k: i32| (0..7).map(|j| a[i][j] * c[j].powi(k)).sum::<f64>();
        // The quadrature conditions to order 5 and the order-4/5 conditions with one A.
        for k in 0..5 {
            assert!((dot(&|i| c[i].powi(k)) - 1.0 / (k as f64 + 1.0)).abs() < 1e-15, "b c^{k}");
        }
        assert!((dot(&|i| ac(i, 1)) - 1.0 / 6.0).abs() < 1e-15);
        assert!((dot(&|i| ac(i, 2)) - 1.0 / 12.0).abs() < 1e-15);
        assert!((dot(&|i| c[i] * ac(i, 1)) - 1.0 / 8.0).abs() < 1e-15);
        assert!((dot(&|i| ac(i, 3)) - 1.0 / 20.0).abs() < 1e-15);
        assert!((dot(&|i| c[i] * c[i] * ac(i, 1)) - 1.0 / 10.0).abs() < 1e-15);
        // The embedded 4th-order weights b - E: order 4 for quadrature.
        for k in 0..4 {
            let s: f64 = (0..7).map(|i| (b[i] - dp5::E[i]) * c[i].powi(k)).sum();
            assert!((s - 1.0 / (k as f64 + 1.0)).abs() < 1e-15, "b_hat c^{k}: {s}");
        }
        // The dense output integrates cubics exactly everywhere in the step: y' = t^3.
        let h = 1.0;
        let k: Vec<f64> = c.iter().map(|ci| ci.powi(3)).collect();
        let d0: f64 = h * (0..7).map(|i| b[i] * k[i]).sum::<f64>();
        assert!((d0 - 0.25).abs() < 1e-15);
        let d1 = h * k[0] - d0;
        let d2 = 2.0 * d0 - h * (k[0] + k[6]);
        let d3: f64 = h * (0..7).map(|i| dp5::D[i] * k[i]).sum::<f64>();
        for x in [0.1, 0.3, 0.5, 0.77, 1.0] {
            let y = x * (d0 + (1.0 - x) * (d1 + x * (d2 + (1.0 - x) * d3)));
            assert!((y - x.powi(4) / 4.0).abs() < 1e-15, "dense at {x}: {y}");
        }
    }
}
