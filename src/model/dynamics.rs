//! Equations of motion (SPEC section 5): loads on every sphere at its current
//! inertial position, thrust, gravity; rigid-body translation and rotation with a
//! quaternion; the blast impulse as a state. Also the event functions that mark
//! where the right-hand side is not smooth (SPEC section 6).

use super::blast::{ArrivalTime, FrontSpeed, PeakLaw};
use super::params::{Parameters, WaveGeometry, WindModel};
use super::quadrature::Rule;
use super::sphere::{self, CentreBlast, Phase};
use super::vehicle::Vehicle;
use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};

/// State layout: x(3) v(3) q(4: w x y z) Omega(3) impulse(3).
pub const N: usize = 16;
pub type State = [f64; N];
/// Event functions per sphere: front enters, wind starts, front leaves, along-ray relative air speed.
pub const EVENTS_PER_SPHERE: usize = 4;
pub const NE: usize = 5 * EVENTS_PER_SPHERE;

/// The blast environment, fixed for a run.
#[derive(Debug, Clone)]
pub struct Blast {
    pub charge: Vector3<f64>,
    pub law: PeakLaw,
    pub arrival: ArrivalTime,
    pub geometry: WaveGeometry,
    pub wind_model: WindModel,
    /// W^(1/3)
    pub w13: f64,
    /// c_inf of the scaled time T (sound_speed).
    pub sound_speed: f64,
    /// sound_speed / W^(1/3): Dewey's scaled time per second, T = time_scale (t - t_a).
    pub time_scale: f64,
    pub rule: Rule,
}

impl Blast {
    pub fn new(p: &Parameters) -> Blast {
        let front = FrontSpeed { a: p.front_speed_coefficient, b: p.front_speed_exponent, c_inf: p.sound_speed };
        Blast {
            charge: Vector3::new(p.blast_x, p.blast_y, p.blast_z),
            law: PeakLaw::new(p),
            arrival: ArrivalTime::with_charge(front, p.detonation_time, p.charge_mass.cbrt()),
            geometry: p.wave_geometry,
            wind_model: p.wind_model,
            w13: p.charge_mass.cbrt(),
            sound_speed: p.sound_speed,
            time_scale: p.sound_speed / p.charge_mass.cbrt(),
            rule: Rule::new(12),
        }
    }

    /// Blast quantities at a sphere centre distance d.
    #[inline]
    pub fn centre(&self, d: f64) -> CentreBlast {
        self.centre_inverse(d, 1.0 / d)
    }

    /// [`Blast::centre`] given inv_d = 1 / d.
    #[inline]
    pub fn centre_inverse(&self, d: f64, inv_d: f64) -> CentreBlast {
        let (ps, inv_tau) = self.law.at_inverse(d, inv_d);
        let (ta, slowness) = self.arrival.at_with_slowness(d);
        CentreBlast { ps, inv_tau, slowness, ta }
    }

    /// Blast quantities and the wind speed at a sphere centre distance d (inv_d = 1 / d),
    /// from one lookup.
    #[inline]
    pub fn centre_and_wind(&self, d: f64, inv_d: f64, t: f64) -> (CentreBlast, f64) {
        let (ps, inv_tau) = self.law.at_inverse(d, inv_d);
        let (ta, slowness, dewey) = self.arrival.at_with_slowness_and_dewey(d);
        let wind = if self.wind_model == WindModel::None { 0.0 } else { dewey.speed(self.wind_model, self.time_scale * (t - ta)) };
        (CentreBlast { ps, inv_tau, slowness, ta }, wind)
    }

    /// Wind speed along the ray at distance d, time t, given that it has started.
    #[inline]
    pub fn wind_speed(&self, d: f64, ta: f64, t: f64) -> f64 {
        if self.wind_model == WindModel::None {
            return 0.0;
        }
        self.arrival.dewey(d).speed(self.wind_model, self.time_scale * (t - ta))
    }

    /// Free-field overpressure at distance d (cut Friedlander).
    pub fn overpressure(&self, d: f64, t: f64) -> f64 {
        let (ps, tau) = self.law.at(d);
        ps * super::blast::friedlander((t - self.arrival.at(d)) / tau)
    }

    /// Arrival times bounding the loaded interval of a sphere: front enters, front leaves.
    #[inline]
    fn front_window(&self, d: f64, radius: f64, b: &CentreBlast) -> (f64, f64) {
        match self.geometry {
            WaveGeometry::Planar => {
                let half = radius * b.slowness;
                (b.ta - half, b.ta + half)
            }
            WaveGeometry::Spherical => (self.arrival.at(d - radius), self.arrival.at(d + radius)),
        }
    }
}

/// Relative change of every sphere's distance to the charge within which a certifiable
/// [`DecayBound`] holds, to a factor [`CERT_FACTOR`].
pub const CERT_EPS: f64 = 3e-3;
/// The factor: see [`DecayBound::certifiable`].
pub const CERT_FACTOR: f64 = 1.5;
const CERT_MAX_KAPPA: f64 = 3.0;
const CERT_MAX_EXPONENT: f64 = 10.0;

