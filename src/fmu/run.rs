//! What an initialized instance runs: the flight (QuadBlast) or the loads alone
//! (QuadBlastLoads), with what the adapter asks of either.

use crate::model::loads::{LoadsOutputs, LoadsRun};
use crate::model::{ModelError, Simulation};
use crate::variables::{ModelKind, ModelTable};

/// The run of an instance after fmi2ExitInitializationMode, on the heap (the flight is
/// some 8 kB, the loads' run 1.4 kB).
#[derive(Debug, Clone)]
pub enum Run {
    Flight(Box<Simulation>),
    Loads(Box<LoadsRun>),
}

impl Run {
    /// The communication time.
    pub fn time(&self) -> f64 {
        match self {
            Run::Flight(s) => s.time(),
            Run::Loads(r) => r.time(),
        }
    }

    pub fn last_successful_time(&self) -> f64 {
        match self {
            Run::Flight(s) => s.last_successful_time(),
            Run::Loads(r) => r.last_successful_time(),
        }
    }

    /// Warnings not yet handed out.
    pub fn take_warnings(&mut self) -> Vec<String> {
        match self {
            Run::Flight(s) => s.take_warnings(),
            Run::Loads(r) => r.take_warnings(),
        }
    }

    /// The flight, if this is one.
    pub fn flight(&self) -> Option<&Simulation> {
        match self {
            Run::Flight(s) => Some(s.as_ref()),
            Run::Loads(_) => None,
        }
    }

    /// The outputs of the loads alone, if this is that run.
    pub fn loads_outputs(&self) -> Option<LoadsOutputs> {
        match self {
            Run::Loads(r) => Some(r.outputs()),
            Run::Flight(_) => None,
        }
    }

    /// The serialized form, tagged with `guid`.
    pub fn serialize(&self, guid: &str) -> Vec<u8> {
        match self {
            Run::Flight(s) => s.serialize(guid),
            Run::Loads(r) => r.serialize(guid),
        }
    }

    /// Reads [`Run::serialize`]'s output for `model`.
    pub fn deserialize(model: &ModelTable, bytes: &[u8]) -> Result<Run, ModelError> {
        let guid = model.guid_str();
        Ok(match model.kind {
            ModelKind::Flight => Run::Flight(Box::new(Simulation::deserialize(bytes, guid)?)),
            ModelKind::Loads => Run::Loads(Box::new(LoadsRun::deserialize(bytes, guid)?)),
        })
    }
}
