//! [`ModelDescription::validate`]: the structural rules of FMI 2.0 section 2.2.

use super::types::{
    allowed_initials, combination_allowed, Causality, Initial, ModelDescription, SimpleType, Unit,
    Variability, VariableType,
};
use std::collections::{HashMap, HashSet};

impl ModelDescription {
    /// Checks the structural rules of FMI 2.0 section 2.2 and returns every
    /// violation found, one per line.
    ///
    /// Checked: model name and identifier, naming convention; unique unit,
    /// type, log category and variable names; unique value references per
    /// base type (Real, Integer+Enumeration, Boolean, String); declared types
    /// and units that exist; the causality/variability table, continuous only
    /// for Real, allowed `initial` values, start values required (inputs,
    /// initial exact/approx) or forbidden (initial calculated, independent);
    /// `min <= start <= max`; finite numbers; text XML 1.0 can represent.
    pub fn validate(&self) -> Result<(), String> {
        let mut errors = Vec::new();
        self.validate_header(&mut errors);
        self.validate_units_and_types(&mut errors);
        self.validate_variables(&mut errors);
        self.validate_text(&mut errors);
        if errors.is_empty() {
            Ok(())
        } else {
            Err(errors.join("\n"))
        }
    }

    fn validate_header(&self, errors: &mut Vec<String>) {
        if self.model_name.is_empty() {
            errors.push("modelName is empty".into());
        }
        let id = &self.co_simulation.model_identifier;
        let c_identifier = id
            .chars()
            .next()
            .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
            && id.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
        if !c_identifier {
            errors.push(format!(
                "modelIdentifier \"{id}\" is not a valid C identifier (it prefixes the FMU's function and file names)"
            ));
        }
        let convention = &self.variable_naming_convention;
        if convention != "flat" && convention != "structured" {
            errors.push(format!(
                "variableNamingConvention \"{convention}\" must be \"flat\" or \"structured\""
            ));
        }
        check_names(
            errors,
            self.log_categories.iter().map(|c| c.name.as_str()),
            "a log category has an empty name",
            |name| format!("duplicate log category \"{name}\""),
        );
        if let Some(e) = &self.default_experiment {
            for (what, value) in e.numbers() {
                if let Some(v) = value {
                    check_finite(errors, &format!("DefaultExperiment {what}"), v);
                }
            }
            if let (Some(start), Some(stop)) = (e.start_time, e.stop_time) {
                if stop < start {
                    errors.push(format!(
                        "DefaultExperiment stopTime {stop} is before startTime {start}"
                    ));
                }
            }
            for (what, value) in [("tolerance", e.tolerance), ("stepSize", e.step_size)] {
                if let Some(v) = value {
                    if v <= 0.0 {
                        errors.push(format!("DefaultExperiment {what} {v} must be positive"));
                    }
                }
            }
        }
    }

    fn unit(&self, name: &str) -> Option<&Unit> {
        self.unit_definitions.iter().find(|u| u.name == name)
    }

    /// Checks that `unit` / `display_unit` (as used by `what`) are defined.
    fn check_unit_ref(
        &self,
        errors: &mut Vec<String>,
        what: &str,
        unit: Option<&str>,
        display_unit: Option<&str>,
    ) {
        let unit_def = match unit {
            Some(u) => match self.unit(u) {
                Some(def) => Some(def),
                None => {
                    errors.push(format!(
                        "{what} uses unit \"{u}\" which is not in UnitDefinitions"
                    ));
                    None
                }
            },
            None => None,
        };
        if let Some(d) = display_unit {
            match (unit, unit_def) {
                (None, _) => errors.push(format!("{what} has displayUnit \"{d}\" but no unit")),
                (Some(u), Some(def)) if !def.display_units.iter().any(|x| x.name == d) => errors
                    .push(format!(
                        "{what} uses displayUnit \"{d}\" which unit \"{u}\" does not define"
                    )),
                _ => {}
            }
        }
    }