/// Bounds of |blast force| and |blast moment| over all later times for the present
/// geometry ([`Model::decaying_blast_bounds`]).
#[derive(Debug, Clone, Copy)]
pub struct DecayBound {
    pub force: f64,
    pub moment: f64,
    /// The moment bound without the rotors' cancellation: sum_i |F_i| |r_i|.
    pub plain_moment: f64,
    /// With `certifiable`: sum_i C_i and sum_i C_i |r_i|, where C_i is sphere i's bound
    /// |F_i| if that is certifiable by itself (first derivation below), else the looser
    /// C_i = 2 pi R^2 Ps K(s0) (second derivation).
    pub cert_force: f64,
    pub cert_moment: f64,
    /// Whether `cert_force` and `cert_moment` times CERT_FACTOR bound sum_i |F_i| and
    /// sum_i |F_i| |r_i| at any later time for every geometry whose sphere distances d_i'
    /// lie within CERT_EPS (relative) of these d_i (all spheres still passed). Per
    /// sphere, |F_i| = 2 pi R^2 Ps(d) J(s0, kappa), with J(s) = max over u >= s of |I(u)|.
    /// First derivation, for a sphere with s0 at least 0.2 past s*:
    /// - Ps (Sadovskiy: positive terms in 1/d, 1/d^2, 1/d^3; or constant) grows at most
    ///   by (1 - eps)^-3 < 1.01;
    /// - later times only raise s0 = (t - t_a(d)) / tau(d); the distance moves it by at
    ///   most eps (d / (c_inf tau) + s0) (|dt_a/dd| <= 1 / c_inf; tau constant or
    ///   proportional to sqrt(d)), required below 0.1 here; past s* = 1 - alpha / A,
    ///   J(s) = 2 e^(-s) |A| (s - s_z) with s_z = s* - 1, so J(s - 0.1) <= e^0.1 J(s);
    /// - kappa = R / (c tau) moves by at most (|b| + 1/2) eps <= 3.2 % relative (front
    ///   exponent |b| <= 10); d ln|A| / d ln kappa <= 1 + kappa and |d s_z / d kappa| <= 1,
    ///   so for kappa <= 3, |A| changes by at most 13.4 % and s_z by at most 0.095, and
    ///   with s0 at least 0.2 past s* the factor (s - s_z) by at most 8.7 %.
    ///
    /// The product is below 1.01 x 1.106 x 1.134 x 1.087 < 1.38 < CERT_FACTOR.
    ///
    /// Second derivation, for any passed sphere: |I(u)| = 2 e^(-u) |alpha + A u| <= g(u) =
    /// 2 e^(-u) (alpha + |A| u), so J(s) <= K(s) = max over u >= s of g(u), which is g(s)
    /// itself (g falls from u = 1 - alpha / |A| = 1 - s_z on, and s_z >= 2). Then:
    /// - K(s - delta) <= e^delta K(s), since g(u) <= e^delta g(s) on [s - delta, s];
    /// - g is linear in (alpha, |A|), both positive: under the kappa change above each
    ///   moves by at most 13.4 % (d ln alpha / d ln kappa <= 3.2 and d ln|A| / d ln kappa
    ///   <= 2.5 for kappa <= 3);
    /// - Ps as above.
    ///
    /// The product is below 1.01 x 1.106 x 1.134 < 1.27 < CERT_FACTOR. K is looser than J
    /// (near s_z, where I changes sign, by about 11x), but it certifies the long decays
    /// before s*, where the bound is already far below the peaks and would otherwise be
    /// worked out again at every step (the default scenario: 5.4-16.3 ms).
    /// Both need kappa <= 3, the shift <= 0.1 and |b| <= 10.
    pub certifiable: bool,
}

/// Per-sphere modes, frozen within an integration step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Mode {
    pub phase: [Phase; 5],
    pub wind: [bool; 5],
}

impl Default for Mode {
    fn default() -> Self {
        Mode { phase: [Phase::Ahead; 5], wind: [false; 5] }
    }
}

/// The loads at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Loads {
    /// Sum of the diffractive forces, inertial.
    pub blast_force: Vector3<f64>,
    /// Moment of the diffractive forces about G, body axes.
    pub blast_moment: Vector3<f64>,
    pub drag_force: Vector3<f64>,
    pub drag_moment: Vector3<f64>,
}

/// Everything fixed during a run.
#[derive(Debug, Clone)]
pub struct Model {
    pub vehicle: Vehicle,
    pub blast: Option<Blast>,
    pub air_density: f64,
    pub gravity: f64,
    /// Drag factor per sphere: 1/2 rho C_D pi R^2.
    drag: [f64; 5],
}

/// Positions and velocities of the sphere centres, and the attitude.
#[derive(Debug, Clone, Copy)]
pub struct Kinematics {
    pub rot: Matrix3<f64>,
    pub pos: [Vector3<f64>; 5],
    pub vel: [Vector3<f64>; 5],
    /// R_BI r_i: the sphere offsets in inertial axes (zero for the body).
    pub arm: [Vector3<f64>; 5],
}

/// R_BI of the state's quaternion, normalised on the fly: the rotation of q / |q|,
/// written with 2 / |q|^2 so that no square root is taken.
#[inline]
pub fn rotation(y: &State) -> Matrix3<f64> {
    let (w, x, yq, z) = (y[6], y[7], y[8], y[9]);
    let s = 2.0 / (w * w + x * x + yq * yq + z * z);
    let (xx, yy, zz) = (s * x * x, s * yq * yq, s * z * z);
    let (xy, xz, yz) = (s * x * yq, s * x * z, s * yq * z);
    let (wx, wy, wz) = (s * w * x, s * w * yq, s * w * z);
    Matrix3::new(
        1.0 - yy - zz, xy - wz, xz + wy,
        xy + wz, 1.0 - xx - zz, yz - wx,
        xz - wy, yz + wx, 1.0 - xx - yy,
    )
}

