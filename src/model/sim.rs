//! The simulation object the FMU adapter drives: advances from t to t + h for any
//! h > 0 on its own step sequence (dense output between steps), tracks the running
//! peaks, reports validity warnings once, and snapshots / serializes bit-exactly.

use super::blast::{DeweyParams, DEWEY_MACH_SPEED, DEWEY_RANGE, SADOVSKIY_RANGE};
use super::codec::{Reader, Writer};
use super::dynamics::{self, Loads, Mode, Model, State, CERT_EPS, CERT_FACTOR, N, NE};
use super::integrator::{Method, StepError, Stepper, System};
use super::params::{BlastModel, ParamError, Parameters, SolverKind, WaveGeometry, WindModel};
use super::sphere::Phase;
use super::vehicle::SPHERE_NAMES;
use nalgebra::Vector3;
use std::cell::Cell;

/// Everything an FMU output needs (SPEC 8.2), SI units, inertial or body as named there.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Outputs {
    pub x: f64, pub y: f64, pub z: f64,
    pub vx: f64, pub vy: f64, pub vz: f64,
    pub roll: f64, pub pitch: f64, pub yaw: f64,
    pub p: f64, pub q: f64, pub r: f64,
    pub qw: f64, pub qx: f64, pub qy: f64, pub qz: f64,
    pub blast_force: [f64; 3],
    pub blast_moment: [f64; 3],
    pub drag_force: [f64; 3],
    pub drag_moment: [f64; 3],
    pub blast_impulse: [f64; 3],
    pub peak_blast_force: f64,
    pub peak_blast_moment: f64,
    pub overpressure: f64,
    pub wind: [f64; 3],
}

impl Outputs {
    /// Every output is a finite number.
    pub fn is_finite(&self) -> bool {
        let scalars = [
            self.x, self.y, self.z, self.vx, self.vy, self.vz, self.roll, self.pitch, self.yaw, self.p, self.q, self.r,
            self.qw, self.qx, self.qy, self.qz, self.peak_blast_force, self.peak_blast_moment, self.overpressure,
        ];
        let vectors = [self.blast_force, self.blast_moment, self.drag_force, self.drag_moment, self.blast_impulse, self.wind];
        scalars.iter().chain(vectors.iter().flatten()).all(|v| v.is_finite())
    }
}

/// Calculated parameters (SPEC 8.2).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Calculated {
    pub mass: f64,
    pub inertia_xx: f64,
    pub inertia_yy: f64,
    pub inertia_zz: f64,
    pub standoff: f64,
    pub scaled_distance: f64,
    pub arrival_time: f64,
}

/// Why a simulation could not be set up or advanced.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// A parameter outside its range (SPEC 8.2).
    Parameter(ParamError),
    /// A sphere's surface reaches the charge (d <= R): the charge is a point outside the vehicle.
    InsideCharge { sphere: &'static str, distance: f64, radius: f64, time: f64 },
    /// The state stopped being finite.
    NonFinite { time: f64 },
    /// A bad argument to advance (h <= 0, NaN, or beyond the stop time).
    BadStep(String),
    /// A serialized state that cannot be read.
    BadState(String),
}

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ModelError::Parameter(e) => write!(f, "{e}"),
            ModelError::InsideCharge { sphere, distance, radius, time } => write!(
                f,
                "at t = {time} s the {sphere} sphere (radius {radius} m) is {distance} m from the charge: its surface reaches the charge, which the model treats as a point outside the vehicle"
            ),
            ModelError::NonFinite { time } => write!(f, "the state stopped being finite at t = {time} s"),
            ModelError::BadStep(s) => write!(f, "{s}"),
            ModelError::BadState(s) => write!(f, "invalid serialized state: {s}"),
        }
    }
}

impl std::error::Error for ModelError {}

impl From<ParamError> for ModelError {
    fn from(e: ParamError) -> Self {
        ModelError::Parameter(e)
    }
}


/// The 6-DOF vehicle as an integrable system (thrust held for the step).
struct Flight<'a> {
    model: &'a Model,
    thrust: [f64; 4],
}

impl System<N> for Flight<'_> {
    type Mode = Mode;
    #[inline]
    fn rhs(&self, t: f64, y: &State, mode: &Mode, dy: &mut State) {
        self.model.rhs(t, y, &self.thrust, mode, dy);
    }
    fn mode_at(&self, t: f64, y: &State) -> Mode {
        self.model.mode_at(t, y)
    }
    fn events(&self, t: f64, y: &State, mode: &Mode, g: &mut [f64]) {
        let mut a = [f64::NAN; NE];
        self.model.events(t, y, mode, &mut a);
        g.copy_from_slice(&a[..g.len()]);
    }
    #[inline]
    fn rhs_and_events(&self, t: f64, y: &State, mode: &Mode, dy: &mut State, g: &mut [f64]) {
        let mut a = [f64::NAN; NE];
        self.model.rhs_and_events(t, y, &self.thrust, mode, dy, Some(&mut a));
        g.copy_from_slice(&a[..g.len()]);
    }
    fn event(&self, index: usize, t: f64, y: &State, mode: &Mode) -> f64 {
        self.model.event(index, t, y, mode)
    }
    fn num_events(&self) -> usize {
        NE
    }
    fn switch(&self, mode: &mut Mode, index: usize, direction: i8) {
        self.model.switch(mode, index, direction);
    }
    fn project(&self, y: &mut State) {
        normalize_quaternion(y);
    }
    /// No front has reached a sphere and no wind blows: gravity, thrust and still-air drag.
    fn benign(&self, mode: &Mode) -> bool {
        mode.phase.iter().all(|p| *p == Phase::Ahead) && !mode.wind.iter().any(|w| *w)
    }
}

/// Validity findings (SPEC 3.6), each reported once.
const WARN_SADOVSKIY: u8 = 1;
const WARN_DEWEY: u8 = 2;
const WARN_MACH: u8 = 4;

