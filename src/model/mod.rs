//! The physics of QuadBlast, free of FMI: blast environment, loads on spheres,
//! the five-sphere vehicle, its equations of motion and the integrator.

pub mod blast;
pub mod params;
pub mod quadrature;
pub mod sphere;

pub use params::{BlastModel, ParamError, Parameters, SolverKind, WaveGeometry, WindModel};
pub mod sim;
pub use sim::{Calculated, ModelError, Outputs, Simulation};
