//! The simulation object the FMU adapter drives (API contract; bodies being written).

use super::params::{ParamError, Parameters};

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

/// A running simulation. `Clone` is a complete snapshot (integrator included).
#[derive(Debug, Clone)]
pub struct Simulation {
    _todo: (),
}

impl Simulation {
    /// Validate `params` and set up the initial state at `start_time`. `tolerance`
    /// (from fmi2SetupExperiment when defined) overrides `solver_tolerance`; `stop_time`,
    /// when given, is never stepped past internally.
    pub fn new(params: &Parameters, start_time: f64, thrust: [f64; 4], tolerance: Option<f64>, stop_time: Option<f64>) -> Result<Simulation, ModelError> {
        let _ = (params, start_time, thrust, tolerance, stop_time);
        todo!()
    }
    pub fn parameters(&self) -> &Parameters { todo!() }
    /// Current (communication) time.
    pub fn time(&self) -> f64 { todo!() }
    /// Last time at which the state was good (equals `time()` unless `advance` failed).
    pub fn last_successful_time(&self) -> f64 { todo!() }
    /// Set the thrust commands (N, clamped to [0, max_thrust] inside); NaN is refused.
    pub fn set_thrust(&mut self, thrust: [f64; 4]) -> Result<(), ModelError> { let _ = thrust; todo!() }
    pub fn thrust(&self) -> [f64; 4] { todo!() }
    /// Advance exactly to time() + h, h > 0. On error the outputs stay those of the
    /// last successful time and the simulation refuses further steps.
    pub fn advance(&mut self, h: f64) -> Result<(), ModelError> { let _ = h; todo!() }
    pub fn outputs(&self) -> Outputs { todo!() }
    pub fn calculated(&self) -> Calculated { todo!() }
    /// Validity-range warnings (SPEC 3.6) not yet handed out; each is produced once per simulation.
    pub fn take_warnings(&mut self) -> Vec<String> { todo!() }
    /// Little-endian byte form of the complete state, with magic, format version and `tag` (the GUID).
    pub fn serialize(&self, tag: &str) -> Vec<u8> { let _ = tag; todo!() }
    /// Read `serialize`'s output back; refuses another tag, version or truncated / garbage bytes.
    pub fn deserialize(bytes: &[u8], tag: &str) -> Result<Simulation, ModelError> { let _ = (bytes, tag); todo!() }
}

/// The outputs before initialization (from the start values, no validation; NaN-safe).
pub fn initial_outputs(params: &Parameters) -> Outputs { let _ = params; todo!() }
/// The calculated parameters of a parameter set (no validation).
pub fn calculated(params: &Parameters) -> Calculated { let _ = params; todo!() }
/// Little-endian encoding of a parameter set (for FMU states taken before initialization).
pub fn encode_parameters(params: &Parameters, out: &mut Vec<u8>) { let _ = (params, out); todo!() }
/// Decode `encode_parameters`' output from the front of `bytes`; returns the bytes used.
pub fn decode_parameters(bytes: &[u8]) -> Result<(Parameters, usize), ModelError> { let _ = bytes; todo!() }