/// A running simulation. `Clone` is a complete snapshot (integrator included).
#[derive(Debug, Clone)]
pub struct Simulation {
    params: Parameters,
    model: Model,
    stepper: Stepper<N, Mode>,
    /// Communication time and the state there.
    time: f64,
    state: State,
    last_good: f64,
    failed: bool,
    thrust: [f64; 4],
    /// Thrust changed since the stepper's current step began: restart at `time`.
    restart_pending: bool,
    stop_time: Option<f64>,
    peak_force: f64,
    peak_moment: f64,
    /// Peaks cover [start, peak_until].
    peak_until: f64,
    /// Local maxima of the current internal step (a cache: recomputed from the step's
    /// dense output when missing, so it is not serialized).
    scan: StepMaxima,
    warned: u8,
    /// The smallest scaled distance whose peak wind was found subsonic (a cache, not
    /// serialized: Dewey's peak wind falls with the distance, so no sphere farther out
    /// needs the fit again).
    subsonic_from: f64,
    /// The scaled distances that can raise no warning not yet given (a cache, not
    /// serialized; empty until the first check): within the range of every fit that has
    /// not warned, and, until the Mach warning, no nearer than `subsonic_from`.
    quiet_range: (f64, f64),
    /// A certificate that the blast loads stay below half the running peaks: the time
    /// and the sphere distances of a certifiable bound below 1 / (2 CERT_FACTOR) of the
    /// peaks (a cache, not serialized: where it holds, the bound computed anew would
    /// say the same, so no decision depends on it).
    quiet_certificate: Cell<Option<(f64, [f64; 5])>>,
    /// The sphere distances of the last clearance check, with its time and state (a
    /// cache, not serialized): the next step starts there, and its certificate test
    /// needs only them.
    end_distances: Option<(f64, State, [f64; 5])>,
    pending_warnings: Vec<String>,
    /// Outputs at `time`, computed on first request (hosts read them one by one).
    outputs_cache: Cell<Option<Outputs>>,
}

fn method_of(p: &Parameters, tolerance: Option<f64>) -> Method {
    match p.solver {
        SolverKind::Adaptive => {
            let rtol = tolerance.unwrap_or(p.solver_tolerance);
            Method::Adaptive { rtol, atol: rtol, max_step: p.solver_max_step }
        }
        SolverKind::FixedStep => Method::Fixed { step: p.solver_step },
    }
}

impl Simulation {
    /// Validate `params` and set up the initial state at `start_time`. `tolerance`
    /// (from fmi2SetupExperiment when defined) overrides `solver_tolerance`; `stop_time`,
    /// when given, is never stepped past internally.
    pub fn new(params: &Parameters, start_time: f64, thrust: [f64; 4], tolerance: Option<f64>, stop_time: Option<f64>) -> Result<Simulation, ModelError> {
        params.validate()?;
        if !start_time.is_finite() {
            return Err(ModelError::BadStep(format!("start time {start_time} is not finite")));
        }
        // A host's tolerance outside the solver's range is brought into it, with a warning.
        let mut notes = Vec::new();
        let tolerance = match tolerance {
            Some(tol) if !tol.is_finite() || tol <= 0.0 => {
                return Err(ModelError::Parameter(ParamError { name: "tolerance (fmi2SetupExperiment)", value: tol, allowed: "a positive finite number" }));
            }
            Some(tol) if !(1e-14..=1e-3).contains(&tol) => {
                let used = tol.clamp(1e-14, 1e-3);
                notes.push(format!("the experiment's tolerance {tol} is outside the solver's range [1e-14, 1e-3]; using {used}"));
                Some(used)
            }
            other => other,
        };
        if let Some(stop) = stop_time {
            if !(stop.is_finite() && stop >= start_time) {
                return Err(ModelError::BadStep(format!("stop time {stop} must be finite and not before the start time {start_time}")));
            }
        }
        check_thrust(&thrust)?;
        let model = Model::new(params);
        let y = dynamics::initial_state(params);
        let (clearance, sphere) = model.clearance(&y);
        if clearance <= 0.0 {
            let d = clearance + model.vehicle.radii[sphere];
            return Err(ModelError::InsideCharge { sphere: SPHERE_NAMES[sphere], distance: d, radius: model.vehicle.radii[sphere], time: start_time });
        }
        let clamped = model.vehicle.clamp_thrust(thrust);
        let stepper = Stepper::new(&Flight { model: &model, thrust: clamped }, method_of(params, tolerance), start_time, y);
        let mut sim = Simulation {
            params: params.clone(),
            model,
            stepper,
            time: start_time,
            state: y,
            last_good: start_time,
            failed: false,
            thrust,
            restart_pending: false,
            stop_time,
            peak_force: 0.0,
            peak_moment: 0.0,
            peak_until: start_time,
            scan: StepMaxima::EMPTY,
            warned: 0,
            subsonic_from: f64::INFINITY,
            quiet_range: (f64::INFINITY, f64::NEG_INFINITY),
            quiet_certificate: Cell::new(None),
            end_distances: None,
            pending_warnings: notes,
            outputs_cache: Cell::new(None),
        };
        // Peaks at the start instant.
        let (f, m) = sim.blast_magnitudes(start_time, &y, &sim.stepper.mode);
        sim.peak_force = f;
        sim.peak_moment = m;
        sim.check_validity_at_start();
        Ok(sim)
    }

    pub fn parameters(&self) -> &Parameters {
        &self.params
    }
    /// Current (communication) time.
    pub fn time(&self) -> f64 {
        self.time
    }
    /// Last time at which the state was good (equals `time()` unless `advance` failed).
    pub fn last_successful_time(&self) -> f64 {
        self.last_good
    }
    /// Integrator statistics.
    pub fn stats(&self) -> super::integrator::Stats {
        self.stepper.stats
    }

    /// Set the thrust commands (N, clamped to [0, max_thrust] inside); NaN is refused.
    pub fn set_thrust(&mut self, thrust: [f64; 4]) -> Result<(), ModelError> {
        check_thrust(&thrust)?;
        if thrust != self.thrust {
            let clamped_old = self.model.vehicle.clamp_thrust(self.thrust);
            let clamped_new = self.model.vehicle.clamp_thrust(thrust);
            if clamped_old != clamped_new {
                // The last step's dense output belongs to the old thrust.
                self.ensure_dense();
                self.restart_pending = true;
            }
            self.thrust = thrust;
        }
        Ok(())
    }
    pub fn thrust(&self) -> [f64; 4] {
        self.thrust
    }

