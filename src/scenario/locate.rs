//! Finding a field in scenario text, so that an error found after parsing
//! (a bad rotation, a start out of range) can still point at a line and
//! column. A small scan that skips strings and comments is enough: field
//! names are identifiers followed by `:`.

use crate::ron_text;

/// The line and column (1-based, in characters) of the first `key:` outside
/// strings and comments; `world:` when `key` is absent (a defaulted field).
pub(super) fn field(text: &str, key: &str) -> Option<(usize, usize)> {
    find(text, key).or_else(|| find(text, "world"))
}

fn find(text: &str, key: &str) -> Option<(usize, usize)> {
    let (token, _) = ron_text::fields(text).find(|&(_, name)| name == key)?;
    Some(ron_text::line_col(text, token.start))
}

#[cfg(test)]
mod tests {
    use super::field;

    #[test]
    fn finds_fields_outside_strings_and_comments() {
        let text = "Scenario(\n  name: \"rotation: here\", // rotation: not\n  /* rotation: /* nested */ no */\n  world: Embedded(edges: [], rotation: [[]]),\n)";
        assert_eq!(field(text, "rotation"), Some((4, 30)));
        assert_eq!(field(text, "world"), Some((4, 3)));
        // A defaulted field points at `world:`.
        assert_eq!(field(text, "start"), Some((4, 3)));
        assert_eq!(field("r#\"world:\"# x", "world"), None);
    }
}
