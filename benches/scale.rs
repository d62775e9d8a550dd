//! Costs against the size of the work (issue 13), each beside a baseline
//! measured in the same run, medians of CLEW_BENCH_REPS (default 3):
//!
//! - **degree**: per-crossing time of every algorithm on a star of
//!   CLEW_STAR leaves (default 10^6) against the same algorithm on a
//!   200 × 200 lattice, both over at most 10^7 crossings (`max_crossings`):
//!   the time between a run capped at half its crossings and one capped
//!   at all but the last, so that setup and the final map check drop out.
//!   Each repetition times the lattice and then the star, back to back,
//!   and "ratio" is the median of the repetitions' own ratios.
//!   The algorithms whose hypotheses per crossing grow with the degree
//!   (MODEL.md §5: fixed-epsilon, fixed-epsilon+, fixed-marker) run on a
//!   star of at most 2000 leaves and are judged per hypothesis tested.
//! - **replay**: a knots-door run on a cycle of 10^6 vertices and a
//!   fixed-epsilon run on a 30 × 30 lattice with 20 % holes recorded, then
//!   replayed through a `Timeline` (what verify and the stepper do), the
//!   seek to a step near the end and 99 seeks spread over the run.
//! - **import**: a planar_code file of two vertices joined by 10^6
//!   parallel edges.
//!
//! `cargo bench --bench scale` (CLEW_BENCH_ONLY=NAME for one algorithm).

use clew::algo::{ALGORITHMS, Choice};
use clew::body::NullSink;
use clew::event::Event;
use clew::replay::Timeline;
use clew::world::{self, World};
use std::sync::Arc;
use std::time::{Duration, Instant};

const MAX: u64 = 10_000_000;

fn reps() -> usize {
    std::env::var("CLEW_BENCH_REPS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3)
        .max(1)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// A star: the start at the hub, `leaves` corridors out.
fn star(leaves: usize) -> World {
    let edges: Vec<(usize, usize)> = (1..=leaves).map(|i| (0, i)).collect();
    let mut rotation = vec![(0..leaves).collect::<Vec<_>>()];
    rotation.extend((0..leaves).map(|i| vec![i]));
    world::from_rotation(leaves + 1, &edges, &rotation, 0, 0).expect("a star")
}

/// One algorithm on one world, timed as the marginal cost between two
/// capped runs, at half and at all of the crossings of a run (at most
/// [`MAX`]), so that building the body and checking the map, which scale
/// with the world and not with the work, do not count.
struct Marginal<'a> {
    world: &'a Arc<World>,
    choice: &'a Choice,
    crossings: u64,
    hypotheses: u64,
}

impl<'a> Marginal<'a> {
    fn new(world: &'a Arc<World>, choice: &'a Choice) -> Marginal<'a> {
        let whole = clew::run::run(world, choice, Some(MAX), &mut NullSink);
        Marginal {
            world,
            choice,
            crossings: whole.costs.total(),
            hypotheses: whole.hypotheses,
        }
    }

    fn sample(&self) -> Sample {
        let timed = |cap: u64| {
            let t = Instant::now();
            let out = clew::run::run(self.world, self.choice, Some(cap), &mut NullSink);
            (
                t.elapsed().as_nanos() as f64,
                out.costs.total(),
                out.hypotheses,
            )
        };
        let (t0, x0, h0) = timed(self.crossings / 2);
        let (t1, x1, h1) = timed(self.crossings.saturating_sub(1));
        let dt = (t1 - t0).max(0.0);
        Sample {
            crossing: dt / (x1.saturating_sub(x0)).max(1) as f64,
            hypothesis: dt / (h1.saturating_sub(h0)).max(1) as f64,
        }
    }
}

/// One repetition's marginal cost, in ns.
struct Sample {
    crossing: f64,
    hypothesis: f64,
}

fn degree() {
    let leaves: usize = std::env::var("CLEW_STAR")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1_000_000);
    let lattice = Arc::new(world::lattice(200, 200, &vec![true; 200 * 200]).expect("a lattice"));
    let star_big = Arc::new(star(leaves));
    // Their hypotheses per augmentation grow with the hub's degree
    // (2·10^8 of them on 2·10^4 leaves), whatever the crossing cap: a
    // smaller star, judged per hypothesis.
    let small = leaves.min(2_000);
    let star_small = Arc::new(star(small));
    println!(
        "degree: star of {leaves} leaves against a 200×200 lattice, at most {MAX} crossings, median of {} (each ratio: the median of the repetitions' ratios, the lattice then the star timed back to back)",
        reps()
    );
    println!(
        "{:<18} {:>11} {:>11} {:>7} {:>13} {:>13} {:>7}",
        "algorithm", "lattice ns/x", "star ns/x", "ratio", "lattice ns/h", "star ns/h", "ratio"
    );
    let only = std::env::var("CLEW_BENCH_ONLY").ok();
    for a in ALGORITHMS {
        if only.as_deref().is_some_and(|o| o != a.name) {
            continue;
        }
        let choice = Choice::new(a.name, a.takes_length.then_some(64)).expect("registered");
        let on_lattice = Marginal::new(&lattice, &choice);
        // MODEL.md's exceptions; fixed-epsilon+ is among them, but its
        // degree rule drops every hypothesis on a star, so it runs on the
        // large one with the rest (as fixed-epsilon* does).
        let per_degree = matches!(a.name, "fixed-epsilon" | "fixed-marker");
        let star = if per_degree { &star_small } else { &star_big };
        let on_star = Marginal::new(star, &choice);
        // The two worlds are sampled back to back and each repetition gives
        // its own ratio, so that a change in the machine's load between
        // them moves one repetition, not the median.
        let samples: Vec<(Sample, Sample)> = (0..reps())
            .map(|_| (on_lattice.sample(), on_star.sample()))
            .collect();
        let of = |pick: fn(&(Sample, Sample)) -> f64| median(samples.iter().map(pick).collect());
        let (l, lh) = (of(|s| s.0.crossing), of(|s| s.0.hypothesis));
        let (s, sh) = (of(|s| s.1.crossing), of(|s| s.1.hypothesis));
        let ratio = of(|(l, s)| s.crossing / l.crossing);
        let h_ratio = of(|(l, s)| s.hypothesis / l.hypothesis);
        let (sx, lhyp, shyp) = (on_star.crossings, on_lattice.hypotheses, on_star.hypotheses);
        let per_h = |ns: f64, h: u64| {
            if h == 0 {
                "-".to_string()
            } else {
                format!("{ns:.1}")
            }
        };
        let h_ratio_text = if lhyp > 0 && shyp > 0 {
            format!("{h_ratio:.2}")
        } else {
            "-".into()
        };
        println!(
            "{:<18} {:>11.1} {:>11.1} {:>7.2} {:>13} {:>13} {:>7}   ({sx} crossings, {shyp} hypotheses on a star of {} leaves)",
            choice.label(),
            l,
            s,
            ratio,
            per_h(lh, lhyp),
            per_h(sh, shyp),
            h_ratio_text,
            star.n() - 1
        );
    }
}

