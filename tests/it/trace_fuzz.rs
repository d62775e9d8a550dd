//! Mutated traces never panic: each either fails to load with a located
//! error, or loads and then replays, verifies and reports consistently.

use clew::algo::{ALGORITHMS, Choice};
use clew::trace::{self, Trace, Verdict};
use proptest::prelude::*;
use std::sync::OnceLock;

/// One small trace per algorithm, and its text.
fn originals() -> &'static [(Trace, String)] {
    static CELL: OnceLock<Vec<(Trace, String)>> = OnceLock::new();
    CELL.get_or_init(|| {
        let spec = clew::scenario::parse(
            "Scenario(name: \"h4\", world: Lattice(rows: 4, cols: 4, holes: 0.2, seed: 5))",
            "test",
        )
        .unwrap()
        .spec;
        ALGORITHMS
            .iter()
            .map(|a| {
                let choice = Choice::new(a.name, a.takes_length.then_some(3)).unwrap();
                let t = Trace::record(&spec, &choice, None).unwrap().0;
                let text = trace::to_string(&t);
                (t, text)
            })
            .collect()
    })
}

#[derive(Debug, Clone)]
enum Mutation {
    Flip { at: usize, byte: u8 },
    Truncate { at: usize },
    SwapTokens { a: usize, b: usize },
    Door { token: usize, door: u32 },
    Drop { token: usize },
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), any::<u8>()).prop_map(|(at, byte)| Mutation::Flip { at, byte }),
        any::<usize>().prop_map(|at| Mutation::Truncate { at }),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::SwapTokens { a, b }),
        (any::<usize>(), 0u32..6).prop_map(|(token, door)| Mutation::Door { token, door }),
        any::<usize>().prop_map(|token| Mutation::Drop { token }),
    ]
}

/// The byte ranges of the event tokens in `text`.
fn token_spans(text: &str) -> Vec<(usize, usize)> {
    let start = text.find("events: [").unwrap();
    let mut spans = Vec::new();
    let mut offset = start;
    for line in text[start..].split_inclusive('\n') {
        if let Some(body) = line.trim().strip_prefix('"') {
            let body = body.trim_end_matches(',').trim_end_matches('"');
            let base = offset + line.find('"').unwrap() + 1;
            let mut at = 0;
            for tok in body.split(' ') {
                spans.push((base + at, base + at + tok.len()));
                at += tok.len() + 1;
            }
        }
        offset += line.len();
    }
    spans
}

fn apply(text: &str, m: &Mutation) -> Vec<u8> {
    let mut bytes = text.as_bytes().to_vec();
    let spans = token_spans(text);
    match *m {
        Mutation::Flip { at, byte } => {
            let at = at % bytes.len();
            bytes[at] ^= byte.max(1);
        }
        Mutation::Truncate { at } => bytes.truncate(at % bytes.len()),
        Mutation::SwapTokens { a, b } => {
            let (a, b) = (spans[a % spans.len()], spans[b % spans.len()]);
            let (a, b) = if a.0 <= b.0 { (a, b) } else { (b, a) };
            if a != b {
                let mut out = text[..a.0].to_string();
                out += &text[b.0..b.1];
                out += &text[a.1..b.0];
                out += &text[a.0..a.1];
                out += &text[b.1..];
                bytes = out.into_bytes();
            }
        }
        Mutation::Door { token, door } => {
            let (s, e) = spans[token % spans.len()];
            let tok = &text[s..e];
            // Replace the last number in the token.
            let digits = tok
                .rfind(|c: char| !c.is_ascii_digit())
                .map_or(0, |i| i + 1);
            if digits < tok.len() {
                let new = format!("{}{door}", &tok[..digits]);
                bytes = format!("{}{new}{}", &text[..s], &text[e..]).into_bytes();
            }
        }
        Mutation::Drop { token } => {
            let (s, e) = spans[token % spans.len()];
            let e = if text.as_bytes()[e] == b' ' { e + 1 } else { e };
            bytes = format!("{}{}", &text[..s], &text[e..]).into_bytes();
        }
    }
    bytes
}

