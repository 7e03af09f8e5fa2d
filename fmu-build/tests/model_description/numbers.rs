//! Numbers: `xs:double` text that reads back to the same value, and its use in the XML.

use super::*;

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
    let k = VariableType::Real {
        declared_type: None,
        unit: None,
        display_unit: None,
        start: Some(1e-14),
        min: Some(-1.5e300),
        max: Some(1e7),
        nominal: Some(4.330127018922193),
    };
    let md = model(vec![var("k", 0, C::Parameter, V::Fixed, None, k)]);
    md.validate().unwrap();
    assert!(md.to_xml().contains(
        "<Real start=\"1e-14\" min=\"-1.5e300\" max=\"10000000\" nominal=\"4.330127018922193\"/>"
    ));
}
