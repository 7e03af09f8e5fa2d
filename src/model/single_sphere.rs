//! The single-sphere scenario of the paper's section 3.3 (SPEC section 7): one free
//! sphere moving along the ray under the planar diffractive force and the drag of the
//! blast wind, loads evaluated at its initial position, no gravity. Used to compare
//! with the shock-tube experiment of Ritzel et al. (2018).

use super::blast::{DeweyParams, DEWEY_MACH_SPEED};
use super::integrator::{Method, Stepper, System};
use super::params::WindModel;
use super::sphere::{self, CentreBlast, Phase};

/// One shock-tube case.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SphereCase {
    pub mass: f64,
    pub radius: f64,
    /// Peak overpressure (Pa) and duration (s) of the constant blast model.
    pub ps: f64,
    pub tau: f64,
    /// Constant front speed (m/s).
    pub c: f64,
    /// Charge mass W (kg) and standoff d0 (m) for the wind's scaled distance.
    pub charge_mass: f64,
    pub standoff: f64,
    pub drag_coefficient: f64,
    pub air_density: f64,
    pub wind_model: WindModel,
}

impl SphereCase {
    /// The shock tube of the paper's section 7 with a sphere of Table 1.
    pub fn shock_tube(mass: f64, charge_mass: f64, standoff: f64, drag_coefficient: f64) -> SphereCase {
        SphereCase {
            mass,
            radius: 0.0715,
            ps: 125e3,
            tau: 6e-3,
            c: 343.0,
            charge_mass,
            standoff,
            drag_coefficient,
            air_density: 1.225,
            wind_model: WindModel::DeweyDecayed,
        }
    }
}

#[derive(Debug, Clone, Copy)]
pub struct SphereMode {
    phase: Phase,
    wind: bool,
}

struct OneSphere {
    case: SphereCase,
    blast: CentreBlast,
    dewey: DeweyParams,
    w13: f64,
    drag: f64,
}

impl OneSphere {
    fn wind(&self, t: f64) -> f64 {
        let t_scaled = self.case.c * (t - self.blast.ta) / self.w13;
        self.dewey.speed(self.case.wind_model, t_scaled)
    }
}

impl System<2> for OneSphere {
    type Mode = SphereMode;
    fn rhs(&self, t: f64, y: &[f64; 2], mode: &SphereMode, dy: &mut [f64; 2]) {
        let f = sphere::planar_force(self.case.radius, &self.blast, t, mode.phase);
        let w = if mode.wind { self.wind(t) } else { 0.0 };
        let v_rel = y[1] - w;
        dy[0] = y[1];
        dy[1] = (f - self.drag * v_rel.abs() * v_rel) / self.case.mass;
    }
    fn mode_at(&self, t: f64, _y: &[f64; 2]) -> SphereMode {
        SphereMode { phase: sphere::planar_phase(self.blast.s0(t), self.blast.kappa(self.case.radius)), wind: self.case.wind_model != WindModel::None && t >= self.blast.ta }
    }
    fn events(&self, t: f64, y: &[f64; 2], mode: &SphereMode, g: &mut [f64]) {
        let r_c = self.case.radius / self.case.c;
        g[0] = t - (self.blast.ta - r_c);
        g[1] = if self.case.wind_model != WindModel::None { t - self.blast.ta } else { f64::NAN };
        g[2] = t - (self.blast.ta + r_c);
        g[3] = if mode.wind && self.drag > 0.0 { y[1] - self.wind(t) } else { f64::NAN };
    }
    fn num_events(&self) -> usize {
        4
    }
    fn switch(&self, mode: &mut SphereMode, index: usize, direction: i8) {
        let up = direction > 0;
        match index {
            0 => mode.phase = if up { Phase::Inside } else { Phase::Ahead },
            1 => mode.wind = up,
            2 => mode.phase = if up { Phase::Passed } else { Phase::Inside },
            _ => {}
        }
    }
}

/// Displacement (m) of the sphere at each of `times` (s, ascending, >= 0); the front
/// touches the sphere's near side at t = 0.
pub fn displacement(case: &SphereCase, times: &[f64], rtol: f64) -> Vec<f64> {
    let w13 = case.charge_mass.cbrt();
    let sys = OneSphere {
        case: *case,
        blast: CentreBlast::new(case.ps, case.tau, case.c, case.radius / case.c),
        dewey: DeweyParams::at(case.standoff / w13),
        w13,
        drag: sphere::drag_factor(case.air_density, case.drag_coefficient, case.radius),
    };
    let mut st = Stepper::new(&sys, Method::Adaptive { rtol, atol: rtol * 1e-3, max_step: 1e-3 }, 0.0, [0.0, 0.0]);
    let mut out = Vec::with_capacity(times.len());
    for &t in times {
        while st.t1 < t {
            if st.step(&sys, f64::INFINITY).is_err() {
                out.push(f64::NAN);
                break;
            }
        }
        st.ensure_dense(&sys);
        out.push(st.state_at(t)[0]);
    }
    out.truncate(times.len());
    out
}

/// Peak wind (m/s) at the sphere in a case: Dewey's Vs at its scaled distance.
pub fn peak_wind(case: &SphereCase) -> f64 {
    DEWEY_MACH_SPEED * DeweyParams::at(case.standoff / case.charge_mass.cbrt()).vs
}
