//! The test under way: e, the hypothesis, its path and how far it got.

use crate::tui::app::App;
use crate::tui::style;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget};

pub fn render(app: &App, area: Rect, buf: &mut Buffer) {
    let obs = app.observer();
    let act = obs.activity();
    let width = usize::from(area.width.saturating_sub(2));
    let mut lines = Vec::new();
    let e_style = style::bold().fg(style::EDGE_E);
    let e_line = match act.e {
        Some(e) => Line::from(vec![
            Span::raw("e  = "),
            Span::styled(e.to_string(), e_style),
            Span::raw(if act.v_u.is_some() {
                " → v_u crossed"
            } else {
                " → v_u not yet crossed"
            }),
        ]),
        None if act.done => Line::from("e  —  U is empty: the map is complete"),
        None => Line::styled("e  —  none under exploration", style::dim()),
    };
    fit(&mut lines, e_line, width);
    let t_style = style::bold().fg(style::TEST);
    match &act.hypothesis {
        Some(h) => {
            let algorithm = app.run.choice.name();
            let words = crate::replay::reading::words(algorithm, h);
            let [head, label, question] = words.claim;
            let claim = Line::from(vec![
                Span::raw(head),
                Span::styled(label, t_style),
                Span::raw(question),
            ]);
            fit(&mut lines, claim, width);
            let mut doors = words.path;
            let tally = format!(" {} of {}", words.walked, words.crossings);
            // The boxes go first when room is short, then the path's tail
            // (the log has the whole walk).
            let mut shown = words.crossings.min(16);
            let len = |doors: &str, shown: usize| {
                doors.chars().count() + 2 + shown + tally.chars().count()
            };
            if len(&doors, shown) > width {
                shown = 0;
            }
            if len(&doors, shown) > width {
                // Doors give way; where the walk should come in stays.
                let keep = doors.chars().count() - words.arrival.chars().count();
                let room = width.saturating_sub(len(&words.arrival, 0) + 1);
                doors =
                    doors.chars().take(room.min(keep)).collect::<String>() + "…" + &words.arrival;
            }
            let boxes: String = (0..shown)
                .map(|i| if i < words.walked { '■' } else { '□' })
                .collect();
            lines.push(Line::from(vec![
                Span::raw(doors),
                Span::raw("  "),
                Span::styled(boxes, Style::new().fg(style::TEST)),
                Span::raw(tally),
            ]));
            let st = if h.outcome.is_some() {
                style::bold()
            } else {
                Style::new()
            };
            wrapped(
                &mut lines,
                &format!("outcome  {}", words.outcome),
                st,
                width,
            );
        }
        None => {
            let oracle = if app.run.choice.algorithm.pebble {
                "marker"
            } else {
                "string"
            };
            lines.push(match act.visiting {
                Some(v) => Line::from(vec![
                    Span::raw(format!("looking for the {oracle} at ")),
                    Span::styled(format!("v{v}"), t_style),
                ]),
                None => Line::styled("no hypothesis under test", style::dim()),
            });
            wrapped(&mut lines, &last_augmentation(app), Style::new(), width);
        }
    }
    // The counts go in the bottom border, in the longest words that fit, so
    // the rows above keep room for an outcome that wraps.
    let plural = |n: u64, one: &str, many: &str| {
        if n == 1 {
            format!("1 {one}")
        } else {
            format!("{n} {many}")
        }
    };
    let augs = plural(act.augmentations, "augmentation", "augmentations");
    let tested = act.hypotheses_tested;
    let counts = [
        format!(
            "{} tested · {augs}",
            plural(tested, "hypothesis", "hypotheses")
        ),
        format!("{tested} tested · {augs}"),
        format!("{tested} tested · {} aug.", act.augmentations),
    ];
    let mut block = super::panel("Hypothesis");
    if let Some(c) = counts
        .iter()
        .find(|c| c.chars().count() + 4 <= usize::from(area.width))
    {
        block = block.title_bottom(Line::styled(format!(" {c} "), style::dim()));
    }
    Paragraph::new(lines).block(block).render(area, buf);
}

/// Pushes `line` as it is when it fits in `width` cells, else wrapped (in
/// the line's own style), so nothing runs past the border.
fn fit(lines: &mut Vec<Line<'static>>, line: Line<'static>, width: usize) {
    if line.width() <= width {
        lines.push(line);
        return;
    }
    let text: String = line.spans.iter().map(|s| s.content.as_ref()).collect();
    wrapped(lines, &text, line.style, width);
}

/// Pushes `text` as lines of at most `width` cells, continuations indented.
fn wrapped(lines: &mut Vec<Line<'static>>, text: &str, st: Style, width: usize) {
    if text.chars().count() <= width {
        lines.push(Line::styled(text.to_string(), st));
        return;
    }
    for (i, piece) in super::wrap(text, width.saturating_sub(2).max(8))
        .into_iter()
        .enumerate()
    {
        let piece = if i == 0 { piece } else { format!("  {piece}") };
        lines.push(Line::styled(piece, st));
    }
}

/// The latest augmentation at or before the current position, in words.
fn last_augmentation(app: &App) -> String {
    let augs = &app.augmentations;
    let i = augs.partition_point(|&p| p <= app.position());
    if i == 0 {
        return "no augmentation yet".to_string();
    }
    let p = augs[i - 1];
    let step = app.timeline().crossings_within(p);
    let text = match &app.timeline().event(p - 1) {
        crate::event::Event::Loop { e, other } => format!("last: loop {e} ~ {other}"),
        _ => {
            let new = augs[..i]
                .iter()
                .filter(|&&q| {
                    matches!(
                        app.timeline().event(q - 1),
                        crate::event::Event::NonLoop { .. }
                    )
                })
                .count();
            format!("last: non-loop, new vertex v{new}")
        }
    };
    format!("{text} (step {step})")
}
