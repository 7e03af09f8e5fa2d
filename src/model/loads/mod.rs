//! The loads alone (SPEC 12, the model of QuadBlastLoads): for a host that integrates
//! the rigid body itself, the blast and drag loads on the five spheres averaged over
//! each communication step, so that a host holding them over its step receives that
//! step's exact impulse and angular impulse.
//!
//! - [`pose`]: the pose a host gives at the start of a step and its extrapolation
//!   over the step (position linear, attitude at the constant body rate);
//! - [`switching`]: the step's switching times, the roots of the model's event
//!   functions ([`crate::model::events`]) along the extrapolated pose;
//! - [`average`]: the adaptive Gauss-Kronrod integral of the loads of
//!   [`crate::model::dynamics::Model::loads`] on the pieces between them, and the
//!   maxima of the blast loads;
//! - [`LoadsRun`] (`run.rs`, `codec.rs`): the run a QuadBlastLoads instance keeps, and
//!   its serialized form.

pub mod average;
mod codec;
pub mod pose;
mod run;
pub mod switching;

pub use pose::{Pose, INPUT_NAMES, MAX_POSITION, MAX_RATE, MAX_SPEED, MIN_QUATERNION_NORM};
pub use run::{too_long, LoadsOutputs, LoadsRun, LoadsStats, MAX_STEP, OUTPUT_VALUES};

#[cfg(test)]
mod tests;
