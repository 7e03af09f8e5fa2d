//! The README's generated sections: where they go and how they are replaced.
//! `cargo xtask bless` writes them; `tests/readme.rs` fails when one is out of date.

/// A generated section of the README: the text between its two markers.
pub struct Section {
    pub begin: &'static str,
    pub end: &'static str,
    /// The section's content, from the code.
    pub generate: fn() -> String,
}

pub const BEGIN: &str = "<!-- BEGIN VARIABLES: generated from src/variables.rs by `cargo xtask bless`; do not edit -->";
pub const END: &str = "<!-- END VARIABLES -->";

/// Every generated section: the variable table and the table of refused parameter values.
pub const SECTIONS: [Section; 2] = [
    Section { begin: BEGIN, end: END, generate: crate::variables::readme_variable_table },
    Section {
        begin: "<!-- BEGIN REFUSED: generated from src/model/params.rs by `cargo xtask bless`; do not edit -->",
        end: "<!-- END REFUSED -->",
        generate: refused_table,
    },
];

/// The allowed values of every checked parameter as a Markdown table, parameters with
/// the same range on one row (ranges from `Parameters::range_text`, the same text the
/// refusal message gives).
pub fn refused_table() -> String {
    use crate::model::params::Parameters;
    let mut groups: Vec<(String, Vec<String>)> = Vec::new();
    for name in Parameters::checked_names() {
        let allowed = Parameters::range_text(name).unwrap_or("").to_string();
        let name = format!("`{name}`");
        match groups.iter_mut().find(|(a, _)| *a == allowed) {
            Some((_, names)) => names.push(name),
            None => groups.push((allowed, vec![name])),
        }
    }
    let mut out = String::from("| parameter | allowed (anything else, NaN and +-Inf are refused) |\n|---|---|\n");
    for (allowed, names) in groups {
        out.push_str(&format!("| {} | {} |\n", names.join(", "), allowed.replace('|', "\\|")));
    }
    for (name, refused) in crate::variables::refused_parameter_rows() {
        if Parameters::range_text(&name).is_some() {
            continue;
        }
        // Enumerations read "any integer other than <items> (...)"; the geometry row is
        // worded as what is refused, so it is quoted as it stands.
        let allowed = match refused.strip_prefix("any integer other than ") {
            Some(items) => format!("only {items}"),
            None => format!("refused: {refused}"),
        };
        let name = if name.contains(' ') { name } else { format!("`{name}`") };
        out.push_str(&format!("| {name} | {} |\n", allowed.replace('|', "\\|")));
    }
    out
}

/// `readme` with the text between `begin` and `end` replaced by `content`.
pub fn splice(readme: &str, begin: &str, end: &str, content: &str) -> Result<String, String> {
    let start = readme.find(begin).ok_or_else(|| format!("README.md has no marker {begin}"))? + begin.len();
    let stop = readme[start..]
        .find(end)
        .ok_or_else(|| format!("README.md has no marker {end} after {begin}"))?
        + start;
    Ok(format!("{}\n{}\n{}", &readme[..start], content.trim_end(), &readme[stop..]))
}

/// The README text with the variable section replaced by `table`.
pub fn splice_variables(readme: &str, table: &str) -> Result<String, String> {
    splice(readme, BEGIN, END, table)
}

/// The README with every generated section brought up to date from the code.
pub fn blessed(readme: &str) -> Result<String, String> {
    SECTIONS
        .iter()
        .try_fold(readme.to_string(), |text, s| splice(&text, s.begin, s.end, &(s.generate)()))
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

    #[test]
    fn refused_table_names_the_ranges() {
        let table = refused_table();
        assert!(table.contains("| `charge_mass` | (0, 1e7] kg |"), "{table}");
        assert!(table.contains("`solver_tolerance`") && table.contains("[1e-14, 1e-3]"), "{table}");
        assert!(table.contains("only 1 = Adaptive, 2 = FixedStep"), "{table}");
        assert!(table.lines().count() > 8, "{table}");
    }
}
