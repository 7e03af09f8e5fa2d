//! Parameter validation: any parameter block either is refused with a message naming
//! the parameter (SPEC 8.2), or gives a simulation that initializes (or refuses a
//! sphere on the charge) and steps without panicking, with finite outputs on success.
#![no_main]

use libfuzzer_sys::fuzz_target;
use quadblast::model::{decode_parameters, ModelError, Simulation};

fuzz_target!(|data: &[u8]| {
    // The block's version byte is fixed, so every input reaches the values.
    let mut bytes = vec![3u8];
    bytes.extend_from_slice(data);
    let Ok((p, _)) = decode_parameters(&bytes) else { return };
    if let Err(e) = p.validate() {
        let text = e.to_string();
        assert!(text.contains(e.name) && text.contains(e.allowed), "{text}");
        return;
    }
    match Simulation::new(&p, 0.0, [4.905; 4], None, Some(0.01)) {
        Ok(mut sim) => {
            let _ = sim.outputs();
            let _ = sim.calculated();
            match sim.advance(1e-4) {
                Ok(()) => {
                    let o = sim.outputs();
                    let all = [o.x, o.y, o.z, o.vx, o.vy, o.vz, o.qw, o.qx, o.qy, o.qz, o.p, o.q, o.r, o.peak_blast_force, o.peak_blast_moment];
                    assert!(all.iter().all(|v| v.is_finite()), "valid parameters {p:?} gave outputs {o:?}");
                }
                Err(ModelError::NonFinite { .. } | ModelError::InsideCharge { .. } | ModelError::BadStep(_)) => {}
                Err(e) => panic!("advance: unexpected error {e}"),
            }
        }
        Err(ModelError::InsideCharge { .. }) => {}
        Err(e) => panic!("valid parameters {p:?} refused: {e}"),
    }
});
