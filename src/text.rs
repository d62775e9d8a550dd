//! Text from outside shown safely: names, paths and echoed input go to a
//! terminal, and a terminal obeys control characters. A scenario named
//! `"\u{1b}[2J"` must print as those characters, not clear the screen, and a
//! megabyte of echoed input must not become a megabyte line.

use std::borrow::Cow;
use std::path::Path;

/// Characters a terminal may act on rather than show: C0 and C1 controls,
/// DEL, and the bidirectional overrides that reorder what follows.
fn unsafe_char(c: char) -> bool {
    c.is_control() || matches!(c, '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}')
}

fn escape(s: &str, keep: impl Fn(char) -> bool) -> Cow<'_, str> {
    if !s.chars().any(|c| unsafe_char(c) && !keep(c)) {
        return Cow::Borrowed(s);
    }
    let mut out = String::with_capacity(s.len() + 8);
    for c in s.chars() {
        if unsafe_char(c) && !keep(c) {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    Cow::Owned(out)
}

/// A name (scenario, field, file) with every control character escaped as
/// Rust writes it (`\u{1b}`, `\n`, `\t`): one line, shown, never obeyed.
pub fn name(s: &str) -> Cow<'_, str> {
    escape(s, |_| false)
}

/// A path as [`name`] shows it.
pub fn path(p: &Path) -> String {
    name(&p.display().to_string()).into_owned()
}

/// A whole message or report: control characters escaped except the line
/// breaks and tabs that lay it out.
pub fn lines(s: &str) -> Cow<'_, str> {
    escape(s, |c| matches!(c, '\n' | '\t'))
}

/// The most characters of input an error echoes.
pub const ECHO: usize = 80;

/// `s` cut to `max` characters, saying how much was left out.
pub fn cut(s: &str, max: usize) -> Cow<'_, str> {
    match s.char_indices().nth(max) {
        None => Cow::Borrowed(s),
        Some((i, _)) => {
            let rest = s[i..].chars().count();
            Cow::Owned(format!("{}… ({rest} more characters)", &s[..i]))
        }
    }
}

/// Input echoed in an error: escaped and cut to [`ECHO`] characters.
pub fn echo(s: &str) -> String {
    name(&cut(s, ECHO)).into_owned()
}

/// Each line of a message cut to `max` characters: the last guard, in
/// `main`, against any echo that was not cut where it was made.
pub fn cut_lines(s: &str, max: usize) -> String {
    s.split('\n')
        .map(|l| cut(l, max))
        .collect::<Vec<_>>()
        .join("\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn controls_are_shown_not_obeyed() {
        assert_eq!(name("\u{1b}[2JPWNED"), "\\u{1b}[2JPWNED");
        assert_eq!(name("a\nb\tc\u{7f}\u{9b}"), "a\\nb\\tc\\u{7f}\\u{9b}");
        assert_eq!(name("\u{202e}txt"), "\\u{202e}txt");
        assert_eq!(lines("a\nb\u{1b}"), "a\nb\\u{1b}");
        assert!(matches!(name("plain é"), Cow::Borrowed(_)));
    }

    #[test]
    fn echoes_are_cut() {
        assert_eq!(cut("abcdef", 3), "abc… (3 more characters)");
        assert_eq!(cut("abc", 3), "abc");
        assert!(echo(&"x".repeat(1_000_000)).chars().count() < ECHO + 40);
    }
}
