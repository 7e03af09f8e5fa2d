//! The sweep file (docs/sweeps.md): parsing with messages that name the key, and the
//! expansion into cases.

use super::rng::{self, Distribution};
use quadblast::model::{Parameters, PAPER_STANDOFFS};
use quadblast::variables::{self, Access, Causality, Kind};
use serde_json::{Map, Value};

/// A value as the file gives it.
#[derive(Debug, Clone, PartialEq)]
pub enum Given {
    Number(f64),
    Bool(bool),
    /// An enumeration item's name.
    Text(String),
}

impl Given {
    fn from_json(v: &Value) -> Option<Given> {
        match v {
            Value::Number(n) => n.as_f64().filter(|x| x.is_finite()).map(Given::Number),
            Value::Bool(b) => Some(Given::Bool(*b)),
            Value::String(s) => Some(Given::Text(s.clone())),
            _ => None,
        }
    }

    pub fn to_json(&self) -> Value {
        match self {
            Given::Number(x) => serde_json::json!(x),
            Given::Bool(b) => Value::Bool(*b),
            Given::Text(s) => Value::String(s.clone()),
        }
    }

    /// The number, for quantities that are numbers.
    pub fn number(&self) -> Option<f64> {
        match self {
            Given::Number(x) => Some(*x),
            _ => None,
        }
    }
}

/// A grid axis: one or more columns whose values are taken together.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// The key in the file.
    pub name: String,
    /// Canonical names of the columns.
    pub columns: Vec<String>,
    /// `values[i][c]`: the i-th point of column c.
    pub values: Vec<Vec<Given>>,
}

/// A random parameter.
#[derive(Debug, Clone, PartialEq)]
pub struct Random {
    pub name: String,
    pub distribution: Distribution,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// As written in the file (for the description).
    pub source: Value,
}

/// One entry of `parameters`, in file order.
#[derive(Debug, Clone, PartialEq)]
pub enum Entry {
    Constant(String, Given),
    Axis(Axis),
    Random(Random),
}

/// A parsed sweep file.
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    pub name: String,
    pub description: String,
    pub fmu: String,
    pub stop_time: f64,
    pub step: f64,
    pub seed: u64,
    pub draws: usize,
    pub entries: Vec<Entry>,
    pub outputs: Vec<String>,
}

/// One case: its index and every quantity's value by canonical name, in file order.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    pub index: usize,
    pub values: Vec<(String, Given)>,
}

/// The placement names (the vehicle on the ray from the charge) and their defaults.
pub const PLACEMENT: [(&str, f64); 3] = [("d0", 5.0), ("theta_B", 90.0), ("phi_B", 150.0)];
/// Shorthand: sets both drag coefficients.
pub const DRAG_COEFFICIENT: &str = "drag_coefficient";
/// Older names.
const ALIASES: [(&str, &str); 3] = [("W", "charge_mass"), ("C_D", DRAG_COEFFICIENT), ("rho", "air_density")];

/// Cases at most.
pub const MAX_CASES: usize = 10_000_000;

fn bad(file: &str, key: &str, what: impl std::fmt::Display) -> String {
    format!("{file}: \"{key}\": {what}")
}

/// The canonical name of a parameter key.
pub fn canonical(key: &str) -> &str {
    ALIASES.iter().find(|(a, _)| *a == key).map_or(key, |(_, c)| c)
}

/// What kind of value a canonical name takes, or why it is not known.
fn kind_of(name: &str) -> Result<Kind, String> {
    if PLACEMENT.iter().any(|(p, _)| *p == name) || name == DRAG_COEFFICIENT {
        return Ok(Kind::Real);
    }
    match variables::by_name(name) {
        Some(v) if matches!(v.causality, Causality::Parameter | Causality::Input) => Ok(v.kind()),
        Some(v) => Err(format!("{name} is {} variable, not a parameter or an input", article(v.causality_text()))),
        None => Err(format!(
            "{name} is not a parameter or an input of QuadBlast (nor d0, theta_B, phi_B, drag_coefficient, W, C_D, rho)"
        )),
    }
}