    /// Advance exactly to time() + h, h > 0. On error the outputs stay those of the
    /// last successful time and the simulation refuses further steps.
    pub fn advance(&mut self, h: f64) -> Result<(), ModelError> {
        if self.failed {
            return Err(ModelError::BadStep(format!("the simulation failed at t = {} s and cannot continue; reset or restore a state", self.last_good)));
        }
        if !(h > 0.0 && h.is_finite()) {
            return Err(ModelError::BadStep(format!("communication step size {h} must be positive and finite")));
        }
        self.outputs_cache.set(None);
        let target = self.time + h;
        if target == self.time {
            return Err(ModelError::BadStep(format!("communication step size {h} is too small to advance from t = {} s", self.time)));
        }
        let clamped = self.model.vehicle.clamp_thrust(self.thrust);
        if self.restart_pending {
            if self.stepper.t1 != self.time {
                self.stepper.restart(&Flight { model: &self.model, thrust: clamped }, self.time, self.state);
            } else {
                // The step ends here: only the FSAL derivative is stale.
                self.stepper.restart(&Flight { model: &self.model, thrust: clamped }, self.time, self.stepper.y1);
            }
            self.restart_pending = false;
        }
        // A step may end a hair past a defined stop time (hosts accumulate t + h in
        // floating point); the FMU refuses more than that, so here the integration ends
        // at the stop time and the dense output extends to the target.
        let tolerance = 1e-9 * self.time.abs().max(1.0);
        let (integrate_to, limit) = match self.stop_time {
            Some(stop) if target > stop + tolerance => {
                return Err(ModelError::BadStep(format!("the step to t = {target} s passes the stop time {stop} s")));
            }
            Some(stop) => (target.min(stop), stop),
            // No stop time: the steps run on past the target (its own sequence; the dense
            // output serves the communication points).
            None => (target, f64::INFINITY),
        };
        // Refuse at once what the step limits cannot reach within the budget.
        let finest = match self.params.solver {
            SolverKind::Adaptive => self.params.solver_max_step,
            SolverKind::FixedStep => self.params.solver_step,
        };
        if (integrate_to - self.stepper.t1) / finest > MAX_STEPS_PER_ADVANCE as f64 {
            return Err(ModelError::BadStep(format!(
                "a communication step of {h} s needs more than {MAX_STEPS_PER_ADVANCE} internal steps of at most {finest} s: split it"
            )));
        }
        let mut budget = MAX_STEPS_PER_ADVANCE;
        while self.stepper.t1 < integrate_to {
            if budget == 0 {
                self.failed = true;
                return Err(ModelError::BadStep(format!(
                    "{MAX_STEPS_PER_ADVANCE} internal steps did not reach t = {target} s from t = {} s (solver_max_step = {} s, solver_step = {} s): use shorter communication steps or larger solver steps",
                    self.time, self.params.solver_max_step, self.params.solver_step
                )));
            }
            budget -= 1;
            // Peaks over the rest of the step we leave behind.
            if self.stepper.t1 > self.peak_until {
                self.update_peaks(self.stepper.t1);
            }
            let quiet = self.no_maximum_from_t1();
            let result = {
                let sys = Flight { model: &self.model, thrust: clamped };
                self.stepper.step_with(&sys, limit, quiet)
            };
            if quiet && result.is_ok() {
                // What scan_step would find on this step (the same test on the same state).
                self.scan = StepMaxima { t0: self.stepper.t0, t1: self.stepper.t1, quiet: true, ..StepMaxima::EMPTY };
            }
            if let Err(e) = result {
                self.failed = true;
                return Err(match e {
                    StepError::NonFinite { t } => ModelError::NonFinite { time: t },
                    StepError::StepTooSmall { t, h } => ModelError::BadStep(format!("the integration failed at t = {t} s: its step size fell to {h:e} s")),
                });
            }
            let y1 = self.stepper.y1;
            if y1.iter().any(|v| !v.is_finite()) {
                self.failed = true;
                return Err(ModelError::NonFinite { time: self.stepper.t0 });
            }
            // (One pass over the spheres for the clearance and the validity checks.)
            let distances = self.model.sphere_distances(&y1);
            self.end_distances = distances.map(|d| (self.stepper.t1, y1, d));
            let (clearance, sphere) = distances.map_or((f64::INFINITY, 0), |d| self.model.clearance_from(&d));
            if clearance <= 0.0 {
                self.failed = true;
                let radius = self.model.vehicle.radii[sphere];
                return Err(ModelError::InsideCharge { sphere: SPHERE_NAMES[sphere], distance: clearance + radius, radius, time: self.stepper.t1 });
            }
            if let Some(d) = distances {
                self.check_validity_during_run(&d);
            }
        }
        self.update_peaks(target.min(self.stepper.t1));
        if target != self.stepper.t1 {
            self.ensure_dense();
        }
        self.state = self.stepper.state_at(target);
        if target != self.stepper.t1 {
            normalize_quaternion(&mut self.state);
        }
        self.time = target;
        self.last_good = target;
        Ok(())
    }

    /// Build the last step's dense output if the integrator left it pending (it does
    /// until a state inside the step is needed).
    fn ensure_dense(&mut self) {
        if self.stepper.needs_dense() {
            let sys = Flight { model: &self.model, thrust: self.model.vehicle.clamp_thrust(self.thrust) };
            self.stepper.ensure_dense(&sys);
        }
    }

    /// The mode that governs the loads at the current time.
    fn mode_now(&self) -> Mode {
        if self.time == self.stepper.t1 {
            self.stepper.mode
        } else {
            self.stepper.step_mode
        }
    }

    fn blast_magnitudes(&self, t: f64, y: &State, mode: &Mode) -> (f64, f64) {
        let k = self.model.kinematics(y);
        let l = self.model.loads(t, mode, &k, true);
        (l.blast_force.norm(), l.blast_moment.norm())
    }

    /// Whether no load maximum that matters can lie in a step starting at the stepper's
    /// t1 in its current mode (the test `scan_step` makes on that step, so such a step is
    /// never searched and its dense output serves only the communication points).
    /// Without a front crossing any sphere there are no loads (a crossing is an event,
    /// which the integrator locates with its high-order dense output).
    fn no_maximum_from_t1(&self) -> bool {
        let mode = &self.stepper.mode;
        if self.model.blast.is_none() || mode.phase.iter().all(|p| *p == Phase::Ahead) {
            return true;
        }
        self.decayed_below_peaks(self.stepper.t1, &self.stepper.y1, mode)
    }

