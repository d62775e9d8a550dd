//! SVG line charts with error bars, drawn with plotters.

use plotters::coord::combinators::IntoLogRange;
use plotters::prelude::*;

/// One plotted point: x, y and the standard error of y (0 for none).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    pub x: f64,
    pub y: f64,
    pub se: f64,
}

#[derive(Clone, Debug)]
pub struct Series {
    pub label: String,
    pub points: Vec<Point>,
    /// Palette index.
    pub color: usize,
    /// A dashed line without markers (a fitted curve), else solid with
    /// markers and error bars.
    pub dashed: bool,
}

impl Series {
    pub fn solid(label: impl Into<String>, color: usize, points: Vec<Point>) -> Series {
        Series {
            label: label.into(),
            points,
            color,
            dashed: false,
        }
    }
}

/// A chart: series, plus labelled horizontal and vertical marker lines.
#[derive(Clone, Debug)]
pub struct Chart {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub log_x: bool,
    pub log_y: bool,
    pub series: Vec<Series>,
    pub hlines: Vec<(String, f64)>,
    pub vlines: Vec<(String, f64)>,
    pub legend: Legend,
    /// On a log y axis, the top is the highest point times this: room for
    /// a legend above the curves.
    pub headroom: f64,
}

/// Where the legend goes: the corner the curves leave free.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Legend {
    UpperLeft,
    /// For falling curves.
    UpperRight,
    /// For rising curves that fill the top left.
    LowerRight,
}

pub const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
];

const SIZE: (u32, u32) = (860, 600);

/// Axis labels: whole numbers where they are whole, compact when large.
fn tick(v: &f64) -> String {
    let a = v.abs();
    if a >= 1e5 {
        let e = a.log10().floor();
        format!("{:.1}e{e:.0}", v / 10f64.powf(e))
    } else if a >= 10.0 || v.fract().abs() < 1e-9 {
        format!("{v:.0}")
    } else {
        format!("{v:.1}")
    }
}

/// x labels on a linear axis: only at whole numbers (lattice sides, lengths).
fn whole_tick(v: &f64) -> String {
    if v.fract().abs() < 1e-9 {
        tick(v)
    } else {
        String::new()
    }
}

impl Chart {
    /// The chart as SVG text.
    pub fn svg(&self) -> Result<String, String> {
        let mut out = String::new();
        {
            let root = SVGBackend::with_string(&mut out, SIZE).into_drawing_area();
            self.draw(&root)
                .map_err(|e| format!("plotting {}: {e}", self.title))?;
            root.present()
                .map_err(|e| format!("plotting {}: {e}", self.title))?;
        }
        Ok(out)
    }

