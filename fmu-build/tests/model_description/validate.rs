//! `validate()`: each structural rule refuses what breaks it, naming it.

use super::*;

fn assert_rejected(md: &ModelDescription, needles: &[&str]) {
    match md.validate() {
        Ok(()) => panic!("validate() accepted a description it should reject ({needles:?})"),
        Err(message) => {
            for needle in needles {
                assert!(message.contains(needle), "{needle:?} not in: {message}");
            }
        }
    }
}

#[test]
fn validate_rejects_duplicate_names() {
    let md = model(vec![
        var(
            "x",
            0,
            Causality::Output,
            Variability::Continuous,
            None,
            real(None),
        ),
        var(
            "x",
            1,
            Causality::Output,
            Variability::Continuous,
            None,
            real(None),
        ),
    ]);
    assert_rejected(&md, &["duplicate variable name \"x\""]);
}

#[test]
fn validate_value_reference_spaces() {
    let md = model(vec![
        var(
            "a",
            7,
            Causality::Output,
            Variability::Continuous,
            None,
            real(None),
        ),
        var(
            "b",
            7,
            Causality::Output,
            Variability::Continuous,
            None,
            real(None),
        ),
    ]);
    assert_rejected(&md, &["\"a\"", "\"b\"", "Real valueReference 7"]);

    // Integer and Enumeration share one space.
    let md = model(vec![
        var(
            "i",
            3,
            Causality::Output,
            Variability::Discrete,
            None,
            VariableType::Integer {
                start: None,
                min: None,
                max: None,
            },
        ),
        var(
            "e",
            3,
            Causality::Output,
            Variability::Discrete,
            None,
            VariableType::Enumeration {
                declared_type: "Mode".into(),
                start: None,
                min: None,
                max: None,
            },
        ),
    ]);
    assert_rejected(&md, &["Integer/Enumeration valueReference 3"]);

    // Real 0, Boolean 0, Integer 0 and String 0 are different variables.
    let md = model(vec![
        var(
            "r",
            0,
            Causality::Output,
            Variability::Continuous,
            None,
            real(None),
        ),
        var(
            "b",
            0,
            Causality::Output,
            Variability::Discrete,
            None,
            VariableType::Boolean { start: None },
        ),
        var(
            "i",
            0,
            Causality::Output,
            Variability::Discrete,
            None,
            VariableType::Integer {
                start: None,
                min: None,
                max: None,
            },
        ),
        var(
            "s",
            0,
            Causality::Parameter,
            Variability::Fixed,
            None,
            VariableType::String {
                start: Some(String::new()),
            },
        ),
    ]);
    assert_eq!(md.validate(), Ok(()));
}

#[test]
fn validate_start_values() {
    let md = model(vec![var(
        "p",
        0,
        Causality::Parameter,
        Variability::Fixed,
        None,
        real(None),
    )]);
    assert_rejected(&md, &["variable \"p\"", "start value is required"]);

    let md = model(vec![var(
        "u",
        0,
        Causality::Input,
        Variability::Continuous,
        None,
        real(None),
    )]);
    assert_rejected(&md, &["variable \"u\"", "start value is required"]);

    let md = model(vec![var(
        "cp",
        0,
        Causality::CalculatedParameter,
        Variability::Fixed,
        None,
        real(Some(1.0)),
    )]);
    assert_rejected(&md, &["variable \"cp\"", "start value is not allowed"]);

    let md = model(vec![var(
        "y",
        0,
        Causality::Output,
        Variability::Continuous,
        Some(Initial::Calculated),
        real(Some(1.0)),
    )]);
    assert_rejected(&md, &["variable \"y\"", "start value is not allowed"]);

    // Output with initial exact needs a start.
    let md = model(vec![var(
        "y",
        0,
        Causality::Output,
        Variability::Continuous,
        Some(Initial::Exact),
        real(None),
    )]);
    assert_rejected(&md, &["variable \"y\"", "start value is required"]);

    let md = model(vec![var(
        "y",
        0,
        Causality::Output,
        Variability::Continuous,
        None,
        VariableType::Real {
            declared_type: None,
            unit: None,
            display_unit: None,
            start: None,
            min: Some(2.0),
            max: Some(1.0),
            nominal: None,
        },
    )]);
    assert_rejected(&md, &["min 2 is greater than max 1"]);
}

