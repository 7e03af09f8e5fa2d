//! The blast environment (SPEC section 3): peak overpressure and duration,
//! Friedlander waveform, front speed and arrival time, Dewey wind.

use super::params::{BlastModel, Parameters, WindModel};
use super::exp::exp;
use super::quadrature::Rule;
use std::cell::RefCell;

/// 1 kgf/cm^2 in Pa (Sadovskiy's bracket is in kgf/cm^2).
pub const KGF_PER_CM2: f64 = 98066.5;
/// Dewey's Mach numbers are converted with this fixed speed (SPEC 3.5).
pub const DEWEY_MACH_SPEED: f64 = 343.0;
/// Below this scaled distance the Dewey fits follow their tangent lines (SPEC 3.5).
pub const DEWEY_S0: f64 = 1.983489191;
/// Validity ranges (SPEC 3.6), scaled distance in m/kg^(1/3).
pub const SADOVSKIY_RANGE: (f64, f64) = (1.0, 15.0);
pub const DEWEY_RANGE: (f64, f64) = (3.37, 8.76);

/// Friedlander waveform f(s) = (1 - s) e^(-s) for s >= 0, else 0 (SPEC 3.3).
#[inline]
pub fn friedlander(s: f64) -> f64 {
    if s >= 0.0 {
        (1.0 - s) * (-s).exp()
    } else {
        0.0
    }
}

/// Sadovskiy's Ps = c1/d + c2/d^2 + c3/d^3 from inv_d = 1/d.
#[inline]
fn sadovskiy_bracket(c1: f64, c2: f64, c3: f64, inv_d: f64) -> f64 {
    ((c3 * inv_d + c2) * inv_d + c1) * inv_d
}

/// Peak overpressure and positive-phase duration law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PeakLaw {
    /// Sadovskiy with scale factors; coefficients already multiplied by W powers.
    Sadovskiy { c1: f64, c2: f64, c3: f64, c_tau: f64 },
    Constant { ps: f64, tau: f64 },
}

impl PeakLaw {
    pub fn new(p: &Parameters) -> PeakLaw {
        match p.blast_model {
            BlastModel::Sadovskiy => {
                let w = p.charge_mass;
                let w13 = w.cbrt();
                let k = p.overpressure_scale * KGF_PER_CM2;
                PeakLaw::Sadovskiy {
                    c1: k * 0.95 * w13,
                    c2: k * 3.9 * w13 * w13,
                    c3: k * 13.0 * w,
                    c_tau: p.duration_coefficient * w.powf(1.0 / 6.0) * 1e-3,
                }
            }
            BlastModel::Constant => PeakLaw::Constant { ps: p.constant_peak_overpressure, tau: p.constant_duration },
        }
    }

    /// (Ps in Pa, tau in s) at distance d from the charge.
    #[inline]
    pub fn at(&self, d: f64) -> (f64, f64) {
        match *self {
            PeakLaw::Sadovskiy { c1, c2, c3, c_tau } => (sadovskiy_bracket(c1, c2, c3, 1.0 / d), c_tau * d.sqrt()),
            PeakLaw::Constant { ps, tau } => (ps, tau),
        }
    }

    /// (Ps in Pa, 1 / tau in 1/s) at distance d, given inv_d = 1 / d.
    #[inline]
    pub fn at_inverse(&self, d: f64, inv_d: f64) -> (f64, f64) {
        match *self {
            PeakLaw::Sadovskiy { c1, c2, c3, c_tau } => (sadovskiy_bracket(c1, c2, c3, inv_d), 1.0 / (c_tau * d.sqrt())),
            PeakLaw::Constant { ps, tau } => (ps, 1.0 / tau),
        }
    }

    /// Derivatives (dPs/dd, dtau/dd), used by the spherical-wave front location.
    #[inline]
    pub fn derivative(&self, d: f64) -> (f64, f64) {
        match *self {
            PeakLaw::Sadovskiy { c1, c2, c3, c_tau } => {
                let inv = 1.0 / d;
                (-((3.0 * c3 * inv + 2.0 * c2) * inv + c1) * inv * inv, 0.5 * c_tau / d.sqrt())
            }
            PeakLaw::Constant { .. } => (0.0, 0.0),
        }
    }
}

/// Front speed c(x) = a x^b + c_inf (paper eq. 27).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrontSpeed {
    pub a: f64,
    pub b: f64,
    pub c_inf: f64,
}

