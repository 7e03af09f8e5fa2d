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

/// Each variable, alone in an otherwise valid description, is rejected with a
/// message that contains each of its needles.
fn assert_each_rejected(cases: Vec<(ScalarVariable, &[&str])>) {
    for (variable, needles) in cases {
        assert_rejected(&model(vec![variable]), needles);
    }
}

/// A change that breaks [`three_variable_model`], and what the rejection must say.
type Breakage = (fn(&mut ModelDescription), &'static [&'static str]);

#[test]
fn validate_rejects_duplicate_names() {
    let md = model(vec![
        var("x", 0, C::Output, V::Continuous, None, real(None)),
        var("x", 1, C::Output, V::Continuous, None, real(None)),
    ]);
    assert_rejected(&md, &["duplicate variable name \"x\""]);

    // Units, display units, types, enumeration items and log categories:
    // a name given twice or left empty.
    let cases: [Breakage; 10] = [
        (
            |md| md.unit_definitions.push(md.unit_definitions[0].clone()),
            &["duplicate unit \"m/s2\""],
        ),
        (
            |md| md.unit_definitions[0].name.clear(),
            &["a unit has an empty name"],
        ),
        (
            |md| {
                let deg = md.unit_definitions[1].display_units[0].clone();
                md.unit_definitions[1].display_units.push(deg);
            },
            &["unit \"rad\" defines display unit \"deg\" twice"],
        ),
        (
            |md| md.unit_definitions[1].display_units[0].name.clear(),
            &["unit \"rad\" has a display unit with an empty name"],
        ),
        (
            |md| md.type_definitions.push(md.type_definitions[0].clone()),
            &["duplicate type definition \"Mode\""],
        ),
        (
            |md| {
                md.type_definitions.push(SimpleType::Real {
                    name: String::new(),
                    quantity: None,
                    unit: None,
                    display_unit: None,
                })
            },
            &["a type definition has an empty name"],
        ),
        (
            |md| {
                if let SimpleType::Enumeration { items, .. } = &mut md.type_definitions[0] {
                    items[2].name = "On".into();
                }
            },
            &["enumeration type \"Mode\" has item \"On\" twice"],
        ),
        (
            |md| {
                if let SimpleType::Enumeration { items, .. } = &mut md.type_definitions[0] {
                    items[0].name.clear();
                }
            },
            &["enumeration type \"Mode\" has an item with an empty name"],
        ),
        (
            |md| md.log_categories.push(md.log_categories[0].clone()),
            &["duplicate log category \"logAll\""],
        ),
        (
            |md| md.log_categories[0].name.clear(),
            &["a log category has an empty name"],
        ),
    ];
    for (change, needles) in cases {
        let mut md = three_variable_model();
        change(&mut md);
        assert_rejected(&md, needles);
    }
}

#[test]
fn validate_value_reference_spaces() {
    let md = model(vec![
        var("a", 7, C::Output, V::Continuous, None, real(None)),
        var("b", 7, C::Output, V::Continuous, None, real(None)),
    ]);
    assert_rejected(&md, &["\"a\"", "\"b\"", "Real valueReference 7"]);

    // Integer and Enumeration share one space.
    let md = model(vec![
        var("i", 3, C::Output, V::Discrete, None, integer(None)),
        var("e", 3, C::Output, V::Discrete, None, mode(None)),
    ]);
    assert_rejected(&md, &["Integer/Enumeration valueReference 3"]);

    // Real 0, Boolean 0, Integer 0 and String 0 are different variables.
    let text = VariableType::String {
        start: Some(String::new()),
    };
    let md = model(vec![
        var("r", 0, C::Output, V::Continuous, None, real(None)),
        var("b", 0, C::Output, V::Discrete, None, VariableType::Boolean { start: None }),
        var("i", 0, C::Output, V::Discrete, None, integer(None)),
        var("s", 0, C::Parameter, V::Fixed, None, text),
    ]);
    assert_eq!(md.validate(), Ok(()));
}

