//! The panels, one file each. Each draws from `&App` only.

pub mod costs;
pub mod header;
pub mod help;
pub mod hypothesis;
pub mod inspect;
pub mod keys;
pub mod log;
pub mod pseudocode;
pub mod senses;
pub mod sets;
pub mod status;
pub mod timeline;
pub mod world;

use ratatui::text::Span;
use ratatui::widgets::Block;

/// A panel's frame with its title.
pub(crate) fn panel(title: &str) -> Block<'_> {
    Block::bordered().title(Span::styled(format!(" {title} "), super::style::title()))
}

/// A panel's frame with a title made at run time.
pub(crate) fn panel_owned(title: String) -> Block<'static> {
    Block::bordered().title(Span::styled(format!(" {title} "), super::style::title()))
}

/// A panel's frame with the first of `titles` (longest first) that fits a
/// panel `width` cells wide, so a narrow panel gets a shorter title rather
/// than a cut one.
pub(crate) fn panel_fit<'a>(titles: &[&'a str], width: u16) -> Block<'a> {
    let room = usize::from(width).saturating_sub(4);
    let title = titles
        .iter()
        .find(|t| t.chars().count() <= room)
        .or(titles.last())
        .copied()
        .unwrap_or("");
    panel(title)
}

/// Splits `text` at spaces into pieces of at most `width` characters; a word
/// longer than `width` (a path, say) is broken, so nothing is ever cut off.
pub(crate) fn wrap(text: &str, width: usize) -> Vec<String> {
    let width = width.max(1);
    let mut out = vec![String::new()];
    for word in text.split(' ') {
        let last = out.last_mut().expect("never empty");
        let len = last.chars().count();
        let wlen = word.chars().count();
        if len > 0 && len + 1 + wlen > width {
            out.push(String::new());
        } else if len > 0 {
            last.push(' ');
        }
        let mut rest: Vec<char> = word.chars().collect();
        loop {
            let last = out.last_mut().expect("never empty");
            let room = width - last.chars().count();
            if rest.len() <= room {
                last.extend(rest);
                break;
            }
            last.extend(rest.drain(..room));
            out.push(String::new());
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::wrap;

    #[test]
    fn wrapping_keeps_every_character() {
        let text = "saved /a/very/long/path/to/a/trace-file.ron (`clew replay` opens it)";
        for width in 1..40 {
            let pieces = wrap(text, width);
            assert!(
                pieces.iter().all(|p| p.chars().count() <= width),
                "{pieces:?}"
            );
            assert_eq!(pieces.join(" ").replace(' ', ""), text.replace(' ', ""));
        }
        assert_eq!(wrap("one two three", 7), ["one two", "three"]);
    }
}
