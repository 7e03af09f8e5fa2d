//! The FMI 2.0 model description (`modelDescription.xml`).
//!
//! Implements the parts of FMI 2.0.x section 2.2 ("FMU Description Schema")
//! that a Co-Simulation FMU needs:
//!
//! * 2.2.1 the root `<fmiModelDescription>` attributes (without
//!   `generationDateAndTime`, so that output is reproducible),
//! * 2.2.2 `<UnitDefinitions>`, 2.2.3 `<TypeDefinitions>`,
//!   2.2.4 `<LogCategories>`, 2.2.5 `<DefaultExperiment>`,
//! * 2.2.7 `<ModelVariables>` with the causality / variability / initial
//!   rules that [`ModelDescription::validate`] checks,
//! * 2.2.8 `<ModelStructure>` (`<Outputs>` and `<InitialUnknowns>`),
//! * 4.3.1 the `<CoSimulation>` capability flags.
//!
//! [`ModelDescription::to_xml`] is deterministic: the same value always gives
//! the same bytes, and [`ModelDescription::content_guid`] derives the GUID from
//! those bytes.

use sha2::{Digest, Sha256};
use std::collections::{HashMap, HashSet};

/// `causality` of a scalar variable (FMI 2.0 section 2.2.7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Causality {
    /// Independent parameter, set by the environment (needs a start value).
    Parameter,
    /// Parameter computed from other parameters during initialization.
    CalculatedParameter,
    /// Set from outside; needs a start value.
    Input,
    /// Computed by the FMU and exposed to the environment.
    Output,
    /// Internal variable exposed for inspection only.
    Local,
    /// The independent variable (usually time); at most one.
    Independent,
}

impl Causality {
    /// The attribute value used in the XML ("parameter", "calculatedParameter", ...).
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}

/// `variability` of a scalar variable (FMI 2.0 section 2.2.7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialization.
    Fixed,
    /// Changes only at events, may be set by the environment between steps.
    Tunable,
    /// Changes only at events.
    Discrete,
    /// Changes continuously; only Real variables may be continuous.
    Continuous,
}

impl Variability {
    /// The attribute value used in the XML ("constant", "fixed", ...).
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// `initial` of a scalar variable (FMI 2.0 section 2.2.7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Initial {
    /// Initialized with the start value.
    Exact,
    /// Iteration variable started from the start value.
    Approx,
    /// Computed from other variables; has no start value.
    Calculated,
}

impl Initial {
    /// The attribute value used in the XML ("exact", "approx", "calculated").
    pub fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

/// The type element inside a `<ScalarVariable>` (FMI 2.0 section 2.2.7).
#[derive(Debug, Clone, PartialEq)]
pub enum VariableType {
    /// `<Real declaredType unit displayUnit start min max nominal/>`.
    Real {
        declared_type: Option<String>,
        unit: Option<String>,
        display_unit: Option<String>,
        start: Option<f64>,
        min: Option<f64>,
        max: Option<f64>,
        nominal: Option<f64>,
    },
    /// `<Integer start min max/>`.
    Integer {
        start: Option<i32>,
        min: Option<i32>,
        max: Option<i32>,
    },
    /// `<Boolean start/>`.
    Boolean { start: Option<bool> },
    /// `<Enumeration declaredType start min max/>`; `declared_type` names a
    /// [`SimpleType::Enumeration`].
    Enumeration {
        declared_type: String,
        start: Option<i32>,
        min: Option<i32>,
        max: Option<i32>,
    },
    /// `<String start/>`.
    String { start: Option<String> },
}

impl VariableType {
    /// The XML element name ("Real", "Integer", ...).
    pub fn element_name(&self) -> &'static str {
        match self {
            VariableType::Real { .. } => "Real",
            VariableType::Integer { .. } => "Integer",
            VariableType::Boolean { .. } => "Boolean",
            VariableType::Enumeration { .. } => "Enumeration",
            VariableType::String { .. } => "String",
        }
    }

