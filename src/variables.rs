//! The one table of FMU variables (SPEC 8.2) and everything generated from it:
//! the model description ([`model_description`], committed as
//! `modelDescription/modelDescription.xml`), the documentation page
//! ([`documentation_html`]), the README's variable table
//! ([`readme_variable_table`]) and the value-reference lookup the FMI adapter uses
//! ([`by_value_reference`]).
//!
//! # Value references
//!
//! Value references are part of the FMU's interface. They are unique across all
//! types (not only within each FMI type space, which is all the standard asks), so
//! that a host keying variables by reference alone cannot confuse them, and grouped
//! by kind:
//!
//! | range | kind |
//! |---|---|
//! | 1-4 | Real inputs `thrust_1` .. `thrust_4` |
//! | 100-136 | Real outputs, in SPEC 8.2 order |
//! | 1000-1038 | Real parameters, in SPEC 8.2 order |
//! | 2000-2006 | Real calculated parameters |
//! | 3000 | Boolean parameter `blast_enabled` |
//! | 4000-4003 | Enumeration parameters (read and set with fmi2GetInteger / fmi2SetInteger) |
//!
//! A released value reference is never reused: a variable that is removed leaves a
//! hole, and a new variable takes the next free number of its group.
//!
//! Start values come from [`Parameters::default`] (and [`INPUT_START`] for the
//! inputs), so the model's defaults are the only place defaults are written.

use crate::model::params::HOVER_THRUST;
use crate::model::{
    BlastModel, Calculated, Outputs, Parameters, SolverKind, WaveGeometry, WindModel,
};
use fmu_build::{
    format_f64, BaseUnit, Causality, CoSimulation, DefaultExperiment, DisplayUnit,
    EnumerationItem, Initial, LogCategory, ModelDescription, ScalarVariable, SimpleType, Unit,
    Variability, VariableType,
};
use std::sync::OnceLock;

/// Start value of the four thrust inputs (N): hover, m g / 4, for the default vehicle.
pub const INPUT_START: [f64; 4] = [HOVER_THRUST; 4];

/// The committed model description; the binary checks the GUID passed to
/// fmi2Instantiate against the one in this file. `tests/model_description.rs`
/// guarantees that it equals [`model_description_xml`].
pub const MODEL_DESCRIPTION_XML: &str =
    include_str!("../modelDescription/modelDescription.xml");

/// Model name and model identifier.
pub const MODEL_NAME: &str = "QuadBlast";

/// The citation of the source model.
pub const CITATION: &str = "Kakavitsas, Willis, Maity, Wolek, \"Fast Estimation of the Diffractive Loads on a Quadrotor UAV Following an Explosive Blast\", Aerospace 2026, 13(7), 646";

/// An enumeration type of the model description; item values are 1, 2, 3, ... in
/// the order of `items`.
#[derive(Debug)]
pub struct EnumType {
    pub name: &'static str,
    pub description: &'static str,
    /// (item name, item description)
    pub items: &'static [(&'static str, &'static str)],
}

impl EnumType {
    /// The item name of an FMI enumeration value, if it is one.
    pub fn item_name(&self, value: i32) -> Option<&'static str> {
        usize::try_from(value)
            .ok()
            .and_then(|v| v.checked_sub(1))
            .and_then(|i| self.items.get(i))
            .map(|item| item.0)
    }

    /// "1 = Sadovskiy, 2 = Constant"
    pub fn items_text(&self) -> String {
        self.items
            .iter()
            .enumerate()
            .map(|(i, (name, _))| format!("{} = {name}", i + 1))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// How the adapter reads (and, where allowed, writes) a variable.
#[derive(Clone, Copy)]
pub enum Access {
    /// Real input: index into the thrust array.
    Input(usize),
    /// Real output, read from the model's outputs.
    Output(fn(&Outputs) -> f64),
    /// Real calculated parameter.
    Calculated(fn(&Calculated) -> f64),
    /// Real parameter (a field of [`Parameters`]).
    Real {
        get: fn(&Parameters) -> f64,
        set: fn(&mut Parameters, f64),
    },
    /// Boolean parameter.
    Boolean {
        get: fn(&Parameters) -> bool,
        set: fn(&mut Parameters, bool),
    },
    /// Enumeration parameter; `set` refuses (returns false) a value that is not an item.
    Enumeration {
        ty: &'static EnumType,
        get: fn(&Parameters) -> i32,
        set: fn(&mut Parameters, i32) -> bool,
    },
}

impl std::fmt::Debug for Access {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let s = match self {
            Access::Input(i) => return write!(f, "Input({i})"),
            Access::Output(_) => "Output",
            Access::Calculated(_) => "Calculated",
            Access::Real { .. } => "Real",
            Access::Boolean { .. } => "Boolean",
            Access::Enumeration { ty, .. } => return write!(f, "Enumeration({})", ty.name),
        };
        f.write_str(s)
    }
}

/// The FMI base type of a variable (which fmi2Get/fmi2Set family addresses it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Real,
    Boolean,
    /// Read and written through fmi2GetInteger / fmi2SetInteger.
    Enumeration,
}

impl Kind {
    pub fn name(self) -> &'static str {
        match self {
            Kind::Real => "Real",
            Kind::Boolean => "Boolean",
            Kind::Enumeration => "Enumeration",
        }
    }
}

/// One FMU variable.
#[derive(Debug)]
pub struct Var {
    /// SPEC 8.2 name (for parameters: the field name of [`Parameters`]).
    pub name: &'static str,
    pub vr: u32,
    pub causality: Causality,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    /// Inclusive bounds, only where the allowed range is closed at that end (SPEC 8.2).
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: &'static str,
    pub access: Access,
}

/// A start value for the documentation and the model description.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    Real(f64),
    Boolean(bool),
    Enumeration(i32),
}

impl Var {
    pub fn kind(&self) -> Kind {
        match self.access {
            Access::Boolean { .. } => Kind::Boolean,
            Access::Enumeration { .. } => Kind::Enumeration,
            _ => Kind::Real,
        }
    }

    /// fixed for parameters and calculated parameters, continuous for inputs and outputs.
    pub fn variability(&self) -> Variability {
        match self.causality {
            Causality::Input | Causality::Output => Variability::Continuous,
            _ => Variability::Fixed,
        }
    }

    /// The `initial` attribute written: exact for parameters, calculated for outputs
    /// and calculated parameters, none for inputs.
    pub fn initial(&self) -> Option<Initial> {
        match self.causality {
            Causality::Parameter => Some(Initial::Exact),
            Causality::Output | Causality::CalculatedParameter => Some(Initial::Calculated),
            _ => None,
        }
    }

    /// The start value (inputs and parameters; none for outputs and calculated parameters).
    pub fn start(&self) -> Option<Start> {
        let p = Parameters::default();
        match self.access {
            Access::Input(i) => Some(Start::Real(INPUT_START[i])),
            Access::Real { get, .. } => Some(Start::Real(get(&p))),
            Access::Boolean { get, .. } => Some(Start::Boolean(get(&p))),
            Access::Enumeration { get, .. } => Some(Start::Enumeration(get(&p))),
            Access::Output(_) | Access::Calculated(_) => None,
        }
    }

