//! The Kingery-Bulmash blast model in the simulation (SPEC 11): the waveform at the
//! standoff is the fits', the default scenario converges for both burst types as SPEC 6
//! asks, the loads end with the positive phase, the validity warnings come once, and a
//! snapshot continues bit for bit.

use quadblast::model::kingery_bulmash::{blast_parameters, decay_coefficient, Burst};
use quadblast::model::{calculated, BlastModel, BurstType, Parameters, Simulation};

fn kb(burst_type: BurstType) -> Parameters {
    Parameters { blast_model: BlastModel::KingeryBulmash, burst_type, ..Parameters::default() }
}

mod model_common;
use model_common::{assert_close, run};

#[test]
fn the_standoff_waveform_is_the_fits() {
    // SPEC 11's table at 5 m, W = 10 kg: Surface 202.1 kPa / 4.683 ms / 4.807 ms /
    // 252.5 kPa.ms / b 2.27; FreeAir 140.3 / 4.724 / 5.484 / 173.8 / 2.34.
    for (burst_type, burst, ps, td, ta, is, b) in [
        (BurstType::Surface, Burst::Surface, 202.1e3, 4.683e-3, 4.807e-3, 252.5, 2.27),
        (BurstType::FreeAir, Burst::FreeAir, 140.3e3, 4.724e-3, 5.484e-3, 173.8, 2.34),
    ] {
        let c = calculated(&kb(burst_type));
        assert!((c.standoff_overpressure / ps - 1.0).abs() < 1e-3, "{burst_type:?}: Ps {}", c.standoff_overpressure);
        assert!((c.standoff_duration / td - 1.0).abs() < 1e-3, "{burst_type:?}: t_d {}", c.standoff_duration);
        assert!((c.arrival_time / ta - 1.0).abs() < 1e-3, "{burst_type:?}: t_a {}", c.arrival_time);
        assert!((c.standoff_impulse / is - 1.0).abs() < 1e-3, "{burst_type:?}: I_s {}", c.standoff_impulse);
        assert!((c.standoff_decay - b).abs() < 0.006, "{burst_type:?}: b {}", c.standoff_decay);
        // The waveform carries the fitted impulse exactly.
        let p = blast_parameters(burst, 10.0, 5.0);
        assert!((c.standoff_impulse / p.impulse - 1.0).abs() < 1e-9);
        assert_eq!(c.standoff_decay, decay_coefficient(p.overpressure, p.duration, p.impulse).b);
    }
    // The Sadovskiy default: the paper's Friedlander (b = 1), whose impulse is Ps tau / e.
    let c = calculated(&Parameters::default());
    assert_eq!(c.standoff_decay, 1.0);
    assert!((c.standoff_impulse - c.standoff_overpressure * c.standoff_duration * (-1f64).exp()).abs() < 1e-12 * c.standoff_impulse);
}

#[test]
fn the_default_scenario_converges_for_both_burst_types() {
    // SPEC 6 (as SPEC 11 asks): within 1e-8 relative (1e-10 absolute) of a converged run,
    // and communication steps from 1e-5 to 9e-2 s give the same terminal state.
    for burst_type in [BurstType::FreeAir, BurstType::Surface] {
        let p = kb(burst_type);
        let converged = run(&Parameters { solver_tolerance: 1e-13, ..p.clone() }, 1e-3, 0.09);
        let reference = run(&p, 1e-4, 0.09);
        assert_close(&reference, &converged, 1e-8, 1e-10, &format!("{burst_type:?}"));
        for h in [1e-5, 7.3e-4, 9e-2] {
            assert_close(&run(&p, h, 0.09), &reference, 1e-8, 1e-10, &format!("{burst_type:?}, h = {h}"));
        }
        // A real blast: the vehicle rolls and is pushed away.
        let o = reference.outputs();
        assert!(o.p > 0.1 && o.vy > 0.1 && o.vz < -0.1, "{burst_type:?}: {o:?}");
    }
}

#[test]
fn the_loads_end_with_the_positive_phase() {
    // At 5 m the positive phase (t_d < 5 ms) has passed every sphere well before 15 ms:
    // no blast load remains, while the wind's drag goes on.
    let mut sim = Simulation::new(&kb(BurstType::Surface), 0.0, [4.905; 4], None, Some(0.09)).unwrap();
    let mut before = 0.0f64;
    while sim.time() < 0.0099 {
        sim.advance(1e-4).unwrap();
        before = before.max(sim.outputs().blast_force.iter().map(|f| f.abs()).fold(0.0, f64::max));
    }
    assert!(before > 100.0, "{before}");
    for _ in 0..50 {
        sim.advance(1e-4).unwrap();
        let o = sim.outputs();
        assert_eq!(o.blast_force, [0.0; 3], "t = {}", sim.time());
        assert_eq!(o.blast_moment, [0.0; 3]);
        assert!(o.drag_force.iter().any(|f| f.abs() > 1e-3));
        assert_eq!(o.overpressure, 0.0);
    }
}

