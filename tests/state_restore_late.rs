//! A state taken late must deserialize and continue bit for bit, like one taken early:
//! late in a run (t > ~16 s, or any time when the start time is far from 0), and at the
//! very end, a hair past the stop time.
//!
//! Found by the call fuzzer (`cargo xtask fuzz --calls 1000000 --seed 20261213`):
//! `Stepper::decode` compared the dense output's step with t1 - t0 to a relative
//! 1e-12 only, while t1 - t0 carries a rounding error of a few ulps of t (7e-12
//! relative at t = 30 s, h = 1e-3), so about half of the snapshots after t = 16 s of
//! the t_det = 30 s scenario were refused. The check now allows that rounding.

mod common;

use common::*;

#[test]
fn a_state_taken_after_thirty_seconds_restores_bit_for_bit() {
    let a = Fmu::new("late", false);
    assert_eq!(a.set_real(&[vr_of("detonation_time")], &[30.0]), OK);
    a.init(0.0, None);
    let h = 1e-3;
    let mut t = 0.0;
    let mut refused = 0;
    let mut tried = 0;
    // A second instance restores each state and runs alongside for ALONGSIDE steps; then
    // it is reset, so that every restore has to bring it back.
    const ALONGSIDE: usize = 10;
    let b = Fmu::new("late, restored", false);
    let (mut alongside, mut compared) = (0, 0);
    for n in 0..30_010 {
        assert_eq!(a.step(t, h), OK);
        if alongside > 0 {
            assert_eq!(b.step(t, h), OK, "{:?}", b.host.entries().last());
            assert!(b.output_bits() == a.output_bits(), "t = {} s: the restored instance's outputs differ", t + h);
            compared += 1;
            alongside -= 1;
            if alongside == 0 {
                assert_eq!(b.reset(), OK);
            }
        }
        t += h;
        if n % 500 == 499 {
            let s = a.get_state();
            let bytes = a.serialize(s);
            a.free_state(s);
            let (status, s2) = a.deserialize(&bytes);
            tried += 1;
            if status != OK {
                refused += 1;
            } else {
                a.free_state(s2);
                let (status, s3) = b.deserialize(&bytes);
                assert_eq!(status, OK);
                assert_eq!(b.set_state(s3), OK);
                b.free_state(s3);
                alongside = ALONGSIDE;
            }
        }
    }
    assert_eq!(refused, 0, "{refused} of {tried} serialized states refused by the FMU that wrote them");
    // Every restore, the last one at 30 s: through the blast's arrival at 30.0045 s.
    assert_eq!(compared, tried * ALONGSIDE);
}

#[test]
fn a_state_taken_a_hair_past_the_stop_time_restores() {
    // The model's own API (the FMU ends such a step at the stop time itself): nine
    // hundred advances of 1e-4 s end at 0.09000000000000155 s, past the stop time 0.09 s
    // by less than the tolerance, where the integration stopped. That state must
    // deserialize and go on exactly as the original.
    use quadblast::model::{Parameters, Simulation};
    let mut sim = Simulation::new(&Parameters::default(), 0.0, [4.905; 4], None, Some(0.09)).unwrap();
    for _ in 0..900 {
        sim.advance(1e-4).unwrap();
    }
    assert!(sim.time() > 0.09 && sim.time() - 0.09 < 1e-14, "the test needs a time past the stop time: {}", sim.time());
    let bytes = sim.serialize("tag");
    let mut back = Simulation::deserialize(&bytes, "tag").expect("the state a simulation wrote");
    assert_eq!(back.time().to_bits(), sim.time().to_bits());
    // Debug prints each f64 to its shortest round trip: equal text is equal bits.
    assert_eq!(format!("{:?}", back.outputs()), format!("{:?}", sim.outputs()), "the restored outputs differ");
    assert_eq!(back.serialize("tag"), bytes, "the restored state serializes to the same bytes");
    // Both are at the stop time: a further step is refused by each, the same way.
    assert_eq!(back.advance(1e-4).unwrap_err().to_string(), sim.advance(1e-4).unwrap_err().to_string());
}