    /// The enumeration type, for enumeration variables.
    pub fn enum_type(&self) -> Option<&'static EnumType> {
        match self.access {
            Access::Enumeration { ty, .. } => Some(ty),
            _ => None,
        }
    }

    /// The FMI type as written in tables: "Real", "Boolean" or the enumeration's name.
    pub fn type_text(&self) -> &'static str {
        match self.access {
            Access::Enumeration { ty, .. } => ty.name,
            _ => self.kind().name(),
        }
    }

    /// The start value as text ("4.905", "true", "DeweyDecayed (3)"), or "" if none.
    pub fn start_text(&self) -> String {
        match (self.start(), self.enum_type()) {
            (Some(Start::Real(x)), _) => format_f64(x).unwrap_or_default(),
            (Some(Start::Boolean(b)), _) => b.to_string(),
            (Some(Start::Enumeration(v)), Some(ty)) => {
                format!("{} ({v})", ty.item_name(v).unwrap_or("?"))
            }
            _ => String::new(),
        }
    }

    /// The allowed range as text (parameters: from the model's validation; enumerations:
    /// their items), or "" where any value is accepted.
    pub fn range_text(&self) -> String {
        match self.access {
            Access::Real { .. } => Parameters::range_text(self.name).unwrap_or("").to_string(),
            Access::Enumeration { ty, .. } => ty.items_text(),
            _ => String::new(),
        }
    }

    /// "parameter", "output", ... as in the XML.
    pub fn causality_text(&self) -> &'static str {
        self.causality.as_str()
    }

    /// This variable as a model-description `<ScalarVariable>`.
    pub fn scalar_variable(&self) -> ScalarVariable {
        let ty = match (self.start(), self.enum_type()) {
            (Some(Start::Boolean(b)), _) => VariableType::Boolean { start: Some(b) },
            (Some(Start::Enumeration(v)), Some(ty)) => VariableType::Enumeration {
                declared_type: ty.name.to_string(),
                start: Some(v),
                min: None,
                max: None,
            },
            (start, _) => VariableType::Real {
                declared_type: None,
                unit: self.unit.map(str::to_string),
                display_unit: self.display_unit.map(str::to_string),
                start: match start {
                    Some(Start::Real(x)) => Some(x),
                    _ => None,
                },
                min: self.min,
                max: self.max,
                nominal: None,
            },
        };
        ScalarVariable {
            name: self.name.to_string(),
            value_reference: self.vr,
            description: self.description.to_string(),
            causality: self.causality,
            variability: self.variability(),
            initial: self.initial(),
            ty,
        }
    }
}

// ---------------------------------------------------------------------------
// Enumerations (FMI values 1, 2, 3 in the order of the Rust enums)
// ---------------------------------------------------------------------------

pub const BLAST_MODEL: EnumType = EnumType {
    name: "BlastModel",
    description: "Law for the peak overpressure and the positive-phase duration of the blast wave",
    items: &[
        ("Sadovskiy", "Sadovskiy's empirical law from charge mass and distance (paper eqs. 2-3)"),
        ("Constant", "Peak overpressure and duration given directly (constant_peak_overpressure, constant_duration)"),
    ],
};

pub const WAVE_GEOMETRY: EnumType = EnumType {
    name: "WaveGeometry",
    description: "Shape of the blast wave front over each sphere",
    items: &[
        ("Planar", "Planar convected wave at the overpressure, duration and front speed of the sphere's centre (closed form)"),
        ("Spherical", "Each surface point at its own distance from the charge (quadrature split at the front)"),
    ],
};

pub const WIND_MODEL: EnumType = EnumType {
    name: "WindModel",
    description: "Blast wind behind the front (Dewey's fits, paper eqs. 4, 7, 8)",
    items: &[
        ("None", "No blast wind"),
        ("Dewey", "Dewey's wind without the exp(-T) decay factor (paper eq. 4)"),
        ("DeweyDecayed", "Dewey's wind with the exp(-T) decay factor (paper eqs. 7-8)"),
    ],
};

pub const SOLVER_KIND: EnumType = EnumType {
    name: "SolverKind",
    description: "Internal integration method",
    items: &[
        ("Adaptive", "Error-controlled Dormand-Prince 8(5,3) with dense output and event location"),
        ("FixedStep", "The same 8th-order formula at the fixed step solver_step, no error control (real-time hosts)"),
    ],
};

fn blast_model_get(p: &Parameters) -> i32 {
    match p.blast_model {
        BlastModel::Sadovskiy => 1,
        BlastModel::Constant => 2,
    }
}
fn blast_model_set(p: &mut Parameters, v: i32) -> bool {
    p.blast_model = match v {
        1 => BlastModel::Sadovskiy,
        2 => BlastModel::Constant,
        _ => return false,
    };
    true
}
fn wave_geometry_get(p: &Parameters) -> i32 {
    match p.wave_geometry {
        WaveGeometry::Planar => 1,
        WaveGeometry::Spherical => 2,
    }
}
fn wave_geometry_set(p: &mut Parameters, v: i32) -> bool {
    p.wave_geometry = match v {
        1 => WaveGeometry::Planar,
        2 => WaveGeometry::Spherical,
        _ => return false,
    };
    true
}
fn wind_model_get(p: &Parameters) -> i32 {
    match p.wind_model {
        WindModel::None => 1,
        WindModel::Dewey => 2,
        WindModel::DeweyDecayed => 3,
    }
}
fn wind_model_set(p: &mut Parameters, v: i32) -> bool {
    p.wind_model = match v {
        1 => WindModel::None,
        2 => WindModel::Dewey,
        3 => WindModel::DeweyDecayed,
        _ => return false,
    };
    true
}
fn solver_get(p: &Parameters) -> i32 {
    match p.solver {
        SolverKind::Adaptive => 1,
        SolverKind::FixedStep => 2,
    }
}
fn solver_set(p: &mut Parameters, v: i32) -> bool {
    p.solver = match v {
        1 => SolverKind::Adaptive,
        2 => SolverKind::FixedStep,
        _ => return false,
    };
    true
}

// ---------------------------------------------------------------------------
// The table
// ---------------------------------------------------------------------------

macro_rules! input {
    ($name:literal, $vr:literal, $i:literal, $desc:literal) => {
        Var {
            name: $name,
            vr: $vr,
            causality: Causality::Input,
            unit: Some("N"),
            display_unit: None,
            min: None,
            max: None,
            description: $desc,
            access: Access::Input($i),
        }
    };
}

macro_rules! output {
    ($name:literal, $vr:literal, $unit:literal, $display:expr, |$o:ident| $get:expr, $desc:literal) => {
        Var {
            name: $name,
            vr: $vr,
            causality: Causality::Output,
            unit: Some($unit),
            display_unit: $display,
            min: None,
            max: None,
            description: $desc,
            access: Access::Output(|$o: &Outputs| $get),
        }
    };
}

macro_rules! param {
    ($field:ident, $vr:literal, $unit:expr, $display:expr, $min:expr, $max:expr, $desc:literal) => {
        Var {
            name: stringify!($field),
            vr: $vr,
            causality: Causality::Parameter,
            unit: $unit,
            display_unit: $display,
            min: $min,
            max: $max,
            description: $desc,
            access: Access::Real {
                get: |p: &Parameters| p.$field,
                set: |p: &mut Parameters, v: f64| p.$field = v,
            },
        }
    };
}

macro_rules! enum_param {
    ($field:ident, $vr:literal, $ty:expr, $get:expr, $set:expr, $desc:literal) => {
        Var {
            name: stringify!($field),
            vr: $vr,
            causality: Causality::Parameter,
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            description: $desc,
            access: Access::Enumeration { ty: &$ty, get: $get, set: $set },
        }
    };
}

macro_rules! calc {
    ($field:ident, $vr:literal, $unit:literal, $display:expr, $desc:literal) => {
        Var {
            name: stringify!($field),
            vr: $vr,
            causality: Causality::CalculatedParameter,
            unit: Some($unit),
            display_unit: $display,
            min: None,
            max: None,
            description: $desc,
            access: Access::Calculated(|c: &Calculated| c.$field),
        }
    };
}

const DEG: Option<&str> = Some("deg");
const DEG_S: Option<&str> = Some("deg/s");
const KPA: Option<&str> = Some("kPa");
const MS: Option<&str> = Some("ms");
const M: Option<&str> = Some("m");
const M_S: Option<&str> = Some("m/s");
const KG: Option<&str> = Some("kg");
const RAD: Option<&str> = Some("rad");
const RAD_S: Option<&str> = Some("rad/s");
const S: Option<&str> = Some("s");
const ONE: Option<&str> = Some("1");

