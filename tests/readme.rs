//! The README's variable table is generated from the variable table (run `cargo xtask bless`).

#[test]
fn readme_variable_table_is_up_to_date() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/README.md");
    let readme = std::fs::read_to_string(path).unwrap();
    let blessed = quadblast::readme::blessed(&readme).unwrap();
    assert!(blessed == readme, "README.md's variable table differs from src/variables.rs: run `cargo xtask bless`");
    for name in ["thrust_1", "peak_blast_force", "charge_mass", "solver_tolerance", "arrival_time"] {
        assert!(readme.contains(&format!("| `{name}` |")), "README lacks {name}");
    }
}