impl FrontSpeed {
    #[inline]
    pub fn speed(&self, x: f64) -> f64 {
        if self.a == 0.0 {
            self.c_inf
        } else {
            self.a * x.powf(self.b) + self.c_inf
        }
    }

    /// 1 / c(x), written so that x = 0 gives 0 without an infinity.
    #[inline]
    fn slowness(&self, x: f64) -> f64 {
        if self.a == 0.0 {
            return 1.0 / self.c_inf;
        }
        let xb = x.powf(-self.b); // x^beta, beta = -b > 0
        xb / (self.a + self.c_inf * xb)
    }

    /// Travel time of the front from the charge to distance r, integral of 1/c(x) over
    /// [0, r], to full double precision: Gauss-Legendre on panels [r/2^(j+1), r/2^j]
    /// (the integrand behaves like x^beta / a at 0, so each panel is smooth relative to
    /// its width), plus a series below the last panel.
    ///
    /// Below lo, 1/c = x^beta / (a + c_inf x^beta) = (x^beta / a) sum_n (-q(x))^n with
    /// q(x) = (c_inf / a) x^beta, so the integral over [0, lo] is
    /// lo^(beta+1) / a * sum_n (-q)^n / (beta (n+1) + 1), q = q(lo): an alternating series
    /// with decreasing terms once q < 1. Its first TAIL_TERMS terms are summed; the
    /// panels stop at the first lo where q <= 1/2 and the omitted term is below 1e-18 of
    /// the travel time's scale r / (a + c_inf). (The default front needs 6 panels to
    /// 5 m instead of the 26 a one-term series needs.)
    pub fn travel_time_exact(&self, r: f64, rule: &Rule) -> f64 {
        const TAIL_TERMS: i32 = 6;
        if r <= 0.0 {
            return 0.0;
        }
        if self.a == 0.0 {
            return r / self.c_inf;
        }
        let beta = -self.b;
        let ratio = self.c_inf / self.a;
        let scale = r / (self.a + self.c_inf);
        // Panels from the smallest up, for an accurate sum.
        let mut panels = 0usize;
        let mut lo = r;
        loop {
            lo *= 0.5;
            panels += 1;
            let q = ratio * lo.powf(beta);
            let lead = lo.powf(beta + 1.0) / self.a;
            let omitted = lead * q.powi(TAIL_TERMS) / (beta * (TAIL_TERMS + 1) as f64 + 1.0);
            if (q <= 0.5 && omitted < 1e-18 * scale) || panels >= 1100 {
                break;
            }
        }
        let tail_series = {
            let q = ratio * lo.powf(beta);
            let lead = lo.powf(beta + 1.0) / self.a;
            // Smallest terms first.
            let mut sum = 0.0;
            for n in (0..TAIL_TERMS).rev() {
                sum += (-q).powi(n) / (beta * (n + 1) as f64 + 1.0);
            }
            lead * sum
        };
        let mut sum = tail_series;
        let mut a = lo;
        for _ in 0..panels {
            let b = 2.0 * a;
            sum += rule.integrate(a, b, |x| self.slowness(x));
            a = b;
        }
        sum
    }
}

const CHEB_N: usize = 8;
/// Mantissa bits kept in a piece key: 2^5 = 32 pieces per octave of distance.
const KEY_SHIFT: u32 = 52 - 5;
/// Pieces kept per simulation, by key modulo SLOTS: consecutive keys never collide, and
/// a vehicle spans a few (0.2 m at 2.5 m is 3 keys). The rest come from the shared map.
const SLOTS: usize = 16;

/// What a piece interpolates, in this order: travel time, its derivative d/dr, and
/// Dewey's four parameters (vs, alpha, beta, a).
const Q: usize = 6;

#[derive(Debug, Clone, Copy)]
struct Piece {
    key: u64,
    mid: f64,
    inv_half: f64,
    /// poly[j][q]: coefficient of x^j of quantity q, x in [-1, 1] across the piece. The
    /// Chebyshev interpolants are converted to the monomial basis once, so that all six
    /// quantities are evaluated by one polynomial scheme (it vectorises); on a piece this
    /// narrow (2% of its distance) the coefficients fall off fast and the conversion loses
    /// nothing (see the tests against the exact travel time and the fits).
    poly: [[f64; Q]; CHEB_N],
    /// Whether the Dewey columns hold (the piece lies on one side of S0).
    dewey_ok: bool,
}