const TABLE: &[Var] = &[
    // --- inputs (1-4) -------------------------------------------------------
    input!("thrust_1", 1, 0, "Thrust command of rotor 1 (front-right), acting along -z body (up); clamped to [0, max_thrust]"),
    input!("thrust_2", 2, 1, "Thrust command of rotor 2 (rear-left), acting along -z body (up); clamped to [0, max_thrust]"),
    input!("thrust_3", 3, 2, "Thrust command of rotor 3 (front-left), acting along -z body (up); clamped to [0, max_thrust]"),
    input!("thrust_4", 4, 3, "Thrust command of rotor 4 (rear-right), acting along -z body (up); clamped to [0, max_thrust]"),
    // --- outputs (100-136) --------------------------------------------------
    output!("x", 100, "m", None, |o| o.x, "Position of the centre of mass G, inertial North-East-Down frame, x (north)"),
    output!("y", 101, "m", None, |o| o.y, "Position of the centre of mass G, inertial North-East-Down frame, y (east)"),
    output!("z", 102, "m", None, |o| o.z, "Position of the centre of mass G, inertial North-East-Down frame, z (down: negative is above the origin)"),
    output!("vx", 103, "m/s", None, |o| o.vx, "Velocity of G in the inertial frame, x (north)"),
    output!("vy", 104, "m/s", None, |o| o.vy, "Velocity of G in the inertial frame, y (east)"),
    output!("vz", 105, "m/s", None, |o| o.vz, "Velocity of G in the inertial frame, z (down)"),
    output!("roll", 106, "rad", DEG, |o| o.roll, "Roll angle of the 3-2-1 (yaw-pitch-roll) Euler sequence of the body attitude, rotation about body x"),
    output!("pitch", 107, "rad", DEG, |o| o.pitch, "Pitch angle of the 3-2-1 Euler sequence of the body attitude, rotation about the intermediate y axis (positive nose up)"),
    output!("yaw", 108, "rad", DEG, |o| o.yaw, "Yaw (heading) angle of the 3-2-1 Euler sequence of the body attitude, rotation about inertial z (positive from north towards east)"),
    output!("p", 109, "rad/s", DEG_S, |o| o.p, "Angular velocity of the body about body x (roll rate)"),
    output!("q", 110, "rad/s", DEG_S, |o| o.q, "Angular velocity of the body about body y (pitch rate)"),
    output!("r", 111, "rad/s", DEG_S, |o| o.r, "Angular velocity of the body about body z (yaw rate)"),
    output!("qw", 112, "1", None, |o| o.qw, "Scalar part of the unit quaternion (Hamilton) of the body-to-inertial rotation"),
    output!("qx", 113, "1", None, |o| o.qx, "x component of the unit quaternion (Hamilton) of the body-to-inertial rotation"),
    output!("qy", 114, "1", None, |o| o.qy, "y component of the unit quaternion (Hamilton) of the body-to-inertial rotation"),
    output!("qz", 115, "1", None, |o| o.qz, "z component of the unit quaternion (Hamilton) of the body-to-inertial rotation"),
    output!("blast_force_x", 116, "N", None, |o| o.blast_force[0], "Diffractive blast force summed over all five spheres, inertial x"),
    output!("blast_force_y", 117, "N", None, |o| o.blast_force[1], "Diffractive blast force summed over all five spheres, inertial y"),
    output!("blast_force_z", 118, "N", None, |o| o.blast_force[2], "Diffractive blast force summed over all five spheres, inertial z"),
    output!("blast_moment_x", 119, "N.m", None, |o| o.blast_moment[0], "Moment of the diffractive blast forces about G, body x"),
    output!("blast_moment_y", 120, "N.m", None, |o| o.blast_moment[1], "Moment of the diffractive blast forces about G, body y"),
    output!("blast_moment_z", 121, "N.m", None, |o| o.blast_moment[2], "Moment of the diffractive blast forces about G, body z"),
    output!("drag_force_x", 122, "N", None, |o| o.drag_force[0], "Drag force of the air flow relative to the spheres (blast wind included), summed over all spheres, inertial x"),
    output!("drag_force_y", 123, "N", None, |o| o.drag_force[1], "Drag force of the air flow relative to the spheres (blast wind included), summed over all spheres, inertial y"),
    output!("drag_force_z", 124, "N", None, |o| o.drag_force[2], "Drag force of the air flow relative to the spheres (blast wind included), summed over all spheres, inertial z"),
    output!("drag_moment_x", 125, "N.m", None, |o| o.drag_moment[0], "Moment of the drag forces about G, body x"),
    output!("drag_moment_y", 126, "N.m", None, |o| o.drag_moment[1], "Moment of the drag forces about G, body y"),
    output!("drag_moment_z", 127, "N.m", None, |o| o.drag_moment[2], "Moment of the drag forces about G, body z"),
    output!("blast_impulse_x", 128, "N.s", None, |o| o.blast_impulse[0], "Time integral of the total diffractive blast force since the start time, inertial x"),
    output!("blast_impulse_y", 129, "N.s", None, |o| o.blast_impulse[1], "Time integral of the total diffractive blast force since the start time, inertial y"),
    output!("blast_impulse_z", 130, "N.s", None, |o| o.blast_impulse[2], "Time integral of the total diffractive blast force since the start time, inertial z"),
    output!("peak_blast_force", 131, "N", None, |o| o.peak_blast_force, "Running maximum since the start time of the magnitude of the total diffractive blast force"),
    output!("peak_blast_moment", 132, "N.m", None, |o| o.peak_blast_moment, "Running maximum since the start time of the magnitude of the blast moment about G"),
    output!("overpressure", 133, "Pa", KPA, |o| o.overpressure, "Free-field overpressure (Friedlander waveform) at the current position of G; 0 before the front arrives, negative in the suction phase"),
    output!("wind_x", 134, "m/s", None, |o| o.wind[0], "Free-field blast wind velocity at G (along the ray away from the charge), inertial x"),
    output!("wind_y", 135, "m/s", None, |o| o.wind[1], "Free-field blast wind velocity at G (along the ray away from the charge), inertial y"),
    output!("wind_z", 136, "m/s", None, |o| o.wind[2], "Free-field blast wind velocity at G (along the ray away from the charge), inertial z"),
    // --- parameters: Real 1000-1038, Boolean 3000, Enumeration 4000-4003 (SPEC 8.2 order)
    Var {
        name: "blast_enabled",
        vr: 3000,
        causality: Causality::Parameter,
        unit: None,
        display_unit: None,
        min: None,
        max: None,
        description: "Whether the blast acts at all; false removes the blast loads and the blast wind (thrust, gravity and drag in still air remain)",
        access: Access::Boolean {
            get: |p: &Parameters| p.blast_enabled,
            set: |p: &mut Parameters, v: bool| p.blast_enabled = v,
        },
    },
    param!(charge_mass, 1000, KG, None, None, Some(1e7), "Charge mass W in kg of TNT equivalent"),
    param!(blast_x, 1001, M, None, None, None, "Charge position, inertial x (north)"),
    param!(blast_y, 1002, M, None, None, None, "Charge position, inertial y (east)"),
    param!(blast_z, 1003, M, None, None, None, "Charge position, inertial z (down)"),
    param!(detonation_time, 1004, S, None, None, None, "Simulation time t_det of the detonation; any time is allowed (the blast may hit a vehicle that has flown for minutes)"),
    enum_param!(blast_model, 4000, BLAST_MODEL, blast_model_get, blast_model_set, "Law for the peak overpressure Ps and positive-phase duration tau: Sadovskiy (from W and distance) or Constant"),
    param!(overpressure_scale, 1005, ONE, None, None, None, "Factor k_P on Sadovskiy's peak overpressure (e.g. 2 for a reflection from the ground)"),
    param!(duration_coefficient, 1006, None, None, None, None, "Factor k_tau in Sadovskiy's positive-phase duration tau = k_tau W^(1/6) sqrt(d) ms (W in kg, d in m)"),
    param!(constant_peak_overpressure, 1007, Some("Pa"), KPA, Some(0.0), None, "Peak overpressure Ps of the Constant blast model"),
    param!(constant_duration, 1008, S, MS, None, None, "Positive-phase duration tau of the Constant blast model"),
    param!(front_speed_coefficient, 1009, M_S, None, Some(0.0), None, "a_c in the front speed c(x) = a_c x^b_c + c_inf (x in m, the distance from the charge); 0 gives the constant speed c_inf"),
    param!(front_speed_exponent, 1010, ONE, None, None, None, "Exponent b_c in the front speed c(x) = a_c x^b_c + c_inf; must be negative"),
    param!(sound_speed, 1011, M_S, None, None, None, "c_inf: the front speed far from the charge and the sound speed of the scaled time in the wind law"),
    enum_param!(wave_geometry, 4001, WAVE_GEOMETRY, wave_geometry_get, wave_geometry_set, "Shape of the wave front over each sphere: Planar (closed form, default) or Spherical"),
    enum_param!(wind_model, 4002, WIND_MODEL, wind_model_get, wind_model_set, "Blast wind behind the front: None, Dewey (eq. 4) or DeweyDecayed (eqs. 7-8)"),
    param!(body_radius, 1012, M, None, None, None, "Radius R_b of the body sphere, centred at G"),
    param!(motor_radius, 1013, M, None, None, None, "Radius R_m of each of the four motor spheres"),
    param!(arm_length, 1014, M, None, Some(0.0), None, "Arm length L from the body sphere's surface to a motor centre (motor centres lie R_b + L from G)"),
    param!(body_mass, 1015, KG, None, None, None, "Mass m_b of the body sphere"),
    param!(motor_mass, 1016, KG, None, None, None, "Mass m_m of each motor (a point mass at the motor centre for the inertia)"),
    param!(arm_mass, 1017, KG, None, None, None, "Mass m_a of each arm (a thin rod from the body surface to the motor centre)"),
    param!(yaw_moment_coefficient, 1018, M, None, None, None, "k_yaw: yaw reaction moment k_yaw (T_1 + T_2 - T_3 - T_4) about body z (rotors 1 and 2 turn counter-clockwise seen from above)"),
    param!(max_thrust, 1019, Some("N"), None, Some(0.0), None, "Upper limit T_max of each thrust command"),
    param!(air_density, 1020, Some("kg/m3"), None, Some(0.0), None, "Air density rho of the drag force; 0 removes all drag"),
    param!(body_drag_coefficient, 1021, ONE, None, Some(0.0), None, "Drag coefficient C_D of the body sphere"),
    param!(motor_drag_coefficient, 1022, ONE, None, Some(0.0), None, "Drag coefficient C_D of each motor sphere"),
    param!(gravity, 1023, Some("m/s2"), None, Some(0.0), None, "Gravitational acceleration g, along inertial +z (down)"),
    param!(initial_x, 1024, M, None, None, None, "Initial position of G, inertial x (north)"),
    param!(initial_y, 1025, M, None, None, None, "Initial position of G, inertial y (east)"),
    param!(initial_z, 1026, M, None, None, None, "Initial position of G, inertial z (down); the default puts the vehicle 5 m from the charge, above and to the side of it"),
    param!(initial_vx, 1027, M_S, None, None, None, "Initial velocity of G, inertial x (north)"),
    param!(initial_vy, 1028, M_S, None, None, None, "Initial velocity of G, inertial y (east)"),
    param!(initial_vz, 1029, M_S, None, None, None, "Initial velocity of G, inertial z (down)"),
    param!(initial_roll, 1030, RAD, DEG, None, None, "Initial roll angle of the 3-2-1 Euler sequence"),
    param!(initial_pitch, 1031, RAD, DEG, None, None, "Initial pitch angle of the 3-2-1 Euler sequence"),
    param!(initial_yaw, 1032, RAD, DEG, None, None, "Initial yaw angle of the 3-2-1 Euler sequence"),
    param!(initial_p, 1033, RAD_S, DEG_S, None, None, "Initial angular velocity about body x"),
    param!(initial_q, 1034, RAD_S, DEG_S, None, None, "Initial angular velocity about body y"),
    param!(initial_r, 1035, RAD_S, DEG_S, None, None, "Initial angular velocity about body z"),
    enum_param!(solver, 4003, SOLVER_KIND, solver_get, solver_set, "Internal integrator: Adaptive (error-controlled, default) or FixedStep (step solver_step)"),
    param!(solver_tolerance, 1036, ONE, None, Some(1e-14), Some(1e-3), "Relative tolerance of the Adaptive solver; a tolerance defined in fmi2SetupExperiment overrides it"),
    param!(solver_max_step, 1037, S, None, None, None, "Largest internal step of the Adaptive solver"),
    param!(solver_step, 1038, S, None, Some(1e-8), Some(1e-2), "Internal step of the FixedStep solver"),
    // --- calculated parameters (2000-2006) ----------------------------------
    calc!(mass, 2000, "kg", None, "Total mass m = m_b + 4 m_m + 4 m_a"),
    calc!(inertia_xx, 2001, "kg.m2", None, "Moment of inertia about body x (the body axes are principal axes)"),
    calc!(inertia_yy, 2002, "kg.m2", None, "Moment of inertia about body y"),
    calc!(inertia_zz, 2003, "kg.m2", None, "Moment of inertia about body z"),
    calc!(standoff, 2004, "m", None, "Initial distance from G to the charge"),
    calc!(scaled_distance, 2005, "m/kg^(1/3)", None, "Scaled distance S = standoff / W^(1/3) (Hopkinson-Cranz)"),
    calc!(arrival_time, 2006, "s", MS, "Absolute time at which the free-field front reaches G's initial position (detonation_time included)"),
];