#[inline]
pub fn quaternion(y: &State) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(y[6], y[7], y[8], y[9]))
}

impl Model {
    pub fn new(p: &Parameters) -> Model {
        let vehicle = Vehicle::new(p);
        let mut drag = [0.0; 5];
        for (i, d) in drag.iter_mut().enumerate() {
            *d = sphere::drag_factor(p.air_density, vehicle.drag_coefficients[i], vehicle.radii[i]);
        }
        Model {
            vehicle,
            blast: if p.blast_enabled { Some(Blast::new(p)) } else { None },
            air_density: p.air_density,
            gravity: p.gravity,
            drag,
        }
    }

    #[inline]
    pub fn kinematics(&self, y: &State) -> Kinematics {
        let rot = rotation(y);
        let x = Vector3::new(y[0], y[1], y[2]);
        let v = Vector3::new(y[3], y[4], y[5]);
        let w = Vector3::new(y[10], y[11], y[12]);
        let arm = self.arms(&rot);
        let mut pos = [x; 5];
        let mut vel = [v; 5];
        // R (w x r) = (R w) x (R r): one rotation per sphere instead of two.
        let rw = rot * w;
        for i in 1..5 {
            pos[i] = x + arm[i];
            vel[i] = v + rw.cross(&arm[i]);
        }
        Kinematics { rot, pos, vel, arm }
    }

    /// R_BI r_i, the sphere offsets in inertial axes (zero for the body), for the rotation
    /// `rot` of the state's attitude.
    #[inline]
    fn arms(&self, rot: &Matrix3<f64>) -> [Vector3<f64>; 5] {
        std::array::from_fn(|i| if i == 0 { Vector3::zeros() } else { rot * self.vehicle.offsets[i] })
    }

    /// The phases and wind flags that hold at (t, y), from the event functions.
    pub fn mode_at(&self, t: f64, y: &State) -> Mode {
        let mut mode = Mode::default();
        let Some(blast) = &self.blast else { return mode };
        let k = self.kinematics(y);
        for i in 0..5 {
            let d = (k.pos[i] - blast.charge).norm();
            let b = blast.centre(d);
            let (t_in, t_out) = blast.front_window(d, self.vehicle.radii[i], &b);
            mode.phase[i] = sphere::spherical_phase(t, t_in, t_out);
            mode.wind[i] = blast.wind_model != WindModel::None && t >= b.ta;
        }
        mode
    }

    /// Loads at time t on the state whose kinematics are `k`, in `mode`. `blast_only` skips drag (for the peak search).
    #[inline]
    pub fn loads(&self, t: f64, mode: &Mode, k: &Kinematics, blast_only: bool) -> Loads {
        self.loads_and_events(t, mode, k, blast_only, None)
    }

    /// [`Model::loads`], and with `events` the event functions at the same point from the
    /// same per-sphere quantities (what [`Model::events`] computes, value for value).
    #[inline]
    fn loads_and_events(&self, t: f64, mode: &Mode, k: &Kinematics, blast_only: bool, mut events: Option<&mut [f64; NE]>) -> Loads {
        let mut out = Loads::default();
        if let Some(g) = events.as_deref_mut() {
            g.fill(f64::NAN);
        }
        let mut f_sphere = [Vector3::zeros(); 5];
        let mut d_sphere = [Vector3::zeros(); 5];
        let mut wind = [Vector3::zeros(); 5];
        if let Some(blast) = &self.blast {
            for i in 0..5 {
                let rel = k.pos[i] - blast.charge;
                let d = rel.norm();
                let inv_d = 1.0 / d;
                let e = rel * inv_d;
                let radius = self.vehicle.radii[i];
                let need_centre = mode.phase[i] != Phase::Ahead || mode.wind[i];
                if !need_centre && events.is_none() {
                    continue;
                }
                let with_wind = mode.wind[i] && !blast_only;
                let (b, w) = if with_wind { blast.centre_and_wind(d, inv_d, t) } else { (blast.centre_inverse(d, inv_d), 0.0) };
                if let Some(g) = events.as_deref_mut() {
                    // with_wind holds where the wind blows (no events in a blast-only evaluation).
                    self.sphere_events(blast, i, t, d, &b, mode.wind[i], g, || k.vel[i].dot(&e) - w);
                }
                if !need_centre {
                    continue;
                }
                let f = match blast.geometry {
                    WaveGeometry::Planar => sphere::planar_force(radius, &b, t, mode.phase[i]),
                    WaveGeometry::Spherical => sphere::spherical_force(d, radius, t, mode.phase[i], &blast.law, &blast.arrival, &blast.rule),
                };
                f_sphere[i] = f * e;
                if with_wind {
                    wind[i] = w * e;
                }
            }
        }
        if !blast_only {
            for i in 0..5 {
                let v_rel = k.vel[i] - wind[i];
                d_sphere[i] = -self.drag[i] * v_rel.norm() * v_rel;
            }
        }
        // r_i x (R^T F_i) = R^T ((R r_i) x F_i): the moments summed in inertial axes,
        // then turned into body axes once.
        let (mut mb, mut md) = (Vector3::zeros(), Vector3::zeros());
        for i in 0..5 {
            out.blast_force += f_sphere[i];
            out.drag_force += d_sphere[i];
            if i > 0 {
                mb += k.arm[i].cross(&f_sphere[i]);
                md += k.arm[i].cross(&d_sphere[i]);
            }
        }
        let rt = k.rot.transpose();
        out.blast_moment = rt * mb;
        out.drag_moment = rt * md;
        out
    }

