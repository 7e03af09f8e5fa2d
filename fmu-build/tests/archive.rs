//! Tests of the .fmu archive: reproducible writing, reading back, merging.

use fmu_build::*;
use std::io::Read;

fn xml_with_guid(guid: &str) -> String {
    ModelDescription {
        model_name: "Demo".into(),
        guid: guid.into(),
        co_simulation: CoSimulation {
            model_identifier: "Demo".into(),
            ..Default::default()
        },
        ..Default::default()
    }
    .to_xml()
}

const GUID_A: &str = "{aaaaaaaa-0000-0000-0000-000000000001}";
const GUID_B: &str = "{bbbbbbbb-0000-0000-0000-000000000002}";

/// One addition to an archive.
enum Add {
    Binary(Platform, &'static [u8]),
    File(&'static str, &'static [u8]),
}

/// What [`sample`] adds, in its order.
const SAMPLE: [Add; 5] = [
    Add::Binary(Platform::Win64, b"MZ windows"),
    Add::Binary(Platform::Linux64, b"\x7fELF linux"),
    Add::File("documentation/index.html", b"<html></html>"),
    Add::File("extra/ref.csv", b"t,x\n0,1\n"),
    Add::File("sources/model.c", b"/* c */"),
];

/// An archive of the "Demo" description with GUID_A, made by these additions
/// in this order (binaries with model identifier "Demo").
fn archive_adding<'a>(additions: impl IntoIterator<Item = &'a Add>) -> FmuArchive {
    let mut fmu = FmuArchive::new(xml_with_guid(GUID_A));
    for addition in additions {
        match *addition {
            Add::Binary(platform, binary) => {
                fmu.add_binary(platform, "Demo", binary.to_vec());
            }
            Add::File(path, data) => {
                fmu.add_file(path, data.to_vec()).unwrap();
            }
        }
    }
    fmu
}

fn sample() -> FmuArchive {
    archive_adding(&SAMPLE)
}

/// A unique scratch directory under the target directory's tmp folder.
fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("fmu-build-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn write_then_read_back() {
    let fmu = sample();
    let path = scratch("roundtrip").join("Demo.fmu");
    fmu.write_to(&path).unwrap();
    let contents = read_fmu(&path).unwrap();
    assert_eq!(contents.model_description_xml, xml_with_guid(GUID_A));
    assert_eq!(
        contents.binaries,
        vec![
            (
                Platform::Linux64,
                "Demo.so".to_string(),
                b"\x7fELF linux".to_vec()
            ),
            (
                Platform::Win64,
                "Demo.dll".to_string(),
                b"MZ windows".to_vec()
            ),
        ]
    );
    assert_eq!(
        contents.files,
        vec![
            (
                "documentation/index.html".to_string(),
                b"<html></html>".to_vec()
            ),
            ("extra/ref.csv".to_string(), b"t,x\n0,1\n".to_vec()),
            ("sources/model.c".to_string(), b"/* c */".to_vec()),
        ]
    );
}

#[test]
fn zip_layout_is_standard_and_fixed() {
    let bytes = sample().to_bytes().unwrap();
    let mut zip = zip::ZipArchive::new(std::io::Cursor::new(bytes)).unwrap();
    let expected_names = [
        "modelDescription.xml",
        "binaries/",
        "binaries/linux64/",
        "binaries/linux64/Demo.so",
        "binaries/win64/",
        "binaries/win64/Demo.dll",
        "documentation/",
        "documentation/index.html",
        "extra/",
        "extra/ref.csv",
        "sources/",
        "sources/model.c",
    ];
    assert_eq!(zip.len(), expected_names.len());
    assert_eq!(sample().entry_names(), expected_names);
    for (i, expected) in expected_names.iter().enumerate() {
        let mut entry = zip.by_index(i).unwrap();
        let name = entry.name().unwrap().to_string();
        assert_eq!(name, *expected, "entry {i}");
        assert!(!name.contains('\\'));
        let last = name.trim_end_matches('/').rsplit('/').next().unwrap();
        assert!(!last.starts_with('.'), "dot-file {name}");
        assert!(!entry.is_symlink());
        let modified = entry.last_modified().unwrap();
        assert_eq!(
            (
                modified.year(),
                modified.month(),
                modified.day(),
                modified.hour(),
                modified.minute(),
                modified.second()
            ),
            (1980, 1, 1, 0, 0, 0),
            "{name}"
        );
        if name.ends_with('/') {
            assert!(entry.is_dir());
            assert_eq!(entry.unix_mode().unwrap() & 0o777, 0o755, "{name}");
        } else {
            assert!(entry.is_file());
            assert_eq!(entry.unix_mode().unwrap() & 0o777, 0o644, "{name}");
            assert_eq!(
                entry.compression(),
                zip::CompressionMethod::Deflated,
                "{name}"
            );
            let mut data = Vec::new();
            entry.read_to_end(&mut data).unwrap();
            assert!(!data.is_empty());
        }
    }
}

