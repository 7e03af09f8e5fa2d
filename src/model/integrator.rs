//! DOP853 with error control, a 7th-order dense output and event location
//! (SPEC section 6).
//!
//! The system's right-hand side is evaluated in a *mode* frozen for the whole step
//! (e.g. which spheres the front has reached), so it is smooth within every step.
//! Event functions g_i(t, y) mark where the mode changes or the right-hand side has
//! a kink; a sign change over an accepted step is located on the dense output
//! (Illinois method), the step is cut there and the mode switched. The state at the
//! event is the method's own: a step predicted to cross an event ends just past it
//! (the event then lies within the step's last EVENT_EDGE, where the dense output
//! meets the step's end value), and an event found elsewhere is reached by taking the
//! step again to it.
//!
//! Where the caller needs no load maximum located inside the step (`low_order_ok`),
//! cheaper methods take the steps that `max_step` limits: an Adams pair of order 7 in
//! PEC mode (one evaluation) once six steps of exactly max_step lie behind in one mode, else
//! DOPRI5 (six), each accepted on its own error estimate against the same tolerance.
//! Where DOP853 takes steps of max_step that DOPRI5 could not, the Adams pair starts at
//! max_step / 8 from a history read off DOP853's dense output, and doubles its spacing
//! as its estimate allows; it runs in PECE mode (two evaluations) where an estimate of
//! the Lipschitz constant says PEC would not be stable. DOPRI5 also takes the short
//! steps that land on events.
//!
//! A `Stepper` is plain data: `Clone` is a snapshot from which the continuation is
//! bit-identical.

use super::tableau::{adams, dp5, A, BHH, C, D, E5, STAGES, STAGES_EXT};

/// Maximum number of event functions.
pub const MAX_EVENTS: usize = 32;

pub trait System<const N: usize> {
    type Mode: Copy + std::fmt::Debug;
    /// Right-hand side in `mode`.
    fn rhs(&self, t: f64, y: &[f64; N], mode: &Self::Mode, dy: &mut [f64; N]);
    /// Mode that holds at (t, y), for the start and for fixed-step integration.
    fn mode_at(&self, t: f64, y: &[f64; N]) -> Self::Mode;
    /// Event function values (NaN where inactive); at most MAX_EVENTS.
    fn events(&self, t: f64, y: &[f64; N], mode: &Self::Mode, g: &mut [f64]);
    /// The right-hand side and the event functions at the same point (the end of a
    /// step), for systems where one pass can serve both.
    fn rhs_and_events(&self, t: f64, y: &[f64; N], mode: &Self::Mode, dy: &mut [f64; N], g: &mut [f64]) {
        self.rhs(t, y, mode, dy);
        self.events(t, y, mode, g);
    }
    fn num_events(&self) -> usize;
    /// One event function (the root finder calls this many times).
    fn event(&self, index: usize, t: f64, y: &[f64; N], mode: &Self::Mode) -> f64 {
        let mut g = [f64::NAN; MAX_EVENTS];
        self.events(t, y, mode, &mut g[..self.num_events()]);
        g[index]
    }
    /// Event `index` fired in `direction` (+1: g went from negative to positive).
    fn switch(&self, mode: &mut Self::Mode, index: usize, direction: i8);
    /// Projection after every accepted step (e.g. renormalise a quaternion).
    fn project(&self, _y: &mut [f64; N]) {}
    /// Whether the right-hand side in `mode` is so benign (e.g. no forcing yet) that a step
    /// cut short to land on an event may be taken with DOPRI5 whatever its length, where
    /// DOPRI5 would take the full step.
    fn benign(&self, _mode: &Self::Mode) -> bool {
        false
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Method {
    Adaptive { rtol: f64, atol: f64, max_step: f64 },
    Fixed { step: f64 },
}

#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    NonFinite { t: f64 },
    StepTooSmall { t: f64, h: f64 },
}

#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Stats {
    pub rhs_evaluations: u64,
    pub accepted: u64,
    pub rejected: u64,
    pub events: u64,
    /// Accepted steps taken with the 5th-order pair (see [`Stepper::step_with`]).
    pub low_order_steps: u64,
    /// Steps cut at an event and taken again to it (an event away from the step's ends).
    pub resteps: u64,
    /// Accepted steps taken with the Adams pair (see [`Stepper::step_with`]).
    pub multistep_steps: u64,
}

/// After a failed attempt with the 5th-order pair, steps to wait before the next one
/// (doubling with each consecutive failure, up to this many). An accepted DOP853 step of
/// max_step overrides the wait with its own estimate ([`LOW_ORDER_HINT`]), so the
/// doubling still counts only where DOP853 then had to shorten the step.
const LOW_ORDER_MAX_WAIT: u32 = 8;

/// Below this RMS of DOP853's 5th-order error estimate (in tolerances) on a step of
/// max_step, the next step tries DOPRI5: DOPRI5's own estimate runs about 3-4x higher
/// (measured on the pulse's decay), so it then meets the tolerance.
const LOW_ORDER_HINT: f64 = 0.2;

/// An event located within this fraction of a step from either end takes its state from
/// the dense output; elsewhere the step is taken again to the event.
const EVENT_EDGE: f64 = 1e-2;

/// A step that would cross a predicted event ends this fraction past the prediction, so
/// that the crossing falls inside it, near its end.
const LAND_PAST: f64 = 3e-3;

/// The Adams pair's history holds up to twice the derivatives it uses: with all of them
/// its spacing can double (every other one is the history at twice the spacing).
const HIST_MAX: usize = 2 * (adams::K - 1);

/// Where DOP853 takes steps of max_step that DOPRI5 could not, the Adams pair starts at
/// max_step / FINE_SPLIT, its history read off the DOP853 step's dense output; its
/// spacing doubles (towards max_step) when its estimate says the doubled step would pass.
const FINE_SPLIT: f64 = 8.0;

/// An accepted Adams step with its estimate below this (in tolerances) doubles the
/// spacing: the estimate scales as h^8, so the doubled step's is then below 1/2.
const DOUBLE_BELOW: f64 = 1.0 / 512.0;

/// The Adams pair runs in PEC mode (one evaluation per step) where h L is below this
/// (L the last estimate of the Lipschitz constant): half the bound of PEC's stability.
const PEC_STABLE: f64 = 0.0125;

/// PEC steps before the next PECE step renews the estimate of L.
const PEC_RECHECK: u32 = 16;

/// A step cut short to land on a predicted event goes to DOPRI5 (where the caller allows
/// it) when it is at most this fraction of the step the controller wanted.
const LANDING_LOW_ORDER: f64 = 0.5;

/// Where the caller searches the step for load maxima (no `low_order_ok`), a landing step
/// goes to DOPRI5 when it is at most this fraction of the step the controller wanted:
/// the pulse's fronts reach the spheres microseconds apart, and on such a step DOPRI5's
/// estimate passes and its 4th-order dense output is as accurate as the step (the grid's
/// peaks agree to 1e-15); 6 evaluations instead of DOP853's 15 (-1.6 % of the grid's
/// instructions; the default scenario has no such step).
const SEARCHED_LANDING_LOW_ORDER: f64 = 0.05;

/// An event predicted nearer than this fraction of the step is left to the step: a
/// landing there would hardly move (the prediction is then at its resolution).
const TINY_LANDING: f64 = 1e-4;

/// After a failed attempt with the Adams pair, steps to wait before the next one
/// (doubling with each consecutive failure, up to this many).
const MULTISTEP_MAX_WAIT: u32 = 8;

/// What became of an attempt with the Adams pair.
enum Attempt {
    /// Accepted, with its error estimate (in tolerances).
    Taken(f64),
    /// Its error estimate failed.
    Failed,
    /// An event function changed sign on it.
    Crossed,
}

/// The last accepted step [t0, t1] with its dense output, and the integrator state.
#[derive(Debug, Clone)]
pub struct Stepper<const N: usize, M> {
    pub method: Method,
    pub t0: f64,
    pub y0: [f64; N],
    pub t1: f64,
    pub y1: [f64; N],
    /// Mode during [t0, t1].
    pub step_mode: M,
    /// Mode from t1 on.
    pub mode: M,
    /// Length of the trial step the dense output was built on (>= t1 - t0).
    h_dense: f64,
    /// Dense-output coefficients F1..F7; valid when `dense_ready`.
    cont: [[f64; N]; 7],
    dense_ready: bool,
    /// The 13 stages of the last DOP853 step whose dense output is not built yet (its
    /// three extra evaluations are made only when a state inside the step is asked for:
    /// [`Stepper::ensure_dense`]); valid when `dense_pending`. After a step of the Adams
    /// pair (`pending_multistep`) only rows 0 and 1 are used: f at the predicted point and
    /// the extrapolation added to the corrector (the rest of its dense output is the
    /// history, which stays as it is until the next step).
    k_pending: [[f64; N]; STAGES + 1],
    /// The step's new solution before projection (what the dense output interpolates to).
    y_pending: [f64; N],
    dense_pending: bool,
    pending_multistep: bool,
    /// f(t1, y1) in `mode`, when known (first same as last).
    f1: [f64; N],
    f1_ready: bool,
    /// After a step of the Adams pair, f1 is f at t1 on its predicted state (the pair runs
    /// in PEC mode: that derivative joins its history), not on y1: a Runge-Kutta step
    /// evaluates f(t1, y1) first.
    f1_predicted: bool,
    /// Next trial step.
    h: f64,
    /// Event values at t0 (NaN where unknown), for predicting the next crossing.
    g0: [f64; MAX_EVENTS],
    /// Event values at tm, the start of the step before (NaN where unknown): with g0 and
    /// g1 the parabola of the prediction.
    gm: [f64; MAX_EVENTS],
    tm: f64,
    /// Event values at t1 and which events fired at t1.
    g1: [f64; MAX_EVENTS],
    fired_at_t1: u32,
    fired_sign: u32,
    /// Steps to wait before the next attempt with the 5th-order pair, and the number of
    /// consecutive failed attempts.
    low_wait: u32,
    low_misses: u32,
    /// f at t1 - h, t1 - 2h, ... (h = `hist_h`): the derivatives at the starts of the
    /// last steps, when they were steps of exactly hist_h in one mode with no event (or,
    /// for hist_h = max_step / FINE_SPLIT, taken from a DOP853 step's dense output); the
    /// first `hist_len` are valid. With f1 they are the Adams pair's history.
    /// A ring: entry j (newest first) is at (hist_head + j) % HIST_MAX (see `past`).
    hist: [[f64; N]; HIST_MAX],
    hist_head: usize,
    hist_len: u32,
    hist_h: f64,
    /// The Lipschitz constant seen by the last PECE step of the Adams pair (infinite until
    /// one), and the PEC steps since.
    lipschitz: f64,
    pec_steps: u32,
    /// Steps to wait before the next attempt with the Adams pair, and the number of
    /// consecutive failed attempts.
    multi_wait: u32,
    multi_misses: u32,
    pub stats: Stats,
}