#[test]
fn validate_start_values() {
    let required = "start value is required";
    let not_allowed = "start value is not allowed";
    let empty_range = VariableType::Real {
        declared_type: None,
        unit: None,
        display_unit: None,
        start: None,
        min: Some(2.0),
        max: Some(1.0),
        nominal: None,
    };
    assert_each_rejected(vec![
        (var("p", 0, C::Parameter, V::Fixed, None, real(None)), &["variable \"p\"", required]),
        (var("u", 0, C::Input, V::Continuous, None, real(None)), &["variable \"u\"", required]),
        (
            var("cp", 0, C::CalculatedParameter, V::Fixed, None, real(Some(1.0))),
            &["variable \"cp\"", not_allowed],
        ),
        (
            var("y", 0, C::Output, V::Continuous, Some(Initial::Calculated), real(Some(1.0))),
            &["variable \"y\"", not_allowed],
        ),
        // Output with initial exact needs a start.
        (
            var("y", 0, C::Output, V::Continuous, Some(Initial::Exact), real(None)),
            &["variable \"y\"", required],
        ),
        (
            var("y", 0, C::Output, V::Continuous, None, empty_range),
            &["min 2 is greater than max 1"],
        ),
    ]);
}

#[test]
fn validate_declared_types_and_units() {
    let gear = VariableType::Enumeration {
        declared_type: "Gear".into(),
        start: None,
        min: None,
        max: None,
    };
    let furlong = VariableType::Real {
        declared_type: None,
        unit: Some("furlong".into()),
        display_unit: None,
        start: None,
        min: None,
        max: None,
        nominal: None,
    };
    assert_each_rejected(vec![
        (
            var("e", 0, C::Output, V::Discrete, None, gear),
            &["variable \"e\"", "declaredType \"Gear\" is not in TypeDefinitions"],
        ),
        (
            var("e", 0, C::Parameter, V::Fixed, None, mode(Some(4))),
            &["start 4 is not an item of enumeration \"Mode\""],
        ),
        (
            var("x", 0, C::Output, V::Continuous, None, furlong),
            &["variable \"x\"", "unit \"furlong\" which is not in UnitDefinitions"],
        ),
    ]);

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
    assert_each_rejected(vec![
        (
            var("flag", 0, C::Output, V::Continuous, None, VariableType::Boolean { start: None }),
            &["variable \"flag\"", "only Real variables may be continuous"],
        ),
        (
            var("p", 0, C::Parameter, V::Continuous, None, real(Some(1.0))),
            &["causality \"parameter\" with variability \"continuous\" is not allowed"],
        ),
        (
            var("u", 0, C::Input, V::Fixed, None, real(Some(1.0))),
            &["causality \"input\" with variability \"fixed\" is not allowed"],
        ),
        (
            var("cp", 0, C::CalculatedParameter, V::Discrete, None, real(None)),
            &["causality \"calculatedParameter\" with variability \"discrete\""],
        ),
        (
            var("p", 0, C::Parameter, V::Fixed, Some(Initial::Calculated), real(None)),
            &["initial \"calculated\" is not allowed", "allowed: exact"],
        ),
        (
            var("u", 0, C::Input, V::Continuous, Some(Initial::Exact), real(Some(0.0))),
            &["initial \"exact\" is not allowed", "allowed: none"],
        ),
    ]);

    // Every allowed pair with a fitting start value passes.
    let md = model(vec![
        var("c", 0, C::Local, V::Constant, None, real(Some(1.0))),
        var("p", 1, C::Parameter, V::Tunable, None, real(Some(1.0))),
        var("cp", 2, C::CalculatedParameter, V::Tunable, None, real(None)),
        var("u", 3, C::Input, V::Discrete, None, real(Some(0.0))),
        var("y", 4, C::Output, V::Discrete, None, real(None)),
        var("t", 5, C::Independent, V::Continuous, None, real(None)),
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