fn article(word: &str) -> String {
    format!("{} {word}", if word.starts_with(['a', 'e', 'i', 'o', 'u']) { "an" } else { "a" })
}

/// Checks that `v` suits the variable `name` of kind `kind`.
fn check_given(file: &str, key: &str, name: &str, kind: Kind, v: &Given) -> Result<(), String> {
    let ok = match (kind, v) {
        (Kind::Real, Given::Number(_)) | (Kind::Boolean, Given::Bool(_)) => true,
        (Kind::Enumeration, Given::Text(t)) => enum_value(name, t).is_some(),
        (Kind::Enumeration, Given::Number(x)) => {
            x.fract() == 0.0 && variables::by_name(name).and_then(|v| v.enum_type()).and_then(|t| t.item_name(*x as i32)).is_some()
        }
        _ => false,
    };
    if ok {
        Ok(())
    } else {
        let want = match kind {
            Kind::Real => "a finite number".to_string(),
            Kind::Boolean => "true or false".to_string(),
            Kind::Enumeration => variables::by_name(name)
                .and_then(|v| v.enum_type())
                .map_or(String::new(), |t| format!("one of {}", t.items_text())),
        };
        Err(bad(file, key, format!("{name} takes {want}, not {}", v.to_json())))
    }
}

/// The FMI value of an enumeration item of variable `name`.
pub fn enum_value(name: &str, item: &str) -> Option<i32> {
    let ty = variables::by_name(name)?.enum_type()?;
    ty.items.iter().position(|(n, _)| *n == item).map(|i| i as i32 + 1)
}

fn number(file: &str, key: &str, what: &str, v: Option<&Value>) -> Result<f64, String> {
    match v.and_then(Value::as_f64) {
        Some(x) if x.is_finite() => Ok(x),
        _ => Err(bad(file, key, format!("{what} must be a finite number, got {}", v.map_or("nothing".into(), |v| v.to_string())))),
    }
}

/// A range object's values.
fn range(file: &str, key: &str, o: &Map<String, Value>) -> Result<Vec<f64>, String> {
    for k in o.keys() {
        if !["from", "to", "count", "step"].contains(&k.as_str()) {
            return Err(bad(file, key, format!("unknown range key \"{k}\" (a range has from, to and count or step)")));
        }
    }
    let from = number(file, key, "\"from\"", o.get("from"))?;
    let to = number(file, key, "\"to\"", o.get("to"))?;
    match (o.get("count"), o.get("step")) {
        (Some(c), None) => {
            let n = c
                .as_u64()
                .filter(|&n| (1..=100_000).contains(&n))
                .ok_or_else(|| bad(file, key, format!("\"count\" must be an integer in [1, 100000], got {c}")))?;
            if n == 1 {
                if from != to {
                    return Err(bad(file, key, "\"count\": 1 needs \"from\" equal to \"to\""));
                }
                return Ok(vec![from]);
            }
            Ok((0..n).map(|i| from + (to - from) * i as f64 / (n - 1) as f64).collect())
        }
        (None, Some(s)) => {
            let s = number(file, key, "\"step\"", Some(s))?;
            if s <= 0.0 || to < from {
                return Err(bad(file, key, format!("\"step\" must be > 0 with \"to\" >= \"from\" (got from {from}, to {to}, step {s})")));
            }
            let n = ((to - from) / s + 1e-9).floor() as u64 + 1;
            if n > 100_000 {
                return Err(bad(file, key, format!("{n} values: at most 100000")));
            }
            Ok((0..n).map(|i| from + s * i as f64).collect())
        }
        _ => Err(bad(file, key, "a range needs exactly one of \"count\" and \"step\"")),
    }
}

