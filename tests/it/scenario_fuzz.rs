//! No input may panic or hang: random bytes, RON-like noise and mutations of
//! the shipped scenarios go through `scenario::parse`, random bytes through
//! the planar_code reader and the exchange loader. Each case must come back
//! Ok or Err. The time limit is a hang guard, not a performance measure.

use clew::exchange::Exchange;
use clew::iso::isomorphic;
use clew::scenario::{self, planar_code};
use proptest::prelude::*;
use std::time::{Duration, Instant};

const HANG: Duration = Duration::from_secs(20);

/// The shipped scenarios' texts (all small: lattices are two numbers).
fn seeds() -> Vec<String> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| std::fs::read_to_string(e.unwrap().path()).unwrap())
        .collect();
    v.sort();
    v
}

const TOKENS: &[&str] = &[
    "(",
    ")",
    "[",
    "]",
    ",",
    ":",
    "\"",
    "//",
    "/*",
    "*/",
    "-1",
    "0",
    "1",
    "7",
    "99",
    "0.5",
    "1e9",
    "NaN",
    "inf",
    "-inf",
    "Some(",
    "None",
    "rotation: [[0]]",
    "positions: [(0.0, 0.0)]",
    "edges: [(0, 0)]",
    "holes: 0.999",
    "holes: 0.5",
    "seed: 3",
    "start: 1",
    "start_port: 3",
    "18446744073709551615",
    "18446744073709551616",
    "Cycle",
    "Lattice",
    "Torus",
    "Embedded",
    "\u{0}",
    "é",
    "r#\"",
    "\\",
    "#![enable(implicit_some)]",
];

#[derive(Debug, Clone)]
enum Mutation {
    Delete(usize, usize),
    Insert(usize, usize),
    Digit(usize, u8),
    Duplicate(usize, usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), 0usize..12).prop_map(|(a, l)| Mutation::Delete(a, l)),
        (any::<usize>(), 0..TOKENS.len()).prop_map(|(a, t)| Mutation::Insert(a, t)),
        (any::<usize>(), 0u8..10).prop_map(|(a, d)| Mutation::Digit(a, d)),
        (any::<usize>(), 0usize..20).prop_map(|(a, l)| Mutation::Duplicate(a, l)),
    ]
}