/// Every FMU variable, in model-description order: inputs, outputs, parameters (SPEC
/// 8.2 order), calculated parameters.
pub static VARIABLES: &[Var] = TABLE;

// Direct-index lookup tables, built at compile time: for each value-reference group,
// the index into TABLE of the variable with reference base + i (u8::MAX: none).
const GROUP_LEN: usize = 100;
const NONE: u8 = u8::MAX;

const fn build_index(base: u32) -> [u8; GROUP_LEN] {
    let mut out = [NONE; GROUP_LEN];
    let mut i = 0;
    while i < TABLE.len() {
        let vr = TABLE[i].vr;
        if vr >= base && vr < base + GROUP_LEN as u32 {
            // A duplicate reference would be caught by the tests; keep the first.
            if out[(vr - base) as usize] == NONE {
                out[(vr - base) as usize] = i as u8;
            }
        }
        i += 1;
    }
    out
}

const _: () = assert!(TABLE.len() < NONE as usize);

static INDEX_0: [u8; GROUP_LEN] = build_index(0);
static INDEX_100: [u8; GROUP_LEN] = build_index(100);
static INDEX_1000: [u8; GROUP_LEN] = build_index(1000);
static INDEX_2000: [u8; GROUP_LEN] = build_index(2000);
static INDEX_3000: [u8; GROUP_LEN] = build_index(3000);
static INDEX_4000: [u8; GROUP_LEN] = build_index(4000);

/// The variable with value reference `vr`, of any type (references are unique across
/// types in QuadBlast). Constant time.
pub fn by_value_reference(vr: u32) -> Option<&'static Var> {
    let (index, base): (&[u8; GROUP_LEN], u32) = match vr {
        0..=99 => (&INDEX_0, 0),
        100..=199 => (&INDEX_100, 100),
        1000..=1099 => (&INDEX_1000, 1000),
        2000..=2099 => (&INDEX_2000, 2000),
        3000..=3099 => (&INDEX_3000, 3000),
        4000..=4099 => (&INDEX_4000, 4000),
        _ => return None,
    };
    match index[(vr - base) as usize] {
        NONE => None,
        i => VARIABLES.get(usize::from(i)),
    }
}