/// The error norms' scale of one component over a step from a to b (Hairer's): every
/// estimate (DOP853, DOPRI5, the Adams pair's, its Lipschitz constant) is measured in it.
#[inline]
fn error_scale(atol: f64, rtol: f64, a: f64, b: f64) -> f64 {
    atol + rtol * a.abs().max(b.abs())
}

/// sum_j w[j] k_j over the stages that `w` covers, in stage order, skipping zero
/// weights (most of a tableau is zero): stage arguments, dense-output coefficients.
#[inline]
fn weighted_sum<const N: usize>(w: &[f64], k: &[[f64; N]]) -> [f64; N] {
    // Stage by stage over whole vectors (vectorises).
    let mut acc = [0.0; N];
    for (&a, kj) in w.iter().zip(k) {
        if a != 0.0 {
            for i in 0..N {
                acc[i] += a * kj[i];
            }
        }
    }
    acc
}

/// y + h sum_{j < s} row[j] k_j: the argument of stage s of a tableau whose row s of A
/// is `row` (DOP853's s = 12, DOPRI5's s = 6: the new solution).
#[inline]
fn stage_state<const N: usize>(y: &[f64; N], h: f64, row: &[f64], k: &[[f64; N]], s: usize) -> [f64; N] {
    let acc = weighted_sum(&row[..s], k);
    let mut ys = *y;
    for i in 0..N {
        ys[i] += h * acc[i];
    }
    ys
}

/// After a failed attempt with a cheaper method: count it, and wait 1, 2, 4, ... steps
/// (at most `max`) before the next attempt.
fn back_off(misses: &mut u32, wait: &mut u32, max: u32) {
    *misses = (*misses + 1).min(8);
    *wait = (1u32 << (*misses - 1)).min(max);
}

#[inline]
fn sign_pos(v: f64) -> bool {
    v >= 0.0
}

impl<const N: usize, M: Copy + std::fmt::Debug> Stepper<N, M> {
    pub fn new<S: System<N, Mode = M>>(sys: &S, method: Method, t: f64, y: [f64; N]) -> Self {
        let mode = sys.mode_at(t, &y);
        let h = match method {
            Method::Adaptive { max_step, .. } => max_step,
            Method::Fixed { step } => step,
        };
        let mut s = Stepper {
            method,
            t0: t,
            y0: y,
            t1: t,
            y1: y,
            step_mode: mode,
            mode,
            h_dense: 0.0,
            cont: [[0.0; N]; 7],
            dense_ready: false,
            k_pending: [[0.0; N]; STAGES + 1],
            y_pending: [0.0; N],
            dense_pending: false,
            pending_multistep: false,
            f1: [0.0; N],
            f1_ready: false,
            f1_predicted: false,
            h,
            g0: [f64::NAN; MAX_EVENTS],
            gm: [f64::NAN; MAX_EVENTS],
            tm: 0.0,
            g1: [f64::NAN; MAX_EVENTS],
            fired_at_t1: 0,
            fired_sign: 0,
            low_wait: 0,
            low_misses: 0,
            hist: [[0.0; N]; HIST_MAX],
            hist_head: 0,
            hist_len: 0,
            hist_h: h,
            lipschitz: f64::INFINITY,
            pec_steps: 0,
            multi_wait: 0,
            multi_misses: 0,
            stats: Stats::default(),
        };
        s.refresh_events(sys);
        s
    }

    fn refresh_events<S: System<N, Mode = M>>(&mut self, sys: &S) {
        let ne = sys.num_events();
        sys.events(self.t1, &self.y1, &self.mode, &mut self.g1[..ne]);
    }

    /// Restart from (t, y): forget the step (after an input change).
    pub fn restart<S: System<N, Mode = M>>(&mut self, sys: &S, t: f64, y: [f64; N]) {
        self.t0 = t;
        self.t1 = t;
        self.y0 = y;
        self.y1 = y;
        self.mode = sys.mode_at(t, &y);
        self.step_mode = self.mode;
        self.dense_ready = false;
        self.dense_pending = false;
        self.f1_ready = false;
        self.fired_at_t1 = 0;
        self.g0 = [f64::NAN; MAX_EVENTS];
        self.gm = [f64::NAN; MAX_EVENTS];
        self.hist_len = 0;
        self.refresh_events(sys);
    }

    /// Write the complete integrator state (little-endian), modes through `put_mode`.
    pub fn encode(&self, w: &mut super::codec::Writer, put_mode: impl Fn(&M, &mut super::codec::Writer)) {
        match self.method {
            Method::Adaptive { rtol, atol, max_step } => {
                w.u8(0);
                w.f64(rtol);
                w.f64(atol);
                w.f64(max_step);
            }
            Method::Fixed { step } => {
                w.u8(1);
                w.f64(step);
                w.f64(0.0);
                w.f64(0.0);
            }
        }
        w.f64(self.t0);
        w.f64s(&self.y0);
        w.f64(self.t1);
        w.f64s(&self.y1);
        put_mode(&self.step_mode, w);
        put_mode(&self.mode, w);
        w.f64(self.h_dense);
        for row in &self.cont {
            w.f64s(row);
        }
        w.bool(self.dense_ready);
        w.bool(self.dense_pending);
        if self.dense_pending {
            w.bool(self.pending_multistep);
            for row in &self.k_pending {
                w.f64s(row);
            }
            w.f64s(&self.y_pending);
        }
        w.f64s(&self.f1);
        w.bool(self.f1_ready);
        w.bool(self.f1_predicted);
        w.f64(self.h);
        w.f64s(&self.g0);
        w.f64s(&self.gm);
        w.f64(self.tm);
        w.f64s(&self.g1);
        w.u32(self.fired_at_t1);
        w.u32(self.fired_sign);
        w.u32(self.low_wait);
        w.u32(self.low_misses);
        w.u32(self.hist_len);
        w.f64(self.hist_h);
        w.f64(self.lipschitz);
        w.u32(self.pec_steps);
        for j in 0..self.hist_len as usize {
            w.f64s(self.past(j));
        }
        w.u32(self.multi_wait);
        w.u32(self.multi_misses);
        w.u64(self.stats.rhs_evaluations);
        w.u64(self.stats.accepted);
        w.u64(self.stats.rejected);
        w.u64(self.stats.events);
        w.u64(self.stats.low_order_steps);
        w.u64(self.stats.resteps);
        w.u64(self.stats.multistep_steps);
    }

    pub fn decode(r: &mut super::codec::Reader, get_mode: impl Fn(&mut super::codec::Reader) -> Result<M, String>) -> Result<Self, String> {
        let kind = r.u8()?;
        let (a, b, c) = (r.f64()?, r.f64()?, r.f64()?);
        let method = match kind {
            0 => Method::Adaptive { rtol: a, atol: b, max_step: c },
            1 => Method::Fixed { step: a },
            k => return Err(format!("unknown integration method {k}")),
        };
        let t0 = r.f64()?;
        let y0 = r.f64_array::<N>()?;
        let t1 = r.f64()?;
        let y1 = r.f64_array::<N>()?;
        let step_mode = get_mode(r)?;
        let mode = get_mode(r)?;
        let h_dense = r.f64()?;
        let mut cont = [[0.0; N]; 7];
        for row in cont.iter_mut() {
            *row = r.f64_array::<N>()?;
        }
        let dense_ready = r.bool()?;
        let dense_pending = r.bool()?;
        let mut k_pending = [[0.0; N]; STAGES + 1];
        let mut y_pending = [0.0; N];
        let mut pending_multistep = false;
        if dense_pending {
            pending_multistep = r.bool()?;
            for row in k_pending.iter_mut() {
                *row = r.f64_array::<N>()?;
            }
            y_pending = r.f64_array::<N>()?;
        }
        if dense_ready && dense_pending {
            return Err("dense output both built and pending".into());
        }
        let f1 = r.f64_array::<N>()?;
        let f1_ready = r.bool()?;
        let f1_predicted = r.bool()?;
        let h = r.f64()?;
        let g0 = r.f64_array::<MAX_EVENTS>()?;
        let gm = r.f64_array::<MAX_EVENTS>()?;
        let tm = r.f64()?;
        let g1 = r.f64_array::<MAX_EVENTS>()?;
        let fired_at_t1 = r.u32()?;
        let fired_sign = r.u32()?;
        let low_wait = r.u32()?;
        let low_misses = r.u32()?;
        let hist_len = r.u32()?;
        if hist_len as usize > HIST_MAX {
            return Err(format!("multistep history of {hist_len} steps is more than {HIST_MAX}"));
        }
        let hist_h = r.f64()?;
        if !(hist_h > 0.0 && hist_h.is_finite()) {
            return Err(format!("multistep spacing {hist_h} is not positive"));
        }
        let lipschitz = r.f64()?;
        let pec_steps = r.u32()?;
        if !(lipschitz >= 0.0) || pec_steps > PEC_RECHECK {
            return Err(format!("multistep stability estimate {lipschitz} after {pec_steps} steps is out of range"));
        }
        let mut hist = [[0.0; N]; HIST_MAX];
        for row in hist[..hist_len as usize].iter_mut() {
            *row = r.f64_array::<N>()?;
        }
        let multi_wait = r.u32()?;
        let multi_misses = r.u32()?;
        if pending_multistep && (hist_len as usize) < adams::K - 1 {
            return Err("a pending multistep dense output without its history".into());
        }
        let stats = Stats { rhs_evaluations: r.u64()?, accepted: r.u64()?, rejected: r.u64()?, events: r.u64()?, low_order_steps: r.u64()?, resteps: r.u64()?, multistep_steps: r.u64()? };
        if low_wait > LOW_ORDER_MAX_WAIT {
            return Err(format!("low-order wait {low_wait} is more than {LOW_ORDER_MAX_WAIT}"));
        }
        if multi_wait > MULTISTEP_MAX_WAIT {
            return Err(format!("multistep wait {multi_wait} is more than {MULTISTEP_MAX_WAIT}"));
        }
        if !(t0.is_finite() && t1.is_finite() && t1 >= t0 && h.is_finite() && h > 0.0) {
            return Err("integrator times or step out of range".into());
        }
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        if !(finite(&y0) && finite(&y1) && finite(&f1) && cont.iter().all(|row| finite(row)) && k_pending.iter().all(|row| finite(row)) && finite(&y_pending) && hist.iter().all(|row| finite(row)) && g0.iter().chain(&gm).chain(&g1).all(|g| !g.is_infinite()) && tm.is_finite()) {
            return Err("non-finite integrator state".into());
        }
        // The dense output's step h_dense was the step taken; t1 - t0 is that step after
        // rounding t0 + h_dense, so it may exceed h_dense by a few ulps of the time itself
        // (7e-12 relative at t = 30 s with h = 1e-3), not only by a relative 1e-12.
        let rounding = 4.0 * f64::EPSILON * t0.abs().max(t1.abs());
        if (dense_ready || dense_pending) && !(h_dense.is_finite() && h_dense > 0.0 && h_dense >= (t1 - t0) * (1.0 - 1e-12) - rounding) {
            return Err("dense output inconsistent with its step".into());
        }
        Ok(Stepper { method, t0, y0, t1, y1, step_mode, mode, h_dense, cont, dense_ready, k_pending, y_pending, dense_pending, pending_multistep, f1, f1_ready, f1_predicted, h, g0, gm, tm, g1, fired_at_t1, fired_sign, low_wait, low_misses, hist, hist_head: 0, hist_len, hist_h, lipschitz, pec_steps, multi_wait, multi_misses, stats })
    }

