//! The types of a model description (FMI 2.0 section 2.2): variables, units, type
//! definitions, log categories, the default experiment, the Co-Simulation flags, and the
//! causality / variability / initial tables of section 2.2.7.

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

    /// The numbers of a Real by attribute name (`start`, `min`, `max`,
    /// `nominal`), in writing order; none for the other types.
    pub(super) fn real_numbers(&self) -> Vec<(&'static str, Option<f64>)> {
        match *self {
            VariableType::Real {
                start,
                min,
                max,
                nominal,
                ..
            } => vec![
                ("start", start),
                ("min", min),
                ("max", max),
                ("nominal", nominal),
            ],
            _ => Vec::new(),
        }
    }

    pub(super) fn has_start(&self) -> bool {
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
pub(super) fn default_initial(causality: Causality, variability: Variability) -> Option<Initial> {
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
pub(super) fn combination_allowed(causality: Causality, variability: Variability) -> bool {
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
pub(super) fn allowed_initials(
    causality: Causality,
    variability: Variability,
) -> &'static [Initial] {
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

impl DefaultExperiment {
    /// The numbers by attribute name, in writing order.
    pub(super) fn numbers(&self) -> [(&'static str, Option<f64>); 4] {
        [
            ("startTime", self.start_time),
            ("stopTime", self.stop_time),
            ("tolerance", self.tolerance),
            ("stepSize", self.step_size),
        ]
    }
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
}