    /// Whether, far into the decay, no maximum from (t, y) on can reach half the running
    /// peaks ([`Model::decaying_blast_bounds`]).
    ///
    /// Once a bound is certifiable ([`DecayBound::certifiable`]) and below
    /// 1 / (2 CERT_FACTOR) of the peaks, later states whose sphere distances stay within
    /// CERT_EPS of its own (every sphere passed) need no bound: theirs is below
    /// CERT_FACTOR times it, i.e. below half the peaks (which only grow). After the pulse
    /// that spares the bound on most steps (the vehicle moves some millimetres per ms).
    fn decayed_below_peaks(&self, t: f64, y: &State, mode: &Mode) -> bool {
        if !mode.phase.iter().all(|p| *p == Phase::Passed) {
            return false;
        }
        let (k, d) = match self.end_distances {
            Some((t_e, y_e, d)) if t_e == t && y_e == *y => (None, d),
            _ => {
                let k = self.model.kinematics(y);
                let Some(d) = self.model.sphere_distances_from(&k) else { return false };
                (Some(k), d)
            }
        };
        if let Some((t_c, d_c)) = self.quiet_certificate.get() {
            if t >= t_c && d.iter().zip(&d_c).all(|(d, c)| (d - c).abs() <= CERT_EPS * c) {
                return true;
            }
        }
        let k = k.unwrap_or_else(|| self.model.kinematics(y));
        let half_moment = 0.5 * self.peak_moment;
        let Some(b) = self.model.decaying_blast_bounds_detail(t, y, &k, mode, half_moment) else { return false };
        let limit = 0.5 / CERT_FACTOR;
        if b.certifiable && b.cert_force <= limit * self.peak_force && b.cert_moment <= limit * self.peak_moment {
            self.quiet_certificate.set(Some((t, d)));
        }
        b.force <= 0.5 * self.peak_force && b.moment <= half_moment
    }

    /// Find the local maxima of |blast force| and |blast moment| on the current internal
    /// step [t0, t1], once per step: samples, then Brent's method on every sample at
    /// least as large as its neighbours that could matter for the running peak.
    fn scan_step(&mut self) {
        let (a, b) = (self.stepper.t0, self.stepper.t1);
        if self.scan.t0 == a && self.scan.t1 == b {
            return;
        }
        let mut scan = StepMaxima { t0: a, t1: b, ..StepMaxima::EMPTY };
        let mode = self.stepper.step_mode;
        let loaded = self.model.blast.is_some() && mode.phase.iter().any(|p| *p != Phase::Ahead);
        if !loaded || b <= a {
            scan.quiet = true;
            self.scan = scan;
            return;
        }
        // Far into the decay no new maximum can appear.
        let ya = self.stepper.state_at(a);
        if self.decayed_below_peaks(a, &ya, &mode) {
            scan.quiet = true;
            self.scan = scan;
            return;
        }
        scan.quiet = false;
        self.ensure_dense();
        let eval = |t: f64| -> (f64, f64) {
            let y = self.stepper.state_at(t);
            self.blast_magnitudes(t, &y, &mode)
        };
        // The previous step's last sample, if taken at this step's start in the same mode.
        let reuse = match self.scan.end {
            Some((y, m, v)) if self.scan.t1 == a && y == ya && m == mode => Some(v),
            _ => None,
        };
        let mut ts = [0.0; SAMPLES + 1];
        let mut fs = [(0.0, 0.0); SAMPLES + 1];
        for i in 0..=SAMPLES {
            ts[i] = if i == SAMPLES { b } else { a + (b - a) * i as f64 / SAMPLES as f64 };
            fs[i] = match reuse {
                Some(v) if i == 0 => v,
                _ => eval(ts[i]),
            };
        }
        scan.end = Some((self.stepper.state_at(b), mode, fs[SAMPLES]));
        let running = [
            fs.iter().fold(self.peak_force, |m, v| m.max(v.0)),
            fs.iter().fold(self.peak_moment, |m, v| m.max(v.1)),
        ];
        for which in 0..2 {
            let pick = |v: (f64, f64)| if which == 0 { v.0 } else { v.1 };
            for i in 0..=SAMPLES {
                let lo = i.saturating_sub(1);
                let hi = (i + 1).min(SAMPLES);
                let (l, c, r) = (pick(fs[lo]), pick(fs[i]), pick(fs[hi]));
                // A sample at least as large as its neighbours brackets a maximum. At an end
                // sample the maximum may lie just inside, or be the end itself: searched
                // only where the parabola through the three samples at that end peaks
                // inside the end interval (within a step the loads are smooth on the scale
                // of the sample spacing, or the step's error control would have cut it).
                let end_inside = || {
                    let (x0, x1, x2) = if i == 0 { (0, 1, 2) } else { (SAMPLES - 2, SAMPLES - 1, SAMPLES) };
                    let (f0, f1, f2) = (pick(fs[x0]), pick(fs[x1]), pick(fs[x2]));
                    let curvature = f0 - 2.0 * f1 + f2;
                    // Vertex at x1 + offset sample spacings.
                    let offset = -0.5 * (f2 - f0) / curvature;
                    let (lo_x, hi_x) = if i == 0 { (-1.0, 0.0) } else { (0.0, 1.0) };
                    // (Convex or linear: the end interval's maximum is one of its ends.)
                    curvature.is_nan() || (curvature < 0.0 && offset > lo_x && offset < hi_x)
                };
                let interior = i > 0 && i < SAMPLES;
                if c >= l && c >= r && c > 0.0 && c >= 0.5 * running[which] && (interior || end_inside()) {
                    // An interior sample starts the search with its neighbours: the first
                    // step is the parabola through the three.
                    let start = interior.then(|| [(ts[lo], l), (ts[i], c), (ts[hi], r)]);
                    let (t, v) = brent_max(|t| pick(eval(t)), ts[lo], ts[hi], start);
                    let list = if which == 0 { &mut scan.force } else { &mut scan.moment };
                    list[i] = (t, v);
                }
            }
        }
        self.scan = scan;
    }

    /// Extend the running maxima over [peak_until, until] within the current step: the
    /// maximum over an interval is at its end or at an interior local maximum.
    fn update_peaks(&mut self, until: f64) {
        let b = until.min(self.stepper.t1);
        if self.model.blast.is_none() || b <= self.peak_until.max(self.stepper.t0) {
            self.peak_until = self.peak_until.max(until);
            return;
        }
        self.scan_step();
        if !self.scan.quiet {
            self.ensure_dense();
            let mode = self.stepper.step_mode;
            let yb = self.stepper.state_at(b);
            let (mut f, mut m) = match self.scan.end {
                Some((y, md, v)) if b == self.scan.t1 && y == yb && md == mode => v,
                _ => self.blast_magnitudes(b, &yb, &mode),
            };
            for &(t, v) in &self.scan.force {
                if t <= b {
                    f = f.max(v);
                }
            }
            for &(t, v) in &self.scan.moment {
                if t <= b {
                    m = m.max(v);
                }
            }
            self.peak_force = self.peak_force.max(f);
            self.peak_moment = self.peak_moment.max(m);
        }
        self.peak_until = until;
    }

