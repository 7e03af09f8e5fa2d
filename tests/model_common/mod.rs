//! What the model-level tests share: a run of the simulation to a time, its state by
//! name, and a comparison of two runs' states.

use quadblast::model::{Parameters, Simulation};

/// The simulation of `p` from rest at hover thrust, advanced in steps of `h` to `t_end`.
pub fn run(p: &Parameters, h: f64, t_end: f64) -> Simulation {
    let mut sim = Simulation::new(p, 0.0, [4.905; 4], None, Some(t_end)).expect("valid parameters");
    while sim.time() < t_end - 1e-12 {
        let step = h.min(t_end - sim.time());
        sim.advance(step).expect("step");
    }
    assert!((sim.time() - t_end).abs() < 1e-12);
    sim
}

/// The twelve states of SPEC 8.2 plus quaternion, impulse and peaks.
pub fn state(sim: &Simulation) -> Vec<(&'static str, f64)> {
    let o = sim.outputs();
    vec![
        ("x", o.x), ("y", o.y), ("z", o.z), ("vx", o.vx), ("vy", o.vy), ("vz", o.vz),
        ("roll", o.roll), ("pitch", o.pitch), ("yaw", o.yaw), ("p", o.p), ("q", o.q), ("r", o.r),
        ("qw", o.qw), ("qx", o.qx), ("qy", o.qy), ("qz", o.qz),
        ("blast_impulse_x", o.blast_impulse[0]), ("blast_impulse_y", o.blast_impulse[1]), ("blast_impulse_z", o.blast_impulse[2]),
        ("peak_blast_force", o.peak_blast_force), ("peak_blast_moment", o.peak_blast_moment),
    ]
}

/// Every state of `a` within `rel` relative plus `abs` absolute of `b`'s.
pub fn assert_close(a: &Simulation, b: &Simulation, rel: f64, abs: f64, what: &str) {
    for ((name, x), (_, y)) in state(a).into_iter().zip(state(b)) {
        assert!((x - y).abs() <= rel * y.abs() + abs, "{what}: {name} = {x:e} vs {y:e}");
    }
}