const DISTRIBUTIONS: [(&str, [&str; 2]); 3] =
    [("uniform", ["low", "high"]), ("normal", ["mean", "std"]), ("lognormal", ["median", "sigma"])];

/// A random-draw object, if `o` is one.
fn random(file: &str, key: &str, name: &str, o: &Map<String, Value>) -> Result<Option<Random>, String> {
    let Some((dist_name, params)) = DISTRIBUTIONS.iter().find(|(d, _)| o.contains_key(*d)) else {
        return Ok(None);
    };
    for k in o.keys() {
        if k != dist_name && k != "min" && k != "max" {
            return Err(bad(file, key, format!("unknown key \"{k}\" in a {dist_name} draw (allowed: min, max)")));
        }
    }
    let inner = o[*dist_name]
        .as_object()
        .ok_or_else(|| bad(file, key, format!("\"{dist_name}\" takes an object {{\"{}\": .., \"{}\": ..}}", params[0], params[1])))?;
    for k in inner.keys() {
        if !params.contains(&k.as_str()) {
            return Err(bad(file, key, format!("unknown key \"{k}\" of \"{dist_name}\" (it takes {} and {})", params[0], params[1])));
        }
    }
    let a = number(file, key, &format!("\"{}\"", params[0]), inner.get(params[0]))?;
    let b = number(file, key, &format!("\"{}\"", params[1]), inner.get(params[1]))?;
    let distribution = match *dist_name {
        "uniform" if b > a => Distribution::Uniform { low: a, high: b },
        "uniform" => return Err(bad(file, key, format!("a uniform draw needs low < high, got {a} and {b}"))),
        "normal" if b > 0.0 => Distribution::Normal { mean: a, std: b },
        "normal" => return Err(bad(file, key, format!("\"std\" must be > 0, got {b}"))),
        _ if a > 0.0 && b > 0.0 => Distribution::LogNormal { median: a, sigma: b },
        _ => return Err(bad(file, key, format!("a lognormal draw needs median > 0 and sigma > 0, got {a} and {b}"))),
    };
    let bound = |k: &str| o.get(k).map(|v| number(file, key, &format!("\"{k}\""), Some(v))).transpose();
    let (min, max) = (bound("min")?, bound("max")?);
    if let (Some(lo), Some(hi)) = (min, max) {
        if lo > hi {
            return Err(bad(file, key, format!("\"min\" {lo} is above \"max\" {hi}")));
        }
    }
    if kind_of(name).ok() != Some(Kind::Real) {
        return Err(bad(file, key, format!("{name} is not a real quantity: it cannot be drawn at random")));
    }
    Ok(Some(Random { name: name.to_string(), distribution, min, max, source: Value::Object(o.clone()) }))
}