/// The variable called `name`.
pub fn by_name(name: &str) -> Option<&'static Var> {
    VARIABLES.iter().find(|v| v.name == name)
}

// ---------------------------------------------------------------------------
// Log categories
// ---------------------------------------------------------------------------

/// The log categories of the model description, (name, description). The adapter's
/// `Category` enum refers to these by index.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logEvents", "Life-cycle events: instantiation, initialization, termination, reset, FMU state get/set/serialize"),
    ("logStatusWarning", "Warnings, e.g. a scenario outside the validity ranges of the fitted blast laws (reported once per instance)"),
    ("logStatusDiscard", "Requests answered with fmi2Discard (status queries QuadBlast does not provide); always logged"),
    ("logStatusError", "Errors: illegal call sequences, invalid arguments, refused parameters, failed steps; always logged"),
    ("logStatusFatal", "Internal errors (a caught panic): the instance cannot be used any more; always logged"),
    ("logAll", "All categories above"),
];

// ---------------------------------------------------------------------------
// Units
// ---------------------------------------------------------------------------

const DEG_PER_RAD: f64 = 180.0 / std::f64::consts::PI;

fn base(kg: i32, m: i32, s: i32, rad: i32) -> Option<BaseUnit> {
    Some(BaseUnit { kg, m, s, rad, ..BaseUnit::default() })
}

fn display(name: &str, factor: f64) -> DisplayUnit {
    DisplayUnit { name: name.to_string(), factor, offset: 0.0 }
}

/// Every unit the table may use, with its SI exponents and display units.
fn all_units() -> Vec<Unit> {
    let unit = |name: &str, base_unit: Option<BaseUnit>, display_units: Vec<DisplayUnit>| Unit {
        name: name.to_string(),
        base_unit,
        display_units,
    };
    vec![
        unit("1", base(0, 0, 0, 0), vec![]),
        unit("m", base(0, 1, 0, 0), vec![]),
        unit("m/s", base(0, 1, -1, 0), vec![display("km/h", 3.6)]),
        unit("m/s2", base(0, 1, -2, 0), vec![]),
        unit("s", base(0, 0, 1, 0), vec![display("ms", 1000.0)]),
        unit("kg", base(1, 0, 0, 0), vec![]),
        unit("kg.m2", base(1, 2, 0, 0), vec![]),
        unit("kg/m3", base(1, -3, 0, 0), vec![]),
        unit("rad", base(0, 0, 0, 1), vec![display("deg", DEG_PER_RAD)]),
        unit("rad/s", base(0, 0, -1, 1), vec![display("deg/s", DEG_PER_RAD)]),
        unit("N", base(1, 1, -2, 0), vec![]),
        unit("N.m", base(1, 2, -2, 0), vec![]),
        unit("N.s", base(1, 1, -1, 0), vec![]),
        unit("Pa", base(1, -1, -2, 0), vec![display("kPa", 1e-3)]),
        // kg^(-1/3) has no integer SI exponents, so no BaseUnit.
        unit("m/kg^(1/3)", None, vec![]),
    ]
}

fn used_units() -> Vec<Unit> {
    all_units()
        .into_iter()
        .filter(|u| VARIABLES.iter().any(|v| v.unit == Some(u.name.as_str())))
        .collect()
}

fn enum_types() -> [&'static EnumType; 4] {
    [&BLAST_MODEL, &WAVE_GEOMETRY, &WIND_MODEL, &SOLVER_KIND]
}

// ---------------------------------------------------------------------------
// Model description
// ---------------------------------------------------------------------------

/// Default experiment (SPEC 8.1): start 0, stop 0.09 s, step 1e-4 s, no tolerance.
pub const DEFAULT_START_TIME: f64 = 0.0;
pub const DEFAULT_STOP_TIME: f64 = 0.09;
pub const DEFAULT_STEP_SIZE: f64 = 1e-4;

/// The model description, with the content GUID (SPEC 8.1).
pub fn model_description() -> ModelDescription {
    let version = env!("CARGO_PKG_VERSION");
    ModelDescription {
        model_name: MODEL_NAME.to_string(),
        guid: String::new(),
        description: format!(
            "Quadrotor UAV hit by an explosive blast: diffractive loads on a five-sphere vehicle and its rigid-body motion, after {CITATION}"
        ),
        author: String::new(),
        version: version.to_string(),
        copyright: String::new(),
        license: "MIT".to_string(),
        generation_tool: format!("QuadBlast {version} (fmu-build)"),
        variable_naming_convention: "flat".to_string(),
        co_simulation: CoSimulation {
            model_identifier: MODEL_NAME.to_string(),
            needs_execution_tool: false,
            can_handle_variable_communication_step_size: true,
            can_interpolate_inputs: false,
            max_output_derivative_order: 0,
            can_run_asynchronuously: false,
            can_be_instantiated_only_once_per_process: false,
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivative: false,
        },
        unit_definitions: used_units(),
        type_definitions: enum_types()
            .iter()
            .map(|t| SimpleType::Enumeration {
                name: t.name.to_string(),
                description: t.description.to_string(),
                items: t
                    .items
                    .iter()
                    .map(|(name, description)| EnumerationItem {
                        name: name.to_string(),
                        description: description.to_string(),
                    })
                    .collect(),
            })
            .collect(),
        log_categories: LOG_CATEGORIES
            .iter()
            .map(|(name, description)| LogCategory {
                name: name.to_string(),
                description: description.to_string(),
            })
            .collect(),
        default_experiment: Some(DefaultExperiment {
            start_time: Some(DEFAULT_START_TIME),
            stop_time: Some(DEFAULT_STOP_TIME),
            tolerance: None,
            step_size: Some(DEFAULT_STEP_SIZE),
        }),
        variables: VARIABLES.iter().map(Var::scalar_variable).collect(),
    }
    .with_content_guid()
}

/// The generated `modelDescription.xml` (what must be committed).
pub fn model_description_xml() -> String {
    model_description().to_xml()
}

/// The GUID of the committed model description (the binary's GUID), as a static string.
pub fn guid_str() -> &'static str {
    static GUID: OnceLock<String> = OnceLock::new();
    GUID.get_or_init(|| fmu_build::parse_guid(MODEL_DESCRIPTION_XML).unwrap_or_default())
}

/// The GUID of the committed model description (the binary's GUID).
pub fn guid() -> String {
    guid_str().to_string()
}

// ---------------------------------------------------------------------------
// Documentation
// ---------------------------------------------------------------------------

/// HTML text and attributes take the same escapes as XML attributes.
fn html_escape(text: &str) -> String {
    fmu_build::escape_attr(text)
}

fn unit_text(v: &Var) -> String {
    match (v.unit, v.display_unit) {
        (Some(u), Some(d)) => format!("{u} (display {d})"),
        (Some(u), None) => u.to_string(),
        _ => String::new(),
    }
}

fn of_causality(c: Causality) -> impl Iterator<Item = &'static Var> {
    VARIABLES.iter().filter(move |v| v.causality == c)
}

fn html_table(out: &mut String, header: &[&str], rows: Vec<Vec<String>>) {
    out.push_str("<table>\n<thead><tr>");
    for h in header {
        out.push_str(&format!("<th>{}</th>", html_escape(h)));
    }
    out.push_str("</tr></thead>\n<tbody>\n");
    for row in rows {
        out.push_str("<tr>");
        for (i, cell) in row.iter().enumerate() {
            if i == 0 {
                out.push_str(&format!("<td><code>{}</code></td>", html_escape(cell)));
            } else {
                out.push_str(&format!("<td>{}</td>", html_escape(cell)));
            }
        }
        out.push_str("</tr>\n");
    }
    out.push_str("</tbody>\n</table>\n");
}

