use quadblast::model::{Parameters, Simulation};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let h: f64 = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(1e-4);
    let tol: f64 = args.get(2).map(|s| s.parse().unwrap()).unwrap_or(1e-10);
    let p = Parameters { solver_tolerance: tol, ..Parameters::default() };
    for _ in 0..20 { let t0 = std::time::Instant::now(); let mut s = Simulation::new(&p, 0.0, [4.905; 4], None, Some(0.09)).unwrap(); s.advance(0.09).unwrap(); let _ = s.outputs(); eprint!("{:?} ", t0.elapsed()); }
    eprintln!();
    let t0 = std::time::Instant::now();
    let mut sim = Simulation::new(&p, 0.0, [4.905; 4], None, Some(0.09)).unwrap();
    let n = (0.09 / h).round() as usize;
    let mut maxp: f64 = 0.0;
    for _ in 0..n { sim.advance(h).unwrap(); maxp = maxp.max(sim.outputs().p.abs()); }
    let el = t0.elapsed();
    let o = sim.outputs();
    println!("time {:.6} s elapsed {:?} stats {:?}", sim.time(), el, sim.stats());
    println!("x {:.12e} {:.12e} {:.12e}\nv {:.12e} {:.12e} {:.12e}\nrpy {:.12e} {:.12e} {:.12e}\npqr {:.12e} {:.12e} {:.12e}", o.x,o.y,o.z,o.vx,o.vy,o.vz,o.roll,o.pitch,o.yaw,o.p,o.q,o.r);
    println!("impulse {:?} peakF {} peakM {} max|p| {} deg/s", o.blast_impulse, o.peak_blast_force, o.peak_blast_moment, maxp.to_degrees());
    let mut s2 = Simulation::new(&p, 0.0, [4.905; 4], None, Some(0.09)).unwrap();
    s2.advance(0.0050).unwrap();
    let (mut bf, mut bt): (f64, f64) = (0.0, 0.0);
    for _ in 0..200000 { s2.advance(1e-9).unwrap(); let o = s2.outputs(); let f = (o.blast_force[0].powi(2)+o.blast_force[1].powi(2)+o.blast_force[2].powi(2)).sqrt(); if f > bf { bf = f; bt = s2.time(); } }
    println!("brute max |F| {bf} at {bt}  running peak {}", s2.outputs().peak_blast_force);
    println!("warnings {:?}", sim.take_warnings());
}