    fn validate_units_and_types(&self, errors: &mut Vec<String>) {
        check_names(
            errors,
            self.unit_definitions.iter().map(|u| u.name.as_str()),
            "a unit has an empty name",
            |name| format!("duplicate unit \"{name}\""),
        );
        for unit in &self.unit_definitions {
            if let Some(b) = &unit.base_unit {
                check_finite(
                    errors,
                    &format!("unit \"{}\" BaseUnit factor", unit.name),
                    b.factor,
                );
                check_finite(
                    errors,
                    &format!("unit \"{}\" BaseUnit offset", unit.name),
                    b.offset,
                );
            }
            check_names(
                errors,
                unit.display_units.iter().map(|d| d.name.as_str()),
                &format!("unit \"{}\" has a display unit with an empty name", unit.name),
                |name| format!("unit \"{}\" defines display unit \"{name}\" twice", unit.name),
            );
            for d in &unit.display_units {
                let what = format!("display unit \"{}\" of unit \"{}\"", d.name, unit.name);
                check_finite(errors, &format!("{what} factor"), d.factor);
                check_finite(errors, &format!("{what} offset"), d.offset);
            }
        }

        check_names(
            errors,
            self.type_definitions.iter().map(SimpleType::name),
            "a type definition has an empty name",
            |name| format!("duplicate type definition \"{name}\""),
        );
        for ty in &self.type_definitions {
            let name = ty.name();
            match ty {
                SimpleType::Enumeration { items, .. } => {
                    if items.is_empty() {
                        errors.push(format!("enumeration type \"{name}\" has no items"));
                    }
                    check_names(
                        errors,
                        items.iter().map(|item| item.name.as_str()),
                        &format!("enumeration type \"{name}\" has an item with an empty name"),
                        |item| format!("enumeration type \"{name}\" has item \"{item}\" twice"),
                    );
                }
                SimpleType::Real {
                    unit, display_unit, ..
                } => self.check_unit_ref(
                    errors,
                    &format!("type \"{name}\""),
                    unit.as_deref(),
                    display_unit.as_deref(),
                ),
            }
        }
    }

    fn validate_variables(&self, errors: &mut Vec<String>) {
        let mut names = HashSet::new();
        let mut references: HashMap<(&str, u32), &str> = HashMap::new();
        let mut independents = 0;
        for v in &self.variables {
            let what = format!("variable \"{}\"", v.name);
            if v.name.is_empty() {
                errors.push(format!(
                    "a variable with valueReference {} has an empty name",
                    v.value_reference
                ));
            } else if !names.insert(v.name.as_str()) {
                errors.push(format!("duplicate variable name \"{}\"", v.name));
            }
            let space = v.ty.value_reference_space();
            if let Some(other) = references.insert((space, v.value_reference), &v.name) {
                errors.push(format!(
                    "variables \"{other}\" and \"{}\" share {space} valueReference {}",
                    v.name, v.value_reference
                ));
            }

            let (c, var) = (v.causality, v.variability);
            if !combination_allowed(c, var) {
                errors.push(format!(
                    "{what}: causality \"{}\" with variability \"{}\" is not allowed by FMI 2.0",
                    c.as_str(),
                    var.as_str()
                ));
            } else if let Some(initial) = v.initial {
                let allowed = allowed_initials(c, var);
                if !allowed.contains(&initial) {
                    let allowed: Vec<&str> = allowed.iter().map(|i| i.as_str()).collect();
                    errors.push(format!(
                        "{what}: initial \"{}\" is not allowed for causality \"{}\" and variability \"{}\" (allowed: {})",
                        initial.as_str(),
                        c.as_str(),
                        var.as_str(),
                        if allowed.is_empty() { "none".to_string() } else { allowed.join(", ") }
                    ));
                }
            }
            let is_real = matches!(v.ty, VariableType::Real { .. });
            if var == Variability::Continuous && !is_real {
                errors.push(format!(
                    "{what}: only Real variables may be continuous, this is {}",
                    v.ty.element_name()
                ));
            }
            if c == Causality::Independent {
                independents += 1;
                if !is_real {
                    errors.push(format!("{what}: the independent variable must be Real"));
                }
            }

            let initial = v.effective_initial();
            let needs_start =
                c == Causality::Input || matches!(initial, Some(Initial::Exact | Initial::Approx));
            let forbids_start = c == Causality::Independent || initial == Some(Initial::Calculated);
            if needs_start && !v.ty.has_start() {
                errors.push(format!(
                    "{what}: a start value is required (causality \"{}\", initial \"{}\")",
                    c.as_str(),
                    initial.map_or("none", Initial::as_str)
                ));
            }
            if forbids_start && v.ty.has_start() {
                errors.push(format!(
                    "{what}: a start value is not allowed (causality \"{}\", initial \"{}\")",
                    c.as_str(),
                    initial.map_or("none", Initial::as_str)
                ));
            }

            self.validate_type(errors, &what, &v.ty);
        }
        if independents > 1 {
            errors.push(format!(
                "{independents} variables have causality \"independent\"; at most one may"
            ));
        }
    }

