//! The README's generated variable table: where it goes and how it is replaced.
//! `cargo xtask bless` writes it; `tests/readme.rs` fails when it is out of date.

pub const BEGIN: &str = "<!-- BEGIN VARIABLES: generated from src/variables.rs by `cargo xtask bless`; do not edit -->";
pub const END: &str = "<!-- END VARIABLES -->";

/// The README text with the section between the markers replaced by `table`.
pub fn splice_variables(readme: &str, table: &str) -> Result<String, String> {
    let start = readme.find(BEGIN).ok_or("README.md has no BEGIN VARIABLES marker")? + BEGIN.len();
    let end = readme[start..].find(END).ok_or("README.md has no END VARIABLES marker after BEGIN")? + start;
    Ok(format!("{}\n{}\n{}", &readme[..start], table.trim_end(), &readme[end..]))
}

/// The README with its variable table brought up to date from the variable table.
pub fn blessed(readme: &str) -> Result<String, String> {
    splice_variables(readme, &crate::variables::readme_variable_table())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splice_replaces_only_the_section() {
        let text = format!("a\n{BEGIN}\nold\n{END}\nb\n");
        let out = splice_variables(&text, "new\n").unwrap();
        assert_eq!(out, format!("a\n{BEGIN}\nnew\n{END}\nb\n"));
        assert_eq!(splice_variables(&out, "new").unwrap(), out);
        assert!(splice_variables("no markers", "x").is_err());
    }
}
