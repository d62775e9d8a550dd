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
