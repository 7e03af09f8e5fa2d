//! QuadBlast: diffractive blast loads on a quadrotor UAV (Kakavitsas et al.,
//! Aerospace 2026) as an FMI 2.0 Co-Simulation FMU.
//!
//! - [`model`]: the physics, with no FMI in it.

pub mod model;