#[test]
fn kingery_bulmash_loads_less_than_sadovskiy_in_free_air() {
    // The paper's coefficients sit 35-76 % above the free-air fits: the free-air peak
    // force and roll rate at 5 m are lower; the surface burst is close to Sadovskiy.
    let sad = run(&Parameters::default(), 0.09, 0.09).outputs();
    let free = run(&kb(BurstType::FreeAir), 0.09, 0.09).outputs();
    let surface = run(&kb(BurstType::Surface), 0.09, 0.09).outputs();
    assert!(free.peak_blast_force < 0.8 * sad.peak_blast_force, "{} vs {}", free.peak_blast_force, sad.peak_blast_force);
    assert!((surface.peak_blast_force / sad.peak_blast_force - 1.0).abs() < 0.25, "{} vs {}", surface.peak_blast_force, sad.peak_blast_force);
    assert!(free.peak_blast_force < surface.peak_blast_force);
}

#[test]
fn validity_warnings_come_once() {
    // 1 kg at 45 m: Z = 45, beyond every free-air fit (Z <= 40): one warning per quantity.
    let p = Parameters { charge_mass: 1.0, ..kb(BurstType::FreeAir) }.on_paper_ray(45.0, 1);
    let mut sim = Simulation::new(&p, 0.0, [4.905; 4], None, Some(0.2)).unwrap();
    let mut all = sim.take_warnings();
    for _ in 0..200 {
        sim.advance(1e-3).unwrap();
        all.extend(sim.take_warnings());
    }
    for quantity in ["overpressure", "arrival time", "duration", "impulse", "front speed"] {
        let n = all.iter().filter(|w| w.contains(&format!("free-air-burst {quantity} fitted"))).count();
        assert_eq!(n, 1, "{quantity}: {all:?}");
    }
    // 1 kg at 36 m: Z = 36, inside the free-air fits but where the impulse exceeds what a
    // decaying waveform carries: the linear decay, said once.
    let p = Parameters { charge_mass: 1.0, ..kb(BurstType::FreeAir) }.on_paper_ray(36.0, 1);
    let c = calculated(&p);
    assert_eq!(c.standoff_decay, 0.0);
    assert!((c.standoff_impulse / (0.5 * c.standoff_overpressure * c.standoff_duration) - 1.0).abs() < 1e-12);
    let mut sim = Simulation::new(&p, 0.0, [4.905; 4], None, Some(0.2)).unwrap();
    let mut all = sim.take_warnings();
    for _ in 0..200 {
        sim.advance(1e-3).unwrap();
        all.extend(sim.take_warnings());
    }
    assert_eq!(all.iter().filter(|w| w.contains("decays linearly (b = 0)")).count(), 1, "{all:?}");
    assert!(!all.iter().any(|w| w.contains("fitted for Z")), "{all:?}");
}

#[test]
fn a_snapshot_continues_bit_for_bit() {
    for burst_type in [BurstType::FreeAir, BurstType::Surface] {
        let mut a = Simulation::new(&kb(burst_type), 0.0, [4.905; 4], None, Some(0.09)).unwrap();
        for _ in 0..60 {
            a.advance(1e-4).unwrap();
        }
        let bytes = a.serialize("guid");
        let mut c = Simulation::deserialize(&bytes, "guid").unwrap();
        for _ in 0..200 {
            a.advance(1e-4).unwrap();
            c.advance(1e-4).unwrap();
            assert_eq!(format!("{:?}", a.outputs()), format!("{:?}", c.outputs()));
        }
    }
}

#[test]
fn a_different_decay_changes_the_sadovskiy_waveform_only_where_asked() {
    // friedlander_decay = 1 is the paper's waveform (the default); another b keeps Ps and
    // tau and changes the impulse Ps tau g(b).
    let p = Parameters { friedlander_decay: 2.0, ..Parameters::default() };
    let (c1, c2) = (calculated(&Parameters::default()), calculated(&p));
    assert_eq!(c1.standoff_overpressure, c2.standoff_overpressure);
    assert_eq!(c1.standoff_duration, c2.standoff_duration);
    let g2 = (2.0 - 1.0 + (-2f64).exp()) / 4.0;
    assert!((c2.standoff_impulse / (c2.standoff_overpressure * c2.standoff_duration) - g2).abs() < 1e-15);
    let (o1, o2) = (run(&Parameters::default(), 0.09, 0.09).outputs(), run(&p, 0.09, 0.09).outputs());
    assert!(o2.peak_blast_force < o1.peak_blast_force && o2.peak_blast_force > 0.5 * o1.peak_blast_force, "{} {}", o2.peak_blast_force, o1.peak_blast_force);
}