/// One entry of `parameters`.
fn entry(file: &str, key: &str, v: &Value) -> Result<Entry, String> {
    let name = canonical(key);
    let given_list = |name: &str, items: &[Value]| -> Result<Vec<Given>, String> {
        let kind = kind_of(name).map_err(|e| bad(file, key, e))?;
        if items.is_empty() {
            return Err(bad(file, key, "the list is empty"));
        }
        items
            .iter()
            .map(|x| {
                let g = Given::from_json(x).ok_or_else(|| bad(file, key, format!("{x} is not a number, a Boolean or an item name")))?;
                check_given(file, key, name, kind, &g)?;
                Ok(g)
            })
            .collect()
    };
    let axis = |name: &str, values: Vec<Given>| Entry::Axis(Axis {
        name: key.to_string(),
        columns: vec![name.to_string()],
        values: values.into_iter().map(|g| vec![g]).collect(),
    });
    match v {
        Value::Array(items) => Ok(axis(name, given_list(name, items)?)),
        Value::Object(o) if o.contains_key("zip") => {
            if o.len() != 1 {
                return Err(bad(file, key, "a zip object has the one key \"zip\""));
            }
            let zipped = o["zip"].as_object().filter(|z| !z.is_empty()).ok_or_else(|| {
                bad(file, key, "\"zip\" takes an object of lists of equal length, e.g. {\"theta_B\": [90, 60], \"phi_B\": [150, 120]}")
            })?;
            let mut columns = Vec::new();
            let mut lists = Vec::new();
            for (k, list) in zipped {
                let items = list.as_array().ok_or_else(|| bad(file, key, format!("\"{k}\" in the zip must be a list")))?;
                let column = canonical(k);
                if columns.iter().any(|c| c == column) {
                    return Err(bad(file, key, format!("{column} appears twice in the zip")));
                }
                lists.push(given_list(column, items)?);
                columns.push(column.to_string());
            }
            let n = lists[0].len();
            if let Some((c, l)) = columns.iter().zip(&lists).find(|(_, l)| l.len() != n) {
                return Err(bad(file, key, format!("the zipped lists differ in length: {} has {n} values, {c} has {}", columns[0], l.len())));
            }
            let values = (0..n).map(|i| lists.iter().map(|l| l[i].clone()).collect()).collect();
            Ok(Entry::Axis(Axis { name: key.to_string(), columns, values }))
        }
        Value::Object(o) => {
            if let Some(r) = random(file, key, name, o)? {
                return Ok(Entry::Random(r));
            }
            if kind_of(name).map_err(|e| bad(file, key, e))? != Kind::Real {
                return Err(bad(file, key, format!("{name} is not a real quantity: give a list, not a range")));
            }
            Ok(axis(name, range(file, key, o)?.into_iter().map(Given::Number).collect()))
        }
        other => {
            let kind = kind_of(name).map_err(|e| bad(file, key, e))?;
            let g = Given::from_json(other).ok_or_else(|| {
                bad(file, key, format!("expected a value, a list, a range, a zip or a random draw, got {other}"))
            })?;
            check_given(file, key, name, kind, &g)?;
            Ok(Entry::Constant(name.to_string(), g))
        }
    }
}

/// The `parameters` object of a file in the older form (top-level d0, cases,
/// theta_B, phi_B, W, C_D, rho; the paper's standoffs and directions by default).
fn legacy_parameters(file: &str, obj: &Map<String, Value>) -> Result<Map<String, Value>, String> {
    let mut p = Map::new();
    p.insert("d0".into(), obj.get("d0").cloned().unwrap_or_else(|| serde_json::json!(PAPER_STANDOFFS)));
    match obj.get("cases") {
        Some(cases) => {
            if obj.contains_key("theta_B") || obj.contains_key("phi_B") {
                return Err(format!("{file}: give either \"cases\" or \"theta_B\"/\"phi_B\", not both"));
            }
            let pairs = cases.as_array().filter(|a| !a.is_empty()).ok_or_else(|| {
                bad(file, "cases", "expected a non-empty list of [theta_B, phi_B] pairs in degrees")
            })?;
            let (mut theta, mut phi) = (Vec::new(), Vec::new());
            for pair in pairs {
                match pair.as_array().map(Vec::as_slice) {
                    Some([t, f]) if t.is_number() && f.is_number() => {
                        theta.push(t.clone());
                        phi.push(f.clone());
                    }
                    _ => return Err(bad(file, "cases", format!("{pair} is not a [theta_B, phi_B] pair"))),
                }
            }
            p.insert("direction".into(), serde_json::json!({"zip": {"theta_B": theta, "phi_B": phi}}));
        }
        None if obj.contains_key("theta_B") || obj.contains_key("phi_B") => {
            for k in ["theta_B", "phi_B"] {
                if let Some(v) = obj.get(k) {
                    p.insert(k.into(), v.clone());
                }
            }
        }
        None => {
            let (theta, phi): (Vec<f64>, Vec<f64>) = (1..=6).map(quadblast::model::paper_direction).unzip();
            p.insert("direction".into(), serde_json::json!({"zip": {"theta_B": theta, "phi_B": phi}}));
        }
    }
    for k in ["W", "C_D", "rho"] {
        if let Some(v) = obj.get(k) {
            p.insert(k.into(), v.clone());
        }
    }
    Ok(p)
}

