//! `clew scenario ...`: check, show, export, generate and import scenarios.

use super::{CliResult, Failure};
use clap::Subcommand;
use clew::exchange::Exchange;
use clew::replay::count;
use clew::scenario::{self, Scenario, Spec, WorldSpec};
use std::path::{Path, PathBuf};

#[derive(Subcommand, Debug)]
pub enum ScenarioCmd {
    /// Check scenario files: one line per file (name, n, m, degree range).
    #[command(after_help = "Examples:
  clew scenario check scenarios/*.ron
  clew scenario check my-office.ron

Prints `FILE: ok  NAME  n=.. m=.. degree LO..HI` per good file and a one-line
reason per bad one (on stderr). Exits 2 if any file is bad.")]
    Check {
        #[arg(required = true, value_name = "FILE")]
        files: Vec<PathBuf>,
    },
    /// Summarise a scenario: size, degrees, start, loops, parallel edges, embedding.
    #[command(after_help = "Example:
  clew scenario show scenarios/petersen.ron")]
    Show {
        #[arg(value_name = "FILE")]
        file: PathBuf,
    },
    /// Export a scenario: the exchange JSON (--json), or RON with an explicit rotation.
    #[command(
        after_help = "Without --json, writes the scenario as an Embedded RON world with
explicit edges and rotation (and positions when known) that builds the very
same world: a way to edit a generated lattice or cycle by hand.
With --json, writes the exchange form that maps use too:
  {\"start\": s, \"start_port\": p, \"vertices\": [{\"doors\": [{\"to\": w, \"door\": j}, ...]}, ...]}

Examples:
  clew scenario export scenarios/office.ron --json
  clew scenario export scenarios/lattice-4x4.ron --out my-lattice.ron
  clew scenario export scenarios/petersen.ron --json --out petersen.json --force"
    )]
    Export {
        #[arg(value_name = "FILE")]
        file: PathBuf,
        /// Write the exchange JSON instead of RON.
        #[arg(long)]
        json: bool,
        /// Write to this file (atomically) instead of standard output.
        #[arg(long, value_name = "PATH")]
        out: Option<PathBuf>,
        /// Overwrite PATH if it exists.
        #[arg(long)]
        force: bool,
    },
    /// Generate a cycle, lattice or torus scenario as RON.
    #[command(after_help = "Examples:
  clew scenario gen cycle 6
  clew scenario gen lattice 10 10 --holes 0.2 --seed 7 --out holes-10x10.ron
  clew scenario gen torus 4 5 --name donut")]
    Gen {
        #[command(subcommand)]
        form: GenForm,
        /// The scenario's name (default: derived from the form).
        #[arg(long, global = true)]
        name: Option<String>,
        /// Write to this file (atomically) instead of standard output.
        #[arg(long, value_name = "PATH", global = true)]
        out: Option<PathBuf>,
        /// Overwrite PATH if it exists.
        #[arg(long, global = true)]
        force: bool,
    },
    /// Import a plantri/nauty planar_code file: one RON scenario per graph.
    #[command(after_help = "Examples:
  nauty-geng -cq 5 | nauty-planarg -pq > planar5.pc
  clew scenario import planar5.pc --out planar5/

Writes DIR/NAME-0001.ron, DIR/NAME-0002.ron, ... (NAME defaults to the file's
stem) with an explicit rotation from the clockwise neighbour lists. Nothing is
written if any graph is bad or any target exists (unless --force).")]
    Import {
        #[arg(value_name = "FILE")]
        file: PathBuf,
        /// The directory to write into (created if missing).
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
        /// The name prefix of the scenarios (default: the file's stem).
        #[arg(long)]
        name: Option<String>,
        /// Overwrite existing files.
        #[arg(long)]
        force: bool,
    },
}

#[derive(Subcommand, Debug)]
pub enum GenForm {
    /// The cycle C_N.
    Cycle {
        #[arg(value_name = "N")]
        n: usize,
    },
    /// A ROWS × COLS lattice, ports N, E, S, W, optionally with random holes.
    Lattice {
        rows: usize,
        cols: usize,
        /// Fraction of vertices to delete, in [0, 1); redrawn until connected.
        #[arg(long, value_name = "F")]
        holes: Option<f64>,
        /// Seed of the hole draw (ChaCha8); default 0.
        #[arg(long, value_name = "S")]
        seed: Option<u64>,
    },
    /// A ROWS × COLS torus (a lattice whose edges wrap around).
    Torus { rows: usize, cols: usize },
}

pub fn run(cmd: ScenarioCmd) -> CliResult {
    match cmd {
        ScenarioCmd::Check { files } => check(&files),
        ScenarioCmd::Show { file } => {
            print!("{}", summary(&load(&file)?));
            Ok(())
        }
        ScenarioCmd::Export {
            file,
            json,
            out,
            force,
        } => {
            let s = load(&file)?;
            let text = if json {
                Exchange::from_world(&s.world).to_json()
            } else {
                scenario::to_ron(&scenario::embedded_spec(&s))
            };
            emit(&text, out.as_deref(), force)
        }
        ScenarioCmd::Gen {
            form,
            name,
            out,
            force,
        } => {
            let spec = gen_spec(form, name);
            let text = scenario::to_ron(&spec);
            // Build it the way a reader would, so a bad request fails here.
            // Its line numbers mean nothing to the user: give the reason only.
            scenario::parse(&text, "gen").map_err(|e| Failure::input(e.message))?;
            emit(&text, out.as_deref(), force)
        }
        ScenarioCmd::Import {
            file,
            out,
            name,
            force,
        } => import(&file, &out, name, force),
    }
}

fn load(file: &Path) -> Result<Scenario, Failure> {
    scenario::load(file).map_err(Failure::input)
}

fn emit(text: &str, out: Option<&Path>, force: bool) -> CliResult {
    match out {
        Some(path) => {
            clew::fsio::write_atomic(path, text.as_bytes(), force).map_err(Failure::write)?;
            super::wrote(path, "the scenario");
            Ok(())
        }
        None => {
            super::out::data(text.as_bytes());
            Ok(())
        }
    }
}

/// The name prefix of imported scenarios, which becomes part of file names:
/// one path component, never empty, nothing a terminal obeys. A name given
/// with --name is refused if it is not one; a file's stem is made one.
fn import_prefix(name: Option<String>, file: &Path) -> Result<String, Failure> {
    let bad = |c: char| matches!(c, '/' | '\\' | '\0') || c.is_control();
    if let Some(name) = name {
        let why = if name.is_empty() {
            Some("is empty")
        } else if name.contains(bad) {
            Some("holds a path separator or a control character")
        } else if name.starts_with('.') {
            Some("starts with `.` (a hidden file, or a way out of --out)")
        } else {
            None
        };
        return match why {
            Some(why) => Err(Failure::input(format!(
                "--name `{}` {why}: it names files DIR/NAME-0001.ron, so give a plain word such as planar5",
                clew::text::echo(&name)
            ))),
            None => Ok(name),
        };
    }
    let stem = file
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let clean: String = stem
        .trim_start_matches('.')
        .chars()
        .map(|c| if bad(c) { '_' } else { c })
        .collect();
    Ok(if clean.is_empty() {
        "graph".into()
    } else {
        clean
    })
}

fn check(files: &[PathBuf]) -> CliResult {
    let mut bad = 0;
    for f in files {
        match scenario::load(f) {
            Ok(s) => {
                let (lo, hi) = s.world.degree_range();
                println!(
                    "{}: ok  {}  n={} m={} degree {lo}..{hi}",
                    f.display(),
                    s.spec.name,
                    s.world.n(),
                    s.world.m()
                );
            }
            Err(e) => {
                eprintln!("{e}");
                bad += 1;
            }
        }
    }
    if bad > 0 {
        return Err(Failure::input(format!(
            "{bad} of {} files are bad",
            files.len()
        )));
    }
    Ok(())
}

fn summary(s: &Scenario) -> String {
    use std::fmt::Write;
    let w = &s.world;
    let mut out = String::new();
    let _ = writeln!(out, "name:        {}", s.spec.name);
    if let Some(d) = &s.spec.description {
        let _ = writeln!(out, "description: {d}");
    }
    let _ = writeln!(out, "form:        {}", form(&s.spec));
    let _ = writeln!(
        out,
        "size:        n = {}, m = {}",
        count(w.n() as u64, "vertex", "vertices"),
        count(w.m() as u64, "edge", "edges")
    );
    let mut histogram = std::collections::BTreeMap::new();
    for v in 0..w.n() {
        *histogram.entry(w.degree(v)).or_insert(0usize) += 1;
    }
    let degrees: Vec<String> = histogram
        .iter()
        .map(|(d, c)| format!("{c} of degree {d}"))
        .collect();
    let _ = writeln!(out, "degrees:     {}", degrees.join(", "));
    let _ = writeln!(
        out,
        "start:       vertex {}, port {} (degree {})",
        w.start(),
        w.start_port(),
        w.degree(w.start())
    );
    let (loops, parallel) = (w.self_loops(), w.parallel_edges());
    let _ = writeln!(out, "self-loops:  {loops}");
    let _ = writeln!(
        out,
        "parallel:    {} beside another edge with the same ends",
        count(parallel as u64, "edge", "edges")
    );
    let genus = w.genus();
    let _ = writeln!(
        out,
        "embedding:   genus {genus}{}; {}",
        if genus == 0 {
            " (drawn on the sphere without crossings)"
        } else {
            " (not plane: some corridors cross)"
        },
        match (&s.spec.world, &s.positions) {
            (WorldSpec::Embedded { rotation: None, .. }, _) => "rotation from the positions",
            (WorldSpec::Embedded { .. }, Some(_)) => "explicit rotation, positions for drawing",
            (WorldSpec::Embedded { .. }, None) => "explicit rotation, no positions",
            _ => "generated, ports N, E, S, W or along the cycle",
        }
    );
    let _ = writeln!(
        out,
        "farthest:    {} from the start",
        count(w.eccentricity_of_start() as u64, "crossing", "crossings")
    );
    out
}

fn form(spec: &Spec) -> String {
    match &spec.world {
        WorldSpec::Cycle { n } => format!("Cycle, n = {n}"),
        WorldSpec::Lattice {
            rows,
            cols,
            holes,
            seed,
        } => match holes {
            Some(h) if *h > 0.0 => format!(
                "Lattice {rows} × {cols}, holes {h}, seed {}",
                seed.unwrap_or(0)
            ),
            _ => format!("Lattice {rows} × {cols}"),
        },
        WorldSpec::Torus { rows, cols } => format!("Torus {rows} × {cols}"),
        WorldSpec::Embedded { .. } => "Embedded".into(),
    }
}

fn gen_spec(form: GenForm, name: Option<String>) -> Spec {
    let (default_name, description, world) = match form {
        GenForm::Cycle { n } => (
            format!("cycle-{n}"),
            format!("The cycle C{n}: {n} rooms in a ring, each with two doors."),
            WorldSpec::Cycle { n },
        ),
        GenForm::Lattice {
            rows,
            cols,
            holes,
            seed,
        } => {
            let with_holes = holes.is_some_and(|h| h > 0.0);
            (
                if with_holes {
                    format!("holes-{rows}x{cols}-seed{}", seed.unwrap_or(0))
                } else {
                    format!("lattice-{rows}x{cols}")
                },
                if with_holes {
                    format!(
                        "A {rows} × {cols} lattice with {}% of its rooms deleted at random (seed {}), redrawn until connected.",
                        holes.unwrap_or(0.0) * 100.0,
                        seed.unwrap_or(0)
                    )
                } else {
                    format!("A full {rows} × {cols} lattice, ports N, E, S, W.")
                },
                WorldSpec::Lattice {
                    rows,
                    cols,
                    holes,
                    // A seed is always written so the file means one world forever.
                    seed: if with_holes {
                        Some(seed.unwrap_or(0))
                    } else {
                        seed
                    },
                },
            )
        }
        GenForm::Torus { rows, cols } => (
            format!("torus-{rows}x{cols}"),
            format!(
                "A {rows} × {cols} torus: a lattice whose edges wrap around, every room of degree 4."
            ),
            WorldSpec::Torus { rows, cols },
        ),
    };
    Spec {
        name: name.unwrap_or(default_name),
        description: Some(description),
        world,
        start: 0,
        start_port: 0,
    }
}

fn import(file: &Path, dir: &Path, name: Option<String>, force: bool) -> CliResult {
    let origin = clew::text::path(file);
    const MAX_BYTES: u64 = 256 << 20;
    let bytes = clew::fsio::read_limited(file, MAX_BYTES)
        .map_err(|e| Failure::input(format!("{origin}: {e} (split it)")))?;
    let graphs = scenario::planar_code::parse(&bytes, &origin).map_err(Failure::input)?;
    if graphs.is_empty() {
        return Err(Failure::input(format!(
            "{origin}: the file holds no graphs, only the header"
        )));
    }
    let prefix = import_prefix(name, file)?;
    let width = graphs.len().to_string().len().max(4);
    let mut files = Vec::with_capacity(graphs.len());
    for (i, g) in graphs.iter().enumerate() {
        let k = i + 1;
        let spec_name = format!("{prefix}-{k:0width$}");
        let spec = g
            .to_spec(
                &spec_name,
                &format!("Graph {k} of {origin} (planar_code), n = {}.", g.n()),
            )
            .map_err(|e| Failure::input(format!("{origin}: graph {k}: {e}")))?;
        let text = scenario::to_ron(&spec);
        scenario::parse(&text, &origin)
            .map_err(|e| Failure::input(format!("{origin}: graph {k}: {}", e.message)))?;
        files.push((dir.join(format!("{spec_name}.ron")), text));
    }
    if let Some((p, _)) = files
        .iter()
        .find(|(p, _)| !force && p.symlink_metadata().is_ok())
    {
        return Err(Failure::input(format!(
            "{}: already exists; pass --force to overwrite, or choose another --out or --name",
            clew::text::path(p)
        )));
    }
    if dir.symlink_metadata().is_ok() && !dir.is_dir() {
        return Err(Failure::input(format!(
            "{}: is not a directory; --out takes a directory",
            clew::text::path(dir)
        )));
    }
    std::fs::create_dir_all(dir).map_err(|e| {
        Failure::input(format!(
            "{}: cannot create the directory: {e}",
            clew::text::path(dir)
        ))
    })?;
    let set: Vec<(&Path, &[u8])> = files
        .iter()
        .map(|(p, text)| (p.as_path(), text.as_bytes()))
        .collect();
    // One sync for the whole set, not one per file: 10^5 graphs in seconds.
    clew::fsio::write_set(&set, force, clew::fsio::Durability::Once).map_err(Failure::write)?;
    let (first, last) = (&files[0].0, &files[files.len() - 1].0);
    let name = |p: &Path| {
        p.file_name()
            .map_or(String::new(), |n| n.to_string_lossy().into())
    };
    eprintln!(
        "clew: {origin}: wrote {} to {} ({}{})",
        clew::replay::count(files.len() as u64, "scenario", "scenarios"),
        clew::text::path(dir),
        name(first),
        if files.len() > 1 {
            format!(" … {}", name(last))
        } else {
            String::new()
        }
    );
    Ok(())
}
