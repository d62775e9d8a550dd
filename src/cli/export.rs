//! `clew export TRACE --svg DIR [--every N] --cast FILE`: a saved run as
//! pictures for teaching. SVG frames come from `clew::export::svg` (no
//! terminal code); the asciicast is the stepper's own rendering
//! (`clew::tui::cast`), one frame per position, at fixed times.

use super::{CliResult, Failure};
use clap::{Args, ValueEnum};
use clew::tui::{App, Run};
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(Args, Debug)]
#[command(
    long_about = "Writes a saved trace as pictures. --svg DIR writes DIR/frame-0001.svg, … one frame \
per augmentation (or, with --every N, at steps 0, N, 2N, … and the last step), with a caption. \
--view world (the default) draws the world with S, U, the string, the robot, e and the test path; \
--view map draws the robot's own map S as the stepper's Tab view does, from the robot's knowledge \
only (open doors as short stubs, e in red). Every straight edge is an SVG <line class=\"edge …\"> \
(classes s, u, string, test, e; self-loops and parallel edges are <path>s), so a drawing can be \
checked outside clew. --cast FILE writes an asciicast v2 recording of the stepper playing the trace \
(the start, the same frames, then the end), half a second a frame; `asciinema play FILE` plays it. \
Existing files are kept unless --force; with --force, --svg first removes the frames \
(frame-NNNN.svg) of an earlier export in DIR, so none is left over."
)]
pub struct ExportArgs {
    /// A trace file (from `s` in the stepper or `clew run --trace-out`).
    pub trace: PathBuf,
    /// Write SVG frames into this directory (created if missing).
    #[arg(long, value_name = "DIR")]
    pub svg: Option<PathBuf>,
    /// Write an asciicast v2 recording of the stepper to this file.
    #[arg(long, value_name = "FILE")]
    pub cast: Option<PathBuf>,
    /// A frame every N crossings instead of one per augmentation.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..))]
    pub every: Option<u64>,
    /// The recording's terminal size, columns (at least 80).
    #[arg(long, default_value_t = 120, value_parser = clap::value_parser!(u16).range(80..=500))]
    pub width: u16,
    /// The recording's terminal size, rows (at least 24).
    #[arg(long, default_value_t = 40, value_parser = clap::value_parser!(u16).range(24..=300))]
    pub height: u16,
    /// What the SVG frames draw: the world, or the robot's own map.
    #[arg(long, value_enum, default_value_t = View::World)]
    pub view: View,
    /// Overwrite existing frames or recording.
    #[arg(long)]
    pub force: bool,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum View {
    /// The world with S, U, the string and the robot.
    World,
    /// The robot's map S at the stepper's map layout.
    Map,
}

/// Frames at most, so that `--every 1` on a huge trace fails fast instead
/// of filling the disk.
const MAX_FRAMES: usize = 100_000;

pub fn run(args: ExportArgs) -> CliResult {
    if args.svg.is_none() && args.cast.is_none() {
        return Err(Failure::input(
            "export: nothing to write; add --svg DIR and/or --cast FILE",
        ));
    }
    let (timeline, scenario, choice, trace) =
        clew::trace::load_timeline(&args.trace).map_err(Failure::input)?;
    let every = args.every.map(|n| usize::try_from(n).unwrap_or(usize::MAX));
    let frames = clew::export::frames(&timeline, every);
    if frames.len() > MAX_FRAMES {
        return Err(Failure::input(format!(
            "{}: {} frames is too many (at most {MAX_FRAMES}); use a larger --every",
            args.trace.display(),
            frames.len()
        )));
    }
    let title = format!("{} · {}", scenario.spec.name, choice.label());
    let started = Instant::now();
    if let Some(dir) = &args.svg {
        svg(
            dir,
            &frames,
            &timeline,
            &scenario,
            choice.name(),
            &title,
            &args,
        )?;
        // Confirmed on stderr, as every file clew writes.
        eprintln!(
            "clew: wrote {} SVG frames to {} in {:.0?}",
            frames.len(),
            clew::text::path(dir),
            started.elapsed()
        );
    }
    if let Some(path) = &args.cast {
        clew::fsio::check_writable(path, args.force).map_err(Failure::input)?;
        let started = Instant::now();
        let mut positions = Vec::with_capacity(frames.len() + 2);
        positions.push(0);
        positions.extend(frames.iter().copied().filter(|&p| p > 0));
        if positions.last() != Some(&timeline.len()) {
            positions.push(timeline.len());
        }
        let run = Run {
            scenario,
            choice,
            max_crossings: trace.max_crossings,
        };
        let mut app = App::replay(run, timeline, trace);
        let text = clew::tui::cast::cast(&mut app, &positions, args.width, args.height, &title);
        clew::fsio::write_atomic(path, text.as_bytes(), args.force).map_err(Failure::write)?;
        eprintln!(
            "clew: wrote {} ({} frames, {}×{}) in {:.0?}; play it with `asciinema play {}`",
            clew::text::path(path),
            positions.len(),
            args.width,
            args.height,
            started.elapsed(),
            path.display()
        );
    }
    Ok(())
}

fn svg(
    dir: &Path,
    frames: &[usize],
    timeline: &clew::replay::Timeline,
    scenario: &clew::scenario::Scenario,
    algorithm: &str,
    title: &str,
    args: &ExportArgs,
) -> CliResult {
    let (view, force) = (args.view, args.force);
    if dir.exists() && !dir.is_dir() {
        return Err(Failure::input(format!(
            "{}: is not a directory; --svg takes a directory",
            dir.display()
        )));
    }
    let digits = frames.len().max(1).to_string().len().max(4);
    let names: Vec<PathBuf> = (1..=frames.len())
        .map(|i| dir.join(format!("frame-{i:0digits$}.svg")))
        .collect();
    // Refuse before writing anything.
    if !force && let Some(taken) = names.iter().find(|p| p.exists()) {
        return Err(Failure::input(format!(
            "{}: already exists; pass --force to overwrite the frames",
            taken.display()
        )));
    }
    std::fs::create_dir_all(dir)
        .map_err(|e| Failure::input(format!("{}: cannot create it: {e}", dir.display())))?;
    if force {
        remove_old_frames(dir)?;
    }
    let world = &scenario.world;
    let positions = clew::layout::positions(world, scenario.positions.as_ref());
    let unit = clew::layout::typical_edge(world, &positions);
    // Stepping one state forward frame by frame: the state before each
    // frame's last event (for its caption), then that event.
    let mut before = timeline.at(0);
    // The map view lays S out as the stepper does: once at the start, then
    // once per augmentation, in order.
    let mut layout = clew::layout::map::MapLayout::new();
    let mut laid = timeline.at(0);
    layout.update(&laid.map().rotation());
    let augmentations: Vec<usize> = clew::export::frames(timeline, None);
    let mut next = 0;
    for (name, &pos) in names.iter().zip(frames) {
        timeline.seek(&mut before, pos.saturating_sub(1));
        let mut obs = before.clone();
        timeline.seek(&mut obs, pos);
        let frame = clew::export::svg::Frame {
            title,
            algorithm,
            timeline,
            pos,
            obs: &obs,
            before: (pos > 0).then_some(&before),
            positions: &positions,
            unit,
        };
        let text = match view {
            View::World => clew::export::svg::frame(&frame),
            View::Map => {
                while next < augmentations.len() && augmentations[next] <= pos {
                    timeline.seek(&mut laid, augmentations[next]);
                    layout.update(&laid.map().rotation());
                    next += 1;
                }
                clew::export::map::frame(&frame, &layout)
            }
        };
        clew::fsio::write_atomic(name, text.as_bytes(), force).map_err(Failure::write)?;
    }
    Ok(())
}

/// Removes the frames an earlier export left in `dir` (clew's own names,
/// frame-NNNN.svg, only), so that a forced export leaves no stale frame.
fn remove_old_frames(dir: &Path) -> CliResult {
    let entries = std::fs::read_dir(dir)
        .map_err(|e| Failure::input(format!("{}: cannot read it: {e}", dir.display())))?;
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some(name) = name.to_str() else { continue };
        let digits = name
            .strip_prefix("frame-")
            .and_then(|r| r.strip_suffix(".svg"));
        let ours = digits.is_some_and(|d| d.len() >= 4 && d.bytes().all(|b| b.is_ascii_digit()));
        if ours && entry.file_type().is_ok_and(|t| t.is_file()) {
            std::fs::remove_file(entry.path()).map_err(|e| {
                Failure::input(format!("{}: cannot remove it: {e}", entry.path().display()))
            })?;
        }
    }
    Ok(())
}