const KEYS: [&str; 9] = ["name", "description", "fmu", "stop_time", "step", "seed", "draws", "parameters", "outputs"];
const LEGACY_KEYS: [&str; 7] = ["d0", "cases", "theta_B", "phi_B", "W", "C_D", "rho"];

/// Parses a sweep file's text (`file` names it in messages, and gives the default name).
pub fn parse(file: &str, text: &str) -> Result<Sweep, String> {
    let doc: Value = serde_json::from_str(text).map_err(|e| format!("{file}: not valid JSON: {e}"))?;
    let obj = doc.as_object().ok_or_else(|| format!("{file}: expected a JSON object with a \"parameters\" object"))?;
    let legacy = !obj.contains_key("parameters") && obj.keys().any(|k| LEGACY_KEYS.contains(&k.as_str()));
    for k in obj.keys() {
        let known = KEYS.contains(&k.as_str()) || (legacy && LEGACY_KEYS.contains(&k.as_str()));
        if !known {
            return Err(format!("{file}: unknown key \"{k}\" (allowed: {})", KEYS.join(", ")));
        }
    }
    let parameters = if legacy {
        legacy_parameters(file, obj)?
    } else {
        obj.get("parameters")
            .and_then(Value::as_object)
            .cloned()
            .ok_or_else(|| format!("{file}: \"parameters\" must be an object of parameter names (see docs/sweeps.md)"))?
    };
    let fmu = match obj.get("fmu") {
        None => "QuadBlast".to_string(),
        Some(Value::String(s)) if s == "QuadBlast" => s.clone(),
        Some(v) => return Err(bad(file, "fmu", format!("{v}: this sweep engine runs QuadBlast"))),
    };
    let positive = |key: &str, default: f64| -> Result<f64, String> {
        match obj.get(key) {
            None => Ok(default),
            Some(v) => match v.as_f64() {
                Some(x) if x.is_finite() && x > 0.0 => Ok(x),
                _ => Err(bad(file, key, format!("must be a number > 0, got {v}"))),
            },
        }
    };
    let stop_time = positive("stop_time", variables::DEFAULT_STOP_TIME)?;
    let step = positive("step", variables::DEFAULT_STEP_SIZE)?;
    if step > stop_time {
        return Err(bad(file, "step", format!("{step} s is longer than stop_time {stop_time} s")));
    }
    let seed = match obj.get("seed") {
        None => 0,
        Some(v) => v.as_u64().ok_or_else(|| bad(file, "seed", format!("must be an integer in [0, 2^64), got {v}")))?,
    };
    let mut entries = Vec::new();
    let mut seen: Vec<String> = Vec::new();
    for (key, v) in &parameters {
        let e = entry(file, key, v)?;
        let names: Vec<String> = match &e {
            Entry::Constant(n, _) => vec![n.clone()],
            Entry::Axis(a) => a.columns.clone(),
            Entry::Random(r) => vec![r.name.clone()],
        };
        for n in names {
            if seen.contains(&n) {
                return Err(bad(file, key, format!("{n} is given twice")));
            }
            seen.push(n);
        }
        entries.push(e);
    }
    let placed = PLACEMENT.iter().any(|(p, _)| seen.iter().any(|s| s == p));
    if placed {
        if let Some(n) = ["initial_x", "initial_y", "initial_z"].iter().find(|n| seen.iter().any(|s| s == *n)) {
            return Err(format!("{file}: \"parameters\": {n} and d0/theta_B/phi_B both place the vehicle: give one or the other"));
        }
    }
    if seen.iter().any(|s| s == DRAG_COEFFICIENT) {
        if let Some(n) = ["body_drag_coefficient", "motor_drag_coefficient"].iter().find(|n| seen.iter().any(|s| s == *n)) {
            return Err(format!("{file}: \"parameters\": {n} and drag_coefficient both set it: give one or the other"));
        }
    }
    let has_random = entries.iter().any(|e| matches!(e, Entry::Random(_)));
    let draws = match (obj.get("draws"), has_random) {
        (None, false) => 1,
        (None, true) => return Err(bad(file, "draws", "the file has random parameters: say how many draws per grid point")),
        (Some(v), _) => v
            .as_u64()
            .filter(|&n| (1..=MAX_CASES as u64).contains(&n))
            .ok_or_else(|| bad(file, "draws", format!("must be an integer >= 1, got {v}")))? as usize,
    };
    let all_outputs = crate::grid::output_names();
    let outputs = match obj.get("outputs") {
        None => all_outputs.iter().map(|s| s.to_string()).collect(),
        Some(Value::Array(list)) if !list.is_empty() => {
            let mut out = Vec::new();
            for v in list {
                let n = v.as_str().ok_or_else(|| bad(file, "outputs", format!("{v} is not an output name")))?;
                if !all_outputs.contains(&n) {
                    return Err(bad(file, "outputs", format!("{n} is not an output of QuadBlast (outputs: {})", all_outputs.join(", "))));
                }
                if out.iter().any(|o| o == n) {
                    return Err(bad(file, "outputs", format!("{n} is listed twice")));
                }
                out.push(n.to_string());
            }
            out
        }
        Some(v) => return Err(bad(file, "outputs", format!("expected a non-empty list of output names, got {v}"))),
    };
    let name = match obj.get("name") {
        None => std::path::Path::new(file).file_stem().map_or("sweep".into(), |s| s.to_string_lossy().into_owned()),
        Some(Value::String(s)) if !s.is_empty() && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-') => s.clone(),
        Some(v) => return Err(bad(file, "name", format!("must be a non-empty string of letters, digits, _ or -, got {v}"))),
    };
    let description = obj.get("description").and_then(Value::as_str).unwrap_or("").to_string();
    let sweep = Sweep { name, description, fmu, stop_time, step, seed, draws, entries, outputs };
    let n = sweep.case_count();
    if n > MAX_CASES {
        return Err(format!("{file}: {n} cases: at most {MAX_CASES}"));
    }
    Ok(sweep)
}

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