    fn validate_type(&self, errors: &mut Vec<String>, what: &str, ty: &VariableType) {
        match ty {
            VariableType::Real {
                declared_type,
                unit,
                display_unit,
                start,
                min,
                max,
                ..
            } => {
                let mut effective_unit = unit.as_deref();
                let mut effective_display = display_unit.as_deref();
                if let Some(d) = declared_type {
                    match self.type_definitions.iter().find(|t| t.name() == d) {
                        Some(SimpleType::Real {
                            unit: type_unit,
                            display_unit: type_display,
                            ..
                        }) => {
                            // Each attribute the variable leaves out comes from its type.
                            effective_unit = effective_unit.or(type_unit.as_deref());
                            effective_display = effective_display.or(type_display.as_deref());
                        }
                        Some(SimpleType::Enumeration { .. }) => errors.push(format!(
                            "{what}: declaredType \"{d}\" is an enumeration, not a Real type"
                        )),
                        None => errors.push(format!(
                            "{what}: declaredType \"{d}\" is not in TypeDefinitions"
                        )),
                    }
                }
                self.check_unit_ref(errors, what, effective_unit, effective_display);
                for (name, value) in ty.real_numbers() {
                    if let Some(x) = value {
                        check_finite(errors, &format!("{what} {name}"), x);
                    }
                }
                check_range(errors, what, *start, *min, *max);
            }
            VariableType::Integer { start, min, max } => {
                check_range(errors, what, *start, *min, *max);
            }
            VariableType::Enumeration {
                declared_type,
                start,
                min,
                max,
            } => {
                match self.type_definitions.iter().find(|t| t.name() == declared_type) {
                    Some(SimpleType::Enumeration { items, .. }) => {
                        let count = i32::try_from(items.len()).unwrap_or(i32::MAX);
                        for (name, value) in [("start", start), ("min", min), ("max", max)] {
                            if let Some(x) = value {
                                if !(1..=count).contains(x) {
                                    errors.push(format!(
                                        "{what}: {name} {x} is not an item of enumeration \"{declared_type}\" (1..={count})"
                                    ));
                                }
                            }
                        }
                    }
                    Some(SimpleType::Real { .. }) => errors.push(format!(
                        "{what}: declaredType \"{declared_type}\" is a Real type, not an enumeration"
                    )),
                    None => errors.push(format!(
                        "{what}: declaredType \"{declared_type}\" is not in TypeDefinitions"
                    )),
                }
                check_range(errors, what, *start, *min, *max);
            }
            VariableType::Boolean { .. } | VariableType::String { .. } => {}
        }
    }

    /// XML 1.0 cannot carry most control characters even escaped.
    fn validate_text(&self, errors: &mut Vec<String>) {
        let xml = self.to_xml();
        for (line_number, line) in xml.lines().enumerate() {
            if let Some(c) = line
                .chars()
                .find(|&c| (c < ' ' && c != '\t') || c == '\u{FFFE}' || c == '\u{FFFF}')
            {
                errors.push(format!(
                    "modelDescription.xml line {} contains character U+{:04X}, which XML 1.0 cannot represent: {}",
                    line_number + 1,
                    c as u32,
                    line.trim()
                ));
            }
        }
    }
}

/// Reports each empty name among `names` with `empty`, and each repeated one
/// with `twice(name)`.
fn check_names<'a>(
    errors: &mut Vec<String>,
    names: impl IntoIterator<Item = &'a str>,
    empty: &str,
    twice: impl Fn(&str) -> String,
) {
    let mut seen = HashSet::new();
    for name in names {
        if name.is_empty() {
            errors.push(empty.to_string());
        } else if !seen.insert(name) {
            errors.push(twice(name));
        }
    }
}

fn check_finite(errors: &mut Vec<String>, what: &str, value: f64) {
    if !value.is_finite() {
        errors.push(format!(
            "{what} is {value}; only finite numbers are allowed"
        ));
    }
}

fn check_range<T: PartialOrd + std::fmt::Display + Copy>(
    errors: &mut Vec<String>,
    what: &str,
    start: Option<T>,
    min: Option<T>,
    max: Option<T>,
) {
    if let (Some(lo), Some(hi)) = (min, max) {
        if lo > hi {
            errors.push(format!("{what}: min {lo} is greater than max {hi}"));
        }
    }
    if let Some(s) = start {
        if min.is_some_and(|lo| s < lo) || max.is_some_and(|hi| s > hi) {
            let show = |x: Option<T>| x.map_or("-".to_string(), |x| x.to_string());
            errors.push(format!(
                "{what}: start {s} is outside [min {}, max {}]",
                show(min),
                show(max)
            ));
        }
    }
}