#[test]
fn writes_are_byte_identical() {
    let a = sample().to_bytes().unwrap();
    let b = sample().to_bytes().unwrap();
    assert_eq!(a, b);

    // Insertion order does not matter either.
    let reordered = archive_adding(SAMPLE.iter().rev());
    assert_eq!(reordered.to_bytes().unwrap(), a);

    let dir = scratch("identical");
    let (p1, p2) = (dir.join("one.fmu"), dir.join("two.fmu"));
    sample().write_to(&p1).unwrap();
    sample().write_to(&p2).unwrap();
    assert_eq!(std::fs::read(&p1).unwrap(), std::fs::read(&p2).unwrap());
    assert_eq!(std::fs::read(&p1).unwrap(), a);

    // A different byte in a file gives a different archive.
    let mut changed = sample();
    changed.add_binary(Platform::Linux64, "Demo", b"\x7fELF linuy".to_vec());
    assert_ne!(changed.to_bytes().unwrap(), a);
}

#[test]
fn bad_paths_are_refused_with_their_name() {
    let mut fmu = sample();
    for bad in [
        "",
        "/etc/passwd",
        "documentation\\index2.html",
        "../escape.txt",
        "extra/../../escape.txt",
        "./extra/a.txt",
        "extra//a.txt",
        "extra/",
        "extra/.hidden",
        ".gitignore",
        "C:/windows/a.txt",
        "modelDescription.xml",
        "extra/ref.csv",
        "extra",
        "extra/ref.csv/inner.txt",
    ] {
        match fmu.add_file(bad, b"x".to_vec()) {
            Ok(_) => panic!("accepted bad path {bad:?}"),
            Err(message) => assert!(message.contains(&format!("\"{bad}\"")), "{message}"),
        }
    }
    // Nothing was added by the refused calls.
    assert_eq!(fmu, sample());
    assert!(fmu
        .add_file("resources/data/table.txt", b"1".to_vec())
        .is_ok());
}

#[test]
fn read_refuses_a_zip_without_model_description() {
    let mut writer = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    writer
        .start_file("other.txt", zip::write::SimpleFileOptions::default())
        .unwrap();
    std::io::Write::write_all(&mut writer, b"hello").unwrap();
    let bytes = writer.finish().unwrap().into_inner();
    let error = read_fmu_bytes(&bytes).unwrap_err();
    assert!(
        error.to_string().contains("modelDescription.xml"),
        "{error}"
    );
}

fn single_platform(platform: Platform, guid: &str, binary: &[u8]) -> FmuContents {
    let mut fmu = FmuArchive::new(xml_with_guid(guid));
    fmu.add_binary(platform, "Demo", binary.to_vec());
    fmu.add_file("documentation/index.html", b"<html></html>".to_vec())
        .unwrap();
    read_fmu_bytes(&fmu.to_bytes().unwrap()).unwrap()
}

#[test]
fn merge_combines_platforms() {
    let linux = single_platform(Platform::Linux64, GUID_A, b"linux");
    let windows = single_platform(Platform::Win64, GUID_A, b"windows");
    let merged = merge(&[linux.clone(), windows]).unwrap();
    let contents = read_fmu_bytes(&merged.to_bytes().unwrap()).unwrap();
    assert_eq!(contents.model_description_xml, linux.model_description_xml);
    assert_eq!(
        contents.binaries,
        vec![
            (Platform::Linux64, "Demo.so".to_string(), b"linux".to_vec()),
            (Platform::Win64, "Demo.dll".to_string(), b"windows".to_vec()),
        ]
    );
    assert_eq!(
        contents.files,
        vec![(
            "documentation/index.html".to_string(),
            b"<html></html>".to_vec()
        )]
    );

    // The same binary twice is fine.
    let again = single_platform(Platform::Linux64, GUID_A, b"linux");
    assert!(merge(&[linux.clone(), again]).is_ok());
}

#[test]
fn merge_refuses_mismatches() {
    let linux = single_platform(Platform::Linux64, GUID_A, b"linux");

    let other_model = single_platform(Platform::Win64, GUID_B, b"windows");
    let message = merge(&[linux.clone(), other_model]).unwrap_err();
    assert!(
        message.contains(GUID_A) && message.contains(GUID_B),
        "{message}"
    );

    let other_build = single_platform(Platform::Linux64, GUID_A, b"linux, rebuilt");
    let message = merge(&[linux.clone(), other_build]).unwrap_err();
    assert!(
        message.contains("binaries/linux64/Demo.so")
            && message.contains("FMU 1")
            && message.contains("FMU 2"),
        "{message}"
    );

    let mut other_docs = single_platform(Platform::Win64, GUID_A, b"windows");
    other_docs.files[0].1 = b"<html>changed</html>".to_vec();
    let message = merge(&[linux.clone(), other_docs]).unwrap_err();
    assert!(message.contains("documentation/index.html"), "{message}");

    let mut same_guid_other_xml = single_platform(Platform::Win64, GUID_A, b"windows");
    same_guid_other_xml.model_description_xml = same_guid_other_xml
        .model_description_xml
        .replace("modelName=\"Demo\"", "modelName=\"Demo2\"");
    let message = merge(&[linux, same_guid_other_xml]).unwrap_err();
    assert!(
        message.contains("different modelDescription.xml") && message.contains(GUID_A),
        "{message}"
    );

    assert!(merge(&[]).is_err());
}