    fn bounds(&self) -> (f64, f64, f64, f64) {
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for p in self.series.iter().flat_map(|s| s.points.iter()) {
            x0 = x0.min(p.x);
            x1 = x1.max(p.x);
            y0 = y0.min(p.y - p.se);
            y1 = y1.max(p.y + p.se);
        }
        for (_, y) in &self.hlines {
            y0 = y0.min(*y);
            y1 = y1.max(*y);
        }
        for (_, x) in &self.vlines {
            x0 = x0.min(*x);
            x1 = x1.max(*x);
        }
        if x0 > x1 {
            return (1.0, 10.0, 1.0, 10.0);
        }
        let (x0, x1) = if self.log_x {
            (x0.max(1e-3) / 1.15, x1 * 1.15)
        } else {
            let pad = ((x1 - x0) * 0.03).max(0.5);
            (x0 - pad, x1 + pad)
        };
        let (y0, y1) = if self.log_y {
            let lo = self
                .series
                .iter()
                .flat_map(|s| s.points.iter())
                .map(|p| p.y)
                .fold(f64::MAX, f64::min)
                .max(1.0);
            (lo.min(y0.max(1.0)) / 1.5, y1 * self.headroom)
        } else {
            let pad = ((y1 - y0) * 0.05).max(1.0);
            ((y0 - pad).max(0.0), y1 + pad)
        };
        (x0, x1, y0, y1)
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, plotters::coord::Shift>,
    ) -> Result<(), String>
    where
        DB::ErrorType: 'static,
    {
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let (x0, x1, y0, y1) = self.bounds();
        let mut builder = ChartBuilder::on(root);
        builder
            .caption(&self.title, ("sans-serif", 22))
            .margin(16)
            .x_label_area_size(48)
            .y_label_area_size(80);
        // Error-bar caps: a fixed share of the axis, in data units.
        let cap = |x: f64| -> (f64, f64) {
            if self.log_x {
                (x / 1.01, x * 1.01)
            } else {
                let w = (x1 - x0) * 0.006;
                (x - w, x + w)
            }
        };
        // On a log axis only 1, 2 and 5 times a power of ten are labelled, so
        // the crowded ticks near each decade do not run into each other.
        let sparse_tick = |v: &f64| {
            let lead = *v / 10f64.powf(v.log10().floor());
            if [1.0, 2.0, 5.0].iter().any(|d| (lead - d).abs() < 1e-6) {
                tick(v)
            } else {
                String::new()
            }
        };
        let x_fmt: &dyn Fn(&f64) -> String = if self.log_x {
            &sparse_tick
        } else {
            &whole_tick
        };
        macro_rules! body {
            ($chart:ident) => {{
                $chart
                    .configure_mesh()
                    .x_desc(self.x_label.as_str())
                    .y_desc(self.y_label.as_str())
                    .x_label_formatter(x_fmt)
                    .x_labels(12)
                    .max_light_lines(4)
                    .y_label_formatter(&tick)
                    .label_style(("sans-serif", 14))
                    .axis_desc_style(("sans-serif", 16))
                    .draw()
                    .map_err(|e| e.to_string())?;
                for s in &self.series {
                    let color = PALETTE[s.color % PALETTE.len()];
                    let pts: Vec<(f64, f64)> = s.points.iter().map(|p| (p.x, p.y)).collect();
                    let drawn = if s.dashed {
                        $chart.draw_series(DashedLineSeries::new(
                            pts.clone(),
                            6,
                            4,
                            color.stroke_width(1),
                        ))
                    } else {
                        $chart.draw_series(LineSeries::new(pts.clone(), color.stroke_width(2)))
                    }
                    .map_err(|e| e.to_string())?;
                    if !s.label.is_empty() {
                        let width = if s.dashed { 1 } else { 2 };
                        drawn.label(s.label.as_str()).legend(move |(x, y)| {
                            PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(width))
                        });
                    }
                    if s.dashed {
                        continue;
                    }
                    $chart
                        .draw_series(pts.iter().map(|&p| Circle::new(p, 3, color.filled())))
                        .map_err(|e| e.to_string())?;
                    let bars = s.points.iter().filter(|p| p.se > 0.0).flat_map(|p| {
                        let lo = (p.y - p.se).max(y0);
                        let hi = p.y + p.se;
                        let (l, r) = cap(p.x);
                        [
                            PathElement::new(vec![(p.x, lo), (p.x, hi)], color.stroke_width(1)),
                            PathElement::new(vec![(l, lo), (r, lo)], color.stroke_width(1)),
                            PathElement::new(vec![(l, hi), (r, hi)], color.stroke_width(1)),
                        ]
                    });
                    $chart.draw_series(bars).map_err(|e| e.to_string())?;
                }
                let markers = self.series.iter().map(|s| s.color + 1).max().unwrap_or(0);
                for (j, (label, y)) in self.hlines.iter().enumerate() {
                    let color = PALETTE[(markers + j) % PALETTE.len()];
                    $chart
                        .draw_series(DashedLineSeries::new(
                            vec![(x0, *y), (x1, *y)],
                            8,
                            5,
                            color.stroke_width(2),
                        ))
                        .map_err(|e| e.to_string())?
                        .label(label.as_str())
                        .legend(move |(x, y)| {
                            PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(2))
                        });
                }
                for (j, (label, x)) in self.vlines.iter().enumerate() {
                    let color = PALETTE[(markers + self.hlines.len() + j) % PALETTE.len()];
                    $chart
                        .draw_series(DashedLineSeries::new(
                            vec![(*x, y0), (*x, y1)],
                            4,
                            4,
                            color.stroke_width(2),
                        ))
                        .map_err(|e| e.to_string())?
                        .label(label.as_str())
                        .legend(move |(x, y)| {
                            PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(2))
                        });
                }
                $chart
                    .configure_series_labels()
                    .position(match self.legend {
                        Legend::UpperLeft => SeriesLabelPosition::UpperLeft,
                        Legend::UpperRight => SeriesLabelPosition::UpperRight,
                        Legend::LowerRight => SeriesLabelPosition::LowerRight,
                    })
                    .label_font(("sans-serif", 14))
                    .background_style(WHITE.mix(0.85))
                    .border_style(BLACK)
                    .draw()
                    .map_err(|e| e.to_string())?;
            }};
        }
        let fail = |e: plotters::drawing::DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
        match (self.log_x, self.log_y) {
            (false, false) => {
                let mut chart = builder.build_cartesian_2d(x0..x1, y0..y1).map_err(fail)?;
                body!(chart);
            }
            (false, true) => {
                let mut chart = builder
                    .build_cartesian_2d(x0..x1, (y0..y1).log_scale())
                    .map_err(fail)?;
                body!(chart);
            }
            (true, false) => {
                let mut chart = builder
                    .build_cartesian_2d((x0..x1).log_scale(), y0..y1)
                    .map_err(fail)?;
                body!(chart);
            }
            (true, true) => {
                let mut chart = builder
                    .build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())
                    .map_err(fail)?;
                body!(chart);
            }
        }
        Ok(())
    }
}
