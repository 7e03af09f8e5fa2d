//! The FMU binary exports the 34 FMI 2.0 Co-Simulation functions and nothing else
//! (SPEC 8.4). Reads the dynamic symbol table of the cdylib cargo built next to this
//! test (target/<profile>/deps/libquadblast.so) with binutils' nm.

const FMI2_CS: [&str; 34] = [
    "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2Instantiate", "fmi2FreeInstance", "fmi2SetupExperiment",
    "fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate", "fmi2Reset", "fmi2GetReal", "fmi2GetInteger",
    "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal", "fmi2SetInteger", "fmi2SetBoolean", "fmi2SetString", "fmi2GetFMUstate",
    "fmi2SetFMUstate", "fmi2FreeFMUstate", "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives", "fmi2DoStep", "fmi2CancelStep",
    "fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus", "fmi2GetBooleanStatus", "fmi2GetStringStatus",
];

#[test]
#[cfg(target_os = "linux")]
fn exports_exactly_the_fmi_functions() {
    let exe = std::env::current_exe().unwrap();
    let lib = exe.parent().unwrap().join("libquadblast.so");
    assert!(lib.exists(), "{} not built", lib.display());
    let out = std::process::Command::new("nm").args(["-D", "--defined-only"]).arg(&lib).output().expect("nm (binutils) runs");
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    let mut exported: Vec<&str> = text
        .lines()
        .filter_map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            // "address type name"; functions are T, data D/B/R.
            (f.len() == 3 && f[1].chars().all(|c| c.is_ascii_uppercase())).then(|| f[2])
        })
        .collect();
    exported.sort();
    let mut want = FMI2_CS.to_vec();
    want.sort();
    assert_eq!(exported, want);
}
