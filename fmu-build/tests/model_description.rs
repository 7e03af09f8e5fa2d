//! Tests of the FMI 2.0 model description: XML, GUID, validation, numbers.

use fmu_build::*;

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
    let mut g = var(
        "g",
        0,
        Causality::Parameter,
        Variability::Fixed,
        None,
        VariableType::Real {
            declared_type: None,
            unit: Some("m/s2".into()),
            display_unit: None,
            start: Some(9.80665),
            min: Some(0.0),
            max: None,
            nominal: None,
        },
    );
    g.description = "gravity \"g0\" < 10 & > 9".into();
    let mode = var(
        "mode",
        0,
        Causality::Input,
        Variability::Discrete,
        None,
        VariableType::Enumeration {
            declared_type: "Mode".into(),
            start: Some(1),
            min: None,
            max: None,
        },
    );
    let angle = var(
        "angle",
        1,
        Causality::Output,
        Variability::Continuous,
        Some(Initial::Calculated),
        VariableType::Real {
            declared_type: None,
            unit: Some("rad".into()),
            display_unit: Some("deg".into()),
            start: None,
            min: None,
            max: None,
            nominal: Some(1e-3),
        },
    );
    let mut md = model(vec![g, mode, angle]);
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

const THREE_VARIABLE_XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Demo" guid="{00000000-0000-0000-0000-000000000000}" description="Three &amp; more" version="1.0" license="MIT" generationTool="fmu-build" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Demo" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="false" canGetAndSetFMUstate="false" canSerializeFMUstate="false" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232" offset="0"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Mode">
      <Enumeration>
        <Item name="Off" value="1"/>
        <Item name="On" value="2"/>
        <Item name="Auto" value="3" description="automatic"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logAll" description="all messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2.5" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="g" valueReference="0" description="gravity &quot;g0&quot; &lt; 10 &amp; &gt; 9" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="9.80665" min="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="mode" valueReference="0" causality="input" variability="discrete">
      <Enumeration declaredType="Mode" start="1"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="angle" valueReference="1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" nominal="0.001"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"#;

#[test]
fn three_variable_model_gives_the_exact_xml() {
    let md = three_variable_model();
    md.validate().unwrap();
    let xml = md.to_xml();
    if xml != THREE_VARIABLE_XML {
        // Show the first differing line rather than two pages of XML.
        for (i, (got, want)) in xml.lines().zip(THREE_VARIABLE_XML.lines()).enumerate() {
            assert_eq!(got, want, "line {}", i + 1);
        }
        assert_eq!(xml.lines().count(), THREE_VARIABLE_XML.lines().count());
        panic!("XML differs (line endings?)");
    }
    assert!(!xml.contains("generationDateAndTime"));
}

/// Asserts that each needle occurs in `haystack`, after the previous one.
fn assert_in_order(haystack: &str, needles: &[&str]) {
    let mut from = 0;
    for needle in needles {
        match haystack[from..].find(needle) {
            Some(at) => from += at + needle.len(),
            None => panic!("{needle:?} missing (or out of order) in:\n{haystack}"),
        }
    }
}

#[test]
fn one_of_each_variable_kind() {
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
            "n",
            0,
            Causality::Parameter,
            Variability::Tunable,
            None,
            VariableType::Integer {
                start: Some(-3),
                min: Some(-10),
                max: Some(10),
            },
        ),
        var(
            "on",
            0,
            Causality::Input,
            Variability::Discrete,
            None,
            VariableType::Boolean { start: Some(true) },
        ),
        var(
            "mode",
            1,
            Causality::Parameter,
            Variability::Fixed,
            None,
            VariableType::Enumeration {
                declared_type: "Mode".into(),
                start: Some(3),
                min: Some(1),
                max: Some(3),
            },
        ),
        var(
            "label",
            0,
            Causality::Parameter,
            Variability::Fixed,
            None,
            VariableType::String {
                start: Some("a<b".into()),
            },
        ),
        var(
            "time",
            1,
            Causality::Independent,
            Variability::Continuous,
            None,
            real(None),
        ),
    ]);
    md.validate().unwrap();
    let xml = md.to_xml();
    assert_in_order(
        &xml,
        &[
            "    <!-- index 1 -->\n    <ScalarVariable name=\"x\" valueReference=\"0\" causality=\"output\" variability=\"continuous\">\n      <Real/>\n    </ScalarVariable>\n",
            "    <!-- index 2 -->\n    <ScalarVariable name=\"n\" valueReference=\"0\" causality=\"parameter\" variability=\"tunable\">\n      <Integer start=\"-3\" min=\"-10\" max=\"10\"/>\n",
            "    <!-- index 3 -->\n    <ScalarVariable name=\"on\" valueReference=\"0\" causality=\"input\" variability=\"discrete\">\n      <Boolean start=\"true\"/>\n",
            "    <!-- index 4 -->\n    <ScalarVariable name=\"mode\" valueReference=\"1\" causality=\"parameter\" variability=\"fixed\">\n      <Enumeration declaredType=\"Mode\" start=\"3\" min=\"1\" max=\"3\"/>\n",
            "    <!-- index 5 -->\n    <ScalarVariable name=\"label\" valueReference=\"0\" causality=\"parameter\" variability=\"fixed\">\n      <String start=\"a&lt;b\"/>\n",
            "    <!-- index 6 -->\n    <ScalarVariable name=\"time\" valueReference=\"1\" causality=\"independent\" variability=\"continuous\">\n      <Real/>\n",
            "  <ModelStructure>\n    <Outputs>\n      <Unknown index=\"1\" dependencies=\"\"/>\n    </Outputs>\n    <InitialUnknowns>\n      <Unknown index=\"1\"/>\n    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n",
        ],
    );
    // No empty sections.
    assert!(!xml.contains("UnitDefinitions"));
    assert!(!xml.contains("LogCategories"));
    assert!(!xml.contains("DefaultExperiment"));
}