    /// The state at t in [t0, t1] (t1 itself exactly). Inside a step whose dense output is
    /// still pending, call [`Stepper::ensure_dense`] first (`needs_dense` says when).
    pub fn state_at(&self, t: f64) -> [f64; N] {
        if t == self.t1 || !self.dense_ready {
            debug_assert!(t == self.t1 || t == self.t0 || !self.dense_pending, "state_at({t}) inside a step with its dense output pending");
            return if t == self.t0 && self.dense_pending { self.y0 } else { self.y1 };
        }
        if t == self.t0 {
            return self.y0;
        }
        self.dense(t)
    }

    /// Whether `state_at` inside the last step needs [`Stepper::ensure_dense`] first.
    pub fn needs_dense(&self) -> bool {
        self.dense_pending
    }

    /// Build the last step's dense output if it is pending (three evaluations, with the
    /// system the step was taken with).
    pub fn ensure_dense<S: System<N, Mode = M>>(&mut self, sys: &S) {
        if !self.dense_pending {
            return;
        }
        if self.pending_multistep {
            self.build_multistep_dense();
            return;
        }
        let mut k = [[0.0; N]; STAGES_EXT];
        // k[12] is f at the end of the step (the FSAL value, before projection).
        k[..STAGES + 1].copy_from_slice(&self.k_pending);
        let (t, y, h, mode, y_end) = (self.t0, self.y0, self.h_dense, self.step_mode, self.y_pending);
        self.build_dense(sys, t, &y, h, &y_end, &mut k, &mode);
        self.dense_pending = false;
        self.dense_ready = true;
    }

    #[inline]
    fn dense(&self, t: f64) -> [f64; N] {
        let x = (t - self.t0) / self.h_dense;
        let x1 = 1.0 - x;
        let c = &self.cont;
        let mut y = [0.0; N];
        for i in 0..N {
            // Horner form: y0 + x (F1 + x1 (F2 + x (F3 + x1 (F4 + x (F5 + x1 (F6 + x F7))))))
            let inner = c[5][i] + x * c[6][i];
            let inner = c[4][i] + x1 * inner;
            let inner = c[3][i] + x * inner;
            let inner = c[2][i] + x1 * inner;
            let inner = c[1][i] + x * inner;
            let inner = c[0][i] + x1 * inner;
            y[i] = self.y0[i] + x * inner;
        }
        y
    }

    /// Take one step, never past `t_limit`.
    pub fn step<S: System<N, Mode = M>>(&mut self, sys: &S, t_limit: f64) -> Result<(), StepError> {
        self.step_with(sys, t_limit, false)
    }

    /// Take one step, never past `t_limit`. With `low_order_ok` (the caller needs no more
    /// than a 4th-order dense output on this step: e.g. no load maximum can lie in it),
    /// the adaptive method first tries the cheaper methods when the step is limited by
    /// `max_step` rather than by the error: the Adams pair when its history is full
    /// (`try_multistep`), then DOPRI5 (`try_low_order`).
    pub fn step_with<S: System<N, Mode = M>>(&mut self, sys: &S, t_limit: f64, low_order_ok: bool) -> Result<(), StepError> {
        match self.method {
            Method::Adaptive { rtol, atol, max_step } => self.step_adaptive(sys, t_limit, rtol, atol, max_step, low_order_ok),
            Method::Fixed { step } => self.step_fixed(sys, t_limit, step),
        }
    }

    fn stages<S: System<N, Mode = M>>(&mut self, sys: &S, h: f64, k: &mut [[f64; N]; STAGES_EXT], mode: &M, frozen: bool) -> [f64; N] {
        let t = self.t1;
        for s in 1..STAGES {
            let ys = stage_state(&self.y1, h, &A[s], k, s);
            let ts = t + C[s] * h;
            let m = if frozen { *mode } else { sys.mode_at(ts, &ys) };
            sys.rhs(ts, &ys, &m, &mut k[s]);
        }
        self.stats.rhs_evaluations += (STAGES - 1) as u64;
        // Row 12 of A holds the weights of the 8th-order solution.
        stage_state(&self.y1, h, &A[12], k, 12)
    }

    fn first_stage<S: System<N, Mode = M>>(&mut self, sys: &S, k0: &mut [f64; N]) {
        if !self.f1_ready {
            sys.rhs(self.t1, &self.y1, &self.mode, &mut self.f1);
            self.stats.rhs_evaluations += 1;
            self.f1_ready = true;
            self.f1_predicted = false;
        }
        *k0 = self.f1;
    }

    /// Build the dense output of the step from (t, y) with length h and stages k
    /// (k[12] = f(t+h, y_new)).
    #[allow(clippy::too_many_arguments)]
    fn build_dense<S: System<N, Mode = M>>(&mut self, sys: &S, t: f64, y: &[f64; N], h: f64, y_new: &[f64; N], k: &mut [[f64; N]; STAGES_EXT], mode: &M) {
        for s in 13..STAGES_EXT {
            let ys = stage_state(y, h, &A[s], k, s);
            sys.rhs(t + C[s] * h, &ys, mode, &mut k[s]);
        }
        self.stats.rhs_evaluations += 3;
        for i in 0..N {
            let delta = y_new[i] - y[i];
            self.cont[0][i] = delta;
            self.cont[1][i] = h * k[0][i] - delta;
            self.cont[2][i] = 2.0 * delta - h * (k[0][i] + k[12][i]);
        }
        for r in 0..4 {
            let acc = weighted_sum(&D[r], k);
            for i in 0..N {
                self.cont[3 + r][i] = h * acc[i];
            }
        }
        self.h_dense = h;
    }

    fn step_fixed<S: System<N, Mode = M>>(&mut self, sys: &S, t_limit: f64, step: f64) -> Result<(), StepError> {
        let t = self.t1;
        let mut h = step;
        if t + h > t_limit {
            h = t_limit - t;
        }
        let mut k = [[0.0; N]; STAGES_EXT];
        self.mode = sys.mode_at(t, &self.y1);
        sys.rhs(t, &self.y1, &self.mode, &mut k[0]);
        self.stats.rhs_evaluations += 1;
        let mode = self.mode;
        let mut y_new = self.stages(sys, h, &mut k, &mode, false);
        let t_new = if h == t_limit - t { t_limit } else { t + h };
        let m_end = sys.mode_at(t_new, &y_new);
        sys.rhs(t_new, &y_new, &m_end, &mut k[12]);
        self.stats.rhs_evaluations += 1;
        if y_new.iter().any(|v| !v.is_finite()) {
            return Err(StepError::NonFinite { t });
        }
        let y_start = self.y1;
        self.build_dense(sys, t, &y_start, h, &y_new, &mut k, &mode);
        sys.project(&mut y_new);
        self.t0 = t;
        self.y0 = self.y1;
        self.t1 = t_new;
        self.y1 = y_new;
        self.step_mode = mode;
        self.mode = m_end;
        self.dense_ready = true;
        self.dense_pending = false;
        self.f1_ready = false;
        self.stats.accepted += 1;
        Ok(())
    }

