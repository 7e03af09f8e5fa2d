//! Valid inputs for the libFuzzer targets to start from (libFuzzer mutates them):
//! serialized FMU states before and after initialization and mid-run, their
//! simulation blocks, parameter blocks.

use quadblast::fmu::fmi2::fmi2Type_fmi2CoSimulation;
use quadblast::fmu::instance::{encode_state, Instance, InstantiateArgs, StateSlot};
use quadblast::model::{encode_parameters, Parameters, Simulation, SolverKind, WaveGeometry};

/// The targets in fuzz/fuzz_targets/.
pub const TARGETS: [&str; 2] = ["deserialize", "parameters"];

/// The seeds of `target`.
pub fn seeds(target: &str) -> crate::Result<Vec<Vec<u8>>> {
    let guid = quadblast::variables::guid_str();
    let mut seeds: Vec<Vec<u8>> = Vec::new();
    match target {
        "deserialize" => {
            let args = InstantiateArgs {
                instance_name: Some("seed"),
                fmu_type: fmi2Type_fmi2CoSimulation,
                guid: Some(guid),
                resource_location: None,
                visible: false,
                logging_on: false,
            };
            let mut inst = Instance::instantiate(&args, None).ok_or("the seed instance was refused")?;
            let snap = |inst: &mut Instance, seeds: &mut Vec<Vec<u8>>| {
                if let (_, Some(s)) = inst.get_fmu_state(Some(StateSlot::Null)) {
                    let mut b = vec![0u8];
                    b.extend(encode_state(&s));
                    seeds.push(b);
                }
            };
            snap(&mut inst, &mut seeds);
            inst.enter_initialization_mode();
            inst.exit_initialization_mode();
            snap(&mut inst, &mut seeds);
            for n in 0..60 {
                inst.do_step(n as f64 * 1e-4, 1e-4, false);
            }
            snap(&mut inst, &mut seeds);
            let mut sim = Simulation::new(&Parameters::default(), 0.0, quadblast::variables::INPUT_START, None, Some(0.09))
                .map_err(|e| e.to_string())?;
            for _ in 0..2 {
                let bytes = sim.serialize(guid);
                let mut b = vec![1u8];
                b.extend_from_slice(&bytes[8..bytes.len() - 8]);
                seeds.push(b);
                sim.advance(6e-3).map_err(|e| e.to_string())?;
            }
        }
        "parameters" => {
            let mut p = Parameters::default();
            for k in 0..3 {
                let mut b = Vec::new();
                encode_parameters(&p, &mut b);
                seeds.push(b[1..].to_vec());
                match k {
                    0 => p.solver = SolverKind::FixedStep,
                    _ => p.wave_geometry = WaveGeometry::Spherical,
                }
            }
        }
        other => return Err(format!("unknown libFuzzer target {other} (known: {})", TARGETS.join(", "))),
    }
    Ok(seeds)
}

/// Writes the seeds of `target` into `dir` as seed-0, seed-1, ...
pub fn write_seeds(target: &str, dir: &std::path::Path) -> crate::Result<usize> {
    let seeds = seeds(target)?;
    for (k, b) in seeds.iter().enumerate() {
        crate::write(&dir.join(format!("seed-{k}")), b)?;
    }
    Ok(seeds.len())
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_target_has_seeds() {
        assert_eq!(super::seeds("deserialize").unwrap().len(), 5);
        assert_eq!(super::seeds("parameters").unwrap().len(), 3);
        assert!(super::seeds("other").is_err());
    }
}
