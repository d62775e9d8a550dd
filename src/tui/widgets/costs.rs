//! Crossings so far, by intent, against the algorithm's bound. The same
//! numbers `clew run` prints for the whole run.
//!
//! Every number is printed in full: the screen gives the panel the rows its
//! one-column layout needs ([`HEIGHT`]); with fewer it uses two columns
//! where they fit.

use crate::event::Intent;
use crate::tui::app::App;
use crate::tui::style;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget};

/// Rows of the panel, borders included, in its one-column layout: the total,
/// the five intents and the bound.
pub const HEIGHT: u16 = 9;

/// One labelled number.
struct Item {
    label: &'static str,
    value: u64,
    style: Style,
}

pub fn render(app: &App, area: Rect, buf: &mut Buffer) {
    let costs = app.observer().body().costs();
    let world = app.observer().world();
    let algo = app.run.choice.algorithm;
    let (n, m) = (world.n() as u64, world.m() as u64);
    let mut items = vec![Item {
        label: "total",
        value: costs.total(),
        style: style::bold(),
    }];
    // The bound sits beside the total when there are two columns. A robot
    // program has none of its own: the bound of the built-in whose oracle it
    // carries would read as a promise the program never made.
    let robot = app.run.choice.is_robot();
    let bound = (!robot).then(|| Item {
        label: "bound ≈",
        value: (algo.bound_value)(n, m),
        style: style::dim(),
    });
    let intents = Intent::ALL.iter().map(|&i| Item {
        label: i.name(),
        value: costs.get(i),
        style: Style::new(),
    });
    let width = usize::from(area.width.saturating_sub(2));
    let rows = usize::from(area.height.saturating_sub(2));
    let label_w = 1 + Intent::ALL
        .iter()
        .map(|i| i.name().chars().count())
        .chain(bound.iter().map(|b| b.label.chars().count()))
        .chain([5])
        .max()
        .unwrap_or(8);
    let value_w = items
        .iter()
        .chain(bound.iter())
        .map(|i| i.value.to_string().len())
        .chain(Intent::ALL.iter().map(|&i| costs.get(i).to_string().len()))
        .max()
        .unwrap_or(1);
    // Numbers line up in a column of their own where there is room.
    let value_w = value_w.max(7.min(width.saturating_sub(label_w)));
    let column = label_w + value_w;
    let gap = 3;
    let mut lines: Vec<Line> = Vec::new();
    // One column reads best; two only when the rows are too few for one.
    if rows < 7 && width >= 2 * column + gap {
        items.extend(bound);
        items.extend(intents);
        for pair in items.chunks(2) {
            let mut spans = Vec::new();
            for (j, item) in pair.iter().enumerate() {
                if j > 0 {
                    spans.push(Span::raw(" ".repeat(gap)));
                }
                spans.extend(cell(item, label_w, value_w));
            }
            lines.push(Line::from(spans));
        }
    } else {
        items.extend(intents);
        items.extend(bound);
        for item in &items {
            let tight = format!("{} {}", item.label, item.value);
            if width >= column {
                lines.push(Line::from(cell(item, label_w, value_w).to_vec()));
            } else if tight.chars().count() <= width {
                lines.push(Line::styled(tight, item.style));
            } else {
                // Too narrow for the column: the number on a line of its own
                // rather than cut.
                lines.push(Line::styled(item.label, item.style));
                lines.push(Line::styled(
                    format!("{:>width$}", item.value, width = width.max(1)),
                    item.style,
                ));
            }
        }
    }
    let formula = if robot {
        format!("a robot program · n={n} m={m}")
    } else {
        format!("bound {} at n={n} m={m}", algo.bound)
    };
    let mut block = super::panel_fit(&["Costs · crossings", "Costs"], area.width);
    let pieces = super::wrap(&formula, width.max(1));
    if rows >= lines.len() + pieces.len() {
        lines.extend(pieces.into_iter().map(|p| Line::styled(p, style::dim())));
    } else {
        let short = if robot {
            format!(" robot · n={n} m={m} ")
        } else {
            format!(" {} · n={n} m={m} ", algo.bound)
        };
        if short.chars().count() + 2 <= usize::from(area.width) {
            block = block.title_bottom(Line::styled(short, style::dim()));
        }
    }
    Paragraph::new(lines).block(block).render(area, buf);
}

fn cell(item: &Item, label_w: usize, value_w: usize) -> [Span<'static>; 1] {
    [Span::styled(
        format!("{:<label_w$}{:>value_w$}", item.label, item.value),
        item.style,
    )]
}