    #[allow(clippy::too_many_arguments)]
    fn step_adaptive<S: System<N, Mode = M>>(&mut self, sys: &S, t_limit: f64, rtol: f64, atol: f64, max_step: f64, low_order_ok: bool) -> Result<(), StepError> {
        let t = self.t1;
        let y = self.y1;
        let mode = self.mode;
        let mut k0 = [0.0; N];
        self.first_stage(sys, &mut k0);
        let mut rejected_before = false;
        let crossing = self.predicted_crossing(sys.num_events(), self.h.min(max_step));
        // The 5th-order pair only where the step size controller asks for max_step or
        // more, i.e. DOP853 would take max_step with error to spare.
        let mut try_low = low_order_ok && self.h >= max_step;
        // The Adams pair needs a full history, and the controller asking for at least its
        // spacing.
        let mut try_multi = low_order_ok && self.hist_len as usize >= adams::K - 1 && self.h >= self.hist_h;
        let multi_waited = try_multi && self.multi_wait > 0;
        if multi_waited {
            self.multi_wait -= 1;
            try_multi = false;
        }
        if try_low && self.low_wait > 0 {
            self.low_wait -= 1;
            try_low = false;
        }
        // DOPRI5 is tried at most once per step (a rejection leaves the rest to DOP853);
        // `landing` marks a try on a step cut short to land on an event.
        let (mut low_tried, mut landing) = (false, false);
        // Whether to start the Adams pair's history at a fraction of max_step after this step.
        let mut fine = false;
        loop {
            let mut h = self.h.min(max_step);
            let wanted = h;
            // Ending a step just past a predicted event puts the event near the step's end
            // (see cut_at_event). Such a step, when it is at most LANDING_LOW_ORDER of the
            // step the controller wanted, is taken with DOPRI5 where the caller allows it
            // (SEARCHED_LANDING_LOW_ORDER where it does not, see there): DOP853's error
            // there is far below the tolerance, and 6 evaluations do. One predicted
            // within the first EVENT_EDGE of the step is landed on too (if not nearer
            // than TINY_LANDING): a step across it would be cut there, so it goes no
            // farther for its evaluations, and the step the controller wanted before an
            // event often fails after it (the pulse's next sphere: a 1-ms try with an
            // error of 1e3-1e6, 12 evaluations lost, 46 of the grid's 60 rejections).
            if let Some(tc) = crossing {
                let to_event = (tc - t) * (1.0 + LAND_PAST);
                if to_event < h && to_event > TINY_LANDING * h {
                    h = to_event;
                    try_multi = false;
                    // (Near the start h is at most EVENT_EDGE of `wanted`.)
                    landing = !low_tried && h <= if low_order_ok { LANDING_LOW_ORDER } else { SEARCHED_LANDING_LOW_ORDER } * wanted;
                    // (Where DOPRI5 would take the full step and the mode is benign, it
                    // takes the landing too: before the first front arrives.)
                    try_low = landing || (try_low && sys.benign(&mode));
                }
            }
            let remaining = t_limit - t;
            let mut lands = false;
            if h >= remaining || remaining - h < 1e-3 * h {
                h = remaining;
                lands = true;
            }
            if h.is_nan() || h <= 16.0 * f64::EPSILON * t.abs().max(1e-300) {
                return Err(StepError::StepTooSmall { t, h });
            }
            // A step of exactly max_step continues the uniform grid of the history.
            let uniform = !lands && h == max_step;
            if try_multi {
                try_multi = false;
                // A step of the history's spacing, within this one (no event predicted in
                // it, t_limit not reached).
                let ha = self.hist_h;
                if !lands && ha <= h {
                    match self.try_multistep(sys, t + ha, ha, k0, mode, rtol, atol) {
                        Attempt::Taken(err) => {
                            self.multi_misses = 0;
                            if err <= DOUBLE_BELOW && self.hist_len as usize == HIST_MAX && 2.0 * ha <= max_step {
                                self.double_spacing();
                            }
                            // The controller's step (left by the last Runge-Kutta step)
                            // must not stop the pair at the spacing its estimate passed:
                            // below it, the next step would go to DOP853 and end the
                            // history (after a doubling, 55 evaluations over 6 ms of the
                            // default scenario before the pair ran again).
                            self.h = self.h.max(self.hist_h);
                            return Ok(());
                        }
                        // The step is cut at the event and the history starts again: no wait.
                        Attempt::Crossed => {}
                        Attempt::Failed => back_off(&mut self.multi_misses, &mut self.multi_wait, MULTISTEP_MAX_WAIT),
                    }
                }
            }
            // A Runge-Kutta method takes the step: its first stage is f(t1, y1), evaluated
            // anew where f1 is the Adams pair's derivative at its predicted state.
            if self.f1_predicted {
                self.f1_ready = false;
                self.first_stage(sys, &mut k0);
            }
            if try_low {
                try_low = false;
                low_tried = true;
                let t_new = if lands { t_limit } else { t + h };
                if self.try_low_order(sys, t_new, h, k0, mode, rtol, atol, uniform) {
                    if !landing {
                        self.low_misses = 0;
                    }
                    return Ok(());
                }
                // DOP853 takes this step; the wait counts the steps of max_step only.
                if !landing {
                    back_off(&mut self.low_misses, &mut self.low_wait, LOW_ORDER_MAX_WAIT);
                }
            }
            // (The stages only here: the Adams pair and DOPRI5 need k0 alone, and the 2 kB
            // of DOP853's stages cost an Adams step a tenth of its bookkeeping to clear.)
            let mut k = [[0.0; N]; STAGES_EXT];
            k[0] = k0;
            let y_new = self.stages(sys, h, &mut k, &mode, true);
            // Error estimate (Hairer's stretched norm of the 5th- and 3rd-order estimators).
            let (mut e5, mut b) = ([0.0; N], [0.0; N]);
            for j in 0..STAGES {
                let (ej, bj) = (E5[j], A[12][j]);
                for i in 0..N {
                    e5[i] += ej * k[j][i];
                    b[i] += bj * k[j][i];
                }
            }
            let (mut err5, mut err3) = (0.0, 0.0);
            for i in 0..N {
                let sk = error_scale(atol, rtol, y[i], y_new[i]);
                let e3 = b[i] - BHH[0] * k[0][i] - BHH[1] * k[8][i] - BHH[2] * k[11][i];
                err5 += (e5[i] / sk).powi(2);
                err3 += (e3 / sk).powi(2);
            }
            let deno = err5 + 0.01 * err3;
            let err = if deno > 0.0 { h * err5 / (deno * N as f64).sqrt() } else { 0.0 };
            if !err.is_finite() || y_new.iter().any(|v| !v.is_finite()) {
                self.stats.rejected += 1;
                self.h = 0.1 * h;
                rejected_before = true;
                if self.h < 1e-15 * t.abs().max(1.0) {
                    return Err(StepError::NonFinite { t });
                }
                continue;
            }
            let fac = 0.9 * err.powf(-1.0 / 8.0);
            if err > 1.0 {
                // A rejected step shrinks by up to 10x (Hairer's DOP853 allows 3x): the
                // first step across a front arrival has errors of 1e8 that would take
                // four rejections at 3x each.
                self.stats.rejected += 1;
                self.h = h * fac.clamp(0.1, 1.0);
                rejected_before = true;
                continue;
            }
            let mut fac = fac.clamp(1.0 / 3.0, 6.0);
            if rejected_before {
                fac = fac.min(1.0);
            }
            // Accepted.
            if h >= max_step {
                // On a step of max_step, DOP853's own 5th-order error estimate says whether
                // the 5th-order pair would meet the tolerance on the next one: try it then
                // (whatever the wait), and not otherwise.
                if h * (err5 / N as f64).sqrt() < LOW_ORDER_HINT {
                    self.low_wait = 0;
                    self.low_misses = 0;
                } else {
                    self.low_wait = self.low_wait.max(1);
                    // Nor would the Adams pair at max_step: it may at a fraction of it.
                    fine = low_order_ok && uniform;
                }
            }
            let t_new = if lands { t_limit } else { t + h };
            let mut g_new = [f64::NAN; MAX_EVENTS];
            sys.rhs_and_events(t_new, &y_new, &mode, &mut k[12], &mut g_new[..sys.num_events()]);
            self.stats.rhs_evaluations += 1;
            self.stats.accepted += 1;
            // A step shortened to land on an event (or on t_limit) says little about the
            // next one: the controller keeps the step it wanted, unless this one asks for
            // more. That holds after a rejection too (then `wanted` is the step the
            // rejection left): a step across a drag kink fails, and the landing on the
            // kink that follows must not make the controller start again from the
            // landing's length.
            self.h = (h * fac).max(if wanted > h { wanted } else { 0.0 });
            self.finish_step(sys, t, t_new, h, y_new, g_new, &mut k, mode, uniform);
            // (The Adams pair's wait after a failure counts these steps too.)
            if fine && self.t1 == t_new {
                if self.multi_wait == 0 {
                    self.start_fine_history(sys, max_step / FINE_SPLIT);
                } else if !multi_waited {
                    self.multi_wait -= 1;
                }
            }
            return Ok(());
        }
    }

    /// Entry j of the Adams pair's history, newest first: f at t1 - (j + 1) hist_h.
    #[inline]
    fn past(&self, j: usize) -> &[f64; N] {
        // (head + j < 2 HIST_MAX: one conditional subtraction instead of a division by 12.)
        let i = self.hist_head + j;
        &self.hist[if i >= HIST_MAX { i - HIST_MAX } else { i }]
    }

    /// sum over j = 0..K-1 of w(j) F_j, in that order: the Adams formulas' sums, where
    /// the newest nodes' derivatives F_j are `newest[j]` and the older ones the history
    /// (F_j = past(j - newest.len())).
    fn adams_sum(&self, w: impl Fn(usize) -> f64, newest: &[&[f64; N]]) -> [f64; N] {
        let mut acc = [0.0; N];
        for j in 0..adams::K {
            let f = if j < newest.len() { newest[j] } else { self.past(j - newest.len()) };
            let wj = w(j);
            for i in 0..N {
                acc[i] = if j == 0 { wj * f[i] } else { acc[i] + wj * f[i] };
            }
        }
        acc
    }

    /// The Adams pair's history at spacing hf (hf <= (t1 - t0) / 6) from the last step's
    /// dense output: f at t1 - j hf, j = 1..6, in the step's mode (the step had no event).
    fn start_fine_history<S: System<N, Mode = M>>(&mut self, sys: &S, hf: f64) {
        self.ensure_dense(sys);
        let mode = self.step_mode;
        for j in 0..adams::K - 1 {
            let tj = self.t1 - (j + 1) as f64 * hf;
            let yj = self.dense(tj);
            sys.rhs(tj, &yj, &mode, &mut self.hist[j]);
        }
        self.hist_head = 0;
        self.stats.rhs_evaluations += (adams::K - 1) as u64;
        self.hist_h = hf;
        self.hist_len = (adams::K - 1) as u32;
    }

    /// Double the Adams pair's spacing: every other derivative of a full history is the
    /// history at twice the spacing. The last step's dense output, which needs the
    /// history at its own spacing, is built first.
    fn double_spacing(&mut self) {
        if self.dense_pending && self.pending_multistep {
            self.build_multistep_dense();
        }
        let every_other: [[f64; N]; adams::K - 1] = std::array::from_fn(|j| *self.past(2 * j + 1));
        self.hist[..adams::K - 1].copy_from_slice(&every_other);
        self.hist_head = 0;
        self.hist_h *= 2.0;
        self.hist_len = (adams::K - 1) as u32;
    }

    /// The earliest time in (t1, t1 + horizon) at which an event function is predicted to
    /// change sign: the root of the parabola through its values at tm, t0 and t1, or of the
    /// secant through the last two where the first is unknown (the event functions are
    /// smooth within a mode, most of them nearly linear in t). The parabola sees what the
    /// secant cannot: the drag kinks' functions (v - w) . e approach zero ever more slowly
    /// as the wind decays, and the secant's prediction fell short of them by 0.4-5 %, each
    /// shortfall a landing step that found nothing.
    fn predicted_crossing(&self, ne: usize, horizon: f64) -> Option<f64> {
        let dt = self.t1 - self.t0;
        if dt <= 0.0 {
            return None;
        }
        let dtm = self.t1 - self.tm;
        let with_parabola = dtm > dt;
        let (inv_dt, inv_before, inv_dtm) = (1.0 / dt, 1.0 / (dtm - dt), 1.0 / dtm);
        let mut first = f64::INFINITY;
        for i in 0..ne {
            let (gm, a, b) = (self.gm[i], self.g0[i], self.g1[i]);
            // Only a function heading for zero over the last step (most are moving away
            // from it: the fronts' functions once they have fired), and not fired at t1;
            // a NaN value fails the test too.
            if !(b * (b - a) < 0.0) || self.fired_at_t1 & (1 << i) != 0 {
                continue;
            }
            // b + s u + c u^2 in u = t - t1 (c = 0: the secant).
            let d1 = (b - a) * inv_dt;
            let c = if with_parabola && gm.is_finite() { (d1 - (a - gm) * inv_before) * inv_dtm } else { 0.0 };
            let s = d1 + c * dt;
            // No root within the horizon unless |b| <= |s| H + |c| H^2 (this also passes
            // over a NaN gm without a branch of its own).
            if !(b.abs() <= (s.abs() + c.abs() * horizon) * horizon) {
                continue;
            }
            // The first root after t1 (none where the parabola turns before reaching zero:
            // NaN; the stable pair of formulas, u2 the secant's root where c = 0).
            let q = -0.5 * (s + (s * s - 4.0 * b * c).sqrt().copysign(s));
            let (u1, u2) = (q / c, b / q);
            let u = if u1 > 0.0 && (u1 < u2 || !(u2 > 0.0)) { u1 } else { u2 };
            let tc = self.t1 + u;
            // (A parabola at zero at t1 or turning before zero fails this: tc = t1 or NaN.)
            if tc > self.t1 && tc < first {
                first = tc;
            }
        }
        first.is_finite().then_some(first)
    }

