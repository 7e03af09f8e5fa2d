//! Tests of the FMI 2.0 model description: XML, GUID, validation, numbers (a module
//! each); here, the descriptions they build.

use fmu_build::*;
// Short names for the variable tables of the test modules.
use fmu_build::{Causality as C, Variability as V};

mod guid;
mod numbers;
mod validate;
mod xml;

/// A Real with only `start` set.
fn real(start: Option<f64>) -> VariableType {
    VariableType::Real {
        declared_type: None,
        unit: None,
        display_unit: None,
        start,
        min: None,
        max: None,
        nominal: None,
    }
}

/// An Integer with only `start` set.
fn integer(start: Option<i32>) -> VariableType {
    VariableType::Integer {
        start,
        min: None,
        max: None,
    }
}

/// An Enumeration of the type "Mode" of [`model`] with only `start` set.
fn mode(start: Option<i32>) -> VariableType {
    VariableType::Enumeration {
        declared_type: "Mode".into(),
        start,
        min: None,
        max: None,
    }
}

fn var(
    name: &str,
    vr: u32,
    causality: Causality,
    variability: Variability,
    initial: Option<Initial>,
    ty: VariableType,
) -> ScalarVariable {
    ScalarVariable {
        name: name.into(),
        value_reference: vr,
        description: String::new(),
        causality,
        variability,
        initial,
        ty,
    }
}

/// A valid description with the given variables and an enumeration type "Mode".
fn model(variables: Vec<ScalarVariable>) -> ModelDescription {
    ModelDescription {
        model_name: "Demo".into(),
        guid: "{00000000-0000-0000-0000-000000000000}".into(),
        co_simulation: CoSimulation {
            model_identifier: "Demo".into(),
            ..Default::default()
        },
        type_definitions: vec![SimpleType::Enumeration {
            name: "Mode".into(),
            description: String::new(),
            items: vec![
                EnumerationItem {
                    name: "Off".into(),
                    description: String::new(),
                },
                EnumerationItem {
                    name: "On".into(),
                    description: String::new(),
                },
                EnumerationItem {
                    name: "Auto".into(),
                    description: "automatic".into(),
                },
            ],
        }],
        variables,
        ..Default::default()
    }
}

fn three_variable_model() -> ModelDescription {
    let gravity = VariableType::Real {
        declared_type: None,
        unit: Some("m/s2".into()),
        display_unit: None,
        start: Some(9.80665),
        min: Some(0.0),
        max: None,
        nominal: None,
    };
    let mut g = var("g", 0, C::Parameter, V::Fixed, None, gravity);
    g.description = "gravity \"g0\" < 10 & > 9".into();
    let angle = VariableType::Real {
        declared_type: None,
        unit: Some("rad".into()),
        display_unit: Some("deg".into()),
        start: None,
        min: None,
        max: None,
        nominal: Some(1e-3),
    };
    let variables = vec![
        g,
        var("mode", 0, C::Input, V::Discrete, None, mode(Some(1))),
        var("angle", 1, C::Output, V::Continuous, Some(Initial::Calculated), angle),
    ];
    let mut md = model(variables);
    md.description = "Three & more".into();
    md.version = "1.0".into();
    md.license = "MIT".into();
    md.generation_tool = "fmu-build".into();
    md.co_simulation.can_handle_variable_communication_step_size = true;
    md.co_simulation.max_output_derivative_order = 1;
    md.unit_definitions = vec![
        Unit {
            name: "m/s2".into(),
            base_unit: Some(BaseUnit {
                m: 1,
                s: -2,
                ..Default::default()
            }),
            display_units: vec![],
        },
        Unit {
            name: "rad".into(),
            base_unit: Some(BaseUnit {
                rad: 1,
                ..Default::default()
            }),
            display_units: vec![DisplayUnit {
                name: "deg".into(),
                factor: 57.29577951308232,
                offset: 0.0,
            }],
        },
    ];
    md.log_categories = vec![LogCategory {
        name: "logAll".into(),
        description: "all messages".into(),
    }];
    md.default_experiment = Some(DefaultExperiment {
        start_time: Some(0.0),
        stop_time: Some(2.5),
        tolerance: None,
        step_size: Some(1e-3),
    });
    md
}