/// A value an FMU variable is set to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Setting {
    Real(f64),
    Boolean(bool),
    Integer(i32),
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

/// The paper's 36 cases (SPEC 8.3) as a sweep: d0 outer, the six directions zipped.
pub fn paper_sweep() -> Sweep {
    parse("paper.json", PAPER_SWEEP).expect("the paper's sweep parses")
}

/// The paper's sweep file (also written to `target/sweep/paper.json` by the sweep).
pub const PAPER_SWEEP: &str = r#"{
  "name": "paper",
  "description": "the paper's 36 cases (SPEC 8.3): six standoffs on six directions, W = 10 kg, 90 ms",
  "parameters": {
    "d0": [2.5, 5, 7.5, 10, 12.5, 15],
    "direction": {"zip": {"theta_B": [90, 60, 30, 0, -30, -60], "phi_B": [150, 120, 90, 60, 30, 0]}}
  }
}
"#;

/// The blast models side by side: Sadovskiy (the paper's), Kingery-Bulmash free-air and
/// surface bursts, on the default scenario's ray, d0 from 2.5 to 15 m.
pub const BLAST_MODELS_SWEEP: &str = r#"{
  "name": "blast_models",
  "description": "Sadovskiy, Kingery-Bulmash free air and Kingery-Bulmash surface burst: W = 10 kg, d0 = 2.5 to 15 m on the default ray, 90 ms",
  "parameters": {
    "model": {"zip": {"blast_model": ["Sadovskiy", "KingeryBulmash", "KingeryBulmash"], "burst_type": ["FreeAir", "FreeAir", "Surface"]}},
    "d0": {"from": 2.5, "to": 15, "count": 51}
  }
}
"#;