    /// The value-reference space of this type: FMI 2.0 addresses Real,
    /// Integer (shared with Enumeration), Boolean and String variables
    /// through separate `fmi2Get*`/`fmi2Set*` functions, so value references
    /// need only be unique within each space.
    pub fn value_reference_space(&self) -> &'static str {
        match self {
            VariableType::Real { .. } => "Real",
            VariableType::Integer { .. } | VariableType::Enumeration { .. } => {
                "Integer/Enumeration"
            }
            VariableType::Boolean { .. } => "Boolean",
            VariableType::String { .. } => "String",
        }
    }

    fn has_start(&self) -> bool {
        match self {
            VariableType::Real { start, .. } => start.is_some(),
            VariableType::Integer { start, .. } => start.is_some(),
            VariableType::Boolean { start } => start.is_some(),
            VariableType::Enumeration { start, .. } => start.is_some(),
            VariableType::String { start } => start.is_some(),
        }
    }
}

/// One `<ScalarVariable>` (FMI 2.0 section 2.2.7).
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    pub value_reference: u32,
    /// Written only when not empty.
    pub description: String,
    pub causality: Causality,
    pub variability: Variability,
    /// `None` writes no `initial` attribute, meaning the default of the FMI
    /// 2.0 table for this causality and variability.
    pub initial: Option<Initial>,
    pub ty: VariableType,
}

impl ScalarVariable {
    /// `initial` as given, or the FMI 2.0 default for this causality and
    /// variability (`None` where `initial` is not defined, e.g. inputs).
    pub fn effective_initial(&self) -> Option<Initial> {
        self.initial
            .or_else(|| default_initial(self.causality, self.variability))
    }
}

/// The default `initial` of FMI 2.0 section 2.2.7 (table of cases A-E).
fn default_initial(causality: Causality, variability: Variability) -> Option<Initial> {
    use Causality as C;
    use Variability as V;
    match (causality, variability) {
        (C::Output | C::Local, V::Constant) => Some(Initial::Exact),
        (C::Parameter, V::Fixed | V::Tunable) => Some(Initial::Exact),
        (C::CalculatedParameter | C::Local, V::Fixed | V::Tunable) => Some(Initial::Calculated),
        (C::Output | C::Local, V::Discrete | V::Continuous) => Some(Initial::Calculated),
        _ => None,
    }
}

/// Whether FMI 2.0 section 2.2.7 allows this causality / variability pair.
fn combination_allowed(causality: Causality, variability: Variability) -> bool {
    use Causality as C;
    use Variability as V;
    matches!(
        (causality, variability),
        (C::Output | C::Local, V::Constant)
            | (
                C::Parameter | C::CalculatedParameter | C::Local,
                V::Fixed | V::Tunable
            )
            | (C::Input | C::Output | C::Local, V::Discrete)
            | (
                C::Input | C::Output | C::Local | C::Independent,
                V::Continuous
            )
    )
}

/// The `initial` values FMI 2.0 section 2.2.7 allows for a valid pair.
fn allowed_initials(causality: Causality, variability: Variability) -> &'static [Initial] {
    use Causality as C;
    use Variability as V;
    match (causality, variability) {
        (C::Output | C::Local, V::Constant) | (C::Parameter, _) => &[Initial::Exact],
        (C::CalculatedParameter | C::Local, V::Fixed | V::Tunable) => {
            &[Initial::Calculated, Initial::Approx]
        }
        (C::Output | C::Local, V::Discrete | V::Continuous) => {
            &[Initial::Calculated, Initial::Exact, Initial::Approx]
        }
        _ => &[],
    }
}

/// `<DisplayUnit name factor offset/>` inside a `<Unit>` (FMI 2.0 section
/// 2.2.2): `display value = factor * unit value + offset`.
#[derive(Debug, Clone, PartialEq)]
pub struct DisplayUnit {
    pub name: String,
    pub factor: f64,
    pub offset: f64,
}

/// `<BaseUnit>` of a `<Unit>` (FMI 2.0 section 2.2.2): the SI exponents and
/// `value in SI = factor * value + offset`. Only attributes that differ from
/// [`Default`] (all exponents 0, factor 1, offset 0) are written.
#[derive(Debug, Clone, PartialEq)]
pub struct BaseUnit {
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub a: i32,
    pub k: i32,
    pub mol: i32,
    pub cd: i32,
    pub rad: i32,
    pub factor: f64,
    pub offset: f64,
}