    pub fn outputs(&self) -> Outputs {
        if let Some(o) = self.outputs_cache.get() {
            return o;
        }
        let o = self.compute_outputs();
        self.outputs_cache.set(Some(o));
        o
    }

    fn compute_outputs(&self) -> Outputs {
        let y = &self.state;
        let t = self.time;
        let mode = self.mode_now();
        let k = self.model.kinematics(y);
        let loads = self.model.loads(t, &mode, &k, false);
        outputs_from(&self.model, t, y, &loads, self.peak_force, self.peak_moment)
    }

    pub fn calculated(&self) -> Calculated {
        calculated(&self.params)
    }

    /// Validity-range warnings (SPEC 3.6) not yet handed out; each is produced once per simulation.
    pub fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.pending_warnings)
    }

    fn warn(&mut self, flag: u8, text: impl FnOnce() -> String) {
        if self.warned & flag == 0 {
            self.warned |= flag;
            self.pending_warnings.push(text());
        }
    }

    #[inline]
    fn check_scaled_distance(&mut self, s: f64, who: &str, t: f64) {
        if !(self.quiet_range.0 <= s && s <= self.quiet_range.1) {
            self.check_scaled_distance_outside(s, who, t);
        }
    }

    /// [`Simulation::check_scaled_distance`] of a distance outside the quiet range, which
    /// it then renews.
    #[inline(never)]
    fn check_scaled_distance_outside(&mut self, s: f64, who: &str, t: f64) {
        let (blast_model, wind_model, sound_speed) = (self.params.blast_model, self.params.wind_model, self.params.sound_speed);
        if blast_model == BlastModel::Sadovskiy && !(SADOVSKIY_RANGE.0..=SADOVSKIY_RANGE.1).contains(&s) {
            self.warn(WARN_SADOVSKIY, || format!(
                "validity: scaled distance S = {s:.4} m/kg^(1/3) ({who}, t = {t} s) is outside the range of Sadovskiy's fit [{}, {}]; the overpressure and duration are extrapolated",
                SADOVSKIY_RANGE.0, SADOVSKIY_RANGE.1
            ));
        }
        if wind_model != WindModel::None {
            if !(DEWEY_RANGE.0..=DEWEY_RANGE.1).contains(&s) {
                self.warn(WARN_DEWEY, || format!(
                    "validity: scaled distance S = {s:.4} m/kg^(1/3) ({who}, t = {t} s) is outside the range of Dewey's wind fits [{}, {}]; the wind is extrapolated",
                    DEWEY_RANGE.0, DEWEY_RANGE.1
                ));
            }
            // (Dewey's fits cost a logarithm and four exponentials: only until it warned,
            // and only nearer than the nearest distance found subsonic.)
            if self.warned & WARN_MACH == 0 && s < self.subsonic_from {
                let mach = DEWEY_MACH_SPEED * DeweyParams::at(s).vs / sound_speed;
                if mach >= 1.0 {
                    self.warn(WARN_MACH, || format!(
                        "validity: the peak blast wind at S = {s:.4} m/kg^(1/3) ({who}, t = {t} s) is Mach {mach:.3}; a constant drag coefficient needs subsonic wind (Mach < 1)"
                    ));
                } else {
                    self.subsonic_from = s;
                }
            }
        }
        let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
        if blast_model == BlastModel::Sadovskiy && self.warned & WARN_SADOVSKIY == 0 {
            (lo, hi) = (lo.max(SADOVSKIY_RANGE.0), hi.min(SADOVSKIY_RANGE.1));
        }
        if wind_model != WindModel::None {
            if self.warned & WARN_DEWEY == 0 {
                (lo, hi) = (lo.max(DEWEY_RANGE.0), hi.min(DEWEY_RANGE.1));
            }
            if self.warned & WARN_MACH == 0 {
                lo = lo.max(self.subsonic_from);
            }
        }
        self.quiet_range = (lo, hi);
    }

    fn check_validity_at_start(&mut self) {
        if self.model.blast.is_none() {
            return;
        }
        // The scaled distance of `calculated` (without its arrival time, which would
        // build an interpolation piece of a second ArrivalTime).
        let p = &self.params;
        let standoff = Vector3::new(p.initial_x - p.blast_x, p.initial_y - p.blast_y, p.initial_z - p.blast_z).norm();
        let s = standoff / p.charge_mass.cbrt();
        let t = self.time;
        self.check_scaled_distance(s, "initial position of G", t);
    }

    /// The validity checks at the stepper's t1, from the sphere centres' distances to the
    /// charge there.
    fn check_validity_during_run(&mut self, distances: &[f64; 5]) {
        let Some(blast) = &self.model.blast else { return };
        if self.warned == WARN_SADOVSKIY | WARN_DEWEY | WARN_MACH {
            return;
        }
        let mode = self.stepper.mode;
        let w13 = blast.w13;
        let t = self.stepper.t1;
        for i in 0..5 {
            if mode.phase[i] != Phase::Ahead {
                self.check_scaled_distance(distances[i] / w13, SPHERE_NAMES[i], t);
            }
        }
    }

    /// Little-endian byte form of the complete state, with magic, format version and `tag` (the GUID).
    pub fn serialize(&self, tag: &str) -> Vec<u8> {
        let mut w = Writer::default();
        w.0.extend_from_slice(STATE_MAGIC);
        w.u32(STATE_VERSION);
        w.bytes(tag.as_bytes());
        let mut pbytes = Vec::new();
        encode_parameters(&self.params, &mut pbytes);
        w.bytes(&pbytes);
        self.stepper.encode(&mut w, encode_mode);
        w.f64(self.time);
        w.f64s(&self.state);
        w.f64(self.last_good);
        w.bool(self.failed);
        w.f64s(&self.thrust);
        w.bool(self.restart_pending);
        w.bool(self.stop_time.is_some());
        w.f64(self.stop_time.unwrap_or(0.0));
        w.f64(self.peak_force);
        w.f64(self.peak_moment);
        w.f64(self.peak_until);
        w.u8(self.warned);
        w.u32(self.pending_warnings.len() as u32);
        for s in &self.pending_warnings {
            w.bytes(s.as_bytes());
        }
        let check = fnv1a(&w.0);
        w.u64(check);
        w.0
    }

    /// Read `serialize`'s output back; refuses another tag, version or truncated / garbage bytes.
    pub fn deserialize(bytes: &[u8], tag: &str) -> Result<Simulation, ModelError> {
        let bad = ModelError::BadState;
        if bytes.len() < STATE_MAGIC.len() || &bytes[..STATE_MAGIC.len()] != STATE_MAGIC {
            return Err(bad("not a QuadBlast simulation state (wrong magic)".into()));
        }
        if bytes.len() < STATE_MAGIC.len() + 12 {
            return Err(bad(format!("truncated: {} bytes", bytes.len())));
        }
        let (body, check) = bytes.split_at(bytes.len() - 8);
        let mut r = Reader::new(&body[STATE_MAGIC.len()..]);
        let version = r.u32().map_err(bad)?;
        if version != STATE_VERSION {
            return Err(bad(format!("format version {version}, this build reads version {STATE_VERSION}")));
        }
        if u64::from_le_bytes(check.try_into().map_err(|_| bad("checksum".into()))?) != fnv1a(body) {
            return Err(bad("checksum mismatch: the bytes were altered or truncated".into()));
        }
        let mut r = Reader::new(&body[STATE_MAGIC.len()..]);
        let version = r.u32().map_err(bad)?;
        if version != STATE_VERSION {
            return Err(bad(format!("format version {version}, this build reads version {STATE_VERSION}")));
        }
        let got_tag = r.bytes().map_err(bad)?;
        if got_tag != tag.as_bytes() {
            return Err(bad(format!("state of another model build (GUID {}), expected {tag}", String::from_utf8_lossy(got_tag))));
        }
        let pbytes = r.bytes().map_err(bad)?;
        let (params, used) = decode_parameters(pbytes)?;
        if used != pbytes.len() {
            return Err(bad("parameter block has trailing bytes".into()));
        }
        params.validate()?;
        let stepper = Stepper::decode(&mut r, decode_mode).map_err(bad)?;
        let time = r.f64().map_err(bad)?;
        let state = r.f64_array::<N>().map_err(bad)?;
        let last_good = r.f64().map_err(bad)?;
        let failed = r.bool().map_err(bad)?;
        let thrust = r.f64_array::<4>().map_err(bad)?;
        let restart_pending = r.bool().map_err(bad)?;
        let has_stop = r.bool().map_err(bad)?;
        let stop = r.f64().map_err(bad)?;
        let peak_force = r.f64().map_err(bad)?;
        let peak_moment = r.f64().map_err(bad)?;
        let peak_until = r.f64().map_err(bad)?;
        let warned = r.u8().map_err(bad)?;
        let n = r.u32().map_err(bad)? as usize;
        if n > 8 {
            return Err(bad(format!("{n} pending warnings is more than the model produces")));
        }
        let mut pending_warnings = Vec::with_capacity(n);
        for _ in 0..n {
            let b = r.bytes().map_err(bad)?;
            pending_warnings.push(String::from_utf8(b.to_vec()).map_err(|_| bad("warning text is not UTF-8".into()))?);
        }
        if r.remaining() != 0 {
            return Err(bad(format!("{} trailing bytes", r.remaining())));
        }
        if !(time.is_finite() && stepper.t0 <= time && time <= stepper.t1 || time == stepper.t1) {
            return Err(bad(format!("time {time} lies outside the integrator's step [{}, {}]", stepper.t0, stepper.t1)));
        }
        if thrust.iter().any(|v| !v.is_finite()) || state.iter().any(|v| !v.is_finite()) {
            return Err(bad("non-finite state or thrust".into()));
        }
        if !(peak_force.is_finite() && peak_force >= 0.0 && peak_moment.is_finite() && peak_moment >= 0.0 && peak_until.is_finite()) {
            return Err(bad("invalid running peaks".into()));
        }
        if has_stop && !(stop.is_finite() && time <= stop + 1e-9 * stop.abs().max(1.0)) {
            return Err(bad(format!("stop time {stop} does not fit time {time}")));
        }
        // The integration method must be the one the parameters ask for.
        let method_ok = match (stepper.method, params.solver) {
            (Method::Adaptive { rtol, atol, max_step }, SolverKind::Adaptive) => {
                (1e-14..=1e-3).contains(&rtol) && atol == rtol && max_step == params.solver_max_step
            }
            (Method::Fixed { step }, SolverKind::FixedStep) => step == params.solver_step,
            _ => false,
        };
        if !method_ok {
            return Err(bad("the integrator settings do not match the parameters".into()));
        }
        let sim = Simulation {
            model: Model::new(&params),
            params,
            stepper,
            time,
            state,
            last_good,
            failed,
            thrust,
            restart_pending,
            stop_time: if has_stop { Some(stop) } else { None },
            peak_force,
            peak_moment,
            peak_until,
            scan: StepMaxima::EMPTY,
            warned,
            subsonic_from: f64::INFINITY,
            quiet_range: (f64::INFINITY, f64::NEG_INFINITY),
            quiet_certificate: Cell::new(None),
            end_distances: None,
            pending_warnings,
            outputs_cache: Cell::new(None),
        };
        // A block whose checksum holds but whose contents do not fit together (a state on
        // the charge, say) would give non-finite loads from a finite state: refuse it here
        // rather than answer such outputs later.
        for (what, y) in [("state", &sim.state), ("integrator state", &sim.stepper.y1)] {
            let (clearance, sphere) = sim.model.clearance(y);
            if clearance <= 0.0 {
                return Err(bad(format!("the {what} puts the {} on the charge (inconsistent contents)", SPHERE_NAMES[sphere])));
            }
        }
        if !sim.outputs().is_finite() {
            return Err(bad("the state gives non-finite outputs (inconsistent contents)".into()));
        }
        Ok(sim)
    }
}

