//! The GUID: derived from the content, and read back from the XML.

use super::*;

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
