//! A small lexer over RON text, for pointing error messages at a line and
//! column after serde has parsed (or failed to parse) a file. It knows just
//! enough RON to skip strings (plain and raw) and comments (nested block
//! comments included); everything else is an identifier, a bracket, a colon
//! or another character.

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Ident,
    /// A string literal; `start..end` is its body, without the quotes.
    Str,
    Open,
    Close,
    Colon,
    Other,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Token {
    pub kind: Kind,
    pub start: usize,
    pub end: usize,
    /// Brackets open around the token (an `Open` counts itself out).
    pub depth: usize,
}

/// The tokens of `text`, comments and whitespace left out, one at a time:
/// an error in a file of millions of tokens is located without holding
/// them (a list of them took 32 bytes a token, 1 GB for a 30 MB scenario).
pub fn tokens(text: &str) -> Tokens<'_> {
    Tokens {
        b: text.as_bytes(),
        i: 0,
        depth: 0,
    }
}

/// The lexer's place in the text: see [`tokens`].
pub struct Tokens<'a> {
    b: &'a [u8],
    i: usize,
    depth: usize,
}

impl Iterator for Tokens<'_> {
    type Item = Token;

    fn next(&mut self) -> Option<Token> {
        let b = self.b;
        loop {
            let i = self.i;
            let c = *b.get(i)?;
            let (kind, body, next) = match c {
                c if c.is_ascii_whitespace() => {
                    self.i += 1;
                    continue;
                }
                b'/' if b.get(i + 1) == Some(&b'/') => {
                    self.i = b[i..]
                        .iter()
                        .position(|&c| c == b'\n')
                        .map_or(b.len(), |n| i + n);
                    continue;
                }
                b'/' if b.get(i + 1) == Some(&b'*') => {
                    self.i = skip_block_comment(b, i);
                    continue;
                }
                b'"' => {
                    let end = string_end(b, i + 1, 0);
                    (Kind::Str, (i + 1, end), close_quote(b, end, 0))
                }
                b'r' if matches!(b.get(i + 1), Some(b'"' | b'#')) => {
                    let hashes = b[i + 1..].iter().take_while(|&&c| c == b'#').count();
                    if b.get(i + 1 + hashes) == Some(&b'"') {
                        let body = i + 2 + hashes;
                        let end = string_end(b, body, hashes);
                        (Kind::Str, (body, end), close_quote(b, end, hashes))
                    } else {
                        (Kind::Ident, (i, i + 1), i + 1)
                    }
                }
                c if c.is_ascii_alphabetic() || c == b'_' => {
                    let end = b[i..]
                        .iter()
                        .position(|&c| !(c.is_ascii_alphanumeric() || c == b'_'))
                        .map_or(b.len(), |n| i + n);
                    (Kind::Ident, (i, end), end)
                }
                b'(' | b'[' | b'{' => (Kind::Open, (i, i + 1), i + 1),
                b')' | b']' | b'}' => (Kind::Close, (i, i + 1), i + 1),
                b':' => (Kind::Colon, (i, i + 1), i + 1),
                _ => (Kind::Other, (i, i + 1), i + 1),
            };
            if kind == Kind::Close {
                self.depth = self.depth.saturating_sub(1);
            }
            let token = Token {
                kind,
                start: if kind == Kind::Str { body.0 } else { i },
                end: body.1,
                depth: self.depth,
            };
            if kind == Kind::Open {
                self.depth += 1;
            }
            self.i = next;
            return Some(token);
        }
    }
}

/// Identifiers followed by a colon: the fields, with their tokens, in order.
pub fn fields(text: &str) -> impl Iterator<Item = (Token, &str)> {
    let mut tokens = tokens(text).peekable();
    std::iter::from_fn(move || {
        loop {
            let t = tokens.next()?;
            if t.kind == Kind::Ident && tokens.peek().is_some_and(|n| n.kind == Kind::Colon) {
                return Some((t, &text[t.start..t.end]));
            }
        }
    })
}

fn skip_block_comment(b: &[u8], mut i: usize) -> usize {
    let mut depth = 0usize;
    while i < b.len() {
        if b[i..].starts_with(b"/*") {
            depth += 1;
            i += 2;
        } else if b[i..].starts_with(b"*/") {
            depth -= 1;
            i += 2;
            if depth == 0 {
                break;
            }
        } else {
            i += 1;
        }
    }
    i
}

/// Where the body of a string starting at `i` ends (at its closing quote);
/// `hashes` > 0 for a raw string `r#"..."#`, which has no escapes.
fn string_end(b: &[u8], mut i: usize, hashes: usize) -> usize {
    while i < b.len() {
        match b[i] {
            b'\\' if hashes == 0 => i += 2,
            b'"' if b[i + 1..]
                .iter()
                .take(hashes)
                .filter(|&&c| c == b'#')
                .count()
                == hashes =>
            {
                return i;
            }
            _ => i += 1,
        }
    }
    b.len()
}

fn close_quote(b: &[u8], end: usize, hashes: usize) -> usize {
    (end + 1 + hashes).min(b.len())
}

/// Line and column (1-based, in characters) of byte `offset`.
pub fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let start = before.rfind('\n').map_or(0, |i| i + 1);
    (line, before[start..].chars().count() + 1)
}

/// The byte offset of 1-based `line` and `col` (characters), clamped.
pub fn offset_of(text: &str, line: usize, col: usize) -> usize {
    let start: usize = text
        .split_inclusive('\n')
        .take(line.saturating_sub(1))
        .map(str::len)
        .sum();
    let rest = &text[start..];
    start
        + rest
            .char_indices()
            .nth(col.saturating_sub(1))
            .map_or(rest.len(), |(i, _)| i)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn skips_strings_and_nested_comments() {
        let text = "A(x: \"a(b\\\"\", /* y: /* z: */ w: */ r#\"q: \"#, v: [1])";
        let t: Vec<Token> = tokens(text).collect();
        let names: Vec<_> = fields(text).map(|(_, n)| n).collect();
        assert_eq!(names, ["x", "v"]);
        let strs: Vec<_> = t
            .iter()
            .filter(|t| t.kind == Kind::Str)
            .map(|t| &text[t.start..t.end])
            .collect();
        assert_eq!(strs, ["a(b\\\"", "q: "]);
        let v = t.iter().find(|t| &text[t.start..t.end] == "v").unwrap();
        assert_eq!(v.depth, 1);
    }

    #[test]
    fn unterminated_input_does_not_panic() {
        for text in ["\"abc", "r#\"abc", "/* abc", "A(", ")))", "r", "é\"é"] {
            let _ = tokens(text).count();
            let _ = fields(text).count();
        }
    }
}
