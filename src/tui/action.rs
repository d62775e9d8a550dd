//! What the user can ask for, and which key asks for it.

use super::app::Mode;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyModifiers};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    TogglePlay,
    /// One crossing forward.
    Forward,
    /// One crossing back.
    Back,
    /// The next (previous) hypothesis result or augmentation.
    NextEvent,
    PrevEvent,
    NextAugmentation,
    PrevAugmentation,
    Home,
    End,
    Faster,
    Slower,
    /// `g`: start typing a step number.
    GoTo,
    Digit(u8),
    Erase,
    /// Enter, while typing a step number.
    Submit,
    /// Esc while typing a step number or reading the help.
    Cancel,
    ToggleView,
    /// `p`: show or hide the pseudocode panel.
    TogglePseudocode,
    Save,
    /// `S`: save gzipped.
    SaveGzip,
    Help,
    /// Scroll the open help by this many lines (negative: up).
    HelpScroll(i16),
    LogUp,
    LogDown,
    /// `z` / `Z`: the world pane closer / farther.
    ZoomIn,
    ZoomOut,
    /// Pan the world pane by a quarter of it: (columns, rows), signs only.
    Pan(i8, i8),
    /// `f`: keep the robot centred while zoomed.
    ToggleFollow,
    /// `n`: vertex numbers on or off.
    ToggleLabels,
    /// `i`: start typing a map vertex number to inspect.
    Inspect,
    Quit,
}

/// The action for a key press, given what the screen is in the middle of.
pub fn for_key(key: KeyEvent, mode: &Mode, help: bool) -> Option<Action> {
    if key.kind == KeyEventKind::Release {
        return None;
    }
    // Raw mode delivers Ctrl-C as a key: it always quits.
    if key.modifiers.contains(KeyModifiers::CONTROL) && key.code == KeyCode::Char('c') {
        return Some(Action::Quit);
    }
    if let Mode::GoTo(_) | Mode::Inspect(_) = mode {
        return match key.code {
            KeyCode::Char(c @ '0'..='9') => Some(Action::Digit(c as u8 - b'0')),
            KeyCode::Backspace => Some(Action::Erase),
            KeyCode::Enter => Some(Action::Submit),
            KeyCode::Esc => Some(Action::Cancel),
            KeyCode::Char('q') => Some(Action::Quit),
            _ => None,
        };
    }
    if help {
        match key.code {
            KeyCode::Esc => return Some(Action::Cancel),
            KeyCode::Up => return Some(Action::HelpScroll(-1)),
            KeyCode::Down => return Some(Action::HelpScroll(1)),
            KeyCode::PageUp => return Some(Action::HelpScroll(-10)),
            KeyCode::PageDown => return Some(Action::HelpScroll(10)),
            _ => {}
        }
    }
    if key.modifiers.contains(KeyModifiers::SHIFT) {
        match key.code {
            KeyCode::Left => return Some(Action::Pan(-1, 0)),
            KeyCode::Right => return Some(Action::Pan(1, 0)),
            KeyCode::Up => return Some(Action::Pan(0, -1)),
            KeyCode::Down => return Some(Action::Pan(0, 1)),
            _ => {}
        }
    }
    Some(match key.code {
        KeyCode::Char(' ') => Action::TogglePlay,
        KeyCode::Char('z') => Action::ZoomIn,
        KeyCode::Char('Z') => Action::ZoomOut,
        KeyCode::Char('H') => Action::Pan(-1, 0),
        KeyCode::Char('L') => Action::Pan(1, 0),
        KeyCode::Char('K') => Action::Pan(0, -1),
        KeyCode::Char('J') => Action::Pan(0, 1),
        KeyCode::Char('f') => Action::ToggleFollow,
        KeyCode::Char('n') => Action::ToggleLabels,
        KeyCode::Char('i') => Action::Inspect,
        KeyCode::Right | KeyCode::Char('l') => Action::Forward,
        KeyCode::Left | KeyCode::Char('h') => Action::Back,
        KeyCode::Char(']') => Action::NextEvent,
        KeyCode::Char('[') => Action::PrevEvent,
        KeyCode::Char('}') => Action::NextAugmentation,
        KeyCode::Char('{') => Action::PrevAugmentation,
        KeyCode::Home => Action::Home,
        KeyCode::End => Action::End,
        KeyCode::Char('+') | KeyCode::Char('=') => Action::Faster,
        KeyCode::Char('-') => Action::Slower,
        KeyCode::Char('g') => Action::GoTo,
        KeyCode::Tab => Action::ToggleView,
        KeyCode::Char('p') => Action::TogglePseudocode,
        KeyCode::Char('s') => Action::Save,
        KeyCode::Char('S') => Action::SaveGzip,
        KeyCode::Char('?') => Action::Help,
        KeyCode::Up | KeyCode::PageUp => Action::LogUp,
        KeyCode::Down | KeyCode::PageDown => Action::LogDown,
        KeyCode::Char('q') | KeyCode::Esc => Action::Quit,
        _ => return None,
    })
}