#[test]
fn initial_unknowns_rule() {
    let md = model(vec![
        // 1: parameter: never listed
        var(
            "p",
            0,
            Causality::Parameter,
            Variability::Fixed,
            None,
            real(Some(1.0)),
        ),
        // 2: output, initial exact: in Outputs but not an initial unknown
        var(
            "y_exact",
            1,
            Causality::Output,
            Variability::Continuous,
            Some(Initial::Exact),
            real(Some(0.0)),
        ),
        // 3: calculated parameter: listed
        var(
            "cp",
            2,
            Causality::CalculatedParameter,
            Variability::Fixed,
            None,
            real(None),
        ),
        // 4: input: never listed
        var(
            "u",
            3,
            Causality::Input,
            Variability::Continuous,
            None,
            real(Some(0.0)),
        ),
        // 5: output, initial calculated (explicit): listed
        var(
            "y_calc",
            4,
            Causality::Output,
            Variability::Continuous,
            Some(Initial::Calculated),
            real(None),
        ),
        // 6: output, initial approx: listed
        var(
            "y_approx",
            5,
            Causality::Output,
            Variability::Discrete,
            Some(Initial::Approx),
            real(Some(1.0)),
        ),
        // 7: local: never listed
        var(
            "l",
            6,
            Causality::Local,
            Variability::Continuous,
            None,
            real(None),
        ),
        // 8: output with default initial (calculated): listed
        var(
            "y_default",
            7,
            Causality::Output,
            Variability::Continuous,
            None,
            real(None),
        ),
        // 9: tunable calculated parameter with initial approx: listed
        var(
            "cp2",
            8,
            Causality::CalculatedParameter,
            Variability::Tunable,
            Some(Initial::Approx),
            real(Some(2.0)),
        ),
    ]);
    md.validate().unwrap();
    assert_eq!(md.output_indices(), vec![2, 5, 6, 8]);
    assert_eq!(md.initial_unknown_indices(), vec![3, 5, 6, 8, 9]);
    let xml = md.to_xml();
    assert!(xml.contains(
        "    <InitialUnknowns>\n      <Unknown index=\"3\"/>\n      <Unknown index=\"5\"/>\n      <Unknown index=\"6\"/>\n      <Unknown index=\"8\"/>\n      <Unknown index=\"9\"/>\n    </InitialUnknowns>\n"
    ), "{xml}");
    assert!(xml.contains(
        "    <Outputs>\n      <Unknown index=\"2\" dependencies=\"\"/>\n      <Unknown index=\"5\" dependencies=\"\"/>\n      <Unknown index=\"6\" dependencies=\"\"/>\n      <Unknown index=\"8\" dependencies=\"\"/>\n    </Outputs>\n"
    ), "{xml}");

    // Only parameters and inputs: no InitialUnknowns or Outputs element at all.
    let md = model(vec![
        var(
            "p",
            0,
            Causality::Parameter,
            Variability::Fixed,
            None,
            real(Some(1.0)),
        ),
        var(
            "u",
            1,
            Causality::Input,
            Variability::Continuous,
            None,
            real(Some(0.0)),
        ),
    ]);
    let xml = md.to_xml();
    assert!(!xml.contains("InitialUnknowns"));
    assert!(!xml.contains("Outputs"));
    assert!(xml.contains("  <ModelStructure/>\n"));
}