fn replay() {
    let cycle = Arc::new(world::cycle(1_000_000).expect("a cycle"));
    replay_on("knots-door on a 10^6 cycle", &cycle, "knots-door");
    let holed = clew::scenario::parse(
        "Scenario(name: \"holes-30x30\", world: Lattice(rows: 30, cols: 30, holes: 0.2, seed: 3))",
        "bench",
    )
    .expect("a scenario")
    .spec
    .build()
    .expect("a world")
    .world;
    replay_on(
        "fixed-epsilon on a 30 × 30 lattice, 20 % holes (seed 3)",
        &holed,
        "fixed-epsilon",
    );
}

fn replay_on(name: &str, world: &Arc<World>, algorithm: &str) {
    let choice = Choice::new(algorithm, None).expect("registered");
    let (mut run_ms, mut replay_ms, mut seek_ms) = (Vec::new(), Vec::new(), Vec::new());
    let mut seeks = Vec::new();
    let (mut events_len, mut checkpoints, mut bytes) = (0, 0, 0);
    for _ in 0..reps() {
        let t = Instant::now();
        let mut events: Vec<Event> = Vec::new();
        let out = clew::run::run(world, &choice, None, &mut events);
        run_ms.push(ms(t.elapsed()));
        assert!(out.correct());
        events_len = events.len();
        let t = Instant::now();
        let timeline = Timeline::from_events(Arc::clone(world), choice.string(), events)
            .expect("a recorded run replays");
        replay_ms.push(ms(t.elapsed()));
        checkpoints = timeline.checkpoint_count();
        bytes = timeline.checkpoint_bytes();
        let t = Instant::now();
        let at = timeline.step_position(timeline.crossing_count() * 9 / 10);
        let state = timeline.at(at);
        seek_ms.push(ms(t.elapsed()));
        assert_eq!(state.applied() as usize, at);
        // Seeks to steps spread evenly over the run, each from a checkpoint.
        for k in 1..100 {
            let at = timeline.len() * k / 100 + k;
            let t = Instant::now();
            let state = timeline.at(at);
            seeks.push(ms(t.elapsed()));
            assert_eq!(state.applied() as usize, at.min(timeline.len()));
        }
    }
    let (r, p, s) = (median(run_ms), median(replay_ms), median(seek_ms));
    seeks.sort_by(f64::total_cmp);
    println!(
        "replay: {name}, {events_len} events, {checkpoints} checkpoints holding {:.1} MB beyond the state: run recorded {r:.0} ms, replay {p:.0} ms ({:.2}× the run), seek to 90 % {s:.1} ms; 99 seeks spread over the run: median {:.1} ms, worst {:.1} ms",
        bytes as f64 / 1e6,
        p / r,
        seeks[seeks.len() / 2],
        seeks[seeks.len() - 1],
    );
}

fn import() {
    let d = 1_000_000;
    let mut bytes = b">>planar_code<<".to_vec();
    bytes.push(2);
    bytes.extend(std::iter::repeat_n(2u8, d));
    bytes.push(0);
    bytes.extend(std::iter::repeat_n(1u8, d));
    bytes.push(0);
    let mut times = Vec::new();
    for _ in 0..reps() {
        let t = Instant::now();
        let graphs = clew::scenario::planar_code::parse(&bytes, "bench").expect("parses");
        let spec = graphs[0].to_spec("bench", "two rooms, 10^6 corridors");
        assert!(spec.is_ok());
        times.push(ms(t.elapsed()));
    }
    println!(
        "import: planar_code, 2 vertices and {d} parallel edges: {:.0} ms",
        median(times)
    );
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

fn main() {
    let which: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with('-'))
        .collect();
    let wants = |w: &str| which.is_empty() || which.iter().any(|a| a == w);
    if wants("import") {
        import();
    }
    if wants("replay") {
        replay();
    }
    if wants("degree") {
        degree();
    }
}