/// Internal steps one call of `advance` may take: 500 s of flight at the default
/// solver_max_step, and at most some 25 s of CPU where a stiff setting (a huge drag
/// coefficient) forces tiny steps. A communication step that needs more is refused
/// instead of hanging the host.
pub const MAX_STEPS_PER_ADVANCE: u32 = 500_000;

const STATE_MAGIC: &[u8; 8] = b"QBLSTATE";

/// 64-bit FNV-1a, the serialized state's checksum.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| (h ^ b as u64).wrapping_mul(0x0100_0000_01b3))
}
const STATE_VERSION: u32 = 8;

fn encode_mode(m: &Mode, w: &mut Writer) {
    for p in m.phase {
        w.u8(p as u8);
    }
    for b in m.wind {
        w.bool(b);
    }
}

fn decode_mode(r: &mut Reader) -> Result<Mode, String> {
    let mut m = Mode::default();
    for p in m.phase.iter_mut() {
        let v = r.u8()?;
        *p = Phase::from_u8(v).ok_or_else(|| format!("invalid sphere phase {v}"))?;
    }
    for b in m.wind.iter_mut() {
        *b = r.bool()?;
    }
    Ok(m)
}

fn check_thrust(t: &[f64; 4]) -> Result<(), ModelError> {
    for (i, v) in t.iter().enumerate() {
        if !v.is_finite() {
            return Err(ModelError::Parameter(ParamError { name: ["thrust_1", "thrust_2", "thrust_3", "thrust_4"][i], value: *v, allowed: "a finite value (clamped to [0, max_thrust])" }));
        }
    }
    Ok(())
}