fn variable_rows(c: Causality, with_start: bool, with_range: bool) -> Vec<Vec<String>> {
    of_causality(c)
        .map(|v| {
            let mut row = vec![v.name.to_string(), v.vr.to_string(), v.type_text().to_string(), unit_text(v)];
            if with_start {
                row.push(v.start_text());
            }
            if with_range {
                row.push(v.range_text());
            }
            row.push(v.description.to_string());
            row
        })
        .collect()
}

/// The rows of the invalid-parameter table: (parameter, refused values).
pub fn refused_parameter_rows() -> Vec<(String, String)> {
    let mut rows: Vec<(String, String)> = Parameters::checked_names()
        .into_iter()
        .map(|name| {
            let allowed = Parameters::range_text(name).unwrap_or("");
            (name.to_string(), format!("anything outside {allowed}, NaN, +-Inf"))
        })
        .collect();
    for v in VARIABLES.iter().filter(|v| v.kind() == Kind::Enumeration) {
        if let Some(ty) = v.enum_type() {
            rows.push((
                v.name.to_string(),
                format!("any integer other than {} (refused already by fmi2SetInteger)", ty.items_text()),
            ));
        }
    }
    rows.push((
        "initial position, blast position, radii".to_string(),
        "any sphere whose surface reaches the charge (centre distance d <= R): the charge is a point outside the vehicle".to_string(),
    ));
    rows
}

/// The FMU's `documentation/index.html`: a complete standalone page.
pub fn documentation_html() -> String {
    let md = model_description();
    let mut h = String::new();
    h.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    h.push_str("<title>QuadBlast FMU</title>\n<style>\n");
    h.push_str("body{font-family:system-ui,sans-serif;max-width:70em;margin:2em auto;padding:0 1em;line-height:1.45;color:#222}\n");
    h.push_str("table{border-collapse:collapse;margin:1em 0;font-size:0.92em}\n");
    h.push_str("th,td{border:1px solid #bbb;padding:0.25em 0.5em;vertical-align:top;text-align:left}\n");
    h.push_str("th{background:#eee}\ncode{font-family:ui-monospace,monospace}\n");
    h.push_str("</style>\n</head>\n<body>\n");
    h.push_str("<h1>QuadBlast</h1>\n");
    h.push_str(&format!(
        "<p>FMI 2.0 Co-Simulation FMU, version {}, GUID <code>{}</code>.</p>\n",
        html_escape(&md.version),
        html_escape(&md.guid)
    ));

    h.push_str("<h2>What the model is</h2>\n");
    h.push_str(&format!(
        "<p>A quadrotor UAV hit by the blast wave of an explosive charge, after {}. \
The vehicle is five spheres: a body sphere at the centre of mass G and four motor spheres at the ends of the arms (rotor 1 front-right, 2 rear-left, 3 front-left, 4 rear-right); the arms carry mass but no load. \
The blast is a point charge of W kg TNT: its peak overpressure and positive-phase duration follow Sadovskiy's law (or are given directly), the pressure history is the Friedlander waveform, \
the front travels at the distance-dependent speed c(x) = a_c x^b_c + c_inf, and the blast wind behind the front follows Dewey's fits. \
On each sphere the FMU integrates the diffractive pressure load of the convected wave in closed form (planar front) or by quadrature (spherical front), adds the drag of the air flow relative to the sphere, \
and integrates the six-degree-of-freedom rigid-body motion with its own error-controlled integrator, independent of the host's communication step. \
Every sphere's loads are evaluated at its current position, so the arrival order across the vehicle follows from the geometry while it moves and rotates.</p>\n",
        html_escape(CITATION)
    ));
    h.push_str("<p>Frames: inertial North-East-Down (gravity along +z), body x forward, y right, z down. Attitude: the unit quaternion of the body-to-inertial rotation (Hamilton convention) and its 3-2-1 Euler angles. SI units throughout (display units: kPa, deg, deg/s, ms).</p>\n");
    h.push_str(&format!(
        "<p>Default experiment: start {} s, stop {} s, communication step {} s (the internal integrator is independent of the step). The default scenario is the paper's sensitivity case: W = 10 kg at the origin, the vehicle hovering 5 m away, above and to the side of the charge.</p>\n",
        DEFAULT_START_TIME, DEFAULT_STOP_TIME, DEFAULT_STEP_SIZE
    ));

    h.push_str("<h2>The default scenario</h2>\n");
    h.push_str(&default_scenario_figure());
    let header_io = ["name", "value reference", "type", "unit", "start", "description"];
    h.push_str("<h2>Inputs</h2>\n");
    h.push_str("<p>Thrust commands, continuous, clamped to [0, max_thrust] inside the FMU. The start value is hover thrust for the default vehicle (m g / 4); a host that changes masses or g sets its own thrusts.</p>\n");
    html_table(&mut h, &header_io, variable_rows(Causality::Input, true, false));

    h.push_str("<h2>Outputs</h2>\n");
    h.push_str("<p>All outputs are continuous, have no direct feedthrough from the inputs (dependencies=\"\") and can be read from initialization mode on.</p>\n");
    html_table(
        &mut h,
        &["name", "value reference", "type", "unit", "description"],
        variable_rows(Causality::Output, false, false),
    );

    h.push_str("<h2>Parameters</h2>\n");
    h.push_str("<p>All parameters have variability fixed: set them after fmi2Instantiate and before fmi2ExitInitializationMode. Ranges are checked at fmi2ExitInitializationMode.</p>\n");
    html_table(
        &mut h,
        &["name", "value reference", "type", "unit", "start", "allowed", "description"],
        variable_rows(Causality::Parameter, true, true),
    );

    h.push_str("<h2>Calculated parameters</h2>\n");
    html_table(
        &mut h,
        &["name", "value reference", "type", "unit", "description"],
        variable_rows(Causality::CalculatedParameter, false, false),
    );

    h.push_str("<h2>Enumerations</h2>\n");
    let mut rows = Vec::new();
    for t in enum_types() {
        for (i, (name, description)) in t.items.iter().enumerate() {
            rows.push(vec![t.name.to_string(), (i + 1).to_string(), name.to_string(), description.to_string()]);
        }
    }
    html_table(&mut h, &["type", "value", "item", "description"], rows);

    h.push_str("<h2>Validity ranges</h2>\n");
    h.push_str("<p>Outside these ranges the model still runs (by extrapolation) and says so once per instance through the FMI logger (category logStatusWarning), naming the quantity, its value and the range:</p>\n<ul>\n");
    h.push_str("<li>Sadovskiy's overpressure and duration law: scaled distance S = d / W^(1/3) in [1, 15] m/kg^(1/3);</li>\n");
    h.push_str("<li>Dewey's blast-wind fits: S in [3.37, 8.76] m/kg^(1/3) (below S0 = 1.983489191 each fit parameter follows its tangent line);</li>\n");
    h.push_str("<li>a constant drag coefficient: wind below Mach 1.</li>\n</ul>\n");
    h.push_str("<p>The default scenario (S = 2.32) lies outside the Dewey range with wind above Mach 1 and logs its warning.</p>\n");

    h.push_str("<h2>Refused parameter values</h2>\n");
    h.push_str("<p>fmi2ExitInitializationMode answers fmi2Error, with a message naming the variable, its value and the allowed range, for:</p>\n");
    html_table(
        &mut h,
        &["parameter", "refused"],
        refused_parameter_rows().into_iter().map(|(a, b)| vec![a, b]).collect(),
    );
    h.push_str("<p>If a sphere reaches the charge during the run, or the state stops being finite, fmi2DoStep answers fmi2Error with a message, and fmi2GetRealStatus(fmi2LastSuccessfulTime) gives the last good time.</p>\n");

    h.push_str("<h2>FMI capabilities and behaviour</h2>\n<ul>\n");
    h.push_str("<li>FMI 2.0 Co-Simulation; any number of instances, in any threads; no global mutable state.</li>\n");
    h.push_str("<li>canHandleVariableCommunicationStepSize: any step 0 &lt; h &lt;= 1000 s (1e-13 included) ends exactly at t + h (longer intervals are split by the host); the communication point is accepted within 1e-9 max(1, |t|) of the FMU's time; a step may overshoot a defined stop time by the same tolerance and then ends at the stop time.</li>\n");
    h.push_str("<li>canGetAndSetFMUstate, canSerializeFMUstate: restoring a state continues bit for bit like the uninterrupted run; serialized states are little-endian, carry a magic, a format version and the GUID, and are validated on load. A state may be restored into another instance of the same FMU.</li>\n");
    h.push_str("<li>canNotUseMemoryManagementFunctions: the host's allocateMemory/freeMemory callbacks are not used (they may be NULL).</li>\n");
    h.push_str("<li>canInterpolateInputs false, maxOutputDerivativeOrder 0, providesDirectionalDerivative false: fmi2SetRealInputDerivatives, fmi2GetRealOutputDerivatives, fmi2GetDirectionalDerivative and fmi2CancelStep answer fmi2Error.</li>\n");
    h.push_str("<li>fmi2GetRealStatus(fmi2LastSuccessfulTime) and fmi2GetBooleanStatus(fmi2Terminated) (always false: the model never asks to stop) are provided; other status queries answer fmi2Discard.</li>\n");
    h.push_str("<li>A call in the wrong state logs \"Illegal call sequence\" and answers fmi2Error without changing anything; so do invalid arguments (NULL pointers, unknown or wrong-type value references, setting an output or a fixed parameter after initialization). Refused parameters and failed steps put the instance in state error, from which fmi2Reset or fmi2SetFMUstate recover.</li>\n");
    h.push_str("<li>Messages are formatted by the FMU; '%' and '#' are escaped as '%%' and '##' for the host's printf-like logger. Errors are always logged, other messages per fmi2SetDebugLogging.</li>\n</ul>\n");
    h.push_str("<h3>Log categories</h3>\n");
    html_table(
        &mut h,
        &["category", "description"],
        LOG_CATEGORIES.iter().map(|(n, d)| vec![n.to_string(), d.to_string()]).collect(),
    );
    h.push_str("<h3>Value references</h3>\n");
    h.push_str("<p>Unique across all types and never reused once released: 1-4 Real inputs, 100-136 Real outputs, 1000-1038 Real parameters, 2000-2006 calculated parameters, 3000 Boolean parameter, 4000-4003 enumeration parameters (fmi2GetInteger / fmi2SetInteger).</p>\n");
    h.push_str("</body>\n</html>\n");
    h
}