#[test]
fn enumeration_items_are_numbered_from_one() {
    let xml = model(vec![]).to_xml();
    assert_in_order(
        &xml,
        &[
            "<Item name=\"Off\" value=\"1\"/>",
            "<Item name=\"On\" value=\"2\"/>",
            "<Item name=\"Auto\" value=\"3\" description=\"automatic\"/>",
        ],
    );
}

fn is_guid_form(guid: &str) -> bool {
    let Some(inner) = guid.strip_prefix('{').and_then(|g| g.strip_suffix('}')) else {
        return false;
    };
    let groups: Vec<&str> = inner.split('-').collect();
    groups.iter().map(|g| g.len()).collect::<Vec<_>>() == [8, 4, 4, 4, 12]
        && groups.iter().all(|g| {
            g.chars()
                .all(|c| c.is_ascii_digit() || ('a'..='f').contains(&c))
        })
}

#[test]
fn content_guid_properties() {
    let md = three_variable_model();
    let guid = md.content_guid();
    assert!(is_guid_form(&guid), "{guid}");
    assert_eq!(guid, three_variable_model().content_guid(), "stable");

    let mut other_old_guid = three_variable_model();
    other_old_guid.guid = "{something-else}".into();
    assert_eq!(
        other_old_guid.content_guid(),
        guid,
        "independent of the old guid"
    );

    let mut changed = three_variable_model();
    if let VariableType::Real { start, .. } = &mut changed.variables[0].ty {
        *start = Some(9.81);
    }
    assert_ne!(
        changed.content_guid(),
        guid,
        "a changed start value changes the guid"
    );
    let mut renamed = three_variable_model();
    renamed.variables[2].name = "angle2".into();
    assert_ne!(
        renamed.content_guid(),
        guid,
        "a renamed variable changes the guid"
    );

    let with = three_variable_model().with_content_guid();
    assert_eq!(with.guid, guid);
    assert_eq!(with.content_guid(), guid, "idempotent");
    assert_eq!(parse_guid(&with.to_xml()), Some(guid));
}

#[test]
fn parse_guid_reads_the_root_attribute() {
    let xml = three_variable_model().to_xml();
    assert_eq!(
        parse_guid(&xml).as_deref(),
        Some("{00000000-0000-0000-0000-000000000000}")
    );
    let tricky = "<?xml version='1.0'?>\n<!-- guid=\"{nope}\" -->\n<fmiModelDescription\n  fmiVersion='2.0' xguid=\"bad\"\n  guid = '{a&amp;b}'>\n<CoSimulation guid=\"x\"/>";
    assert_eq!(parse_guid(tricky).as_deref(), Some("{a&b}"));
    assert_eq!(
        parse_guid("<fmiModelDescription fmiVersion=\"2.0\"/>"),
        None
    );
    assert_eq!(parse_guid("<other guid=\"{x}\"/>"), None);
    assert_eq!(parse_guid(""), None);
}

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

#[test]
fn f64_formatting_round_trips() {
    let cases = [
        (1e-14, "1e-14"),
        (0.09, "0.09"),
        (1e-4, "0.0001"),
        (98066.5, "98066.5"),
        (4.330127018922193, "4.330127018922193"),
        (1e7, "10000000"),
        (1.5e300, "1.5e300"),
        (-2.5e-5, "-2.5e-5"),
        (0.0, "0"),
        (1e15, "1000000000000000"),
        (1e16, "1e16"),
    ];
    for (value, text) in cases {
        let formatted = format_f64(value).unwrap();
        assert_eq!(formatted, text);
        assert_eq!(
            formatted.parse::<f64>().unwrap().to_bits(),
            value.to_bits(),
            "{text}"
        );
    }
    assert_eq!(format_f64(f64::NAN), None);
    assert_eq!(format_f64(f64::INFINITY), None);
    assert_eq!(format_f64(f64::NEG_INFINITY), None);
}

#[test]
fn xml_uses_formatted_numbers() {
    let md = model(vec![var(
        "k",
        0,
        Causality::Parameter,
        Variability::Fixed,
        None,
        VariableType::Real {
            declared_type: None,
            unit: None,
            display_unit: None,
            start: Some(1e-14),
            min: Some(-1.5e300),
            max: Some(1e7),
            nominal: Some(4.330127018922193),
        },
    )]);
    md.validate().unwrap();
    assert!(md.to_xml().contains(
        "<Real start=\"1e-14\" min=\"-1.5e300\" max=\"10000000\" nominal=\"4.330127018922193\"/>"
    ));
}