fn check(original: &Trace, bytes: &[u8]) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("m.ron");
    std::fs::write(&path, bytes).unwrap();
    // Streaming the file and parsing its whole text agree: the same trace,
    // or the same error at the same place.
    let streamed = trace::read(&path);
    if let Ok(text) = std::str::from_utf8(bytes) {
        let whole = trace::from_str(text, &clew::text::path(&path));
        match (&streamed, &whole) {
            (Ok(f), Ok(t)) => assert_eq!(&f.trace, t),
            (Err(a), Err(b)) => assert_eq!(a.to_string(), b.to_string()),
            (a, b) => panic!(
                "streamed {:?}, whole {:?}",
                a.as_ref().map(|_| ()),
                b.as_ref().map(|_| ())
            ),
        }
    }
    let file = match streamed {
        Ok(f) => f,
        Err(e) => {
            let s = e.to_string();
            assert!(
                s.starts_with(&path.display().to_string()) && !s.contains('\n'),
                "{s}"
            );
            return;
        }
    };
    let t = &file.trace;
    match file.timeline() {
        Ok(timeline) => {
            // A timeline that builds adds up to its summary, and seeks.
            assert_eq!(timeline.head().body().costs(), t.summary.crossings);
            let mid = timeline.at(timeline.len() / 2);
            assert_eq!(mid.applied() as usize, timeline.len() / 2);
        }
        Err(e) => {
            assert!(!e.to_string().contains('\n'), "{e}");
            if let Some(i) = e.event {
                assert!((i as usize) < t.events.len());
            }
        }
    }
    // Rerunning is only cheap on the original world (a mutated scenario may
    // ask for a much larger one).
    if t.scenario == original.scenario
        && t.algorithm == original.algorithm
        && t.length == original.length
        && t.max_crossings == original.max_crossings
    {
        match trace::verify(t) {
            Ok(Verdict::Identical) => {
                assert_eq!(t.events, original.events);
                assert_eq!(t.summary, original.summary);
            }
            Ok(Verdict::Diverged {
                step,
                recorded,
                fresh,
            }) => {
                let step = step as usize;
                assert_eq!(recorded.as_ref(), t.events.get(step));
                assert_eq!(fresh.as_ref(), original.events.get(step));
                assert_eq!(t.events[..step], original.events[..step]);
            }
            Ok(Verdict::SummaryDiffers { .. }) => assert_eq!(t.events, original.events),
            Err(e) => assert!(!e.to_string().contains('\n')),
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn mutated_traces_never_panic(which in any::<usize>(), m in mutation()) {
        let (original, text) = &originals()[which % originals().len()];
        check(original, &apply(text, &m));
    }

    #[test]
    fn mutated_gzip_never_panics(which in any::<usize>(), at in any::<usize>(), byte in any::<u8>()) {
        use std::io::Write;
        let (original, text) = &originals()[which % originals().len()];
        let mut e = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
        e.write_all(text.as_bytes()).unwrap();
        let mut gz = e.finish().unwrap();
        let at = at % gz.len();
        gz[at] ^= byte.max(1);
        check(original, &gz);
    }
}

#[test]
fn random_bytes_never_panic() {
    use rand_chacha::ChaCha8Rng;
    use rand_core::{RngCore, SeedableRng};
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    for len in [1, 2, 10, 100, 1000] {
        let mut bytes = vec![0; len];
        rng.fill_bytes(&mut bytes);
        check(&originals()[0].0, &bytes);
    }
}

#[test]
fn every_changed_door_is_caught_at_its_own_step() {
    for (original, text) in originals() {
        let spans = token_spans(text);
        assert_eq!(spans.len(), original.events.len());
        for (i, &(s, e)) in spans.iter().enumerate() {
            let tok = &text[s..e];
            let Some(d) = tok.rfind(|c: char| !c.is_ascii_digit()).map(|d| d + 1) else {
                continue;
            };
            if d == tok.len() {
                continue;
            }
            let changed = format!("{}{}", &tok[..d], tok[d..].parse::<u32>().unwrap() + 1);
            let edited = format!("{}{changed}{}", &text[..s], &text[e..]);
            let t = trace::from_str(&edited, "F").unwrap();
            match trace::verify(&t).unwrap() {
                Verdict::Diverged { step, .. } => assert_eq!(step as usize, i, "{changed}"),
                v => panic!("{changed} at {i}: {v:?}"),
            }
            check(original, edited.as_bytes());
        }
    }
}

fn half() -> impl Strategy<Value = clew::event::Half> {
    (any::<u32>(), any::<u32>()).prop_map(|(v, door)| clew::event::Half { v, door })
}

fn event() -> impl Strategy<Value = clew::event::Event> {
    use clew::event::{Case, Event, Intent};
    let intent = prop_oneof![
        Just(Intent::Explore),
        Just(Intent::Travel),
        Just(Intent::Validate),
        Just(Intent::Retrace),
        Just(Intent::Rewind),
    ];
    let case = prop_oneof![
        Just(Case::StringEarly),
        Just(Case::WrongEnd),
        Just(Case::NoDoor),
        Just(Case::Degree)
    ];
    prop_oneof![
        (any::<u32>(), intent).prop_map(|(door, intent)| Event::Go { door, intent }),
        any::<u32>().prop_map(|door| Event::Rewind { door }),
        any::<u32>().prop_map(|door| Event::Refused { door }),
        any::<Option<u32>>().prop_map(|door| Event::Tie { door }),
        Just(Event::Untie),
        Just(Event::Drop),
        Just(Event::PickUp),
        (any::<u32>(), any::<Option<u32>>()).prop_map(|(id, door)| Event::Knot { id, door }),
        half().prop_map(|e| Event::Explore { e }),
        (
            any::<u32>(),
            any::<u32>(),
            half(),
            proptest::collection::vec(any::<u32>(), 0..6)
        )
            .prop_map(|(k, of, h, path)| Event::Test { k, of, h, path }),
        (case, any::<u32>()).prop_map(|(case, after)| Event::Reject { case, after }),
        Just(Event::Confirm),
        any::<u32>().prop_map(|v| Event::Visit { v }),
        any::<u32>().prop_map(|degree| Event::NonLoop { degree }),
        (half(), half()).prop_map(|(e, other)| Event::Loop { e, other }),
        any::<u32>().prop_map(|v| Event::Recognise { v }),
        half().prop_map(|e| Event::Defer { e }),
        Just(Event::Done),
    ]
}

proptest! {
    #[test]
    fn any_event_stream_round_trips_through_the_tokens(
        events in proptest::collection::vec(event(), 0..300)
    ) {
        let mut back = Vec::new();
        for line in trace::codec::lines(&events) {
            trace::codec::parse_line(&line, &mut back).unwrap();
        }
        prop_assert_eq!(back, events);
    }
}
