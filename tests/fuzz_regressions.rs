//! What libFuzzer found in state deserialization (fuzz/regressions/README.md), rebuilt
//! from a real state so that the checks survive changes of the serialized format.

use quadblast::model::{Parameters, Simulation};
use quadblast::variables::guid_str;

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| (h ^ b as u64).wrapping_mul(0x0100_0000_01b3))
}

/// `bytes` with the last (or first) occurrence of `from` replaced by `to` and the
/// checksum recomputed: a forged block that passes the checksum.
fn forge(bytes: &[u8], from: &[u8], to: &[u8], last: bool) -> Vec<u8> {
    let hits: Vec<usize> = (0..=bytes.len() - from.len()).filter(|&i| &bytes[i..i + from.len()] == from).collect();
    let at = *if last { hits.last() } else { hits.first() }.expect("pattern present");
    let mut out = bytes[..bytes.len() - 8].to_vec();
    out[at..at + to.len()].copy_from_slice(to);
    let check = fnv1a(&out);
    out.extend_from_slice(&check.to_le_bytes());
    out
}

fn le(values: &[f64]) -> Vec<u8> {
    values.iter().flat_map(|v| v.to_le_bytes()).collect()
}

/// The default scenario stopped in the middle of the pulse (fronts inside spheres).
fn mid_pulse() -> Simulation {
    let mut sim = Simulation::new(&Parameters::default(), 0.0, [4.905; 4], None, None).unwrap();
    sim.advance(5.1e-3).unwrap();
    sim
}

#[test]
fn a_forged_block_with_the_vehicle_on_the_charge_is_refused() {
    // The position in the simulation's state (the last copy of it in the block) moved
    // onto the charge: the checksum holds, the contents do not fit together. It used to
    // be accepted and answer blast_force = inf from a finite state.
    let sim = mid_pulse();
    let o = sim.outputs();
    let bytes = sim.serialize(guid_str());
    assert!(Simulation::deserialize(&bytes, guid_str()).is_ok());
    let forged = forge(&bytes, &le(&[o.x, o.y, o.z]), &le(&[0.0, 0.0, 0.0]), true);
    let e = Simulation::deserialize(&forged, guid_str()).err().expect("refused");
    assert!(e.to_string().contains("on the charge"), "{e}");
}

#[test]
fn a_forged_block_with_a_nan_parameter_is_refused() {
    // charge_mass (the first real parameter, 10 kg) set to NaN behind a valid checksum;
    // it used to trip a debug assertion comparing NaN with itself.
    let bytes = mid_pulse().serialize(guid_str());
    let forged = forge(&bytes, &le(&[10.0]), &le(&[f64::NAN]), false);
    let e = Simulation::deserialize(&forged, guid_str()).err().expect("refused");
    assert!(e.to_string().contains("charge_mass"), "{e}");
}
