//! Trace save, load and seek on runs of about 10^6 crossings.
//!
//!     cargo bench --bench trace
//!
//! Streams: two real runs of about 10^6 crossings (fixed-epsilon on a 32x32
//! lattice with 20% holes, bounded --length 2 on 48x48), and a synthetic but
//! valid stream that lays string on every crossing, the worst case for
//! checkpoint size. Baselines in the same run: the algorithm run unrecorded
//! (or generating the stream), and serde_json of the same events. Each step
//! is timed 5 times and the median reported.

use clew::algo::Choice;
use clew::event::{Event, Intent};
use clew::replay::{Observer, Timeline};
use clew::scenario::Spec;
use clew::trace::{self, Summary, Trace};
use rand_chacha::ChaCha8Rng;
use rand_core::{RngCore, SeedableRng};
use std::sync::Arc;
use std::time::{Duration, Instant};

const CROSSINGS: u64 = 1_000_000;

fn spec() -> Spec {
    clew::scenario::parse(
        "Scenario(name: \"bench-10x10\", world: Lattice(rows: 10, cols: 10, holes: 0.2, seed: 1))",
        "bench",
    )
    .unwrap()
    .spec
}

/// A valid stream of [`CROSSINGS`] crossings that lays string on every one,
/// each event checked by a live observer as it is made.
fn stream() -> Vec<Event> {
    let world = spec().build().unwrap().world;
    let choice = Choice::new("knots-door", None).unwrap();
    let mut obs: Observer<clew::store::Plain> = Observer::new(Arc::clone(&world), choice.string());
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut events = vec![Event::Tie { door: None }];
    obs.apply(&events[0]).unwrap();
    for _ in 0..CROSSINGS {
        let door = (rng.next_u64() % obs.body().degree() as u64) as u32;
        let e = Event::Go {
            door,
            intent: Intent::Travel,
        };
        obs.apply(&e).unwrap();
        events.push(e);
    }
    events
}

fn trace_of(events: Vec<Event>) -> Trace {
    let world = spec().build().unwrap().world;
    let choice = Choice::new("knots-door", None).unwrap();
    let t = Timeline::from_events(world, choice.string(), events.clone()).unwrap();
    let costs = t.head().body().costs();
    Trace {
        format: trace::FORMAT,
        clew: env!("CARGO_PKG_VERSION").into(),
        scenario: spec(),
        algorithm: choice.name().into(),
        length: None,
        seed: None,
        max_crossings: None,
        events,
        summary: Summary {
            crossings: costs,
            total: costs.total(),
            hypotheses: t.head().activity().hypotheses_tested,
            correct: false,
            halt: Some("synthetic benchmark stream".into()),
        },
    }
}

fn time<T>(f: impl FnOnce() -> T) -> (T, Duration) {
    let start = Instant::now();
    let out = f();
    (out, start.elapsed())
}

/// Repetitions of each timed step; the median is reported, since the
/// machine is shared.
const REPS: usize = 5;

/// The median time of [`REPS`] runs of `f`, and the last result.
fn median<T>(mut f: impl FnMut() -> T) -> (T, Duration) {
    let mut times = Vec::new();
    let mut out = None;
    for _ in 0..REPS {
        let (o, d) = time(&mut f);
        times.push(d);
        out = Some(o);
    }
    times.sort();
    (out.unwrap(), times[REPS / 2])
}

fn ms(d: Duration) -> String {
    format!("{:.1} ms", d.as_secs_f64() * 1e3)
}

fn bench(name: &str, t: &Trace, baseline: (&str, Duration)) {
    let crossings = t.summary.total as f64;
    println!(
        "\n{name}: {} events, {} crossings",
        t.events.len(),
        t.summary.total
    );
    let (json, json_time) = median(|| serde_json::to_string(&t.events).unwrap());
    let dir = tempfile::tempdir().unwrap();
    for file in ["t.ron", "t.ron.gz"] {
        let path = dir.path().join(file);
        let ((), save) = median(|| trace::save(&path, t, true).unwrap());
        let bytes = std::fs::metadata(&path).unwrap().len();
        let (loaded, parse) = median(|| trace::load(&path).unwrap());
        assert_eq!(loaded.events.len(), t.events.len());
        // Copies made outside the clock: `into_timeline` consumes the trace.
        let mut copies: Vec<Trace> = (0..REPS).map(|_| loaded.clone()).collect();
        let (timeline, build) = median(|| copies.pop().unwrap().into_timeline().unwrap());
        println!(
            "  {file:9} {bytes:>9} bytes = {:5.2} B/crossing | save {:>9} | load: parse {:>9} + timeline {:>9} = {:>9} | {} checkpoints",
            bytes as f64 / crossings,
            ms(save),
            ms(parse),
            ms(build),
            ms(parse + build),
            timeline.checkpoint_count()
        );
        if file.ends_with(".gz") {
            continue;
        }
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut seeks: Vec<Duration> = (0..1000)
            .map(|_| {
                let k = (rng.next_u64() % (timeline.len() as u64 + 1)) as usize;
                let (s, d) = time(|| timeline.at(k));
                assert_eq!(s.applied() as usize, k);
                d
            })
            .collect();
        seeks.sort();
        println!(
            "  seek (1000 random at(k)): median {:.3} ms, p99 {:.3} ms, worst {:.3} ms",
            seeks[500].as_secs_f64() * 1e3,
            seeks[990].as_secs_f64() * 1e3,
            seeks[999].as_secs_f64() * 1e3
        );
    }
    println!(
        "  baselines: {} {} | serde_json::to_string of the events {} ({:.2} B/crossing)",
        baseline.0,
        ms(baseline.1),
        ms(json_time),
        json.len() as f64 / crossings
    );
}

/// Records a real run and benches its trace, the baseline being the same run
/// unrecorded.
fn real(label: &str, scenario: &str, algorithm: &str, length: Option<u32>) {
    let spec = clew::scenario::parse(scenario, "bench").unwrap().spec;
    let choice = Choice::new(algorithm, length).unwrap();
    let world = spec.build().unwrap().world;
    let (_, null_run) = median(|| clew::run::run(&world, &choice, None, &mut clew::body::NullSink));
    let ((t, _), run) = median(|| Trace::record(&spec, &choice, None).unwrap());
    println!("\n{label}: recorded in {}", ms(run));
    bench(label, &t, ("running the algorithm unrecorded", null_run));
}

fn main() {
    real(
        "fixed-epsilon, 32x32 lattice, 20% holes (seed 1)",
        "Scenario(name: \"bench-32x32\", world: Lattice(rows: 32, cols: 32, holes: 0.2, seed: 1))",
        "fixed-epsilon",
        None,
    );
    real(
        "bounded --length 2, 48x48 lattice, 20% holes (seed 1)",
        "Scenario(name: \"bench-48x48\", world: Lattice(rows: 48, cols: 48, holes: 0.2, seed: 1))",
        "bounded",
        Some(2),
    );
    let (events, generate) = median(stream);
    bench(
        "synthetic: string laid on every crossing (worst case for checkpoints)",
        &trace_of(events),
        ("generating the checked stream", generate),
    );
}