impl Default for BaseUnit {
    fn default() -> Self {
        BaseUnit {
            kg: 0,
            m: 0,
            s: 0,
            a: 0,
            k: 0,
            mol: 0,
            cd: 0,
            rad: 0,
            factor: 1.0,
            offset: 0.0,
        }
    }
}

/// `<Unit name>` in `<UnitDefinitions>` (FMI 2.0 section 2.2.2).
#[derive(Debug, Clone, PartialEq)]
pub struct Unit {
    pub name: String,
    pub base_unit: Option<BaseUnit>,
    pub display_units: Vec<DisplayUnit>,
}

/// `<Item name value description/>` of an enumeration type. The value is
/// the 1-based position in [`SimpleType::Enumeration::items`].
#[derive(Debug, Clone, PartialEq)]
pub struct EnumerationItem {
    pub name: String,
    /// Written only when not empty.
    pub description: String,
}

/// `<SimpleType>` in `<TypeDefinitions>` (FMI 2.0 section 2.2.3).
#[derive(Debug, Clone, PartialEq)]
pub enum SimpleType {
    /// An enumeration; items get the values 1, 2, 3, ... in list order.
    Enumeration {
        name: String,
        description: String,
        items: Vec<EnumerationItem>,
    },
    /// A Real type that variables refer to with `declared_type`.
    Real {
        name: String,
        quantity: Option<String>,
        unit: Option<String>,
        display_unit: Option<String>,
    },
}

impl SimpleType {
    /// The type's name.
    pub fn name(&self) -> &str {
        match self {
            SimpleType::Enumeration { name, .. } | SimpleType::Real { name, .. } => name,
        }
    }
}

/// `<Category name description/>` in `<LogCategories>` (FMI 2.0 section 2.2.4).
#[derive(Debug, Clone, PartialEq)]
pub struct LogCategory {
    pub name: String,
    /// Written only when not empty.
    pub description: String,
}

/// `<DefaultExperiment>` (FMI 2.0 section 2.2.5); only `Some` fields are written.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub step_size: Option<f64>,
}

/// `<CoSimulation>` capability flags (FMI 2.0 section 4.3.1). Every flag is
/// written explicitly. [`Default`] is all `false` and order 0.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CoSimulation {
    pub model_identifier: String,
    pub needs_execution_tool: bool,
    pub can_handle_variable_communication_step_size: bool,
    pub can_interpolate_inputs: bool,
    pub max_output_derivative_order: u32,
    /// Spelled as in the standard.
    pub can_run_asynchronuously: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_not_use_memory_management_functions: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
}

/// A complete FMI 2.0 Co-Simulation model description.
///
/// Variables are numbered 1, 2, 3, ... in `variables` order; that index is
/// what `<ModelStructure>` refers to.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelDescription {
    pub model_name: String,
    /// Written as is; see [`ModelDescription::with_content_guid`].
    pub guid: String,
    /// Optional string attributes (`description` ... `generationTool`) are
    /// written only when not empty.
    pub description: String,
    pub author: String,
    pub version: String,
    pub copyright: String,
    pub license: String,
    pub generation_tool: String,
    /// "flat" or "structured".
    pub variable_naming_convention: String,
    pub co_simulation: CoSimulation,
    pub unit_definitions: Vec<Unit>,
    pub type_definitions: Vec<SimpleType>,
    pub log_categories: Vec<LogCategory>,
    pub default_experiment: Option<DefaultExperiment>,
    pub variables: Vec<ScalarVariable>,
}

impl Default for ModelDescription {
    /// Everything empty, `variable_naming_convention` "flat".
    fn default() -> Self {
        ModelDescription {
            model_name: String::new(),
            guid: String::new(),
            description: String::new(),
            author: String::new(),
            version: String::new(),
            copyright: String::new(),
            license: String::new(),
            generation_tool: String::new(),
            variable_naming_convention: "flat".to_string(),
            co_simulation: CoSimulation::default(),
            unit_definitions: Vec::new(),
            type_definitions: Vec::new(),
            log_categories: Vec::new(),
            default_experiment: None,
            variables: Vec::new(),
        }
    }
}