    /// One step of DOPRI5 from (t1, y1) to t_new = t1 + h (k0 = f(t1, y1)), committed
    /// when its error estimate meets the tolerance. Returns whether the step was taken.
    /// An event function that changes sign on it is located on DOPRI5's own dense output
    /// (4th order, free) and the step is cut there as DOP853's are (`cut_at_event`: the
    /// state at the event is the step's end value or, near either end, the dense output's;
    /// else a DOPRI5 step to the event).
    ///
    /// Why: with the default max_step (1e-3 s, SPEC 6) most steps of a run are limited by
    /// max_step, not by the error: before the front arrives and long after the pulse,
    /// where DOP853's error estimate is 1e-3..1e-20 of the tolerance. There DOPRI5 at
    /// the same step meets the same tolerance with 6 evaluations instead of 12 (15 when
    /// DOP853's dense output is needed). So it does on the short steps that land on
    /// events (the drag kinks: steps of 0.2-65 us against the 0.4-0.7 ms DOP853 wanted).
    #[allow(clippy::too_many_arguments)]
    fn try_low_order<S: System<N, Mode = M>>(&mut self, sys: &S, t_new: f64, h: f64, k0: [f64; N], mode: M, rtol: f64, atol: f64, uniform: bool) -> bool {
        let t = self.t1;
        let y = self.y1;
        let mut k = [[0.0; N]; dp5::STAGES];
        k[0] = k0;
        let mut g_new = [f64::NAN; MAX_EVENTS];
        let y_new = self.dp5_stages(sys, t_new, h, &mut k, &mode, Some(&mut g_new[..sys.num_events()]));
        let mut err = 0.0;
        for i in 0..N {
            let mut e = 0.0;
            for j in 0..dp5::STAGES {
                e += dp5::E[j] * k[j][i];
            }
            let sk = error_scale(atol, rtol, y[i], y_new[i]);
            err += (h * e / sk).powi(2);
        }
        let err = (err / N as f64).sqrt();
        // A NaN error counts as a failure.
        if err.is_nan() || err > 1.0 || y_new.iter().any(|v| !v.is_finite()) {
            return false;
        }
        let last = dp5::STAGES - 1;
        for i in 0..N {
            let delta = y_new[i] - y[i];
            let mut d = 0.0;
            for j in 0..dp5::STAGES {
                d += dp5::D[j] * k[j][i];
            }
            // The same nested form as DOP853's dense output, with its last three terms zero.
            self.cont[0][i] = delta;
            self.cont[1][i] = h * k[0][i] - delta;
            self.cont[2][i] = 2.0 * delta - h * (k[0][i] + k[last][i]);
            self.cont[3][i] = h * d;
            self.cont[4][i] = 0.0;
            self.cont[5][i] = 0.0;
            self.cont[6][i] = 0.0;
        }
        self.h_dense = h;
        self.dense_ready = true;
        self.dense_pending = false;
        let (crossing, any) = self.crossings(sys, &g_new);
        if any {
            // Located on this step's own dense output; an event inside the step is reached
            // by a DOPRI5 step to it.
            self.cut_at_event(sys, t, t_new, h, y_new, g_new, crossing, mode, |s, t_event| {
                let mut k_event = [[0.0; N]; dp5::STAGES];
                k_event[0] = k0;
                s.dp5_stages(sys, t_event, t_event - t, &mut k_event, &mode, None)
            });
        } else {
            self.commit_step(sys, t, y, t_new, y_new, mode, k[last], g_new, uniform.then_some(h));
        }
        self.stats.accepted += 1;
        self.stats.low_order_steps += 1;
        true
    }

    /// The stages of a DOPRI5 step from (t1, y1) to t_new = t1 + h (k[0] = f(t1, y1)
    /// given); returns the new solution. The last stage is f at the new point (row 6 of A
    /// holds the weights), with the event functions there when `g_new` asks for them.
    fn dp5_stages<S: System<N, Mode = M>>(&mut self, sys: &S, t_new: f64, h: f64, k: &mut [[f64; N]; dp5::STAGES], mode: &M, g_new: Option<&mut [f64]>) -> [f64; N] {
        let (t, y) = (self.t1, self.y1);
        for s in 1..dp5::STAGES - 1 {
            let ys = stage_state(&y, h, &dp5::A[s], k, s);
            sys.rhs(t + dp5::C[s] * h, &ys, mode, &mut k[s]);
        }
        let last = dp5::STAGES - 1;
        let y_new = stage_state(&y, h, &dp5::A[last], k, last);
        match g_new {
            Some(g) => sys.rhs_and_events(t_new, &y_new, mode, &mut k[last], g),
            None => sys.rhs(t_new, &y_new, mode, &mut k[last]),
        }
        self.stats.rhs_evaluations += (dp5::STAGES - 1) as u64;
        y_new
    }

    /// One PEC (or PECE) step of the Adams pair from (t1, y1) to t_new = t1 + h, h the
    /// history's spacing (k0 = f(t1, y1); the history holds f at t1 - h, t1 - 2h, ...), committed when
    /// Milne's estimate of its error meets the tolerance and no event function changes
    /// sign on it.
    ///
    /// Why: after the pulse the steps are limited by max_step and the right-hand side is
    /// smooth for tens of steps; there the derivatives of the last steps already carry
    /// what a Runge-Kutta step evaluates anew. The pair makes a 7th-order step from one
    /// evaluation (two in PECE mode; DOPRI5 takes 6 for 5th order), carried at 8th order by adding its
    /// estimate, with a 7th-order dense output.
    #[allow(clippy::too_many_arguments)]
    fn try_multistep<S: System<N, Mode = M>>(&mut self, sys: &S, t_new: f64, h: f64, k0: [f64; N], mode: M, rtol: f64, atol: f64) -> Attempt {
        let t = self.t1;
        let y = self.y1;
        // F_j: f at t - j h (k0, then the history).
        let acc = self.adams_sum(|j| adams::B[j], &[&k0]);
        let mut y_pred = y;
        for i in 0..N {
            y_pred[i] += h * acc[i];
        }
        // f and the event functions at the predicted point. In PEC mode that is the step's
        // only evaluation, and that f joins the history in place of f at the corrected
        // point (they differ by the Lipschitz constant L times the correction). PEC is
        // stable only while |h L| stays below about 0.025 (the order-7 pair's parasitic
        // root leaves the unit disc there; PECE is stable to beyond 0.2), so a step also
        // evaluates f at the corrected point (PECE) where no estimate of L says PEC is
        // safe, and every PEC_RECHECK steps to renew the estimate.
        let pece = !(h * self.lipschitz < PEC_STABLE) || self.pec_steps >= PEC_RECHECK;
        let mut f_pred = [0.0; N];
        let mut g_new = [f64::NAN; MAX_EVENTS];
        sys.rhs_and_events(t_new, &y_pred, &mode, &mut f_pred, &mut g_new[..sys.num_events()]);
        // F_j: f at t + h (predicted), then at t - (j - 1) h.
        let acc = self.adams_sum(|j| adams::M[j], &[&f_pred, &k0]);
        let mut y_new = y;
        for i in 0..N {
            y_new[i] += h * acc[i];
        }
        self.stats.rhs_evaluations += 1;
        // Milne's estimate of the corrector's error, MILNE (y_c - y_p), is checked, and then
        // added (local extrapolation, as DOPRI5 and DOP853 carry their higher order): the
        // step's error is then well below the estimate that accepted it.
        let mut err = 0.0;
        let mut extra = [0.0; N];
        for i in 0..N {
            extra[i] = adams::MILNE * (y_new[i] - y_pred[i]);
            let sk = error_scale(atol, rtol, y[i], y_new[i]);
            err += (extra[i] / sk).powi(2);
        }
        let err = (err / N as f64).sqrt();
        if err.is_nan() || err > 1.0 || y_new.iter().any(|v| !v.is_finite()) {
            return Attempt::Failed;
        }
        let (_, any) = self.crossings(sys, &g_new);
        if any {
            return Attempt::Crossed;
        }
        for i in 0..N {
            y_new[i] += extra[i];
        }
        let f_history = if pece {
            let mut f_new = [0.0; N];
            sys.rhs(t_new, &y_new, &mode, &mut f_new);
            self.stats.rhs_evaluations += 1;
            // L in the direction of the correction, in the error norm's weights.
            let (mut df, mut dy) = (0.0, 0.0);
            for i in 0..N {
                let sk = error_scale(atol, rtol, y[i], y_new[i]);
                df += ((f_new[i] - f_pred[i]) / sk).powi(2);
                dy += ((y_new[i] - y_pred[i]) / sk).powi(2);
            }
            self.lipschitz = if dy > 0.0 { (df / dy).sqrt() } else if df == 0.0 { 0.0 } else { f64::INFINITY };
            self.pec_steps = 0;
            f_new
        } else {
            self.pec_steps += 1;
            f_pred
        };
        // The dense output waits until a state inside the step is asked for: it needs
        // f_pred and the history as the commit leaves it (f at t, t - h, ...).
        self.k_pending[0] = f_pred;
        self.k_pending[1] = extra;
        self.h_dense = h;
        self.dense_ready = false;
        self.dense_pending = true;
        self.pending_multistep = true;
        self.commit_step(sys, t, y, t_new, y_new, mode, f_history, g_new, Some(h));
        self.f1_predicted = !pece;
        self.stats.accepted += 1;
        self.stats.multistep_steps += 1;
        Attempt::Taken(err)
    }