fn normalize_quaternion(y: &mut State) {
    let n = (y[6] * y[6] + y[7] * y[7] + y[8] * y[8] + y[9] * y[9]).sqrt();
    if n > 0.0 && n.is_finite() {
        for v in &mut y[6..10] {
            *v /= n;
        }
    }
}

/// Samples per internal step for the peak search. Within a step the loads are smooth
/// (every front crossing is an event) on the scale of the step, which the error control
/// sets: four samples bracket each maximum there as eight did (the same peaks to 1e-15
/// on the grid, and see the test against a 0.5-us grid), and Brent's method does the rest.
const SAMPLES: usize = 4;

/// Local maxima (time, value) found on one internal step; unused entries are (+inf, 0).
#[derive(Debug, Clone, Copy, PartialEq)]
struct StepMaxima {
    t0: f64,
    t1: f64,
    /// No maximum can appear on this step (no load, or a decay bounded below the peaks).
    quiet: bool,
    force: [(f64, f64); SAMPLES + 1],
    moment: [(f64, f64); SAMPLES + 1],
    /// (|force|, |moment|) at t1 with the state and mode they were computed from (the
    /// last sample): update_peaks at t1 and the next step's first sample reuse it when
    /// state and mode are the same, which gives the same value.
    end: Option<(State, Mode, (f64, f64))>,
}