/// The paper's Figure 14 grid: C_D and rho each 1.0, 1.1, ..., 1.5 times nominal, d0 =
/// 5 m, case 1.
pub const DRAG_SWEEP: &str = r#"{
  "name": "drag",
  "description": "the paper's Figure 14: drag coefficient and air density 1.0 to 1.5 times nominal, d0 = 5 m, case 1",
  "parameters": {
    "drag_coefficient": {"from": 0.47, "to": 0.705, "count": 6},
    "air_density": {"from": 1.225, "to": 1.8375, "count": 6}
  }
}
"#;

#[cfg(test)]
mod tests {
    use super::*;

    fn sweep(text: &str) -> Result<Sweep, String> {
        parse("t.json", text)
    }

    #[test]
    fn the_paper_sweep_is_spec_8_3() {
        let s = paper_sweep();
        let cases = s.cases().unwrap();
        assert_eq!(cases.len(), 36);
        assert_eq!(s.columns(), ["d0", "theta_B", "phi_B"]);
        // The same cases, in the same order, as the model crate's paper grid.
        for (case, (d0, i)) in cases.iter().zip(quadblast::model::paper_grid()) {
            let (p, thrust) = case.model_inputs().unwrap();
            let want = Parameters::default().on_paper_ray(d0, i);
            assert_eq!((p.initial_x, p.initial_y, p.initial_z), (want.initial_x, want.initial_y, want.initial_z), "{case:?}");
            assert_eq!(Parameters { initial_x: 0.0, initial_y: 0.0, initial_z: 0.0, ..p }, Parameters { initial_x: 0.0, initial_y: 0.0, initial_z: 0.0, ..Parameters::default() });
            assert_eq!(thrust, variables::INPUT_START);
        }
        // Case 6 (d0 = 5 m, direction 1) is the default scenario's position, to rounding.
        let p = cases[6].model_inputs().unwrap().0;
        let d = Parameters::default();
        assert!((p.initial_x - d.initial_x).abs() < 1e-15 && (p.initial_y - d.initial_y).abs() < 1e-15 && (p.initial_z - d.initial_z).abs() < 1e-15);
    }