    /// The dense output of the last step, taken with the Adams pair: the corrector's
    /// interpolant, from f at the predicted point (k_pending[0]) and the history, whose
    /// first entries are now f at t0, t0 - h, ..., plus the extrapolation (k_pending[1])
    /// in proportion to the time into the step, so that it ends at the step's value. The
    /// pending dense output is then ready.
    fn build_multistep_dense(&mut self) {
        let h = self.h_dense;
        for r in 0..7 {
            // (The history now starts at t0: the step's k0.)
            let acc = self.adams_sum(|j| adams::DENSE[j][r], &[&self.k_pending[0]]);
            for i in 0..N {
                self.cont[r][i] = h * acc[i];
            }
        }
        for i in 0..N {
            self.cont[0][i] += self.k_pending[1][i];
        }
        self.dense_pending = false;
        self.dense_ready = true;
    }

    /// Make [t, t_new] the last step when it ends without an event: its start, its mode,
    /// the projected new state with the derivative and event values there (first same
    /// as last). The dense output is the caller's.
    #[allow(clippy::too_many_arguments)]
    fn commit_step<S: System<N, Mode = M>>(&mut self, sys: &S, t: f64, y: [f64; N], t_new: f64, y_new: [f64; N], mode: M, f_new: [f64; N], g_new: [f64; MAX_EVENTS], spacing: Option<f64>) {
        // The derivative at the step's start joins the history when the step continues its
        // uniform grid (f1 is f(t, y) in this mode: the step's first stage).
        match spacing {
            Some(h) if self.f1_ready => {
                if h != self.hist_h {
                    // A grid of another spacing starts here.
                    self.hist_h = h;
                    self.hist_len = 0;
                }
                self.hist_head = (self.hist_head + HIST_MAX - 1) % HIST_MAX;
                self.hist[self.hist_head] = self.f1;
                self.hist_len = (self.hist_len + 1).min(HIST_MAX as u32);
            }
            _ => self.hist_len = 0,
        }
        self.tm = self.t0;
        self.gm = self.g0;
        self.t0 = t;
        self.y0 = y;
        self.step_mode = mode;
        self.fired_at_t1 = 0;
        self.fired_sign = 0;
        self.t1 = t_new;
        let mut y1 = y_new;
        sys.project(&mut y1);
        self.y1 = y1;
        // After projection the FSAL value is still f at the unprojected point; the
        // difference is at round-off level and is deterministic.
        self.f1 = f_new;
        self.f1_ready = true;
        self.f1_predicted = false;
        self.g0 = self.g1;
        self.g1 = g_new;
    }

    /// Which events change sign over [t1, t_new], given their values g_new at t_new.
    fn crossings<S: System<N, Mode = M>>(&self, sys: &S, g_new: &[f64; MAX_EVENTS]) -> ([bool; MAX_EVENTS], bool) {
        let ne = sys.num_events();
        let mut crossing = [false; MAX_EVENTS];
        let mut any = false;
        if self.fired_at_t1 == 0 {
            // (Most steps: a sign change between two finite values, without branches.)
            for i in 0..ne {
                let (a, b) = (self.g1[i], g_new[i]);
                crossing[i] = a.is_finite() & b.is_finite() & (sign_pos(a) != sign_pos(b));
                any |= crossing[i];
            }
            return (crossing, any);
        }
        for i in 0..ne {
            let (a, b) = (self.g1[i], g_new[i]);
            if !a.is_finite() || !b.is_finite() {
                continue;
            }
            let mut start_pos = sign_pos(a);
            if self.fired_at_t1 & (1 << i) != 0 {
                // Fired at t: its sign is the side it crossed to, whatever rounding says.
                let after = self.fired_sign & (1 << i) != 0;
                if after != start_pos && sign_pos(b) == start_pos {
                    // The located root was a hair early: no second crossing.
                    continue;
                }
                start_pos = after;
            }
            if start_pos != sign_pos(b) {
                crossing[i] = true;
                any = true;
            }
        }
        (crossing, any)
    }

    #[allow(clippy::too_many_arguments)]
    fn finish_step<S: System<N, Mode = M>>(&mut self, sys: &S, t: f64, t_new: f64, h: f64, y_new: [f64; N], g_new: [f64; MAX_EVENTS], k: &mut [[f64; N]; STAGES_EXT], mode: M, uniform: bool) {
        let (crossing, any) = self.crossings(sys, &g_new);
        let (y_start, t_start) = (self.y1, t);
        if !any {
            // The dense output waits until a state inside the step is asked for.
            self.k_pending.copy_from_slice(&k[..STAGES + 1]);
            self.y_pending = y_new;
            self.h_dense = h;
            self.dense_ready = false;
            self.dense_pending = true;
            self.pending_multistep = false;
            self.commit_step(sys, t_start, y_start, t_new, y_new, mode, k[12], g_new, uniform.then_some(h));
            return;
        }
        // The crossings are located on the dense output.
        self.build_dense(sys, t_start, &y_start, h, &y_new, k, &mode);
        self.dense_ready = true;
        self.dense_pending = false;
        self.cut_at_event(sys, t_start, t_new, h, y_new, g_new, crossing, mode, |s, t_event| {
            let mut k_event = *k;
            s.stages(sys, t_event - t_start, &mut k_event, &mode, true)
        });
    }