impl Piece {
    /// The first M quantities at x.
    #[inline]
    fn eval<const M: usize>(&self, x: f64) -> [f64; M] {
        // Estrin's scheme for the degree-7 polynomials: three levels of products instead
        // of Horner's seven dependent steps (this sits on the critical path of every
        // sphere's loads).
        let c = &self.poly;
        let (x2, x4) = (x * x, (x * x) * (x * x));
        let mut out = [0.0; M];
        for q in 0..M {
            let p01 = c[0][q] + c[1][q] * x;
            let p23 = c[2][q] + c[3][q] * x;
            let p45 = c[4][q] + c[5][q] * x;
            let p67 = c[6][q] + c[7][q] * x;
            out[q] = (p01 + p23 * x2) + (p45 + p67 * x2) * x4;
        }
        out
    }

    #[inline]
    fn dewey(&self, v: &[f64; Q]) -> Option<DeweyParams> {
        self.dewey_ok.then_some(DeweyParams { vs: v[2], alpha: v[3], beta: v[4], a: v[5] })
    }
}

const EMPTY_PIECE: Piece = Piece { key: u64::MAX, mid: 0.0, inv_half: 0.0, poly: [[0.0; Q]; CHEB_N], dewey_ok: false };

/// Pieces built so far, process-wide, by front law, W^(1/3) and key: the simulations of a
/// sweep share their charge, and a piece costs some 300 powers (a third of a short
/// run's set-up and first steps). A piece depends only on these, so where it comes
/// from changes no result. At most SHARED_MAX are kept (about 2 MB); then it starts
/// again.
static SHARED_PIECES: std::sync::Mutex<Option<std::collections::HashMap<[u64; 5], Piece>>> = std::sync::Mutex::new(None);
const SHARED_MAX: usize = 4096;

/// Arrival time of the front t_a(r) = t_det + integral_0^r dx / c(x) (SPEC 3.4).
///
/// Evaluated from Chebyshev interpolants on fixed pieces of distance (32 per octave,
/// keyed by the bits of r), each built on first use from [`FrontSpeed::travel_time_exact`].
/// A piece depends only on its key and the parameters, so the value at r never depends
/// on the history of calls: a restored simulation continues bit for bit.
#[derive(Debug)]
pub struct ArrivalTime {
    pub front: FrontSpeed,
    pub t_det: f64,
    /// W^(1/3), for the Dewey parameters kept in the same pieces.
    pub w13: f64,
    rule: Rule,
    cache: RefCell<Box<[Piece; SLOTS]>>,
}

impl Clone for ArrivalTime {
    fn clone(&self) -> Self {
        ArrivalTime { front: self.front, t_det: self.t_det, w13: self.w13, rule: self.rule.clone(), cache: RefCell::new(self.cache.borrow().clone()) }
    }
}

impl ArrivalTime {
    pub fn new(front: FrontSpeed, t_det: f64) -> ArrivalTime {
        ArrivalTime::with_charge(front, t_det, 1.0)
    }

    /// With the charge's W^(1/3), so that [`ArrivalTime::dewey`] can interpolate too.
    pub fn with_charge(front: FrontSpeed, t_det: f64, w13: f64) -> ArrivalTime {
        ArrivalTime { front, t_det, w13, rule: Rule::new(15), cache: RefCell::new(Box::new([EMPTY_PIECE; SLOTS])) }
    }

    /// Arrival time, the front's slowness 1 / c and Dewey's parameters at r from one
    /// piece lookup.
    #[inline]
    pub fn at_with_slowness_and_dewey(&self, r: f64) -> (f64, f64, DeweyParams) {
        if self.front.a == 0.0 || r < 1e-3 || !r.is_finite() {
            return (self.at(r), 1.0 / self.front.speed(r), self.dewey(r));
        }
        let (t, dt_dr, dewey) = self.with_piece(r, |p, x| {
            let v = p.eval::<Q>(x);
            (v[0], v[1], p.dewey(&v))
        });
        (self.t_det + t, dt_dr, dewey.unwrap_or_else(|| DeweyParams::at(r / self.w13)))
    }

    /// Dewey's parameters at distance r (scaled distance r / W^(1/3)), from the piece's
    /// interpolants (agree with [`DeweyParams::at`] to ~1e-14 relative) or directly
    /// where a piece would straddle S0.
    #[inline]
    pub fn dewey(&self, r: f64) -> DeweyParams {
        if r >= 1e-3 && r.is_finite() {
            let from_piece = self.with_piece(r, |p, x| p.dewey(&p.eval::<Q>(x)));
            if let Some(d) = from_piece {
                return d;
            }
        }
        DeweyParams::at(r / self.w13)
    }