    #[test]
    fn grid_order_zip_and_draws() {
        let s = sweep(
            r#"{"seed": 3, "draws": 4, "parameters": {
                "W": [1, 2],
                "dir": {"zip": {"theta_B": [90, 60, 30], "phi_B": [150, 120, 90]}},
                "detonation_time": 1.0,
                "C_D": {"normal": {"mean": 0.47, "std": 0.05}, "min": 0.4, "max": 0.55},
                "blast_model": "Constant"}}"#,
        )
        .unwrap();
        assert_eq!(s.columns(), ["charge_mass", "theta_B", "phi_B", "drag_coefficient"]);
        let cases = s.cases().unwrap();
        assert_eq!(cases.len(), 2 * 3 * 4);
        // First key slowest, draws innermost.
        assert_eq!(cases[0].get("charge_mass"), Some(&Given::Number(1.0)));
        assert_eq!(cases[12].get("charge_mass"), Some(&Given::Number(2.0)));
        assert_eq!(cases[4].get("theta_B"), Some(&Given::Number(60.0)));
        assert_eq!(cases[4].get("phi_B"), Some(&Given::Number(120.0)));
        // Common random numbers: draw j is the same at every grid point.
        for k in 0..cases.len() {
            assert_eq!(cases[k].get("drag_coefficient"), cases[k % 4].get("drag_coefficient"));
            let x = cases[k].get("drag_coefficient").unwrap().number().unwrap();
            assert!((0.4..=0.55).contains(&x));
        }
        assert_ne!(cases[0].get("drag_coefficient"), cases[1].get("drag_coefficient"));
        let (p, _) = cases[5].model_inputs().unwrap();
        assert_eq!(p.charge_mass, 1.0);
        assert_eq!(p.detonation_time, 1.0);
        assert_eq!(p.blast_model, quadblast::model::BlastModel::Constant);
        assert_eq!(p.body_drag_coefficient, p.motor_drag_coefficient);
        // More draws keep the first ones.
        let more = sweep(&r#"{"seed": 3, "draws": 9, "parameters": {"C_D": {"normal": {"mean": 0.47, "std": 0.05}}}}"#).unwrap();
        let fewer = sweep(&r#"{"seed": 3, "draws": 4, "parameters": {"C_D": {"normal": {"mean": 0.47, "std": 0.05}}}}"#).unwrap();
        assert_eq!(&more.cases().unwrap()[..4].iter().map(|c| c.values.clone()).collect::<Vec<_>>(),
                   &fewer.cases().unwrap().iter().map(|c| c.values.clone()).collect::<Vec<_>>());
    }

    #[test]
    fn legacy_files_read_as_before() {
        let s = sweep(r#"{"d0": {"from": 5, "to": 10, "count": 3}, "cases": [[90, 150]], "C_D": [0.47, 0.5]}"#).unwrap();
        let cases = s.cases().unwrap();
        assert_eq!(cases.len(), 6);
        assert_eq!(cases[2].get("d0"), Some(&Given::Number(7.5)));
        assert_eq!(cases[1].get("drag_coefficient"), Some(&Given::Number(0.5)));
        let s = sweep(r#"{"d0": 5, "theta_B": [0, 90], "phi_B": {"from": 60, "to": 120, "step": 30}}"#).unwrap();
        assert_eq!(s.cases().unwrap().len(), 6);
        let all = sweep(r#"{"W": 10}"#).unwrap();
        assert_eq!(all.cases().unwrap().len(), 36);
    }

    #[test]
    fn bad_files_are_refused_naming_the_key() {
        for (text, needle) in [
            (r#"{"parameters": {"dzero": [1]}}"#, "\"dzero\": dzero is not a parameter"),
            (r#"{"parameters": {"x": [1]}}"#, "x is an output variable"),
            (r#"{"parameters": {"W": "ten"}}"#, "charge_mass takes a finite number"),
            (r#"{"parameters": {"d0": {"from": 1, "to": 2}}}"#, "exactly one of"),
            (r#"{"parameters": {"blast_model": ["Sadovsky"]}}"#, "one of 1 = Sadovskiy"),
            (r#"{"parameters": {"blast_enabled": 1}}"#, "true or false"),
            (r#"{"parameters": {"d0": {"uniform": {"low": 3, "high": 2}}}, "draws": 2}"#, "low < high"),
            (r#"{"parameters": {"d0": {"uniform": {"low": 1, "high": 2}}}}"#, "\"draws\""),
            (r#"{"parameters": {"d0": [1], "initial_x": 2}}"#, "both place the vehicle"),
            (r#"{"parameters": {"dir": {"zip": {"theta_B": [1, 2], "phi_B": [3]}}}}"#, "differ in length"),
            (r#"{"parameters": {"W": 1, "charge_mass": 2}}"#, "charge_mass is given twice"),
            (r#"{"parameters": {}, "outputs": ["vy", "zz"]}"#, "zz is not an output"),
            (r#"{"parameters": {}, "frobnicate": 1}"#, "unknown key \"frobnicate\""),
            (r#"{"parameters": {}, "fmu": "Other"}"#, "\"fmu\""),
            ("[1]", "JSON object"),
        ] {
            let e = sweep(text).unwrap_err();
            assert!(e.contains(needle), "{text}: {e}");
        }
    }
}