    /// Right-hand side. Returns the loads it used.
    #[inline]
    pub fn rhs(&self, t: f64, y: &State, thrust: &[f64; 4], mode: &Mode, dy: &mut State) -> Loads {
        self.rhs_and_events(t, y, thrust, mode, dy, None)
    }

    /// [`Model::rhs`], and with `events` the event functions at the same point
    /// ([`Model::events`]'s values), from one pass over the spheres: what the integrator
    /// evaluates at the end of every step.
    #[inline]
    pub fn rhs_and_events(&self, t: f64, y: &State, thrust: &[f64; 4], mode: &Mode, dy: &mut State, events: Option<&mut [f64; NE]>) -> Loads {
        let k = self.kinematics(y);
        let loads = self.loads_and_events(t, mode, &k, false, events);
        let (thrust_f, thrust_m) = self.vehicle.thrust_load(thrust);
        let m = self.vehicle.mass;
        let mut f = loads.blast_force + loads.drag_force + k.rot * thrust_f;
        f.z += m * self.gravity;
        let w = Vector3::new(y[10], y[11], y[12]);
        let inertia = self.vehicle.inertia;
        let moment = loads.blast_moment + loads.drag_moment + thrust_m;
        let iw = inertia.component_mul(&w);
        let wdot = (moment - w.cross(&iw)).component_div(&inertia);
        // q' = 1/2 q (0, w)
        let (qw, qx, qy, qz) = (y[6], y[7], y[8], y[9]);
        dy[0] = y[3];
        dy[1] = y[4];
        dy[2] = y[5];
        dy[3] = f.x / m;
        dy[4] = f.y / m;
        dy[5] = f.z / m;
        dy[6] = 0.5 * (-qx * w.x - qy * w.y - qz * w.z);
        dy[7] = 0.5 * (qw * w.x + qy * w.z - qz * w.y);
        dy[8] = 0.5 * (qw * w.y + qz * w.x - qx * w.z);
        dy[9] = 0.5 * (qw * w.z + qx * w.y - qy * w.x);
        dy[10] = wdot.x;
        dy[11] = wdot.y;
        dy[12] = wdot.z;
        dy[13] = loads.blast_force.x;
        dy[14] = loads.blast_force.y;
        dy[15] = loads.blast_force.z;
        loads
    }

    /// Event functions, four per sphere (NaN where inactive):
    /// [4i] t - t_enter, [4i+1] t - t_a(d), [4i+2] t - t_leave, [4i+3] (v - w) . e while the wind blows.
    pub fn events(&self, t: f64, y: &State, mode: &Mode, g: &mut [f64; NE]) {
        g.fill(f64::NAN);
        let Some(blast) = &self.blast else { return };
        let k = self.kinematics(y);
        for i in 0..5 {
            let rel = k.pos[i] - blast.charge;
            let d = rel.norm();
            let b = blast.centre(d);
            self.sphere_events(blast, i, t, d, &b, mode.wind[i], g, || k.vel[i].dot(&(rel * (1.0 / d))) - blast.wind_speed(d, b.ta, t));
        }
    }