impl StepMaxima {
    const EMPTY: StepMaxima =
        StepMaxima { t0: f64::NAN, t1: f64::NAN, quiet: true, force: [(f64::INFINITY, 0.0); SAMPLES + 1], moment: [(f64::INFINITY, 0.0); SAMPLES + 1], end: None };
}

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
fn brent_max(f: impl Fn(f64) -> f64, a: f64, b: f64, start: Option<[(f64, f64); 3]>) -> (f64, f64) {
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

fn outputs_from(model: &Model, t: f64, y: &State, loads: &Loads, peak_force: f64, peak_moment: f64) -> Outputs {
    let q = [y[6], y[7], y[8], y[9]];
    let (roll, pitch, yaw) = dynamics::euler_from_quaternion(q);
    let (mut overpressure, mut wind) = (0.0, Vector3::zeros());
    if let Some(blast) = &model.blast {
        let rel = Vector3::new(y[0], y[1], y[2]) - blast.charge;
        let d = rel.norm();
        if d > 0.0 {
            overpressure = blast.overpressure(d, t);
            let ta = blast.arrival.at(d);
            if t >= ta {
                wind = blast.wind_speed(d, ta, t) * (rel / d);
            }
        }
    }
    let v3 = |v: Vector3<f64>| [v.x, v.y, v.z];
    Outputs {
        x: y[0],
        y: y[1],
        z: y[2],
        vx: y[3],
        vy: y[4],
        vz: y[5],
        roll,
        pitch,
        yaw,
        p: y[10],
        q: y[11],
        r: y[12],
        qw: q[0],
        qx: q[1],
        qy: q[2],
        qz: q[3],
        blast_force: v3(loads.blast_force),
        blast_moment: v3(loads.blast_moment),
        drag_force: v3(loads.drag_force),
        drag_moment: v3(loads.drag_moment),
        blast_impulse: [y[13], y[14], y[15]],
        peak_blast_force: peak_force,
        peak_blast_moment: peak_moment,
        overpressure,
        wind: v3(wind),
    }
}

/// The outputs before initialization (from the start values, no validation; NaN-safe).
pub fn initial_outputs(params: &Parameters, start_time: f64) -> Outputs {
    let model = Model::new(params);
    let y = dynamics::initial_state(params);
    let t = start_time;
    let mode = model.mode_at(t, &y);
    let k = model.kinematics(&y);
    let loads = model.loads(t, &mode, &k, false);
    let (f, m) = (loads.blast_force.norm(), loads.blast_moment.norm());
    outputs_from(&model, t, &y, &loads, f, m)
}

/// The calculated parameters of a parameter set (no validation).
pub fn calculated(params: &Parameters) -> Calculated {
    let v = super::vehicle::Vehicle::new(params);
    let rel = Vector3::new(params.initial_x - params.blast_x, params.initial_y - params.blast_y, params.initial_z - params.blast_z);
    let standoff = rel.norm();
    let front = super::blast::FrontSpeed { a: params.front_speed_coefficient, b: params.front_speed_exponent, c_inf: params.sound_speed };
    let arrival = super::blast::ArrivalTime::new(front, params.detonation_time);
    Calculated {
        mass: v.mass,
        inertia_xx: v.inertia.x,
        inertia_yy: v.inertia.y,
        inertia_zz: v.inertia.z,
        standoff,
        scaled_distance: standoff / params.charge_mass.cbrt(),
        arrival_time: if standoff.is_finite() && params.sound_speed > 0.0 { arrival.at(standoff) } else { f64::NAN },
    }
}

const PARAMS_VERSION: u8 = 1;

/// Little-endian encoding of a parameter set (for FMU states taken before initialization).
pub fn encode_parameters(p: &Parameters, out: &mut Vec<u8>) {
    let mut w = Writer::default();
    w.u8(PARAMS_VERSION);
    w.bool(p.blast_enabled);
    w.u8(p.blast_model as u8);
    w.u8(p.wave_geometry as u8);
    w.u8(p.wind_model as u8);
    w.u8(p.solver as u8);
    for v in real_fields(p) {
        w.f64(v);
    }
    out.extend_from_slice(&w.0);
}

fn real_fields(p: &Parameters) -> [f64; 39] {
    [
        p.charge_mass, p.blast_x, p.blast_y, p.blast_z, p.detonation_time, p.overpressure_scale, p.duration_coefficient, p.constant_peak_overpressure,
        p.constant_duration, p.front_speed_coefficient, p.front_speed_exponent, p.sound_speed, p.body_radius, p.motor_radius, p.arm_length, p.body_mass,
        p.motor_mass, p.arm_mass, p.yaw_moment_coefficient, p.max_thrust, p.air_density, p.body_drag_coefficient, p.motor_drag_coefficient, p.gravity,
        p.initial_x, p.initial_y, p.initial_z, p.initial_vx, p.initial_vy, p.initial_vz, p.initial_roll, p.initial_pitch, p.initial_yaw, p.initial_p,
        p.initial_q, p.initial_r, p.solver_tolerance, p.solver_max_step, p.solver_step,
    ]
}

/// Decode `encode_parameters`' output from the front of `bytes`; returns the bytes used.
pub fn decode_parameters(bytes: &[u8]) -> Result<(Parameters, usize), ModelError> {
    let bad = ModelError::BadState;
    let mut r = Reader::new(bytes);
    let version = r.u8().map_err(bad)?;
    if version != PARAMS_VERSION {
        return Err(bad(format!("parameter block version {version}, expected {PARAMS_VERSION}")));
    }
    let blast_enabled = r.bool().map_err(bad)?;
    let blast_model = match r.u8().map_err(bad)? {
        0 => BlastModel::Sadovskiy,
        1 => BlastModel::Constant,
        v => return Err(bad(format!("invalid blast_model {v}"))),
    };
    let wave_geometry = match r.u8().map_err(bad)? {
        0 => WaveGeometry::Planar,
        1 => WaveGeometry::Spherical,
        v => return Err(bad(format!("invalid wave_geometry {v}"))),
    };
    let wind_model = match r.u8().map_err(bad)? {
        0 => WindModel::None,
        1 => WindModel::Dewey,
        2 => WindModel::DeweyDecayed,
        v => return Err(bad(format!("invalid wind_model {v}"))),
    };
    let solver = match r.u8().map_err(bad)? {
        0 => SolverKind::Adaptive,
        1 => SolverKind::FixedStep,
        v => return Err(bad(format!("invalid solver {v}"))),
    };
    let v = r.f64_array::<39>().map_err(bad)?;
    let p = Parameters {
        blast_enabled,
        charge_mass: v[0],
        blast_x: v[1],
        blast_y: v[2],
        blast_z: v[3],
        detonation_time: v[4],
        blast_model,
        overpressure_scale: v[5],
        duration_coefficient: v[6],
        constant_peak_overpressure: v[7],
        constant_duration: v[8],
        front_speed_coefficient: v[9],
        front_speed_exponent: v[10],
        sound_speed: v[11],
        wave_geometry,
        wind_model,
        body_radius: v[12],
        motor_radius: v[13],
        arm_length: v[14],
        body_mass: v[15],
        motor_mass: v[16],
        arm_mass: v[17],
        yaw_moment_coefficient: v[18],
        max_thrust: v[19],
        air_density: v[20],
        body_drag_coefficient: v[21],
        motor_drag_coefficient: v[22],
        gravity: v[23],
        initial_x: v[24],
        initial_y: v[25],
        initial_z: v[26],
        initial_vx: v[27],
        initial_vy: v[28],
        initial_vz: v[29],
        initial_roll: v[30],
        initial_pitch: v[31],
        initial_yaw: v[32],
        initial_p: v[33],
        initial_q: v[34],
        initial_r: v[35],
        solver,
        solver_tolerance: v[36],
        solver_max_step: v[37],
        solver_step: v[38],
    };
    // Bits, not values: a NaN parameter (refused later by validation) must not trip this.
    debug_assert!(real_fields(&p).iter().zip(v.iter()).all(|(a, b)| a.to_bits() == b.to_bits()));
    Ok((p, r.position()))
}

#[cfg(test)]
mod tests {
    use super::{brent_max, Parameters, Simulation};
    use std::cell::Cell;

    #[test]
    fn the_running_peaks_are_the_largest_loads_on_a_fine_grid() {
        // The peak search (SAMPLES per internal step, then Brent where a sample could
        // bracket a maximum that matters) against |F| and |M| read at every 0.5 us over
        // the first 30 ms (the integration does not depend on the communication steps):
        // never below them, and above them by no more than the grid's spacing allows
        // (measured: 4e-5 at most, at a moment peak on a front's kink). The peaks are
        // those of one advance over the 30 ms; the fine run's would also see every
        // communication point. Near and far, charge off every axis and on the vertical one
        // (where the moment is round-off: 1e-9 of the force covers it), a spinning vehicle.
        let configs = [
            Parameters::default(),
            Parameters { initial_x: 1.2, initial_y: -0.9, initial_z: -2.0, ..Parameters::default() },
            Parameters { initial_x: 9.0, initial_y: 8.0, initial_z: 4.0, ..Parameters::default() },
            Parameters { initial_x: 0.0, initial_y: 0.0, initial_z: -5.0, ..Parameters::default() },
            Parameters { initial_p: 5.0, initial_q: -3.0, initial_r: 2.0, ..Parameters::default() },
        ];
        for p in configs {
            let mut sim = Simulation::new(&p, 0.0, [4.905; 4], None, Some(0.03)).unwrap();
            let (mut f_max, mut m_max) = (0.0f64, 0.0f64);
            for _ in 0..60_000 {
                sim.advance(5e-7).unwrap();
                let o = sim.outputs();
                let norm = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
                f_max = f_max.max(norm(o.blast_force));
                m_max = m_max.max(norm(o.blast_moment));
            }
            let mut one = Simulation::new(&p, 0.0, [4.905; 4], None, Some(0.03)).unwrap();
            one.advance(0.03).unwrap();
            let o = one.outputs();
            assert!(f_max > 100.0, "{p:?}: no load");
            assert!(o.peak_blast_force >= f_max * (1.0 - 1e-12) && o.peak_blast_force <= f_max * (1.0 + 1e-4), "{} against {f_max}", o.peak_blast_force);
            assert!(o.peak_blast_moment >= m_max * (1.0 - 1e-12) - 1e-9 * f_max && o.peak_blast_moment <= m_max * (1.0 + 1e-4) + 1e-9 * f_max, "{} against {m_max}", o.peak_blast_moment);
        }
    }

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
