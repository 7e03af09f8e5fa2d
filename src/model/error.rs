//! Why a simulation could not be set up, advanced or restored.

use super::params::ParamError;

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
    /// An input the model cannot use (the loads alone: a zero attitude quaternion).
    BadInput(String),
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
            ModelError::BadInput(s) => write!(f, "{s}"),
        }
    }
}

impl std::error::Error for ModelError {}

impl From<ParamError> for ModelError {
    fn from(e: ParamError) -> Self {
        ModelError::Parameter(e)
    }
}
