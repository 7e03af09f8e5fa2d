//! FMU-state deserialization never panics, and what it accepts can be used.
//!
//! The first byte picks the layer:
//! - 0: the rest is a serialized FMU state as fmi2DeSerializeFMUstate receives it
//!   (decode_state); if accepted it is restored into an instance that then steps;
//! - 1: the rest is the body of a simulation block; the magic and a valid checksum are
//!   added here, so that libFuzzer explores past the checksum (Simulation::deserialize),
//!   and an accepted simulation is advanced and its outputs read.
#![no_main]

use libfuzzer_sys::fuzz_target;
use quadblast::fmu::instance::{decode_state, InstantiateArgs, Instance, StateRef};
use quadblast::model::Simulation;
use quadblast::variables::{guid_str, QUADBLAST};

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| (h ^ b as u64).wrapping_mul(0x0100_0000_01b3))
}

fuzz_target!(|data: &[u8]| {
    let Some((&mode, rest)) = data.split_first() else { return };
    let guid = guid_str();
    if mode % 2 == 0 {
        let Ok(state) = decode_state(rest, &QUADBLAST) else { return };
        let args = InstantiateArgs {
            instance_name: Some("fuzz"),
            fmu_type: fmi_sys_cosim(),
            guid: Some(guid),
            resource_location: None,
            visible: false,
            logging_on: false,
        };
        let mut inst = Instance::instantiate(&args, None).expect("instantiate");
        assert_eq!(inst.set_fmu_state(StateRef::Ours(&state)), quadblast::fmu::instance::Status::Ok);
        if let Some(t) = inst.simulation().map(|s| s.time()) {
            let _ = inst.do_step(t, 1e-4, false);
            let mut v = [0.0; 37];
            let vr: Vec<u32> = (100..137).collect();
            let _ = inst.get_real(vr.len(), Some(&vr), Some(&mut v));
        }
    } else {
        let mut bytes = b"QBLSTATE".to_vec();
        bytes.extend_from_slice(rest);
        let check = fnv1a(&bytes);
        bytes.extend_from_slice(&check.to_le_bytes());
        let Ok(mut sim) = Simulation::deserialize(&bytes, guid) else { return };
        let _ = sim.outputs();
        // Only "no panic" here: a forged block (valid checksum, inconsistent contents)
        // can give non-finite loads with a finite state, see the robustness notes.
        let _ = sim.advance(1e-4);
        let _ = sim.outputs();
        let _ = sim.serialize(guid);
    }
});

fn fmi_sys_cosim() -> u32 {
    1 // fmi2CoSimulation
}