    /// Cut the step [t_start, t_new] of length h (its dense output built, y_new at its
    /// end, g_new the event values there) at its earliest crossing: locate every crossing
    /// on the dense output, take the state at the event and switch the mode of every
    /// event there. `restep(self, t_event)` takes the step again, to t_event, with the
    /// step's own method (from self.t1, self.y1, which are still the step's start).
    #[allow(clippy::too_many_arguments)]
    fn cut_at_event<S: System<N, Mode = M>>(&mut self, sys: &S, t_start: f64, t_new: f64, h: f64, y_new: [f64; N], g_new: [f64; MAX_EVENTS], crossing: [bool; MAX_EVENTS], mode: M, restep: impl FnOnce(&mut Self, f64) -> [f64; N]) {
        let ne = sys.num_events();
        let y_start = self.y1;
        // The grid starts again after the event.
        self.hist_len = 0;
        // And the next step of max_step is DOP853's, whose estimate then says whether
        // DOPRI5 may follow: just after a drag kink (small relative speed, a near-kink)
        // DOPRI5's own estimate passed a 1-ms step that made the grid's largest yaw-rate
        // error (1.4e-10 rad/s at d0 = 5 m, case 3; DOP853 takes 0.16-0.58 ms steps there).
        self.low_wait = self.low_wait.max(1);
        self.tm = self.t0;
        self.gm = self.g0;
        self.t0 = t_start;
        self.y0 = y_start;
        self.step_mode = mode;
        self.fired_at_t1 = 0;
        self.fired_sign = 0;
        // Locate every crossing on the dense output; cut at the earliest.
        let mut t_event = t_new;
        let mut roots = [f64::NAN; MAX_EVENTS];
        for i in 0..ne {
            if !crossing[i] {
                continue;
            }
            let (mut a, mut b) = (t_start, t_new);
            let mut fa = if self.g1[i].is_finite() { self.g1[i] } else { 0.0 };
            let mut fb = g_new[i];
            if fa == 0.0 {
                fa = if fb > 0.0 { -f64::MIN_POSITIVE } else { f64::MIN_POSITIVE };
            }
            let mut side = 0i8;
            // The bracket's final width: a few ulps of the time.
            let final_width = |b: f64| 4.0 * f64::EPSILON * b.abs().max(1e-3);
            for _ in 0..100 {
                let secant = (a * fb - b * fa) / (fb - fa);
                // At least the final width from either end: the event functions are nearly
                // linear in t, so the secant often lands on the root, and the next one on
                // that end again; the probe just inside it then closes the bracket (instead
                // of bisecting the rest of the step down to a few ulps).
                let width = final_width(b);
                let m = if !secant.is_finite() {
                    0.5 * (a + b)
                } else if b - a > 2.0 * width {
                    secant.clamp(a + width, b - width)
                } else if secant > a && secant < b {
                    secant
                } else {
                    0.5 * (a + b)
                };
                let ym = self.dense(m);
                let fm = sys.event(i, m, &ym, &mode);
                if !fm.is_finite() {
                    break;
                }
                if sign_pos(fm) == sign_pos(fb) {
                    b = m;
                    fb = fm;
                    if side == 1 {
                        fa *= 0.5;
                    }
                    side = 1;
                } else {
                    a = m;
                    fa = fm;
                    if side == -1 {
                        fb *= 0.5;
                    }
                    side = -1;
                }
                if b - a <= final_width(b) {
                    break;
                }
            }
            // The root is taken at b: the first instant on the far side.
            roots[i] = b;
            if b < t_event {
                t_event = b;
            }
        }
        let tol = 8.0 * f64::EPSILON * t_event.abs().max(1e-3);
        // The state at the event. The dense output is less accurate than the step inside
        // [t, t_new] (its error is not what the error estimate measures: taken from it at
        // front crossings, that error dominated the cancelling yaw rate), but near either
        // end it approaches the step's own end values (it matches the value and slope
        // there). Elsewhere the step is taken again, to the event (a shorter step of the
        // same method in the same mode, within the accepted step's error).
        let theta = (t_event - t_start) / h;
        let mut y_event = if t_event == t_new {
            y_new
        } else if !(EVENT_EDGE..=1.0 - EVENT_EDGE).contains(&theta) {
            self.dense(t_event)
        } else {
            self.stats.resteps += 1;
            restep(self, t_event)
        };
        for i in 0..ne {
            if crossing[i] && roots[i] - t_event <= tol {
                let dir: i8 = if sign_pos(g_new[i]) { 1 } else { -1 };
                let mut m = self.mode;
                sys.switch(&mut m, i, dir);
                self.mode = m;
                self.fired_at_t1 |= 1 << i;
                if dir > 0 {
                    self.fired_sign |= 1 << i;
                }
                self.stats.events += 1;
            }
        }
        sys.project(&mut y_event);
        self.t1 = t_event;
        self.y1 = y_event;
        self.f1_ready = false;
        let mode_after = self.mode;
        self.g0 = self.g1;
        sys.events(t_event, &self.y1, &mode_after, &mut self.g1[..ne]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// y'' = -y as (y, y'), with two events: g0 = y - level (nonlinear in t) and
    /// g1 = t - t_event.
    struct Oscillator {
        level: f64,
        t_event: f64,
    }

    impl System<2> for Oscillator {
        type Mode = u32;
        fn rhs(&self, _t: f64, y: &[f64; 2], _mode: &u32, dy: &mut [f64; 2]) {
            *dy = [y[1], -y[0]];
        }
        fn mode_at(&self, _t: f64, _y: &[f64; 2]) -> u32 {
            0
        }
        fn events(&self, t: f64, y: &[f64; 2], _mode: &u32, g: &mut [f64]) {
            g[0] = y[0] - self.level;
            g[1] = t - self.t_event;
        }
        fn num_events(&self) -> usize {
            2
        }
        fn switch(&self, mode: &mut u32, _index: usize, _direction: i8) {
            *mode += 1;
        }
    }

    fn run(sys: &Oscillator, max_step: f64, t_end: f64) -> (Vec<(f64, [f64; 2])>, Stats) {
        let mut s = Stepper::new(sys, Method::Adaptive { rtol: 1e-11, atol: 1e-11, max_step }, 0.0, [1.0, 0.0]);
        let mut at_events = Vec::new();
        while s.t1 < t_end {
            let before = s.stats.events;
            s.step(sys, t_end).unwrap();
            if s.stats.events > before {
                at_events.push((s.t1, s.y1));
            }
        }
        (at_events, s.stats)
    }

    #[test]
    fn events_are_landed_on_or_stepped_to() {
        // The event state is the method's own step, not the dense output: cos and sin at
        // the located times to about the tolerance.
        let sys = Oscillator { level: 0.3, t_event: 0.37 };
        let (events, stats) = run(&sys, 0.05, 2.0);
        assert_eq!(events.len(), 2, "{events:?}");
        for (t, y) in &events {
            assert!((y[0] - t.cos()).abs() < 1e-11 && (y[1] + t.sin()).abs() < 1e-11, "t = {t}: {y:?}");
        }
        assert!((events[0].0 - 0.37).abs() < 1e-15);
        assert!((events[1].0 - 0.3f64.acos()).abs() < 1e-14, "{}", events[1].0);
        // Both are predicted within the landing margin (the one linear in t exactly, cos t =
        // 0.3 by the parabola through the last three steps' values) and landed on: no step
        // is taken twice. (The secant through two missed cos t = 0.3 on 0.05-s steps, and
        // that step was taken again.)
        assert_eq!(stats.resteps, 0, "{stats:?}");
        let (events, stats) = run(&Oscillator { level: -2.0, t_event: 0.37 }, 0.05, 2.0);
        assert_eq!(events.len(), 1);
        assert_eq!(stats.resteps, 0, "{stats:?}");
    }

    #[test]
    fn crossings_are_predicted_by_the_parabola_through_three_steps() {
        let sys = Oscillator { level: -2.0, t_event: 10.0 };
        let mut s = Stepper::new(&sys, Method::Adaptive { rtol: 1e-11, atol: 1e-11, max_step: 0.1 }, 0.0, [1.0, 0.0]);
        let at = |s: &mut Stepper<2, u32>, g: &dyn Fn(f64) -> f64, tm: f64, t0: f64, t1: f64| {
            (s.tm, s.t0, s.t1) = (tm, t0, t1);
            s.gm[0] = g(tm);
            s.g0[0] = g(t0);
            s.g1[0] = g(t1);
            s.fired_at_t1 = 0;
            s.predicted_crossing(1, 1.0)
        };
        // g = (t - 1)^2 - 0.01, from unequal steps: the parabola is g itself, root 0.9.
        // (The secant through the last two points says 0.814.)
        let tc = at(&mut s, &|t| (t - 1.0).powi(2) - 0.01, 0.4, 0.6, 0.7).unwrap();
        assert!((tc - 0.9).abs() < 1e-13, "{tc}");
        // Falling towards zero but turning before it: no crossing.
        assert_eq!(at(&mut s, &|t| (t - 1.0).powi(2) + 0.01, 0.4, 0.6, 0.7), None);
        // Linear: the secant's root; moving away: none.
        let tc = at(&mut s, &|t| 0.5 - t, 0.0, 0.1, 0.3).unwrap();
        assert!((tc - 0.5).abs() < 1e-15, "{tc}");
        // Only within the horizon (the longest step the caller may take): the root is 0.2
        // after t1.
        assert_eq!(s.predicted_crossing(1, 0.19), None);
        assert!(s.predicted_crossing(1, 0.21).is_some());
        assert_eq!(at(&mut s, &|t| t + 0.5, 0.0, 0.1, 0.3), None);
        // Without the value before (NaN), the secant: through t0 and t1 of the parabola.
        let tc = at(&mut s, &|t| if t < 0.5 { f64::NAN } else { (t - 1.0).powi(2) - 0.01 }, 0.4, 0.6, 0.7).unwrap();
        assert!((tc - (0.7 + 0.08 / 0.7)).abs() < 1e-13, "{tc}");
    }

    #[test]
    fn the_adams_pair_takes_the_smooth_uniform_steps() {
        // With no maximum to find (low_order_ok), steps of max_step on a smooth stretch go
        // to the Adams pair once six of them are behind; an event starts the history again.
        let sys = Oscillator { level: -2.0, t_event: 1.0 };
        let mut s = Stepper::new(&sys, Method::Adaptive { rtol: 1e-11, atol: 1e-11, max_step: 0.01 }, 0.0, [1.0, 0.0]);
        let mut worst_dense: f64 = 0.0;
        let mut pece = 0;
        let mut first_multistep = None;
        let mut after_event = None;
        while s.t1 < 3.0 {
            let (events, multi, evaluations) = (s.stats.events, s.stats.multistep_steps, s.stats.rhs_evaluations);
            s.step_with(&sys, 3.0, true).unwrap();
            if s.stats.multistep_steps > multi {
                // PEC: one evaluation, at the predicted point (h L = 0.01 here); PECE, two,
                // on the first step and every PEC_RECHECK + 1 after.
                match s.stats.rhs_evaluations - evaluations {
                    1 => {}
                    2 => pece += 1,
                    n => panic!("{n} evaluations at t = {}", s.t0),
                }
                first_multistep.get_or_insert(s.t0);
                if let Some(te) = after_event {
                    if s.t0 > te {
                        after_event = None;
                        // Six steps of max_step after the event before the next Adams step.
                        assert!((s.t0 - te - 0.06).abs() < 1e-9, "first Adams step after the event at {te} starts at {}", s.t0);
                    }
                }
                // Its dense output (built when asked for) is of the pair's order: exact to
                // about the tolerance.
                assert!(s.needs_dense());
                s.ensure_dense(&sys);
                for x in [0.25, 0.5, 0.9] {
                    let t = s.t0 + x * (s.t1 - s.t0);
                    let y = s.state_at(t);
                    worst_dense = worst_dense.max((y[0] - t.cos()).abs()).max((y[1] + t.sin()).abs());
                }
            }
            if s.stats.events > events {
                after_event = Some(s.t1);
            }
        }
        assert!(first_multistep.is_some_and(|t| (t - 0.06).abs() < 1e-15), "{first_multistep:?} {:?}", s.stats);
        assert!(after_event.is_none(), "no Adams step after the event");
        // Of the 300 steps, all but the first six after the start and after the event.
        assert!(s.stats.multistep_steps >= 285, "{:?}", s.stats);
        assert!(pece >= 1 && pece <= s.stats.multistep_steps / (PEC_RECHECK as u64 + 1) + 2, "{pece} PECE steps, {:?}", s.stats);
        assert!((s.y1[0] - 3f64.cos()).abs() < 1e-10 && (s.y1[1] + 3f64.sin()).abs() < 1e-10, "{:?}", s.y1);
        assert!(worst_dense < 1e-10, "dense output error {worst_dense:e}");
        // A snapshot in the middle continues bit for bit (the history is part of it).
        let mut a = Stepper::new(&sys, Method::Adaptive { rtol: 1e-11, atol: 1e-11, max_step: 0.01 }, 0.0, [1.0, 0.0]);
        while a.t1 < 2.0 {
            a.step_with(&sys, 3.0, true).unwrap();
        }
        // (After an Adams step: f1 is the pair's derivative at its predicted point.)
        assert!(a.f1_predicted && a.stats.multistep_steps > 100);
        let mut w = crate::model::codec::Writer(Vec::new());
        a.encode(&mut w, |m, w| w.u32(*m));
        let bytes = w.0;
        let mut r = crate::model::codec::Reader::new(&bytes);
        let mut b = Stepper::<2, u32>::decode(&mut r, |r| r.u32()).unwrap();
        let multi = a.stats.multistep_steps;
        while a.t1 < 3.0 {
            a.step_with(&sys, 3.0, true).unwrap();
            b.step_with(&sys, 3.0, true).unwrap();
            assert_eq!((a.t1, a.y1), (b.t1, b.y1));
        }
        assert!(a.stats.multistep_steps > multi + 90);
    }

    /// Two time events `gap` apart; from the first on, y' = cos(omega t): a right-hand
    /// side that changes a thousand times faster than before it (as the pulse's loads do
    /// after a front reaches a sphere).
    struct TwoFronts {
        t_first: f64,
        gap: f64,
        omega: f64,
    }

    impl System<1> for TwoFronts {
        type Mode = u32;
        fn rhs(&self, t: f64, y: &[f64; 1], mode: &u32, dy: &mut [f64; 1]) {
            dy[0] = if *mode == 0 { -y[0] } else { (self.omega * t).cos() };
        }
        fn mode_at(&self, t: f64, _y: &[f64; 1]) -> u32 {
            u32::from(t >= self.t_first) + u32::from(t >= self.t_first + self.gap)
        }
        fn events(&self, t: f64, _y: &[f64; 1], _mode: &u32, g: &mut [f64]) {
            g[0] = t - self.t_first;
            g[1] = t - (self.t_first + self.gap);
        }
        fn num_events(&self) -> usize {
            2
        }
        fn switch(&self, mode: &mut u32, _index: usize, _direction: i8) {
            *mode += 1;
        }
    }

    #[test]
    fn an_event_predicted_near_the_step_start_is_landed_on() {
        // The second event lies 2e-4 s after the first, within the first EVENT_EDGE of the
        // 0.05-s step the controller wants after it. A step across it would be cut there
        // anyway; tried at 0.05 s over the fast right-hand side its estimate fails: the
        // next step lands on it instead, without a rejection, with or without a peak
        // search (DOPRI5 or DOP853).
        for low_order_ok in [false, true] {
            let sys = TwoFronts { t_first: 0.2, gap: 2e-4, omega: 2000.0 };
            let mut s = Stepper::new(&sys, Method::Adaptive { rtol: 1e-11, atol: 1e-11, max_step: 0.05 }, 0.0, [1.0]);
            while s.stats.events == 0 {
                s.step_with(&sys, 1.0, low_order_ok).unwrap();
            }
            assert!((s.t1 - 0.2).abs() < 1e-15, "{}", s.t1);
            assert!(s.h >= 0.01, "the controller's step after the first event: {}", s.h);
            let rejected = s.stats.rejected;
            s.step_with(&sys, 1.0, low_order_ok).unwrap();
            assert_eq!(s.stats.events, 2, "low_order_ok {low_order_ok}: {:?}", s.stats);
            assert!((s.t1 - 0.2002).abs() < 1e-15, "low_order_ok {low_order_ok}: {}", s.t1);
            assert_eq!(s.stats.rejected, rejected, "low_order_ok {low_order_ok}: {:?}", s.stats);
            // y = e^-0.2 + (sin(omega t) - sin(omega 0.2)) / omega.
            let exact = (-0.2f64).exp() + ((2000.0f64 * 0.2002).sin() - (2000.0f64 * 0.2).sin()) / 2000.0;
            assert!((s.y1[0] - exact).abs() < 1e-11, "{} vs {exact}", s.y1[0]);
        }
    }

    /// [`TwoFronts`], benign before its first event (y' = -y).
    struct BenignBefore(TwoFronts);

    impl System<1> for BenignBefore {
        type Mode = u32;
        fn rhs(&self, t: f64, y: &[f64; 1], mode: &u32, dy: &mut [f64; 1]) {
            self.0.rhs(t, y, mode, dy)
        }
        fn mode_at(&self, t: f64, y: &[f64; 1]) -> u32 {
            self.0.mode_at(t, y)
        }
        fn events(&self, t: f64, y: &[f64; 1], mode: &u32, g: &mut [f64]) {
            self.0.events(t, y, mode, g)
        }
        fn num_events(&self) -> usize {
            2
        }
        fn switch(&self, mode: &mut u32, index: usize, direction: i8) {
            self.0.switch(mode, index, direction)
        }
        fn benign(&self, mode: &u32) -> bool {
            *mode == 0
        }
    }

    #[test]
    fn a_long_landing_in_a_benign_mode_is_taken_with_dopri5() {
        // Steps of max_step = 5 ms (DOPRI5, then the Adams pair) before the first event at
        // 0.2038 s; the step that lands on it is 76 % of the one wanted, more than
        // LANDING_LOW_ORDER: DOP853 (12 evaluations and more), unless the mode is benign,
        // when DOPRI5 takes it.
        let landing = |sys: &dyn Fn(&mut Stepper<1, u32>) -> bool| {
            let plain = TwoFronts { t_first: 0.2038, gap: 0.01, omega: 2000.0 };
            let mut s = Stepper::new(&plain, Method::Adaptive { rtol: 1e-11, atol: 1e-11, max_step: 0.005 }, 0.0, [1.0]);
            let mut before = s.stats;
            while s.stats.events == 0 {
                before = s.stats;
                assert!(sys(&mut s));
            }
            assert!((s.t1 - 0.2038).abs() < 1e-15, "{}", s.t1);
            assert!((s.y1[0] - (-0.2038f64).exp()).abs() < 1e-12, "{}", s.y1[0]);
            (s.stats.low_order_steps - before.low_order_steps, s.stats.rhs_evaluations - before.rhs_evaluations)
        };
        let plain = TwoFronts { t_first: 0.2038, gap: 0.01, omega: 2000.0 };
        let benign = BenignBefore(TwoFronts { t_first: 0.2038, gap: 0.01, omega: 2000.0 });
        let (low, evals) = landing(&|s| s.step_with(&plain, 1.0, true).is_ok());
        assert_eq!(low, 0, "plain: {evals} evaluations");
        assert!(evals >= 12, "plain: {evals} evaluations");
        let (low, evals) = landing(&|s| s.step_with(&benign, 1.0, true).is_ok());
        assert_eq!(low, 1, "benign: {evals} evaluations");
        assert!(evals <= 7, "benign: {evals} evaluations");
    }

    #[test]
    fn an_unpredicted_event_inside_a_step_is_stepped_to() {
        // The first step has no previous one to predict from; the event at its middle is
        // reached by taking the step again to it (the dense output would be used only
        // within EVENT_EDGE of either end).
        let sys = Oscillator { level: -2.0, t_event: 0.05 };
        let (events, stats) = run(&sys, 0.1, 0.2);
        assert_eq!(events.len(), 1);
        let (t, y) = events[0];
        assert!((t - 0.05).abs() < 1e-15);
        assert!((y[0] - t.cos()).abs() < 1e-13 && (y[1] + t.sin()).abs() < 1e-13, "{y:?}");
        assert_eq!(stats.resteps, 1, "{stats:?}");
    }

    /// y' = -y and y' = -2y: smooth, with derivatives that shrink against the absolute
    /// tolerance, so that the Adams pair's spacing can double.
    struct Decay;

    impl System<2> for Decay {
        type Mode = u32;
        fn rhs(&self, _t: f64, y: &[f64; 2], _mode: &u32, dy: &mut [f64; 2]) {
            *dy = [-y[0], -2.0 * y[1]];
        }
        fn mode_at(&self, _t: f64, _y: &[f64; 2]) -> u32 {
            0
        }
        fn events(&self, _t: f64, _y: &[f64; 2], _mode: &u32, _g: &mut [f64]) {}
        fn num_events(&self) -> usize {
            0
        }
        fn switch(&self, _mode: &mut u32, _index: usize, _direction: i8) {}
    }

    #[test]
    fn the_adams_pair_starts_at_an_eighth_of_max_step_and_doubles() {
        // Where DOP853 takes steps of max_step and its estimate says DOPRI5 would not meet
        // the tolerance there, the pair starts at max_step / 8 from DOP853's dense output,
        // and doubles its spacing up to max_step as the derivatives decay.
        let max_step = 0.4;
        let method = Method::Adaptive { rtol: 1e-11, atol: 1e-11, max_step };
        let run = |until: f64| {
            let mut s = Stepper::new(&Decay, method, 0.0, [1.0, 1.0]);
            let mut spacings = Vec::new();
            while s.t1 < until {
                let multi = s.stats.multistep_steps;
                s.step_with(&Decay, 20.0, true).unwrap();
                if s.stats.multistep_steps > multi {
                    let h = s.t1 - s.t0;
                    if spacings.last().is_none_or(|&(last, _): &(f64, u32)| (h - last).abs() > 1e-12) {
                        spacings.push((h, 0));
                    }
                    spacings.last_mut().unwrap().1 += 1;
                }
            }
            (s, spacings)
        };
        let (s, spacings) = run(20.0);
        // Each spacing is max_step / 8 times a power of two, each larger than the last,
        // the first max_step / 8 and the last max_step.
        let ratios: Vec<f64> = spacings.iter().map(|&(h, _)| h / (max_step / 8.0)).collect();
        assert_eq!(ratios.len(), 4, "{spacings:?}");
        for (r, want) in ratios.iter().zip([1.0, 2.0, 4.0, 8.0]) {
            assert!((r - want).abs() < 1e-9, "{spacings:?}");
        }
        // Doubling needs twelve steps of the old spacing behind (six, after a doubling).
        assert!(spacings[1..3].iter().all(|&(_, n)| n >= 6), "{spacings:?}");
        assert!((s.y1[0] - (-20f64).exp()).abs() < 1e-11 && (s.y1[1] - (-40f64).exp()).abs() < 1e-11, "{:?}", s.y1);
        // h L reaches 0.1 (L = 2): PECE, two evaluations per step, keeps the pair stable.
        assert!(s.lipschitz > 1.0 && s.lipschitz < 2.5, "{}", s.lipschitz);
        // A snapshot on the finer spacing continues bit for bit.
        let (mut a, _) = run(6.0);
        assert!(a.hist_h < max_step && a.stats.multistep_steps > 0, "{} {:?}", a.hist_h, a.stats);
        let mut w = crate::model::codec::Writer(Vec::new());
        a.encode(&mut w, |m, w| w.u32(*m));
        let bytes = w.0;
        let mut b = Stepper::<2, u32>::decode(&mut crate::model::codec::Reader::new(&bytes), |r| r.u32()).unwrap();
        while a.t1 < 20.0 {
            a.step_with(&Decay, 20.0, true).unwrap();
            b.step_with(&Decay, 20.0, true).unwrap();
            assert_eq!((a.t1, a.y1), (b.t1, b.y1));
        }
        assert_eq!(a.stats.rhs_evaluations, b.stats.rhs_evaluations);
    }

    #[test]
    fn dopri5_steps_locate_their_events_and_land_on_predicted_ones() {
        // Where the caller allows the cheaper methods (low_order_ok), a DOPRI5 step that
        // crosses an event is cut at it on its own dense output, and the event in its
        // middle is reached by a DOPRI5 step: 1 + 6 + 6 evaluations, where DOP853 took
        // 1 + 12 + 3 (dense) + 12.
        let sys = Oscillator { level: -2.0, t_event: 0.005 };
        let method = Method::Adaptive { rtol: 1e-11, atol: 1e-11, max_step: 0.01 };
        let mut s = Stepper::new(&sys, method, 0.0, [1.0, 0.0]);
        s.step_with(&sys, 1.0, true).unwrap();
        assert_eq!((s.stats.events, s.stats.resteps, s.stats.low_order_steps, s.stats.rhs_evaluations), (1, 1, 1, 13), "{:?}", s.stats);
        assert!((s.t1 - 0.005).abs() < 1e-15, "{}", s.t1);
        assert!((s.y1[0] - s.t1.cos()).abs() < 1e-13 && (s.y1[1] + s.t1.sin()).abs() < 1e-13, "{:?}", s.y1);
        // The next step of max_step after an event is DOP853's (f at the event, 12 stages).
        s.step_with(&sys, 1.0, true).unwrap();
        assert_eq!((s.stats.low_order_steps, s.stats.rhs_evaluations), (1, 26), "{:?}", s.stats);
        assert!((s.t1 - 0.015).abs() < 1e-15, "{}", s.t1);
        // A step cut to land on a predicted event, at most half the step wanted, is a
        // DOPRI5 step (from 0.37 to just past 0.373: 0.3 of max_step).
        let sys = Oscillator { level: -2.0, t_event: 0.373 };
        let mut s = Stepper::new(&sys, method, 0.0, [1.0, 0.0]);
        while s.stats.events == 0 {
            let (low, multi, evaluations) = (s.stats.low_order_steps, s.stats.multistep_steps, s.stats.rhs_evaluations);
            s.step_with(&sys, 1.0, true).unwrap();
            if s.stats.events > 0 {
                assert_eq!((s.stats.low_order_steps - low, s.stats.multistep_steps - multi), (1, 0), "{:?}", s.stats);
                // (7 after an Adams step: f at the step's start is evaluated first.)
                assert!(s.stats.rhs_evaluations - evaluations <= 7, "{:?}", s.stats);
                assert!((s.t0 - 0.37).abs() < 1e-12, "{}", s.t0);
            }
        }
        assert!((s.t1 - 0.373).abs() < 1e-15, "{}", s.t1);
        assert!((s.y1[0] - s.t1.cos()).abs() < 1e-11 && (s.y1[1] + s.t1.sin()).abs() < 1e-11, "{:?}", s.y1);
        assert_eq!(s.stats.resteps, 0);
    }
}
