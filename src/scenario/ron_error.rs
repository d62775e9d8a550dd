//! RON's error codes, reworded to say what to change in a scenario file.

use ron::error::Error;

/// `(before, rest)` is the text split where RON stopped, to tell a negative
/// number or a fraction from other mistakes.
pub(super) fn explain(code: &Error, (before, rest): (&str, &str)) -> String {
    let negative = before.trim_end().ends_with('-') || rest.trim_start().starts_with('-');
    let fraction = rest.starts_with(['.', 'e', 'E']);
    let forms = "Cycle(n: ...), Lattice(rows: ..., cols: ...), Torus(rows: ..., cols: ...) or Embedded(edges: [...], ...)";
    let echo = |s: &str| crate::text::echo(s);
    match code {
        Error::NoSuchStructField {
            expected, found, ..
        } => format!(
            "unknown field `{}`; the fields here are {}",
            echo(found),
            list(expected)
        ),
        Error::MissingStructField { field, outer } => format!(
            "missing field `{field}`{}; add `{field}: ...`",
            outer
                .as_ref()
                .map(|o| format!(" in `{o}`"))
                .unwrap_or_default()
        ),
        Error::DuplicateStructField { field, .. } => {
            format!("field `{field}` is given twice; keep one")
        }
        Error::NoSuchEnumVariant { found, .. } => {
            format!("unknown world form `{}`; use {forms}", echo(found))
        }
        Error::ExpectedNamedStructLike(name) => format!(
            "expected `{name}(...)` here; scenario files are RON, e.g. `Scenario(name: \"ring\", world: Cycle(n: 6))`"
        ),
        Error::ExpectedDifferentStructName { found, .. } => {
            format!("expected `Scenario(...)`, found `{}(...)`", echo(found))
        }
        Error::InvalidValueForType { expected, found } if found.contains('-') => format!(
            "expected {expected}, found {}: indices and sizes must be whole numbers >= 0",
            echo(found)
        ),
        Error::InvalidValueForType { expected, found } => {
            format!("expected {expected}, found {}", echo(found))
        }
        Error::IntegerOutOfBounds | Error::ExpectedInteger if negative => {
            "negative number: indices and sizes must be whole numbers >= 0".into()
        }
        Error::ExpectedComma if fraction => {
            "a fraction where a whole number is expected: indices and sizes are whole numbers >= 0"
                .into()
        }
        Error::ExpectedComma => {
            "expected `,` or a closing bracket here (is a comma or a bracket missing?)".into()
        }
        Error::IntegerOutOfBounds => {
            "number out of range: indices and sizes must be whole numbers >= 0 and fit in 64 bits"
                .into()
        }
        Error::ExpectedInteger => {
            "expected a whole number >= 0 (indices and sizes cannot be negative or fractional)"
                .into()
        }
        Error::Eof => "the file ends too early: a bracket or parenthesis is not closed".into(),
        Error::TrailingCharacters => {
            "text after the end of the scenario; a file holds one `Scenario(...)`".into()
        }
        Error::ExceededRecursionLimit => "nested too deeply; this is not a scenario".into(),
        other => {
            // Some codes quote the input (an identifier, a string).
            let s = crate::text::cut(&other.to_string(), 200).into_owned();
            // RON capitalises its messages; ours are lower case after the colon.
            let mut c = s.chars();
            match c.next() {
                Some(f) => f.to_lowercase().chain(c).collect(),
                None => s,
            }
        }
    }
}

fn list(names: &[&str]) -> String {
    names
        .iter()
        .map(|n| format!("`{n}`"))
        .collect::<Vec<_>>()
        .join(", ")
}