/// Formats a number as an `xs:double` that parses back to exactly `value`:
/// Rust's shortest round-trip digits, in plain notation ("0.09", "98066.5",
/// "10000000") when the decimal exponent is in -4..16, else in scientific
/// notation ("1e-14", "1.5e300"). `None` for infinities and NaN, which a
/// model description must not contain.
pub fn format_f64(value: f64) -> Option<String> {
    if !value.is_finite() {
        return None;
    }
    let scientific = format!("{value:e}");
    let exponent: i32 = scientific
        .rsplit_once('e')
        .and_then(|(_, e)| e.parse().ok())
        .unwrap_or(0);
    if value != 0.0 && !(-4..16).contains(&exponent) {
        Some(scientific)
    } else {
        Some(format!("{value}"))
    }
}

/// Escapes text for a double-quoted XML attribute. Tab, newline and carriage
/// return become character references so that attribute normalisation does
/// not turn them into spaces. The result is also safe as HTML text or attribute.
pub fn escape_attr(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\t' => out.push_str("&#9;"),
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            c => out.push(c),
        }
    }
    out
}

/// Attributes of one element, in writing order.
#[derive(Default)]
struct Attrs(Vec<(&'static str, String)>);

impl Attrs {
    fn text(mut self, name: &'static str, value: &str) -> Self {
        self.0.push((name, value.to_string()));
        self
    }
    fn nonempty(self, name: &'static str, value: &str) -> Self {
        if value.is_empty() {
            self
        } else {
            self.text(name, value)
        }
    }
    fn opt_text(self, name: &'static str, value: Option<&str>) -> Self {
        match value {
            Some(v) => self.text(name, v),
            None => self,
        }
    }
    /// Non-finite numbers are left out (validate() reports them).
    fn real(self, name: &'static str, value: Option<f64>) -> Self {
        match value.and_then(format_f64) {
            Some(v) => self.text(name, &v),
            None => self,
        }
    }
    fn int<T: ToString>(self, name: &'static str, value: Option<T>) -> Self {
        match value {
            Some(v) => self.text(name, &v.to_string()),
            None => self,
        }
    }
    fn boolean(self, name: &'static str, value: bool) -> Self {
        self.text(name, if value { "true" } else { "false" })
    }
}

/// A tiny indenting XML writer (two spaces per level).
struct XmlWriter {
    out: String,
}

impl XmlWriter {
    fn indent(&mut self, depth: usize) {
        for _ in 0..depth {
            self.out.push_str("  ");
        }
    }
    fn start(&mut self, depth: usize, name: &str, attrs: Attrs, empty: bool) {
        self.indent(depth);
        self.out.push('<');
        self.out.push_str(name);
        for (key, value) in attrs.0 {
            self.out.push(' ');
            self.out.push_str(key);
            self.out.push_str("=\"");
            self.out.push_str(&escape_attr(&value));
            self.out.push('"');
        }
        self.out.push_str(if empty { "/>\n" } else { ">\n" });
    }
    fn open(&mut self, depth: usize, name: &str, attrs: Attrs) {
        self.start(depth, name, attrs, false);
    }
    fn empty(&mut self, depth: usize, name: &str, attrs: Attrs) {
        self.start(depth, name, attrs, true);
    }
    fn close(&mut self, depth: usize, name: &str) {
        self.indent(depth);
        self.out.push_str("</");
        self.out.push_str(name);
        self.out.push_str(">\n");
    }
    fn comment(&mut self, depth: usize, text: &str) {
        self.indent(depth);
        self.out.push_str("<!-- ");
        self.out.push_str(text);
        self.out.push_str(" -->\n");
    }
}

impl ModelDescription {
    /// 1-based indices of the variables listed in `<ModelStructure><Outputs>`:
    /// every variable with causality output, in index order.
    pub fn output_indices(&self) -> Vec<usize> {
        self.variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output)
            .map(|(i, _)| i + 1)
            .collect()
    }

    /// 1-based indices of the variables listed in
    /// `<ModelStructure><InitialUnknowns>` for Co-Simulation (FMI 2.0
    /// section 2.2.8): outputs whose (effective) initial is approx or
    /// calculated, and all calculated parameters, in ascending order.
    pub fn initial_unknown_indices(&self) -> Vec<usize> {
        self.variables
            .iter()
            .enumerate()
            .filter(|(_, v)| match v.causality {
                Causality::Output => matches!(
                    v.effective_initial(),
                    Some(Initial::Approx | Initial::Calculated)
                ),
                Causality::CalculatedParameter => true,
                _ => false,
            })
            .map(|(i, _)| i + 1)
            .collect()
    }

    /// The FMI 2.0 `modelDescription.xml`: UTF-8, two-space indentation,
    /// trailing newline, no `generationDateAndTime`. Deterministic.
    ///
    /// Call [`validate`](Self::validate) first: this function never fails,
    /// and leaves out numbers that are not finite.
    pub fn to_xml(&self) -> String {
        let mut w = XmlWriter { out: String::new() };
        w.out
            .push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        w.open(
            0,
            "fmiModelDescription",
            Attrs::default()
                .text("fmiVersion", "2.0")
                .text("modelName", &self.model_name)
                .text("guid", &self.guid)
                .nonempty("description", &self.description)
                .nonempty("author", &self.author)
                .nonempty("version", &self.version)
                .nonempty("copyright", &self.copyright)
                .nonempty("license", &self.license)
                .nonempty("generationTool", &self.generation_tool)
                .nonempty("variableNamingConvention", &self.variable_naming_convention)
                .text("numberOfEventIndicators", "0"),
        );

        let cs = &self.co_simulation;
        w.empty(
            1,
            "CoSimulation",
            Attrs::default()
                .text("modelIdentifier", &cs.model_identifier)
                .boolean("needsExecutionTool", cs.needs_execution_tool)
                .boolean(
                    "canHandleVariableCommunicationStepSize",
                    cs.can_handle_variable_communication_step_size,
                )
                .boolean("canInterpolateInputs", cs.can_interpolate_inputs)
                .int(
                    "maxOutputDerivativeOrder",
                    Some(cs.max_output_derivative_order),
                )
                .boolean("canRunAsynchronuously", cs.can_run_asynchronuously)
                .boolean(
                    "canBeInstantiatedOnlyOncePerProcess",
                    cs.can_be_instantiated_only_once_per_process,
                )
                .boolean(
                    "canNotUseMemoryManagementFunctions",
                    cs.can_not_use_memory_management_functions,
                )
                .boolean("canGetAndSetFMUstate", cs.can_get_and_set_fmu_state)
                .boolean("canSerializeFMUstate", cs.can_serialize_fmu_state)
                .boolean(
                    "providesDirectionalDerivative",
                    cs.provides_directional_derivative,
                ),
        );

        self.write_units(&mut w);
        self.write_types(&mut w);

        if !self.log_categories.is_empty() {
            w.open(1, "LogCategories", Attrs::default());
            for category in &self.log_categories {
                w.empty(
                    2,
                    "Category",
                    Attrs::default()
                        .text("name", &category.name)
                        .nonempty("description", &category.description),
                );
            }
            w.close(1, "LogCategories");
        }

        if let Some(e) = &self.default_experiment {
            w.empty(
                1,
                "DefaultExperiment",
                Attrs::default()
                    .real("startTime", e.start_time)
                    .real("stopTime", e.stop_time)
                    .real("tolerance", e.tolerance)
                    .real("stepSize", e.step_size),
            );
        }

        self.write_variables(&mut w);
        self.write_structure(&mut w);

        w.close(0, "fmiModelDescription");
        w.out
    }

    fn write_units(&self, w: &mut XmlWriter) {
        if self.unit_definitions.is_empty() {
            return;
        }
        w.open(1, "UnitDefinitions", Attrs::default());
        for unit in &self.unit_definitions {
            let name = Attrs::default().text("name", &unit.name);
            if unit.base_unit.is_none() && unit.display_units.is_empty() {
                w.empty(2, "Unit", name);
                continue;
            }
            w.open(2, "Unit", name);
            if let Some(b) = &unit.base_unit {
                let nonzero = |v: i32| (v != 0).then_some(v);
                w.empty(
                    3,
                    "BaseUnit",
                    Attrs::default()
                        .int("kg", nonzero(b.kg))
                        .int("m", nonzero(b.m))
                        .int("s", nonzero(b.s))
                        .int("A", nonzero(b.a))
                        .int("K", nonzero(b.k))
                        .int("mol", nonzero(b.mol))
                        .int("cd", nonzero(b.cd))
                        .int("rad", nonzero(b.rad))
                        .real("factor", (b.factor != 1.0).then_some(b.factor))
                        .real("offset", (b.offset != 0.0).then_some(b.offset)),
                );
            }
            for d in &unit.display_units {
                w.empty(
                    3,
                    "DisplayUnit",
                    Attrs::default()
                        .text("name", &d.name)
                        .real("factor", Some(d.factor))
                        .real("offset", Some(d.offset)),
                );
            }
            w.close(2, "Unit");
        }
        w.close(1, "UnitDefinitions");
    }

    fn write_types(&self, w: &mut XmlWriter) {
        if self.type_definitions.is_empty() {
            return;
        }
        w.open(1, "TypeDefinitions", Attrs::default());
        for ty in &self.type_definitions {
            match ty {
                SimpleType::Enumeration {
                    name,
                    description,
                    items,
                } => {
                    w.open(
                        2,
                        "SimpleType",
                        Attrs::default()
                            .text("name", name)
                            .nonempty("description", description),
                    );
                    w.open(3, "Enumeration", Attrs::default());
                    for (i, item) in items.iter().enumerate() {
                        w.empty(
                            4,
                            "Item",
                            Attrs::default()
                                .text("name", &item.name)
                                .int("value", Some(i + 1))
                                .nonempty("description", &item.description),
                        );
                    }
                    w.close(3, "Enumeration");
                    w.close(2, "SimpleType");
                }
                SimpleType::Real {
                    name,
                    quantity,
                    unit,
                    display_unit,
                } => {
                    w.open(2, "SimpleType", Attrs::default().text("name", name));
                    w.empty(
                        3,
                        "Real",
                        Attrs::default()
                            .opt_text("quantity", quantity.as_deref())
                            .opt_text("unit", unit.as_deref())
                            .opt_text("displayUnit", display_unit.as_deref()),
                    );
                    w.close(2, "SimpleType");
                }
            }
        }
        w.close(1, "TypeDefinitions");
    }

    fn write_variables(&self, w: &mut XmlWriter) {
        if self.variables.is_empty() {
            w.empty(1, "ModelVariables", Attrs::default());
            return;
        }
        w.open(1, "ModelVariables", Attrs::default());
        for (i, v) in self.variables.iter().enumerate() {
            w.comment(2, &format!("index {}", i + 1));
            w.open(
                2,
                "ScalarVariable",
                Attrs::default()
                    .text("name", &v.name)
                    .int("valueReference", Some(v.value_reference))
                    .nonempty("description", &v.description)
                    .text("causality", v.causality.as_str())
                    .text("variability", v.variability.as_str())
                    .opt_text("initial", v.initial.map(Initial::as_str)),
            );
            let attrs = match &v.ty {
                VariableType::Real {
                    declared_type,
                    unit,
                    display_unit,
                    start,
                    min,
                    max,
                    nominal,
                } => Attrs::default()
                    .opt_text("declaredType", declared_type.as_deref())
                    .opt_text("unit", unit.as_deref())
                    .opt_text("displayUnit", display_unit.as_deref())
                    .real("start", *start)
                    .real("min", *min)
                    .real("max", *max)
                    .real("nominal", *nominal),
                VariableType::Integer { start, min, max } => Attrs::default()
                    .int("start", *start)
                    .int("min", *min)
                    .int("max", *max),
                VariableType::Boolean { start } => Attrs::default()
                    .opt_text("start", start.map(|b| if b { "true" } else { "false" })),
                VariableType::Enumeration {
                    declared_type,
                    start,
                    min,
                    max,
                } => Attrs::default()
                    .text("declaredType", declared_type)
                    .int("start", *start)
                    .int("min", *min)
                    .int("max", *max),
                VariableType::String { start } => {
                    Attrs::default().opt_text("start", start.as_deref())
                }
            };
            w.empty(3, v.ty.element_name(), attrs);
            w.close(2, "ScalarVariable");
        }
        w.close(1, "ModelVariables");
    }

    fn write_structure(&self, w: &mut XmlWriter) {
        let outputs = self.output_indices();
        let initial_unknowns = self.initial_unknown_indices();
        if outputs.is_empty() && initial_unknowns.is_empty() {
            w.empty(1, "ModelStructure", Attrs::default());
            return;
        }
        w.open(1, "ModelStructure", Attrs::default());
        if !outputs.is_empty() {
            w.open(2, "Outputs", Attrs::default());
            for index in outputs {
                w.empty(
                    3,
                    "Unknown",
                    Attrs::default()
                        .int("index", Some(index))
                        .text("dependencies", ""),
                );
            }
            w.close(2, "Outputs");
        }
        if !initial_unknowns.is_empty() {
            w.open(2, "InitialUnknowns", Attrs::default());
            for index in initial_unknowns {
                w.empty(3, "Unknown", Attrs::default().int("index", Some(index)));
            }
            w.close(2, "InitialUnknowns");
        }
        w.close(1, "ModelStructure");
    }

    /// A GUID derived from the content: SHA-256 of [`to_xml`](Self::to_xml)
    /// with `guid` set to "", the first 16 bytes as lowercase
    /// `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`. Independent of the current
    /// `guid`; changes whenever anything else in the description changes.
    pub fn content_guid(&self) -> String {
        let mut unguided = self.clone();
        unguided.guid = String::new();
        let digest = Sha256::digest(unguided.to_xml().as_bytes());
        let hex: String = digest[..16].iter().map(|b| format!("{b:02x}")).collect();
        format!(
            "{{{}-{}-{}-{}-{}}}",
            &hex[0..8],
            &hex[8..12],
            &hex[12..16],
            &hex[16..20],
            &hex[20..32]
        )
    }

    /// Sets `guid` to [`content_guid`](Self::content_guid).
    pub fn with_content_guid(mut self) -> Self {
        self.guid = self.content_guid();
        self
    }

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
        let mut names = HashSet::new();
        for category in &self.log_categories {
            if category.name.is_empty() {
                errors.push("a log category has an empty name".into());
            } else if !names.insert(category.name.as_str()) {
                errors.push(format!("duplicate log category \"{}\"", category.name));
            }
        }
        if let Some(e) = &self.default_experiment {
            for (what, value) in [
                ("startTime", e.start_time),
                ("stopTime", e.stop_time),
                ("tolerance", e.tolerance),
                ("stepSize", e.step_size),
            ] {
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
        let mut unit_names = HashSet::new();
        for unit in &self.unit_definitions {
            if unit.name.is_empty() {
                errors.push("a unit has an empty name".into());
            } else if !unit_names.insert(unit.name.as_str()) {
                errors.push(format!("duplicate unit \"{}\"", unit.name));
            }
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
            let mut display_names = HashSet::new();
            for d in &unit.display_units {
                if d.name.is_empty() {
                    errors.push(format!(
                        "unit \"{}\" has a display unit with an empty name",
                        unit.name
                    ));
                } else if !display_names.insert(d.name.as_str()) {
                    errors.push(format!(
                        "unit \"{}\" defines display unit \"{}\" twice",
                        unit.name, d.name
                    ));
                }
                let what = format!("display unit \"{}\" of unit \"{}\"", d.name, unit.name);
                check_finite(errors, &format!("{what} factor"), d.factor);
                check_finite(errors, &format!("{what} offset"), d.offset);
            }
        }

        let mut type_names = HashSet::new();
        for ty in &self.type_definitions {
            let name = ty.name();
            if name.is_empty() {
                errors.push("a type definition has an empty name".into());
            } else if !type_names.insert(name) {
                errors.push(format!("duplicate type definition \"{name}\""));
            }
            match ty {
                SimpleType::Enumeration { items, .. } => {
                    if items.is_empty() {
                        errors.push(format!("enumeration type \"{name}\" has no items"));
                    }
                    let mut item_names = HashSet::new();
                    for item in items {
                        if item.name.is_empty() {
                            errors.push(format!(
                                "enumeration type \"{name}\" has an item with an empty name"
                            ));
                        } else if !item_names.insert(item.name.as_str()) {
                            errors.push(format!(
                                "enumeration type \"{name}\" has item \"{}\" twice",
                                item.name
                            ));
                        }
                    }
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
                nominal,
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
                for (name, value) in [
                    ("start", start),
                    ("min", min),
                    ("max", max),
                    ("nominal", nominal),
                ] {
                    if let Some(x) = value {
                        check_finite(errors, &format!("{what} {name}"), *x);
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

/// The `guid` attribute of the root `<fmiModelDescription>` element of a
/// model description, with entities resolved; `None` if the document does
/// not start with that element or it has no `guid`.
///
/// Meant for FMU binaries that embed the committed `modelDescription.xml`
/// and must check the GUID passed to `fmi2Instantiate`.
pub fn parse_guid(model_description_xml: &str) -> Option<String> {
    let mut rest = model_description_xml
        .strip_prefix('\u{FEFF}')
        .unwrap_or(model_description_xml);
    // Skip the prolog: XML declaration, processing instructions, comments, DOCTYPE.
    loop {
        rest = &rest[rest.find('<')?..];
        if let Some(after) = rest.strip_prefix("<?") {
            rest = &after[after.find("?>")? + 2..];
        } else if let Some(after) = rest.strip_prefix("<!--") {
            rest = &after[after.find("-->")? + 3..];
        } else if let Some(after) = rest.strip_prefix("<!") {
            rest = &after[after.find('>')? + 1..];
        } else {
            break;
        }
    }
    let mut tag = rest.strip_prefix("<fmiModelDescription")?;
    loop {
        tag = tag.trim_start_matches([' ', '\t', '\r', '\n']);
        if tag.starts_with('>') || tag.starts_with("/>") || tag.is_empty() {
            return None;
        }
        let eq = tag.find('=')?;
        let name = tag[..eq].trim_end_matches([' ', '\t', '\r', '\n']);
        if name.is_empty() || name.contains(|c: char| c.is_whitespace() || c == '>' || c == '<') {
            return None;
        }
        let value_part = tag[eq + 1..].trim_start_matches([' ', '\t', '\r', '\n']);
        let quote = value_part
            .chars()
            .next()
            .filter(|&q| q == '"' || q == '\'')?;
        let value_part = &value_part[1..];
        let end = value_part.find(quote)?;
        if name == "guid" {
            return unescape(&value_part[..end]);
        }
        tag = &value_part[end + 1..];
    }
}

/// Resolves the predefined entities and character references of XML.
fn unescape(text: &str) -> Option<String> {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(amp) = rest.find('&') {
        out.push_str(&rest[..amp]);
        let after = &rest[amp + 1..];
        let semi = after.find(';')?;
        let entity = &after[..semi];
        let c = match entity {
            "amp" => '&',
            "lt" => '<',
            "gt" => '>',
            "quot" => '"',
            "apos" => '\'',
            _ => {
                let code = if let Some(hex) = entity.strip_prefix("#x") {
                    u32::from_str_radix(hex, 16).ok()?
                } else {
                    entity.strip_prefix('#')?.parse().ok()?
                };
                char::from_u32(code)?
            }
        };
        out.push(c);
        rest = &after[semi + 1..];
    }
    out.push_str(rest);
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escaping() {
        assert_eq!(
            escape_attr("a&b<c>d\"e'f\ng"),
            "a&amp;b&lt;c&gt;d&quot;e&apos;f&#10;g"
        );
        assert_eq!(
            unescape("a&amp;b&lt;&gt;&quot;&apos;&#65;&#x42;").as_deref(),
            Some("a&b<>\"'AB")
        );
        assert_eq!(unescape("broken &amp"), None);
    }

    #[test]
    fn default_initial_table() {
        use Causality as C;
        use Variability as V;
        assert_eq!(
            default_initial(C::Parameter, V::Fixed),
            Some(Initial::Exact)
        );
        assert_eq!(
            default_initial(C::CalculatedParameter, V::Tunable),
            Some(Initial::Calculated)
        );
        assert_eq!(
            default_initial(C::Output, V::Continuous),
            Some(Initial::Calculated)
        );
        assert_eq!(
            default_initial(C::Output, V::Constant),
            Some(Initial::Exact)
        );
        assert_eq!(default_initial(C::Input, V::Continuous), None);
        assert_eq!(default_initial(C::Independent, V::Continuous), None);
        assert!(!combination_allowed(C::Parameter, V::Continuous));
        assert!(!combination_allowed(C::Input, V::Fixed));
        assert!(!combination_allowed(C::Independent, V::Discrete));
        assert!(combination_allowed(C::Local, V::Constant));
    }
}