    /// Run `f` on the piece holding r (built on first use) with r's position x in [-1, 1].
    #[inline]
    fn with_piece<R>(&self, r: f64, f: impl FnOnce(&Piece, f64) -> R) -> R {
        let key = r.to_bits() >> KEY_SHIFT;
        let slot = (key as usize) & (SLOTS - 1);
        let mut cache = self.cache.borrow_mut();
        if cache[slot].key != key {
            cache[slot] = self.shared_piece(key);
        }
        let p = &cache[slot];
        f(p, (r - p.mid) * p.inv_half)
    }

    /// Travel time from the charge to distance r (no detonation time).
    #[inline]
    pub fn travel_time(&self, r: f64) -> f64 {
        if self.front.a == 0.0 || r <= 0.0 {
            return r.max(0.0) / self.front.c_inf;
        }
        if r < 1e-3 || !r.is_finite() {
            return self.front.travel_time_exact(r, &self.rule);
        }
        self.with_piece(r, |p, x| p.eval::<1>(x)[0])
    }

    /// Absolute arrival time t_det + travel time.
    #[inline]
    pub fn at(&self, r: f64) -> f64 {
        self.t_det + self.travel_time(r)
    }

    /// Absolute arrival time and the front's slowness dt_a/dr = 1 / c(r), from one
    /// interpolant lookup (agrees with 1 / `FrontSpeed::speed` to ~1e-13 relative).
    #[inline]
    pub fn at_with_slowness(&self, r: f64) -> (f64, f64) {
        if self.front.a == 0.0 || r < 1e-3 || !r.is_finite() {
            return (self.at(r), 1.0 / self.front.speed(r));
        }
        let [t, dt_dr] = self.with_piece(r, |p, x| p.eval::<2>(x));
        (self.t_det + t, dt_dr)
    }

    /// The distance the front has reached at absolute time t (inverse of `at`), by Newton.
    pub fn front_radius(&self, t: f64, guess: f64) -> f64 {
        let target = t - self.t_det;
        if target <= 0.0 {
            return 0.0;
        }
        if self.front.a == 0.0 {
            return target * self.front.c_inf;
        }
        let mut r = if guess > 0.0 { guess } else { target * self.front.c_inf };
        for _ in 0..50 {
            let dr = (target - self.travel_time(r)) * self.front.speed(r);
            let next = (r + dr).max(0.5 * r);
            let done = (next - r).abs() <= 1e-15 * r;
            r = next;
            if done {
                break;
            }
        }
        r
    }

    /// The piece `key` from the process-wide store, built and stored if missing.
    fn shared_piece(&self, key: u64) -> Piece {
        let id = [self.front.a.to_bits(), self.front.b.to_bits(), self.front.c_inf.to_bits(), self.w13.to_bits(), key];
        // A panic elsewhere while holding the lock leaves the map as it was: still usable.
        let shared = || SHARED_PIECES.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(p) = shared().as_ref().and_then(|m| m.get(&id).copied()) {
            return p;
        }
        // Built outside the lock.
        let piece = self.build_piece(key);
        let mut guard = shared();
        let map = guard.get_or_insert_with(Default::default);
        if map.len() >= SHARED_MAX {
            map.clear();
        }
        map.insert(id, piece);
        piece
    }

    fn build_piece(&self, key: u64) -> Piece {
        let lo = f64::from_bits(key << KEY_SHIFT);
        let hi = f64::from_bits((key + 1) << KEY_SHIFT);
        let mid = 0.5 * (lo + hi);
        let half = 0.5 * (hi - lo);
        let t_lo = self.front.travel_time_exact(lo, &self.rule);
        // The Chebyshev nodes across the piece, shared by all six quantities.
        let nodes: [f64; CHEB_N] = std::array::from_fn(|j| mid + half * (std::f64::consts::PI * (j as f64 + 0.5) / CHEB_N as f64).cos());
        let values = nodes.map(|x| t_lo + self.rule.integrate(lo, x, |s| self.front.slowness(s)));
        let inv_half = 1.0 / half;
        let mut poly = [[0.0; Q]; CHEB_N];
        let time = monomial(&chebyshev_coefficients(&values));
        for j in 0..CHEB_N {
            poly[j][0] = time[j];
            // d/dr = (1/half) d/dx.
            poly[j][1] = if j + 1 < CHEB_N { (j + 1) as f64 * time[j + 1] * inv_half } else { 0.0 };
        }
        let (s_lo, s_hi) = (lo / self.w13, hi / self.w13);
        let dewey_ok = s_lo >= DEWEY_S0 || s_hi <= DEWEY_S0;
        if dewey_ok {
            for (q, fit) in DEWEY_FITS.iter().enumerate() {
                let vals = nodes.map(|x| dewey_fit(x / self.w13, *fit));
                let m = monomial(&chebyshev_coefficients(&vals));
                for j in 0..CHEB_N {
                    poly[j][2 + q] = m[j];
                }
            }
        }
        Piece { key, mid, inv_half, poly, dewey_ok }
    }
}

