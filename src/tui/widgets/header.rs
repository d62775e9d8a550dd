//! The title and the step counter along the top border.

use crate::tui::app::App;
use crate::tui::style;
use ratatui::text::{Line, Span};

/// The title along the top border of a screen `width` cells wide, beside
/// the counter: a replay names its file, as a path or by its name alone,
/// whichever leaves the counter room.
pub fn title(app: &App, width: u16) -> Line<'static> {
    let room = usize::from(width).saturating_sub(counter(app).width() + 3);
    // Names come from files people share: shown, never obeyed by the terminal.
    let name = crate::text::name(&app.run.scenario.spec.name).into_owned();
    let label = app.run.choice.label();
    let mut titles = vec![format!("· {name} · {label} ")];
    if let Some(file) = app.replay_file() {
        let short = file
            .file_name()
            .map_or(file.as_os_str(), |f| f)
            .to_string_lossy()
            .into_owned();
        let short = crate::text::name(&short).into_owned();
        titles = vec![
            format!(
                "· {name} · {label} · replay of {} ",
                crate::text::path(file)
            ),
            format!("· {name} · {label} · replay of {short} "),
            format!("· {label} · replay of {short} "),
            format!("· replay of {short} "),
            format!("· {name} · {label} · replay "),
        ];
    }
    let fallback = titles.last().cloned().unwrap_or_default();
    let rest = titles
        .into_iter()
        .find(|t| t.chars().count() + 6 <= room)
        .unwrap_or(fallback);
    Line::from(vec![Span::styled(" clew ", style::bold()), Span::raw(rest)])
}

/// "step k / total", in crossings; "…" while a live run is still going.
pub fn counter(app: &App) -> Line<'static> {
    let more = if app.running() { "…" } else { "" };
    Line::from(vec![
        Span::styled(
            format!(" step {} / {}{more} ", app.step(), app.total()),
            style::bold(),
        ),
        Span::raw(format!("{} ", play_state(app))),
    ])
}

pub fn play_state(app: &App) -> String {
    let state = if app.playing() {
        "▶ playing"
    } else {
        "‖ paused"
    };
    format!("{state} {}/s", app.speed())
}