#[test]
fn validate_declared_types_and_units() {
    let md = model(vec![var(
        "e",
        0,
        Causality::Output,
        Variability::Discrete,
        None,
        VariableType::Enumeration {
            declared_type: "Gear".into(),
            start: None,
            min: None,
            max: None,
        },
    )]);
    assert_rejected(
        &md,
        &[
            "variable \"e\"",
            "declaredType \"Gear\" is not in TypeDefinitions",
        ],
    );

    let md = model(vec![var(
        "e",
        0,
        Causality::Parameter,
        Variability::Fixed,
        None,
        VariableType::Enumeration {
            declared_type: "Mode".into(),
            start: Some(4),
            min: None,
            max: None,
        },
    )]);
    assert_rejected(&md, &["start 4 is not an item of enumeration \"Mode\""]);

    let md = model(vec![var(
        "x",
        0,
        Causality::Output,
        Variability::Continuous,
        None,
        VariableType::Real {
            declared_type: None,
            unit: Some("furlong".into()),
            display_unit: None,
            start: None,
            min: None,
            max: None,
            nominal: None,
        },
    )]);
    assert_rejected(
        &md,
        &[
            "variable \"x\"",
            "unit \"furlong\" which is not in UnitDefinitions",
        ],
    );

    let mut md = three_variable_model();
    if let VariableType::Real { display_unit, .. } = &mut md.variables[2].ty {
        *display_unit = Some("grad".into());
    }
    assert_rejected(
        &md,
        &["displayUnit \"grad\" which unit \"rad\" does not define"],
    );
}

#[test]
fn validate_causality_variability_table() {
    let md = model(vec![var(
        "flag",
        0,
        Causality::Output,
        Variability::Continuous,
        None,
        VariableType::Boolean { start: None },
    )]);
    assert_rejected(
        &md,
        &["variable \"flag\"", "only Real variables may be continuous"],
    );

    let md = model(vec![var(
        "p",
        0,
        Causality::Parameter,
        Variability::Continuous,
        None,
        real(Some(1.0)),
    )]);
    assert_rejected(
        &md,
        &["causality \"parameter\" with variability \"continuous\" is not allowed"],
    );

    let md = model(vec![var(
        "u",
        0,
        Causality::Input,
        Variability::Fixed,
        None,
        real(Some(1.0)),
    )]);
    assert_rejected(
        &md,
        &["causality \"input\" with variability \"fixed\" is not allowed"],
    );

    let md = model(vec![var(
        "cp",
        0,
        Causality::CalculatedParameter,
        Variability::Discrete,
        None,
        real(None),
    )]);
    assert_rejected(
        &md,
        &["causality \"calculatedParameter\" with variability \"discrete\""],
    );

    let md = model(vec![var(
        "p",
        0,
        Causality::Parameter,
        Variability::Fixed,
        Some(Initial::Calculated),
        real(None),
    )]);
    assert_rejected(
        &md,
        &["initial \"calculated\" is not allowed", "allowed: exact"],
    );

    let md = model(vec![var(
        "u",
        0,
        Causality::Input,
        Variability::Continuous,
        Some(Initial::Exact),
        real(Some(0.0)),
    )]);
    assert_rejected(&md, &["initial \"exact\" is not allowed", "allowed: none"]);

    // Every allowed pair with a fitting start value passes.
    let md = model(vec![
        var(
            "c",
            0,
            Causality::Local,
            Variability::Constant,
            None,
            real(Some(1.0)),
        ),
        var(
            "p",
            1,
            Causality::Parameter,
            Variability::Tunable,
            None,
            real(Some(1.0)),
        ),
        var(
            "cp",
            2,
            Causality::CalculatedParameter,
            Variability::Tunable,
            None,
            real(None),
        ),
        var(
            "u",
            3,
            Causality::Input,
            Variability::Discrete,
            None,
            real(Some(0.0)),
        ),
        var(
            "y",
            4,
            Causality::Output,
            Variability::Discrete,
            None,
            real(None),
        ),
        var(
            "t",
            5,
            Causality::Independent,
            Variability::Continuous,
            None,
            real(None),
        ),
    ]);
    assert_eq!(md.validate(), Ok(()));
}

#[test]
fn validate_header_and_numbers() {
    let mut md = three_variable_model();
    md.co_simulation.model_identifier = "my model".into();
    assert_rejected(
        &md,
        &["modelIdentifier \"my model\" is not a valid C identifier"],
    );

    let mut md = three_variable_model();
    if let VariableType::Real { start, .. } = &mut md.variables[0].ty {
        *start = Some(f64::NAN);
    }
    assert_rejected(&md, &["variable \"g\" start is NaN"]);
    // to_xml never writes NaN, even for an invalid description.
    assert!(!md.to_xml().contains("NaN"));

    let mut md = three_variable_model();
    md.default_experiment.as_mut().unwrap().stop_time = Some(f64::INFINITY);
    assert_rejected(&md, &["DefaultExperiment stopTime is inf"]);
    let xml = md.to_xml();
    assert!(
        !xml.contains("=\"inf") && !xml.contains("stopTime"),
        "{xml}"
    );

    let mut md = three_variable_model();
    md.variables[0].description = "bell\u{7}".into();
    assert_rejected(&md, &["U+0007"]);
}