/// The byte position `a` (mod len) moved back to a char boundary.
fn boundary(s: &str, a: usize) -> usize {
    let mut i = if s.is_empty() { 0 } else { a % (s.len() + 1) };
    while !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

fn apply(text: &mut String, m: &Mutation) {
    match *m {
        Mutation::Delete(a, l) => {
            let i = boundary(text, a);
            let j = boundary(text, (i + l).min(text.len()));
            text.replace_range(i..j.max(i), "");
        }
        Mutation::Insert(a, t) => {
            let i = boundary(text, a);
            text.insert_str(i, TOKENS[t]);
        }
        Mutation::Digit(a, d) => {
            let digits: Vec<usize> = text
                .char_indices()
                .filter(|(_, c)| c.is_ascii_digit())
                .map(|(i, _)| i)
                .collect();
            if !digits.is_empty() {
                let i = digits[a % digits.len()];
                text.replace_range(i..i + 1, &d.to_string());
            }
        }
        Mutation::Duplicate(a, l) => {
            let i = boundary(text, a);
            let j = boundary(text, (i + l).min(text.len()));
            let piece = text[i..j.max(i)].to_string();
            text.insert_str(j.max(i), &piece);
        }
    }
}

fn parse_quickly(text: &str) {
    let t = Instant::now();
    match scenario::parse(text, "fuzz.ron") {
        Ok(s) => {
            // Whatever builds is a valid world with its start in range.
            assert!(s.world.start() < s.world.n());
            let x = Exchange::from_world(&s.world);
            assert_eq!(isomorphic(&x, &*s.world), Ok(()));
        }
        Err(e) => {
            assert!(!e.message.is_empty());
            assert!(!e.to_string().contains('\n'), "{e}");
        }
    }
    assert!(t.elapsed() < HANG, "took {:?} on {text:?}", t.elapsed());
}

proptest! {
    #[test]
    fn random_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        parse_quickly(&String::from_utf8_lossy(&bytes));
    }

    #[test]
    fn ron_like_noise_never_panics(parts in proptest::collection::vec(0..TOKENS.len(), 0..40)) {
        let text: String = std::iter::once("Scenario(name: \"f\", world: ")
            .chain(parts.iter().map(|&i| TOKENS[i]))
            .collect();
        parse_quickly(&text);
    }

    #[test]
    fn mutated_scenarios_never_panic(
        which in any::<usize>(),
        mutations in proptest::collection::vec(mutation(), 1..6),
    ) {
        let seeds = seeds();
        let mut text = seeds[which % seeds.len()].clone();
        for m in &mutations {
            apply(&mut text, m);
        }
        parse_quickly(&text);
    }

    #[test]
    fn planar_code_bytes_never_panic(
        le in any::<bool>(),
        body in proptest::collection::vec(any::<u8>(), 0..300),
    ) {
        let mut bytes = if le { b">>planar_code le<<".to_vec() } else { b">>planar_code<<".to_vec() };
        bytes.extend(body);
        if let Ok(graphs) = planar_code::parse(&bytes, "fuzz.pc") {
            for g in graphs {
                if let Ok(spec) = g.to_spec("g", "fuzz") {
                    let _ = spec.build();
                }
            }
        }
    }

    #[test]
    fn exchange_json_never_panics(
        start in 0usize..4,
        start_port in 0usize..4,
        doors in proptest::collection::vec(
            proptest::collection::vec(proptest::option::of((0usize..4, 0usize..4)), 0..4),
            0..4,
        ),
    ) {
        let vertices: Vec<String> = doors
            .iter()
            .map(|ds| {
                let ds: Vec<String> = ds
                    .iter()
                    .map(|d| match d {
                        Some((to, door)) => format!("{{\"to\": {to}, \"door\": {door}}}"),
                        None => "null".into(),
                    })
                    .collect();
                format!("{{\"doors\": [{}]}}", ds.join(", "))
            })
            .collect();
        let text = format!(
            "{{\"start\": {start}, \"start_port\": {start_port}, \"vertices\": [{}]}}",
            vertices.join(", ")
        );
        let c3 = clew::world::cycle(3).unwrap();
        if let Ok(x) = Exchange::from_json(&text) {
            let _ = isomorphic(&x, &c3);
            let _ = isomorphic(&c3, &x);
        }
    }
}

#[test]
fn absurd_sizes_are_refused_at_once() {
    for text in [
        "Scenario(name: \"x\", world: Lattice(rows: 100000000, cols: 100000000))",
        "Scenario(name: \"x\", world: Lattice(rows: 100000000, cols: 100000000, holes: 0.2))",
        "Scenario(name: \"x\", world: Lattice(rows: 18446744073709551615, cols: 2))",
        "Scenario(name: \"x\", world: Lattice(rows: 4000001, cols: 1))",
        "Scenario(name: \"x\", world: Torus(rows: 4294967296, cols: 4294967296))",
        "Scenario(name: \"x\", world: Cycle(n: 18446744073709551615))",
        "Scenario(name: \"x\", world: Cycle(n: 4000001))",
        // Few enough vertices, too many corridors.
        "Scenario(name: \"x\", world: Lattice(rows: 2000, cols: 2000, holes: 0.2))",
        "Scenario(name: \"x\", world: Torus(rows: 2000, cols: 2000))",
    ] {
        let t = Instant::now();
        let e = scenario::parse(text, "x").unwrap_err();
        assert!(e.message.contains("too large"), "{e}");
        // Refused before allocating: far below any time a build would take.
        assert!(t.elapsed() < Duration::from_secs(1), "{text}");
    }
    // A hopeless hole request gives up with a clear error instead of spinning.
    let e = scenario::parse(
        "Scenario(name: \"x\", world: Lattice(rows: 300, cols: 300, holes: 0.6, seed: 1))",
        "x",
    )
    .unwrap_err();
    assert!(
        e.message
            .contains("no connected lattice found in 555 draws"),
        "{e}"
    );
}
