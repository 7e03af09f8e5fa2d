//! The expansion of a sweep into cases (grid points and draws), and what each case sets.

use super::{enum_value, Axis, Case, Entry, Given, Random, Setting, Sweep, DRAG_COEFFICIENT, PLACEMENT};
use crate::sweep::rng;
use quadblast::model::Parameters;
use quadblast::variables::{self, Access, Kind};

impl Sweep {
    /// The grid axes, in file order.
    pub fn axes(&self) -> impl Iterator<Item = &Axis> {
        self.entries.iter().filter_map(|e| match e {
            Entry::Axis(a) => Some(a),
            _ => None,
        })
    }

    /// The random parameters, in file order.
    pub fn random(&self) -> impl Iterator<Item = &Random> {
        self.entries.iter().filter_map(|e| match e {
            Entry::Random(r) => Some(r),
            _ => None,
        })
    }

    /// Grid points: the product of the axes' lengths.
    pub fn grid_points(&self) -> usize {
        self.axes().map(|a| a.values.len()).fold(1usize, usize::saturating_mul)
    }

    pub fn case_count(&self) -> usize {
        self.grid_points().saturating_mul(self.draws)
    }

    /// The table's parameter columns: each axis's columns and each random parameter, in
    /// file order.
    pub fn columns(&self) -> Vec<String> {
        let mut out = Vec::new();
        for e in &self.entries {
            match e {
                Entry::Axis(a) => out.extend(a.columns.iter().cloned()),
                Entry::Random(r) => out.push(r.name.clone()),
                Entry::Constant(..) => {}
            }
        }
        out
    }

    /// Every case, in index order: grid point outer (first axis slowest), draw inner.
    pub fn cases(&self) -> Result<Vec<Case>, String> {
        let axes: Vec<&Axis> = self.axes().collect();
        // Draw j of every random parameter: the same at every grid point.
        let mut draws: Vec<Vec<f64>> = Vec::new();
        for r in self.random() {
            draws.push(
                (0..self.draws as u64)
                    .map(|j| rng::draw(self.seed, &r.name, j, &r.distribution, r.min, r.max))
                    .collect::<Result<_, _>>()?,
            );
        }
        let mut cases = Vec::with_capacity(self.case_count());
        for g in 0..self.grid_points() {
            // The index of grid point g along each axis (the last axis fastest).
            let mut rest = g;
            let mut at = vec![0; axes.len()];
            for (k, a) in axes.iter().enumerate().rev() {
                at[k] = rest % a.values.len();
                rest /= a.values.len();
            }
            for j in 0..self.draws {
                let mut values = Vec::new();
                let (mut ai, mut ri) = (0, 0);
                for e in &self.entries {
                    match e {
                        Entry::Constant(n, v) => values.push((n.clone(), v.clone())),
                        Entry::Axis(a) => {
                            for (c, v) in a.columns.iter().zip(&a.values[at[ai]]) {
                                values.push((c.clone(), v.clone()));
                            }
                            ai += 1;
                        }
                        Entry::Random(r) => {
                            values.push((r.name.clone(), Given::Number(draws[ri][j])));
                            ri += 1;
                        }
                    }
                }
                cases.push(Case { index: cases.len(), values });
            }
        }
        Ok(cases)
    }
}

impl Case {
    /// The value of `name` in this case, if the file gives it.
    pub fn get(&self, name: &str) -> Option<&Given> {
        self.values.iter().find(|(n, _)| n == name).map(|p| &p.1)
    }

    /// The FMU variables this case sets, by name, with their values: placement becomes
    /// initial_x/y/z (docs/sweeps.md gives the formula), drag_coefficient both drag
    /// coefficients, item names their values.
    pub fn settings(&self) -> Vec<(&'static str, Setting)> {
        let defaults = Parameters::default();
        let mut out = Vec::new();
        for (name, v) in &self.values {
            if PLACEMENT.iter().any(|(p, _)| p == name) {
                continue;
            }
            if name == DRAG_COEFFICIENT {
                let x = v.number().unwrap_or(f64::NAN);
                out.push(("body_drag_coefficient", Setting::Real(x)));
                out.push(("motor_drag_coefficient", Setting::Real(x)));
                continue;
            }
            let Some(var) = variables::by_name(name) else { continue };
            let setting = match (var.kind(), v) {
                (Kind::Boolean, Given::Bool(b)) => Setting::Boolean(*b),
                (Kind::Enumeration, Given::Text(t)) => Setting::Integer(enum_value(name, t).unwrap_or(0)),
                (Kind::Enumeration, Given::Number(x)) => Setting::Integer(*x as i32),
                (_, g) => Setting::Real(g.number().unwrap_or(f64::NAN)),
            };
            out.push((var.name, setting));
        }
        if PLACEMENT.iter().any(|(p, _)| self.get(p).is_some()) {
            let num = |n: &str, default: f64| self.get(n).and_then(Given::number).unwrap_or(default);
            let d0 = num("d0", PLACEMENT[0].1);
            let t = num("theta_B", PLACEMENT[1].1).to_radians();
            let f = num("phi_B", PLACEMENT[2].1).to_radians();
            let (bx, by, bz) = (num("blast_x", defaults.blast_x), num("blast_y", defaults.blast_y), num("blast_z", defaults.blast_z));
            out.push(("initial_x", Setting::Real(bx + d0 * f.sin() * t.cos())));
            out.push(("initial_y", Setting::Real(by + d0 * f.sin() * t.sin())));
            out.push(("initial_z", Setting::Real(bz + d0 * f.cos())));
        }
        out
    }

    /// The model's parameters and thrust inputs for this case (the same settings the FMU
    /// receives, applied through the variable table). `Err` for a setting the table
    /// refuses (an enumeration value that is not an item).
    pub fn model_inputs(&self) -> Result<(Parameters, [f64; 4]), String> {
        let mut p = Parameters::default();
        let mut thrust = variables::INPUT_START;
        for (name, s) in self.settings() {
            let var = variables::by_name(name).ok_or_else(|| format!("no variable {name}"))?;
            match (var.access, s) {
                (Access::Real { set, .. }, Setting::Real(x)) => set(&mut p, x),
                (Access::Input { index, .. }, Setting::Real(x)) => thrust[index] = x,
                (Access::Boolean { set, .. }, Setting::Boolean(b)) => set(&mut p, b),
                (Access::Enumeration { set, ty, .. }, Setting::Integer(k)) => {
                    if !set(&mut p, k) {
                        return Err(format!("{name}: {k} is not one of {}", ty.items_text()));
                    }
                }
                _ => return Err(format!("{name}: a {s:?} does not fit its type")),
            }
        }
        Ok((p, thrust))
    }

    /// The table's parameter cells of this case, for `columns`.
    pub fn cells(&self, columns: &[String]) -> Vec<Given> {
        columns.iter().map(|c| self.get(c).cloned().unwrap_or(Given::Number(f64::NAN))).collect()
    }
}