/// Chebyshev coefficients (first one halved) from values at the Chebyshev nodes.
fn chebyshev_coefficients(values: &[f64; CHEB_N]) -> [f64; CHEB_N] {
    let mut coeffs = [0.0; CHEB_N];
    for (k, c) in coeffs.iter_mut().enumerate() {
        let mut s = 0.0;
        for (j, v) in values.iter().enumerate() {
            s += v * (std::f64::consts::PI * k as f64 * (j as f64 + 0.5) / CHEB_N as f64).cos();
        }
        *c = 2.0 * s / CHEB_N as f64;
    }
    coeffs[0] *= 0.5;
    coeffs
}

/// Monomial coefficients of sum_k c_k T_k(x) (T_k the Chebyshev polynomials).
fn monomial(c: &[f64; CHEB_N]) -> [f64; CHEB_N] {
    let mut out = [0.0; CHEB_N];
    // T_{k-1}, T_k as monomial coefficients; T_{k+1} = 2x T_k - T_{k-1}.
    let (mut prev, mut cur) = ([0.0; CHEB_N], [0.0; CHEB_N]);
    prev[0] = 1.0;
    cur[1] = 1.0;
    for (k, &ck) in c.iter().enumerate() {
        let t = if k == 0 { prev } else { cur };
        for j in 0..CHEB_N {
            out[j] += ck * t[j];
        }
        if k >= 1 {
            let mut next = [0.0; CHEB_N];
            for j in 0..CHEB_N {
                next[j] = if j > 0 { 2.0 * cur[j - 1] } else { 0.0 } - prev[j];
            }
            prev = cur;
            cur = next;
        }
    }
    out
}

/// Dewey's air-velocity parameters at a scaled distance (SPEC 3.5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeweyParams {
    /// Peak particle velocity, Mach.
    pub vs: f64,
    pub alpha: f64,
    pub beta: f64,
    /// Mach.
    pub a: f64,
}

/// ln(1 + x), from the C library's ln (a table method, cheaper than its log1p): with u = 1 + x rounded, ln(1 + x) = ln u + (x - (u - 1)) / u to first order in
/// the rounding error of u, which makes it exact to an ulp or two for every x > -1
/// (where u - 1 == x the correction is 0; for tiny x, u = 1 and the result is x).
#[inline]
fn ln_1p(x: f64) -> f64 {
    let u = 1.0 + x;
    if u == 1.0 {
        return x;
    }
    u.ln() + (x - (u - 1.0)) / u
}

/// (coefficient, exponent) of the four power-law fits: Vs, alpha, beta, a.
const DEWEY_FITS: [(f64, f64); 4] = [(6.38, -1.51), (1.5, -0.926), (1.64, -0.241), (1.95, -1.02)];

#[inline]
fn dewey_fit(s: f64, (c, e): (f64, f64)) -> f64 {
    if s >= DEWEY_S0 {
        c * s.powf(e)
    } else {
        // Tangent line at S0: p(S0) (1 + e (S - S0) / S0).
        c * DEWEY_S0.powf(e) * (1.0 + e * (s - DEWEY_S0) / DEWEY_S0)
    }
}

impl DeweyParams {
    pub fn at(s: f64) -> DeweyParams {
        if s >= DEWEY_S0 {
            // One logarithm for the four power laws.
            let l = s.ln();
            let f = |(c, e): (f64, f64)| c * (e * l).exp();
            return DeweyParams { vs: f(DEWEY_FITS[0]), alpha: f(DEWEY_FITS[1]), beta: f(DEWEY_FITS[2]), a: f(DEWEY_FITS[3]) };
        }
        DeweyParams {
            vs: dewey_fit(s, DEWEY_FITS[0]),
            alpha: dewey_fit(s, DEWEY_FITS[1]),
            beta: dewey_fit(s, DEWEY_FITS[2]),
            a: dewey_fit(s, DEWEY_FITS[3]),
        }
    }