// ---------------------------------------------------------------------------
// The documentation's figure: the default experiment, run by the model crate
// ---------------------------------------------------------------------------

/// One panel of the documentation figure: title, y-axis label, series (label, colour, values).
struct Panel {
    title: &'static str,
    ylabel: &'static str,
    series: Vec<(&'static str, &'static str, Vec<f64>)>,
}

/// "Nice" tick values covering [lo, hi] (about five).
fn nice_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let span = (hi - lo).max(1e-300);
    let raw = span / 5.0;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0].iter().map(|m| m * mag).find(|&s| s >= raw).unwrap_or(10.0 * mag);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

fn tick_text(v: f64) -> String {
    let t = format!("{:.6}", v);
    let t = t.trim_end_matches('0').trim_end_matches('.').to_string();
    if t == "-0" { "0".into() } else { t }
}

/// An SVG of `panels` (2 columns) over the shared time axis `t_ms`.
fn svg_panels(t_ms: &[f64], panels: &[Panel], caption: &str) -> String {
    let (pw, ph) = (430.0, 210.0); // panel size incl. margins
    let (ml, mr, mt, mb) = (62.0, 12.0, 26.0, 40.0);
    let cols = 2;
    let rows = panels.len().div_ceil(cols);
    let (w, hgt) = (pw * cols as f64, ph * rows as f64 + 24.0);
    let mut out = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{hgt}\" viewBox=\"0 0 {w} {hgt}\" \
font-family=\"sans-serif\" font-size=\"11\" role=\"img\" aria-label=\"{}\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
        html_escape(caption)
    );
    let (t0, t1) = (t_ms[0], t_ms[t_ms.len() - 1]);
    for (i, panel) in panels.iter().enumerate() {
        let (ox, oy) = ((i % cols) as f64 * pw, (i / cols) as f64 * ph);
        let (x0, x1, y0, y1) = (ox + ml, ox + pw - mr, oy + mt, oy + ph - mb);
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        for (_, _, v) in &panel.series {
            for &y in v {
                lo = lo.min(y);
                hi = hi.max(y);
            }
        }
        if hi - lo < 1e-12 * hi.abs().max(1.0) {
            lo -= 1.0;
            hi += 1.0;
        }
        let pad = 0.05 * (hi - lo);
        let (lo, hi) = (lo - pad, hi + pad);
        let sx = |t: f64| x0 + (t - t0) / (t1 - t0) * (x1 - x0);
        let sy = |y: f64| y1 - (y - lo) / (hi - lo) * (y1 - y0);
        out.push_str(&format!(
            "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"12\" font-weight=\"bold\">{}</text>\n",
            x0, oy + 16.0, html_escape(panel.title)
        ));
        for tv in nice_ticks(lo, hi) {
            let y = sy(tv);
            out.push_str(&format!(
                "<line x1=\"{x0:.1}\" y1=\"{y:.1}\" x2=\"{x1:.1}\" y2=\"{y:.1}\" stroke=\"#e4e4e4\"/>\
<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\">{}</text>\n",
                x0 - 4.0, y + 4.0, tick_text(tv)
            ));
        }
        for tv in nice_ticks(t0, t1) {
            let x = sx(tv);
            out.push_str(&format!(
                "<line x1=\"{x:.1}\" y1=\"{y0:.1}\" x2=\"{x:.1}\" y2=\"{y1:.1}\" stroke=\"#e4e4e4\"/>\
<text x=\"{x:.1}\" y=\"{:.1}\" text-anchor=\"middle\">{}</text>\n",
                y1 + 14.0, tick_text(tv)
            ));
        }
        out.push_str(&format!(
            "<rect x=\"{x0:.1}\" y=\"{y0:.1}\" width=\"{:.1}\" height=\"{:.1}\" fill=\"none\" stroke=\"#444\"/>\n",
            x1 - x0, y1 - y0
        ));
        out.push_str(&format!(
            "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\">time t [ms]</text>\n",
            (x0 + x1) / 2.0, y1 + 30.0
        ));
        out.push_str(&format!(
            "<text transform=\"translate({:.1},{:.1}) rotate(-90)\" text-anchor=\"middle\">{}</text>\n",
            ox + 14.0, (y0 + y1) / 2.0, html_escape(panel.ylabel)
        ));
        for (k, (label, colour, v)) in panel.series.iter().enumerate() {
            let pts: Vec<String> = t_ms.iter().zip(v).map(|(&t, &y)| format!("{:.1},{:.1}", sx(t), sy(y))).collect();
            out.push_str(&format!(
                "<polyline fill=\"none\" stroke=\"{colour}\" stroke-width=\"1.4\" points=\"{}\"/>\n",
                pts.join(" ")
            ));
            if panel.series.len() > 1 {
                let (lx, ly) = (x0 + 60.0, y0 + 14.0 + 14.0 * k as f64);
                out.push_str(&format!(
                    "<line x1=\"{lx:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" stroke=\"{colour}\" stroke-width=\"2\"/>\
<text x=\"{:.1}\" y=\"{ly:.1}\">{}</text>\n",
                    ly - 4.0, lx + 18.0, ly - 4.0, lx + 22.0, html_escape(label)
                ));
            }
        }
    }
    out.push_str(&format!(
        "<text x=\"8\" y=\"{:.1}\" font-size=\"11\" fill=\"#333\">{}</text>\n</svg>\n",
        hgt - 8.0, html_escape(caption)
    ));
    out
}