    /// Sphere i's four event functions from its centre's blast quantities;
    /// `relative_air_speed` gives (v - w) . e, asked for only while the wind blows.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    fn sphere_events(&self, blast: &Blast, i: usize, t: f64, d: f64, b: &CentreBlast, wind_on: bool, g: &mut [f64; NE], relative_air_speed: impl FnOnce() -> f64) {
        let (t_in, t_out) = blast.front_window(d, self.vehicle.radii[i], b);
        g[4 * i] = t - t_in;
        g[4 * i + 2] = t - t_out;
        if blast.wind_model != WindModel::None {
            g[4 * i + 1] = t - b.ta;
            if wind_on && self.drag[i] > 0.0 {
                g[4 * i + 3] = relative_air_speed();
            }
        }
    }

    /// Bounds on |sum of blast forces| and |blast moment| from (t, y) on, valid while the
    /// vehicle keeps its distance: when every sphere is engulfed by a planar wave, each
    /// sphere's force magnitude from now on is at most 2 pi R^2 Ps times the largest |I|
    /// ahead of its present s0 ([`sphere::planar_passed_bound`], exact for fixed kappa),
    /// so the sums over spheres bound the future. None where that does not hold.
    ///
    /// The moment bound also sees the cancellation between the rotors (the sum of
    /// |F_i| |r_i| never falls below the running peak when the charge lies on a symmetry
    /// axis, where the moment is round-off): with D = x - charge and e_i = (D + arm_i) / d_i,
    /// the moment is sum_i w_i (arm_i x D), where w_i(u) = e^(-u / tau_i) (P_i + Q_i u) at
    /// u = t' - t for fixed geometry. Factoring out e^(-u / tau_max), with
    /// delta_i = 1/tau_i - 1/tau_max >= 0 and 1 - e^(-u delta_i) <= u delta_i,
    /// |M(u)| <= e^(-u / tau_max) (A0 + A1 u + A2 u^2) where A0 = |sum P_i v_i|,
    /// A1 = |sum Q_i v_i| + sum delta_i |P_i| |v_i|, A2 = sum delta_i |Q_i| |v_i|
    /// (v_i = arm_i x D), whose maximum is found in closed form. Below 1e-12 of the
    /// rotors' summed magnitudes the moment is round-off of that cancellation, and no
    /// maximum there counts: the bound is then 0. The refined bound is worked out only
    /// where the plain one is above `moment_limit` (the caller's threshold).
    pub fn decaying_blast_bounds(&self, t: f64, y: &State, mode: &Mode, moment_limit: f64) -> Option<(f64, f64)> {
        self.decaying_blast_bounds_detail(t, y, &self.kinematics(y), mode, moment_limit).map(|b| (b.force, b.moment))
    }

    /// [`Model::decaying_blast_bounds`] on the state's kinematics `k`, with the plain
    /// moment bound (no cancellation) and whether the bound may be carried to nearby
    /// geometry ([`DecayBound::certifiable`]).
    pub fn decaying_blast_bounds_detail(&self, t: f64, y: &State, k: &Kinematics, mode: &Mode, moment_limit: f64) -> Option<DecayBound> {
        let blast = self.blast.as_ref()?;
        if blast.geometry != WaveGeometry::Planar || mode.phase.iter().any(|p| *p != Phase::Passed) {
            return None;
        }
        let dvec = Vector3::new(y[0], y[1], y[2]) - blast.charge;
        let (mut f, mut m) = (0.0, 0.0);
        let (mut cert_force, mut cert_moment) = (0.0, 0.0);
        let (mut pv, mut qv) = (Vector3::zeros(), Vector3::zeros());
        let mut terms = [(0.0, 0.0, 0.0, 0.0); 5];
        let mut rate = f64::INFINITY;
        let front = &blast.arrival.front;
        let mut certifiable = front.b.abs() <= CERT_MAX_EXPONENT;
        for i in 0..5 {
            let d = (k.pos[i] - blast.charge).norm();
            let b = blast.centre(d);
            let radius = self.vehicle.radii[i];
            let (s0, kappa) = (b.s0(t), b.kappa(radius));
            // Not yet past the sphere (or NaN): no bound.
            if s0.is_nan() || kappa.is_nan() || s0 < kappa {
                return None;
            }
            let scale = 2.0 * std::f64::consts::PI * radius * radius * b.ps;
            let (alpha, a) = sphere::planar_passed_coefficients(kappa);
            // See DecayBound::certifiable: s0 shifted by at most `shift`; the first
            // derivation where that stays 0.2 past the local maximum s* = 1 - alpha / A of
            // |I|, else the second (K(s0) = 2 e^(-s0) (alpha + |A| s0), A < 0).
            let shift = 1.01 * CERT_EPS * (d * b.inv_tau / front.c_inf + s0);
            certifiable &= kappa <= CERT_MAX_KAPPA && shift <= 0.1;
            let e0 = (-s0).exp();
            let fi = scale * sphere::planar_passed_bound_with(s0, alpha, a, e0);
            let ci = if s0 - shift >= 1.2 - alpha / a { fi } else { scale * 2.0 * e0 * (alpha - a * s0) };
            let arm = self.vehicle.offsets[i].norm();
            f += fi;
            m += fi * arm;
            cert_force += ci;
            cert_moment += ci * arm;
            if i > 0 {
                // The force along e_i is -scale I; over d_i it multiplies arm_i x D.
                let c = -2.0 * scale * e0 / d;
                let (p, q) = (c * (alpha + a * s0), c * a * b.inv_tau);
                let v = k.arm[i].cross(&dvec);
                pv += p * v;
                qv += q * v;
                terms[i] = (p.abs(), q.abs(), v.norm(), b.inv_tau);
                rate = rate.min(b.inv_tau);
            }
        }
        let plain_moment = m;
        if m <= moment_limit {
            return Some(DecayBound { force: f, moment: m, plain_moment, cert_force, cert_moment, certifiable });
        }
        let (mut a1, mut a2, mut gross) = (qv.norm(), 0.0, 0.0);
        for &(p, q, v, inv_tau) in &terms[1..] {
            let delta = inv_tau - rate;
            a1 += delta * p * v;
            a2 += delta * q * v;
            gross += p * v;
        }
        let refined = sphere::decaying_quadratic_max(rate, pv.norm(), a1, a2);
        let m = if refined <= 1e-12 * gross { 0.0 } else { m.min(refined) };
        Some(DecayBound { force: f, moment: m, plain_moment, cert_force, cert_moment, certifiable })
    }

    /// One event function (for the root finder): computes only sphere `index / 4`.
    pub fn event(&self, index: usize, t: f64, y: &State, mode: &Mode) -> f64 {
        let Some(blast) = &self.blast else { return f64::NAN };
        let i = index / EVENTS_PER_SPHERE;
        let x = Vector3::new(y[0], y[1], y[2]);
        let (pos, vel) = if i == 0 {
            (x, Vector3::new(y[3], y[4], y[5]))
        } else {
            let rot = rotation(y);
            let r = self.vehicle.offsets[i];
            let w = Vector3::new(y[10], y[11], y[12]);
            (x + rot * r, Vector3::new(y[3], y[4], y[5]) + rot * w.cross(&r))
        };
        let rel = pos - blast.charge;
        let d = rel.norm();
        let radius = self.vehicle.radii[i];
        match index % EVENTS_PER_SPHERE {
            0 | 2 => {
                let b = blast.centre(d);
                let (t_in, t_out) = blast.front_window(d, radius, &b);
                t - if index.is_multiple_of(EVENTS_PER_SPHERE) { t_in } else { t_out }
            }
            1 => if blast.wind_model != WindModel::None { t - blast.arrival.at(d) } else { f64::NAN },
            _ => {
                if blast.wind_model != WindModel::None && mode.wind[i] && self.drag[i] > 0.0 {
                    let ta = blast.arrival.at(d);
                    vel.dot(&(rel / d)) - blast.wind_speed(d, ta, t)
                } else {
                    f64::NAN
                }
            }
        }
    }

    /// Apply fired events (direction +1: the function went from negative to positive).
    pub fn switch(&self, mode: &mut Mode, index: usize, direction: i8) {
        let i = index / EVENTS_PER_SPHERE;
        let up = direction > 0;
        match index % EVENTS_PER_SPHERE {
            0 => mode.phase[i] = if up { Phase::Inside } else { Phase::Ahead },
            1 => mode.wind[i] = up,
            2 => mode.phase[i] = if up { Phase::Passed } else { Phase::Inside },
            _ => {}
        }
    }

    /// Smallest distance of a sphere surface to the charge, negative when a sphere contains it:
    /// (d - R, sphere index).
    pub fn clearance(&self, y: &State) -> (f64, usize) {
        match self.sphere_distances(y) {
            Some(d) => self.clearance_from(&d),
            None => (f64::INFINITY, 0),
        }
    }

    /// [`Model::clearance`] from the sphere centres' distances to the charge.
    pub fn clearance_from(&self, distances: &[f64; 5]) -> (f64, usize) {
        let mut best = (f64::INFINITY, 0);
        for (i, d) in distances.iter().enumerate() {
            let c = d - self.vehicle.radii[i];
            if c < best.0 {
                best = (c, i);
            }
        }
        best
    }

    /// The distances of the sphere centres from the charge (None without a blast).
    pub fn sphere_distances(&self, y: &State) -> Option<[f64; 5]> {
        let blast = self.blast.as_ref()?;
        // The positions of `kinematics` (the same bits), without the velocities.
        let arm = self.arms(&rotation(y));
        let x = Vector3::new(y[0], y[1], y[2]);
        Some(std::array::from_fn(|i| {
            let pos = if i == 0 { x } else { x + arm[i] };
            (pos - blast.charge).norm()
        }))
    }

    /// [`Model::sphere_distances`] from the state's kinematics.
    pub fn sphere_distances_from(&self, k: &Kinematics) -> Option<[f64; 5]> {
        let blast = self.blast.as_ref()?;
        Some(std::array::from_fn(|i| (k.pos[i] - blast.charge).norm()))
    }
}