    /// Wind speed along the ray (m/s) at scaled time T >= 0 (no Heaviside here: the
    /// caller decides whether the wind has started).
    #[inline]
    pub fn speed(&self, model: WindModel, t_scaled: f64) -> f64 {
        let bt = self.beta * t_scaled;
        match model {
            WindModel::None => 0.0,
            WindModel::Dewey => DEWEY_MACH_SPEED * (self.vs * (1.0 - bt) * exp(-self.alpha * t_scaled) + self.a * ln_1p(bt)),
            WindModel::DeweyDecayed => {
                let decay = exp(-t_scaled);
                DEWEY_MACH_SPEED * (self.vs * (1.0 - bt) * exp(-(self.alpha + 1.0) * t_scaled) + self.a * ln_1p(bt) * decay)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        ((a - b) / b).abs()
    }

    #[test]
    fn sadovskiy_reference_figures() {
        // SPEC section 9.
        let law = PeakLaw::new(&Parameters::default());
        for (d, ps, tau) in [(2.5, 1_180_233.92, 2.3208e-3), (5.0, 213_140.72, 3.2821e-3), (15.0, 25_048.17, 5.6848e-3)] {
            let (p, t) = law.at(d);
            assert!((p - ps).abs() < 0.01, "Ps({d}) = {p}");
            assert!((t - tau).abs() < 0.6e-7, "tau({d}) = {t}");
        }
        // Scale factors act as written.
        let p2 = Parameters { overpressure_scale: 2.0, duration_coefficient: 1.5, ..Parameters::default() };
        let (p, t) = PeakLaw::new(&p2).at(5.0);
        let (p1, t1) = law.at(5.0);
        assert!(rel(p, 2.0 * p1) < 1e-15 && rel(t, 1.5 * t1) < 1e-15);
    }

    #[test]
    fn peak_law_derivative_matches_difference() {
        let law = PeakLaw::new(&Parameters::default());
        let d = 4.2;
        let h = 1e-5;
        let (dp, dt) = law.derivative(d);
        let (p1, t1) = law.at(d + h);
        let (p0, t0) = law.at(d - h);
        assert!(rel(dp, (p1 - p0) / (2.0 * h)) < 1e-8);
        assert!(rel(dt, (t1 - t0) / (2.0 * h)) < 1e-8);
    }

    #[test]
    fn friedlander_at_8_tau() {
        assert!((friedlander(8.0) - -0.0023482).abs() < 5e-8);
        assert_eq!(friedlander(-1e-12), 0.0);
        assert_eq!(friedlander(0.0), 1.0);
    }

    #[test]
    fn front_speed_figures() {
        let f = FrontSpeed { a: 1943.0, b: -1.397, c_inf: 343.0 };
        assert!((f.speed(30.0) - 359.8).abs() < 0.05);
        assert!((f.speed(1e6) - 343.0).abs() < 1e-3);
    }

    /// Independent reference: tanh-sinh quadrature of 1/c over [0, r].
    fn travel_time_tanh_sinh(f: &FrontSpeed, r: f64) -> f64 {
        let h = 1.0 / 64.0;
        let mut s = 0.0;
        let mut k = -6.0 * 64.0;
        while k <= 6.0 * 64.0 {
            let t: f64 = k * h;
            let u = std::f64::consts::FRAC_PI_2 * t.sinh();
            let x = 0.5 * r * (1.0 + u.tanh());
            let w = 0.5 * r * std::f64::consts::FRAC_PI_2 * t.cosh() / u.cosh().powi(2);
            if x > 0.0 {
                s += w / f.speed(x);
            }
            k += 1.0;
        }
        s * h
    }

    #[test]
    fn arrival_time_reference_figures_and_accuracy() {
        let f = FrontSpeed { a: 1943.0, b: -1.397, c_inf: 343.0 };
        let ta = ArrivalTime::new(f, 0.0);
        // SPEC 9, to half a unit of the last digit given.
        for (r, want, half_ulp) in [(2.5, 1.3971538e-3, 0.5e-10), (5.0, 5.1949260e-3, 0.5e-10), (10.12, 16.239188e-3, 0.5e-9)] {
            let got = ta.at(r);
            assert!((got - want).abs() <= half_ulp, "t_a({r}) = {got:e}");
        }
        for &r in &[1e-4, 0.0123, 0.3, 1.0, 2.5, 3.46, 4.99, 5.0, 7.77, 15.0, 99.0, 1234.5] {
            let reference = travel_time_tanh_sinh(&f, r);
            let got = ta.travel_time(r);
            assert!(rel(got, reference) < 1e-12, "r={r}: {got:e} vs {reference:e}");
        }
        // The detonation time adds.
        let ta2 = ArrivalTime::new(f, 30.0);
        assert_eq!(ta2.at(5.0), 30.0 + ta.travel_time(5.0));
        // Constant speed.
        let c = ArrivalTime::new(FrontSpeed { a: 0.0, b: -1.397, c_inf: 343.0 }, 0.0);
        assert_eq!(c.travel_time(3.43), 3.43 / 343.0);
    }

    #[test]
    fn arrival_time_is_continuous_across_pieces() {
        let f = FrontSpeed { a: 1943.0, b: -1.397, c_inf: 343.0 };
        let ta = ArrivalTime::new(f, 0.0);
        let edge = 4.0f64 + 4.0 / 32.0 * 3.0;
        let below = f64::from_bits(edge.to_bits() - 1);
        assert!((ta.travel_time(edge) - ta.travel_time(below)).abs() < 1e-17);
        // And the value does not depend on the order of calls (cache slots collide).
        let fresh = ArrivalTime::new(f, 0.0);
        let v = fresh.travel_time(5.0);
        for i in 0..300 {
            ta.travel_time(0.01 + i as f64 * 0.37);
        }
        assert_eq!(ta.travel_time(5.0), v);
    }

    #[test]
    fn tail_series_matches_many_panels() {
        // The series below the last panel against panels carried down to 1e-300 of r,
        // for the default front and fronts with small and large exponents.
        let rule = Rule::new(15);
        for f in [
            FrontSpeed { a: 1943.0, b: -1.397, c_inf: 343.0 },
            FrontSpeed { a: 50.0, b: -0.4, c_inf: 343.0 },
            FrontSpeed { a: 1e5, b: -3.0, c_inf: 300.0 },
        ] {
            for r in [1e-3, 0.37, 5.0, 80.0] {
                let mut sum = 0.0;
                let mut lo = r * 2f64.powi(-996);
                while lo < r {
                    sum += rule.integrate(lo, 2.0 * lo, |x| f.slowness(x));
                    lo *= 2.0;
                }
                let got = f.travel_time_exact(r, &rule);
                assert!(rel(got, sum) < 2e-15, "{f:?} r = {r}: {got:e} vs {sum:e}");
            }
        }
    }

    #[test]
    fn interpolant_matches_exact_travel_time() {
        let f = FrontSpeed { a: 1943.0, b: -1.397, c_inf: 343.0 };
        let ta = ArrivalTime::new(f, 0.0);
        let rule = Rule::new(15);
        let mut worst: f64 = 0.0;
        for i in 0..2000 {
            let r = 1e-3 * 1.005f64.powi(i);
            let e = f.travel_time_exact(r, &rule);
            worst = worst.max(rel(ta.travel_time(r), e));
        }
        assert!(worst < 1e-13, "worst relative error {worst:e}");
    }

    #[test]
    fn speed_from_interpolant_matches_formula() {
        let f = FrontSpeed { a: 1943.0, b: -1.397, c_inf: 343.0 };
        let ta = ArrivalTime::new(f, 0.25);
        for i in 0..500 {
            let r = 0.002 * 1.02f64.powi(i);
            let (t, slowness) = ta.at_with_slowness(r);
            assert_eq!(t, ta.at(r));
            let c = 1.0 / slowness;
            assert!(rel(c, f.speed(r)) < 1e-11, "r = {r}: {c} vs {}", f.speed(r));
        }
    }

    #[test]
    fn dewey_from_pieces_matches_fits() {
        let f = FrontSpeed { a: 1943.0, b: -1.397, c_inf: 343.0 };
        let w13 = 10f64.cbrt();
        let ta = ArrivalTime::with_charge(f, 0.0, w13);
        for i in 0..800 {
            let r = 0.01 * 1.01f64.powi(i);
            let (a, b) = (ta.dewey(r), DeweyParams::at(r / w13));
            for (x, y) in [(a.vs, b.vs), (a.alpha, b.alpha), (a.beta, b.beta), (a.a, b.a)] {
                assert!(rel(x, y) < 1e-13, "r = {r}: {x} vs {y}");
            }
        }
    }

    #[test]
    fn front_radius_inverts_arrival() {
        let f = FrontSpeed { a: 1943.0, b: -1.397, c_inf: 343.0 };
        for (t_det, tol) in [(0.0, 1e-13), (1.0, 1e-10)] {
            // With t_det = 1 s the absolute time itself carries only ~1e-16 s.
            let ta = ArrivalTime::new(f, t_det);
            for r in [0.5, 2.5, 5.0, 12.0] {
                let t = ta.at(r);
                let back = ta.front_radius(t, 0.0);
                assert!(rel(back, r) < tol, "{back} vs {r}");
            }
        }
    }

    #[test]
    fn dewey_at_s0_and_tangent() {
        let p = DeweyParams::at(DEWEY_S0);
        assert!((p.vs - 2.268306).abs() < 2e-6);
        assert!((p.alpha - 0.795557).abs() < 2e-6);
        assert!((p.beta - 1.390475).abs() < 2e-6);
        assert!((p.a - 0.969742).abs() < 2e-6);
        // Continuous in value and slope at S0.
        let h = 1e-6;
        for fit in DEWEY_FITS {
            let left = dewey_fit(DEWEY_S0 - h, fit);
            let right = dewey_fit(DEWEY_S0 + h, fit);
            let centre = dewey_fit(DEWEY_S0, fit);
            assert!((left + right - 2.0 * centre).abs() < 1e-9, "kink in value {fit:?}");
            let slope_left = (centre - dewey_fit(DEWEY_S0 - 2.0 * h, fit)) / (2.0 * h);
            let slope_right = (dewey_fit(DEWEY_S0 + 2.0 * h, fit) - centre) / (2.0 * h);
            assert!(rel(slope_left, slope_right) < 1e-5, "kink in slope {fit:?}");
            // Linear below S0.
            let a = dewey_fit(1.0, fit);
            let b = dewey_fit(1.5, fit);
            let c = dewey_fit(0.5, fit);
            assert!((a - 0.5 * (b + c)).abs() < 1e-12);
        }
    }

    #[test]
    fn dewey_peak_wind_falls_with_distance() {
        // The validity check relies on it: a sphere farther out than one found subsonic is
        // subsonic too (the fit above S0, its tangent line below).
        let mut last = f64::INFINITY;
        for i in 0..=4000 {
            let s = 0.01 * 1.002f64.powi(i);
            let vs = DeweyParams::at(s).vs;
            assert!(vs < last, "Vs({s}) = {vs} after {last}");
            last = vs;
        }
    }

    #[test]
    fn dewey_fits_follow_the_table() {
        // Dewey (1964) as tabulated for the paper's Figure 1a (shared/reference/dewey_params_table.csv):
        // (S, Vs, alpha, beta, a) at three rows; the power-law fits match within within 10%.
        for (s, vs, alpha, beta, a) in [(3.370003897, 1.02, 0.52, 1.242, 0.545), (5.392006235, 0.5, 0.3, 1.101, 0.36), (8.762010132, 0.24, 0.206, 0.975, 0.21)] {
            let p = DeweyParams::at(s);
            assert!(rel(p.vs, vs) < 0.1, "Vs at {s}: {}", p.vs);
            assert!(rel(p.alpha, alpha) < 0.1, "alpha at {s}: {}", p.alpha);
            assert!(rel(p.beta, beta) < 0.1, "beta at {s}: {}", p.beta);
            assert!(rel(p.a, a) < 0.1, "a at {s}: {}", p.a);
        }
    }

    #[test]
    fn ln_1p_agrees_with_the_c_library() {
        let mut worst: f64 = 0.0;
        for i in 0..200_000 {
            // x from 1e-20 to 1e6 (Dewey's beta T runs from 0 up), and a few near -1.
            let x = 10f64.powf(-20.0 + 26.0 * i as f64 / 200_000.0);
            for x in [x, -x.min(0.999_999)] {
                let (a, b) = (ln_1p(x), x.ln_1p());
                worst = worst.max(((a - b) / b).abs());
            }
        }
        assert!(worst <= 2.0 * f64::EPSILON, "largest relative difference {worst:e}");
        assert_eq!(ln_1p(0.0), 0.0);
    }

    #[test]
    fn wind_waveform() {
        let p = DeweyParams::at(5.0);
        let v0 = p.speed(WindModel::DeweyDecayed, 0.0);
        assert!(rel(v0, 343.0 * p.vs) < 1e-15);
        let t = 0.3;
        let undecayed = p.speed(WindModel::Dewey, t);
        assert!(rel(p.speed(WindModel::DeweyDecayed, t), undecayed * (-t).exp()) < 1e-14);
        assert_eq!(p.speed(WindModel::None, t), 0.0);
    }
}