/// The communication points of the documentation figure: every 0.5 ms, and every
/// 20 us from 1 ms before to 3 ms after the front reaches G (the sub-millisecond load
/// pulses on the five spheres).
fn figure_times(arrival: f64, stop: f64) -> Vec<f64> {
    let (a, b) = ((arrival - 1e-3).max(0.0), (arrival + 3e-3).min(stop));
    let mut t: Vec<f64> = (0..=((stop / 5e-4).round() as usize)).map(|k| k as f64 * 5e-4).filter(|&t| t < a || t > b).collect();
    t.extend((0..=(((b - a) / 2e-5).round() as usize)).map(|k| a + k as f64 * 2e-5));
    t.sort_by(f64::total_cmp);
    t.dedup_by(|x, y| (*x - *y).abs() < 1e-12);
    t
}

/// The default experiment (model crate, default parameters, hover thrust) as an inline
/// SVG figure with a caption, or a sentence saying why there is none.
fn default_scenario_figure() -> String {
    let p = Parameters::default();
    let stop = DEFAULT_STOP_TIME;
    let arrival = crate::model::calculated(&p).arrival_time;
    let times = figure_times(arrival, stop);
    let mut sim = match crate::model::Simulation::new(&p, 0.0, [HOVER_THRUST; 4], None, Some(stop)) {
        Ok(s) => s,
        Err(e) => return format!("<p>(No figure: the default scenario does not start: {})</p>\n", html_escape(&e.to_string())),
    };
    let mut rows: Vec<Outputs> = vec![sim.outputs()];
    let mut t_prev = 0.0;
    for &t in &times[1..] {
        if let Err(e) = sim.advance(t - t_prev) {
            return format!("<p>(No figure: the default run failed at t = {t} s: {})</p>\n", html_escape(&e.to_string()));
        }
        t_prev = t;
        rows.push(sim.outputs());
    }
    let norm = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let col = |f: &dyn Fn(&Outputs) -> f64| rows.iter().map(f).collect::<Vec<f64>>();
    let r2d = 180.0 / std::f64::consts::PI;
    let (y0, z0) = (p.initial_y, p.initial_z);
    let panels = [
        Panel {
            title: "Blast force on the vehicle (all spheres)",
            ylabel: "|blast force| [kN]",
            series: vec![("|blast force|", "#c0392b", col(&|o| norm(o.blast_force) / 1e3))],
        },
        Panel {
            title: "Blast moment about the body x axis",
            ylabel: "blast_moment_x [N.m]",
            series: vec![("blast_moment_x", "#8e44ad", col(&|o| o.blast_moment[0]))],
        },
        Panel {
            title: "Roll rate and roll angle",
            ylabel: "p [deg/s], roll [deg]",
            series: vec![
                ("p [deg/s]", "#2471a3", col(&|o| o.p * r2d)),
                ("roll [deg]", "#27ae60", col(&|o| o.roll * r2d)),
            ],
        },
        Panel {
            title: "Displacement from the start (NED, z down)",
            ylabel: "displacement [cm]",
            series: vec![
                ("y - y0 (east)", "#d35400", col(&|o| (o.y - y0) * 100.0)),
                ("z - z0 (down)", "#16a085", col(&|o| (o.z - z0) * 100.0)),
            ],
        },
    ];
    let t_ms: Vec<f64> = times.iter().map(|t| t * 1e3).collect();
    let last = rows[rows.len() - 1];
    let caption = format!(
        "Default experiment (model crate, default parameters, hover thrust): 10 kg TNT at t = 0 at the origin, vehicle at (0, 2.5, -4.33) m; front at G at {:.3} ms.",
        arrival * 1e3
    );
    let mut h = String::from("<figure>\n");
    h.push_str(&svg_panels(&t_ms, &panels, &caption));
    h.push_str(&format!(
        "<figcaption>The FMU's default experiment, computed by the model when this page was generated. \
The front reaches the vehicle's centre at {:.3} ms; the peak blast force is {:.2} N and the peak blast moment {:.2} N.m. \
At {} s the vehicle rolls at {:.1} deg/s (roll {:.2} deg) and has moved {:.1} cm east and {:.1} cm up. \
The components not shown (x, pitch, yaw and their rates) stay zero by symmetry: the ray to the charge lies in the body's y-z plane.</figcaption>\n</figure>\n",
        arrival * 1e3,
        last.peak_blast_force,
        last.peak_blast_moment,
        stop,
        last.p * r2d,
        last.roll * r2d,
        (last.y - y0) * 100.0,
        -(last.z - z0) * 100.0
    ));
    h
}

#[cfg(test)]
mod documentation_figure_tests {
    use super::*;

    #[test]
    fn ticks_cover_the_range() {
        assert_eq!(nice_ticks(0.0, 90.0), vec![0.0, 20.0, 40.0, 60.0, 80.0]);
        assert_eq!(nice_ticks(-0.4, 0.4), vec![-0.4, -0.2, 0.0, 0.2, 0.4]);
        assert_eq!(tick_text(-0.0), "0");
        assert_eq!(tick_text(2.5), "2.5");
    }

    #[test]
    fn figure_shows_the_default_run() {
        let times = figure_times(5.194926e-3, 0.09);
        assert!(times.windows(2).all(|w| w[1] > w[0]));
        assert_eq!(times[0], 0.0);
        assert!((times[times.len() - 1] - 0.09).abs() < 1e-12);
        let html = documentation_html();
        assert_eq!(html.matches("<svg").count(), 1);
        // SPEC 6 / 9: the default case's peak blast force (3328.69 N) and arrival time (5.1949 ms).
        assert!(html.contains("the peak blast force is 3328.69 N"), "figure caption");
        assert!(html.contains("front at G at 5.195 ms"));
        assert_eq!(html.matches("<polyline").count(), 6);
    }
}

fn md_escape(text: &str) -> String {
    text.replace('|', "\\|")
}

fn md_table(out: &mut String, header: &[&str], rows: Vec<Vec<String>>) {
    out.push_str(&format!("| {} |\n", header.join(" | ")));
    out.push_str(&format!("|{}\n", "---|".repeat(header.len())));
    for row in rows {
        let cells: Vec<String> = row
            .iter()
            .enumerate()
            .map(|(i, c)| if i == 0 { format!("`{}`", c) } else { md_escape(c) })
            .collect();
        out.push_str(&format!("| {} |\n", cells.join(" | ")));
    }
}

/// The README's variable tables (Markdown): inputs, outputs, parameters, calculated
/// parameters; columns name, VR, causality, type, unit, default, description.
pub fn readme_variable_table() -> String {
    let header = ["name", "VR", "causality", "type", "unit", "default", "description"];
    let mut out = String::new();
    for (title, c) in [
        ("Inputs", Causality::Input),
        ("Outputs", Causality::Output),
        ("Parameters", Causality::Parameter),
        ("Calculated parameters", Causality::CalculatedParameter),
    ] {
        if !out.is_empty() {
            out.push('\n');
        }
        out.push_str(&format!("**{title}**\n\n"));
        let rows = of_causality(c)
            .map(|v| {
                let mut description = v.description.to_string();
                let range = v.range_text();
                if v.kind() == Kind::Real && !range.is_empty() {
                    description.push_str(&format!(" (allowed: {range})"));
                }
                if let Some(t) = v.enum_type() {
                    description.push_str(&format!(" ({})", t.items_text()));
                }
                vec![
                    v.name.to_string(),
                    v.vr.to_string(),
                    v.causality_text().to_string(),
                    v.type_text().to_string(),
                    v.unit.unwrap_or("").to_string(),
                    v.start_text(),
                    description,
                ]
            })
            .collect();
        md_table(&mut out, &header, rows);
    }
    out
}