/// Initial quaternion from 3-2-1 Euler angles, qw >= 0 (SPEC 1).
pub fn quaternion_from_euler(roll: f64, pitch: f64, yaw: f64) -> [f64; 4] {
    let (sr, cr) = (0.5 * roll).sin_cos();
    let (sp, cp) = (0.5 * pitch).sin_cos();
    let (sy, cy) = (0.5 * yaw).sin_cos();
    let mut q = [
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    ];
    if q[0] < 0.0 {
        q = q.map(|c| -c);
    }
    q
}

/// Euler angles (roll, pitch, yaw) of a unit quaternion (SPEC 1).
pub fn euler_from_quaternion(q: [f64; 4]) -> (f64, f64, f64) {
    let [w, x, y, z] = q;
    let roll = (2.0 * (w * x + y * z)).atan2(1.0 - 2.0 * (x * x + y * y));
    let pitch = (2.0 * (w * y - z * x)).clamp(-1.0, 1.0).asin();
    let yaw = (2.0 * (w * z + x * y)).atan2(1.0 - 2.0 * (y * y + z * z));
    (roll, pitch, yaw)
}

/// The initial state of a parameter set.
pub fn initial_state(p: &Parameters) -> State {
    let q = quaternion_from_euler(p.initial_roll, p.initial_pitch, p.initial_yaw);
    [
        p.initial_x, p.initial_y, p.initial_z, p.initial_vx, p.initial_vy, p.initial_vz, q[0], q[1], q[2], q[3], p.initial_p, p.initial_q,
        p.initial_r, 0.0, 0.0, 0.0,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn euler_round_trip() {
        for (r, p, y) in [(0.1, -0.2, 0.3), (-2.0, 1.2, -3.0), (0.0, 0.0, 0.0)] {
            let q = quaternion_from_euler(r, p, y);
            assert!(q[0] >= 0.0);
            let (r2, p2, y2) = euler_from_quaternion(q);
            assert!((r - r2).abs() < 1e-14 && (p - p2).abs() < 1e-14 && (y - y2).abs() < 1e-14);
        }
        // Matches nalgebra's z-y-x composition: q = q_z(yaw) q_y(pitch) q_x(roll).
        let q = quaternion_from_euler(0.1, -0.2, 0.3);
        let n = UnitQuaternion::from_euler_angles(0.1, -0.2, 0.3);
        let s = if n.w < 0.0 { -1.0 } else { 1.0 };
        assert!((q[0] - s * n.w).abs() < 1e-15 && (q[1] - s * n.i).abs() < 1e-15);
    }

    #[test]
    fn rotation_is_that_of_the_normalised_quaternion() {
        let mut y = [0.0; N];
        for (w, x, yq, z) in [(1.0, 0.0, 0.0, 0.0), (0.9, -0.3, 0.2, 0.1), (-0.2, 0.5, -0.7, 0.4), (1.001, 0.002, -0.003, 0.0005)] {
            y[6..10].copy_from_slice(&[w, x, yq, z]);
            let r = rotation(&y);
            let n = *quaternion(&y).to_rotation_matrix().matrix();
            assert!((r - n).abs().max() < 2e-15, "{r} vs {n}");
        }
    }

    #[test]
    fn fused_events_equal_the_event_functions() {
        // The integrator takes the end-of-step event values from rhs_and_events: they
        // must be the values events() gives, bit for bit, in every phase and wind mode.
        for p in [Parameters::default(), Parameters { wind_model: WindModel::Dewey, ..Parameters::default() }, Parameters { wave_geometry: WaveGeometry::Spherical, ..Parameters::default() }] {
            let m = Model::new(&p);
            let mut y = initial_state(&p);
            y[3] = 0.7;
            y[5] = -0.4;
            y[10] = 3.0;
            y[12] = -1.5;
            for j in 0..400 {
                let t = 4.5e-3 + 1e-5 * j as f64 + if j > 300 { 0.03 } else { 0.0 };
                let q = quaternion_from_euler(0.01 * j as f64, -0.005 * j as f64, 0.3);
                y[6..10].copy_from_slice(&q);
                let mode = m.mode_at(t, &y);
                let (mut g1, mut g2) = ([0.0; NE], [0.0; NE]);
                let (mut d1, mut d2) = ([0.0; N], [0.0; N]);
                m.events(t, &y, &mode, &mut g1);
                m.rhs_and_events(t, &y, &[4.9, 5.0, 5.1, 4.8], &mode, &mut d2, Some(&mut g2));
                m.rhs(t, &y, &[4.9, 5.0, 5.1, 4.8], &mode, &mut d1);
                assert_eq!(g1.map(f64::to_bits), g2.map(f64::to_bits), "t = {t}, mode {mode:?}");
                assert_eq!(d1.map(f64::to_bits), d2.map(f64::to_bits), "t = {t}");
            }
        }
    }

    #[test]
    fn decaying_bounds_hold_ahead_and_see_the_rotor_cancellation() {
        // For fixed geometry the loads depend on time alone: the bounds at t must cover
        // |force| and |moment| at every later time, in tilted, spinning, off-axis states;
        // and with the charge straight above a level vehicle (SPEC 8.3 case 6) the moment
        // is round-off, which the moment bound must see (the old sum of |F_i| |r_i| never
        // fell below the running peak there).
        let tilted = |p: &Parameters| {
            let mut y = initial_state(p);
            y[6..10].copy_from_slice(&quaternion_from_euler(0.3, -0.2, 0.7));
            y
        };
        let off_axis = Parameters { initial_x: 3.0, initial_y: -2.0, initial_z: 1.0, ..Parameters::default() };
        let close = Parameters { initial_x: 1.5, initial_y: 1.0, initial_z: -1.5, ..Parameters::default() };
        for p in [Parameters::default(), off_axis, close] {
            let m = Model::new(&p);
            for y in [initial_state(&p), tilted(&p)] {
                let t_a = m.blast.as_ref().unwrap().arrival.at((Vector3::new(y[0], y[1], y[2]) - m.blast.as_ref().unwrap().charge).norm());
                let mut checked = 0;
                for j in 0..40 {
                    let t = t_a + 2e-4 + 5e-4 * j as f64;
                    let mode = m.mode_at(t, &y);
                    let Some((bf, bm)) = m.decaying_blast_bounds(t, &y, &mode, 0.0) else { continue };
                    checked += 1;
                    assert!(bm > 0.0, "t = {t}: a moment that is not round-off has a positive bound");
                    for l in 0..400 {
                        let t2 = t + 1e-4 * l as f64;
                        let loads = m.loads(t2, &mode, &m.kinematics(&y), true);
                        assert!(loads.blast_force.norm() <= bf * (1.0 + 1e-12), "force at {t2} above its bound from {t}");
                        assert!(loads.blast_moment.norm() <= bm * (1.0 + 1e-12), "moment {} at {t2} above its bound {bm} from {t}", loads.blast_moment.norm());
                    }
                }
                assert!(checked > 30, "only {checked} bounded times");
            }
        }
        // Case 6: the charge 5 m straight above (the vehicle level, no spin).
        let above = Parameters { initial_x: 0.0, initial_y: 0.0, initial_z: 5.0, ..Parameters::default() };
        let m = Model::new(&above);
        let y = initial_state(&above);
        let t = 8e-3;
        let mode = m.mode_at(t, &y);
        let (bf, bm) = m.decaying_blast_bounds(t, &y, &mode, 0.0).unwrap();
        assert!(bf > 10.0, "the force is not small: {bf}");
        assert_eq!(bm, 0.0, "the moment is round-off there");
    }

    #[test]
    fn a_certifiable_bound_covers_nearby_geometry_and_later_times() {
        // DecayBound::certifiable: within CERT_EPS of every sphere distance, at any later
        // time, the bounds stay below CERT_FACTOR times the certified ones. Checked on
        // moves of G (the worst: straight away from the charge, which delays the arrival
        // and lengthens tau) and small rotations, for a near and a far stand-off, the
        // default law and the constant one.
        let near = Parameters { initial_x: 1.5, initial_y: 1.0, initial_z: -1.5, ..Parameters::default() };
        let far = Parameters { initial_x: 12.0, initial_y: -5.0, initial_z: 6.0, ..Parameters::default() };
        let constant = Parameters { blast_model: crate::model::params::BlastModel::Constant, ..Parameters::default() };
        let (mut certified, mut by_k) = (0, 0);
        for p in [Parameters::default(), near, far, constant] {
            let m = Model::new(&p);
            let blast = m.blast.as_ref().unwrap();
            let y = initial_state(&p);
            let g = Vector3::new(y[0], y[1], y[2]);
            let t_a = blast.arrival.at((g - blast.charge).norm());
            let away = (g - blast.charge).normalize();
            for j in 0..40 {
                // From just after the front has passed (the second derivation) into the
                // far decay (the first).
                let t = t_a + 5e-4 + 1e-3 * j as f64;
                let mode = m.mode_at(t, &y);
                let k = m.kinematics(&y);
                let Some(b) = m.decaying_blast_bounds_detail(t, &y, &k, &mode, f64::INFINITY) else { continue };
                if !b.certifiable {
                    continue;
                }
                certified += 1;
                if b.cert_force > b.force {
                    by_k += 1;
                }
                let d = m.sphere_distances(&y).unwrap();
                let reach = CERT_EPS * d.iter().cloned().fold(f64::INFINITY, f64::min);
                let mut worst: f64 = 0.0;
                for l in 0..60 {
                    let mut y2 = y;
                    // G moved by up to the reach (mostly away from the charge), the attitude
                    // turned by a little (spheres 0.1 reach aside at most), time on by 0-40 ms.
                    let u = l as f64 / 60.0;
                    let dir = (away * (1.0 - 0.4 * (l % 3) as f64) + Vector3::new((7.0 * u).sin(), (11.0 * u).cos(), 0.3) * (0.3 * (l % 2) as f64)).normalize();
                    let step = dir * (0.85 * reach);
                    y2[0] += step.x;
                    y2[1] += step.y;
                    y2[2] += step.z;
                    y2[6..10].copy_from_slice(&quaternion_from_euler(0.1 * reach * u, -0.1 * reach * u, 0.0));
                    let d2 = m.sphere_distances(&y2).unwrap();
                    assert!(d2.iter().zip(&d).all(|(a, c)| (a - c).abs() <= CERT_EPS * c), "the move stays within the certificate: {d:?} {d2:?}");
                    let t2 = t + 4e-2 * u;
                    let mode2 = m.mode_at(t2, &y2);
                    let b2 = m.decaying_blast_bounds_detail(t2, &y2, &m.kinematics(&y2), &mode2, f64::INFINITY).unwrap();
                    worst = worst.max(b2.force / b.cert_force).max(b2.plain_moment / b.cert_moment);
                }
                // (In fact they grow by far less than the derivation allows.)
                assert!(worst <= CERT_FACTOR && worst < 1.1, "t = {t}: bounds grew {worst}x");
            }
        }
        assert!(certified > 100 && by_k > 20, "only {certified} certifiable bounds, {by_k} of them by K");
    }

    #[test]
    fn decaying_quadratic_max_is_the_maximum() {
        for (r, a0, a1, a2) in [(250.0, 1.0, 0.0, 0.0), (250.0, 1.0, 900.0, 0.0), (300.0, 0.0, 5.0, 2e5), (1e3, 2.0, 1e4, 1e7), (10.0, 0.0, 0.0, 3.0)] {
            let bound = sphere::decaying_quadratic_max(r, a0, a1, a2);
            // Samples over u in [0, 20 / r], 1e-4 / r apart.
            let sampled = (0..200_000).map(|i| i as f64 * 1e-4 / r).map(|u| (-r * u).exp() * (a0 + a1 * u + a2 * u * u)).fold(0.0, f64::max);
            assert!(bound >= sampled * (1.0 - 1e-15) && bound <= sampled * (1.0 + 1e-7), "r {r}: {bound} vs sampled {sampled}");
        }
    }

    #[test]
    fn hover_is_equilibrium() {
        let p = Parameters { blast_enabled: false, ..Parameters::default() };
        let m = Model::new(&p);
        let y = initial_state(&p);
        let mut dy = [0.0; N];
        m.rhs(0.0, &y, &[4.905; 4], &Mode::default(), &mut dy);
        assert!(dy.iter().all(|v| v.abs() < 1e-14), "{dy:?}");
    }

    #[test]
    fn sphere_distances_are_those_of_the_kinematics_to_the_bit() {
        let p = Parameters { initial_roll: 0.3, initial_pitch: -0.7, initial_yaw: 2.1, ..Parameters::default() };
        let m = Model::new(&p);
        let mut y = initial_state(&p);
        // An unnormalised quaternion, as a stage state has.
        for v in &mut y[6..10] {
            *v *= 1.0 + 3e-9;
        }
        let direct = m.sphere_distances(&y).unwrap();
        let from_kinematics = m.sphere_distances_from(&m.kinematics(&y)).unwrap();
        assert_eq!(direct.map(f64::to_bits), from_kinematics.map(f64::to_bits));
        assert!(direct.iter().all(|d| (d - 5.0).abs() < 0.3), "{direct:?}");
    }

    #[test]
    fn motor_velocity_from_rotation() {
        let p = Parameters { blast_enabled: false, initial_r: 2.0, ..Parameters::default() };
        let m = Model::new(&p);
        let k = m.kinematics(&initial_state(&p));
        // yaw rate 2 rad/s: motor 1 at (a, a, 0) moves with w x r = (-2a, 2a, 0).
        let a = 0.2 * std::f64::consts::FRAC_1_SQRT_2;
        assert!((k.vel[1] - Vector3::new(-2.0 * a, 2.0 * a, 0.0)).norm() < 1e-15);
    }
}
