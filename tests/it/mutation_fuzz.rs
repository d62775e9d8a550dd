//! The mutation fuzz of issue 12: at least 10^5 mutated inputs per parser
//! (scenario RON, trace RON, planar_code, the exchange JSON), each of which
//! must come back Ok or as one error line, never a panic. Mutations are
//! byte flips, insertions of bytes and tokens, deletions, duplicated and
//! swapped spans and truncations, drawn from a fixed ChaCha8 seed, so a
//! failure names a case that reproduces.
//!
//! Ignored by default (about a minute on two cores):
//! `cargo test --release --test it mutation_fuzz -- --ignored --nocapture`;
//! `CLEW_FUZZ_CASES=N` changes the count per parser.

use rand_chacha::ChaCha8Rng;
use rand_core::{RngCore, SeedableRng};
use std::path::Path;
use std::time::Instant;

fn cases() -> usize {
    std::env::var("CLEW_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(100_000)
}

const TOKENS: &[&[u8]] = &[
    b"(",
    b")",
    b"[",
    b"]",
    b",",
    b":",
    b"\"",
    b"//",
    b"/*",
    b"-1",
    b"0",
    b"1e308",
    b"NaN",
    b"inf",
    b"18446744073709551616",
    b"Some(",
    b"None",
    b"Trace(",
    b"Scenario(",
    b"\\u{1b}",
    b"\xff",
    b"\0",
    b"\n",
    b"G0",
    b"R",
    b"{",
    b"}",
    b"\"to\":",
    b"99999999",
];

fn below(rng: &mut ChaCha8Rng, n: usize) -> usize {
    (rng.next_u64() % n.max(1) as u64) as usize
}

/// One to four mutations of `seed`.
fn mutate(rng: &mut ChaCha8Rng, seed: &[u8]) -> Vec<u8> {
    let mut b = seed.to_vec();
    for _ in 0..1 + below(rng, 4) {
        let len = b.len();
        let at = below(rng, len + 1);
        match below(rng, 7) {
            0 if len > 0 => {
                let i = below(rng, len);
                b[i] ^= 1 << below(rng, 8);
            }
            1 => b.insert(at, rng.next_u64() as u8),
            2 => {
                let t = TOKENS[below(rng, TOKENS.len())];
                b.splice(at..at, t.iter().copied());
            }
            3 if len > 0 => {
                let end = (at + 1 + below(rng, 16)).min(len);
                b.drain(at.min(len - 1)..end);
            }
            4 if len > 0 => {
                let from = below(rng, len);
                let end = (from + 1 + below(rng, 32)).min(len);
                let span: Vec<u8> = b[from..end].to_vec();
                b.splice(at..at, span);
            }
            5 if len > 1 => {
                let (i, j) = (below(rng, len), below(rng, len));
                b.swap(i, j);
            }
            _ => b.truncate(at),
        }
    }
    b
}

fn one_line(what: &str, k: usize, message: &str) {
    assert!(
        !message.contains('\n') || message.contains("\n(recorded by"),
        "{what} case {k}: a message of several lines:\n{message}"
    );
    assert!(
        !message.contains('\u{1b}'),
        "{what} case {k}: a raw escape in {message:?}"
    );
}

/// Runs `parse` on `cases()` mutations of the seeds; returns (ok, err).
fn fuzz(what: &str, seeds: &[Vec<u8>], parse: impl Fn(&[u8]) -> Result<(), String>) {
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    let (mut ok, mut err) = (0usize, 0usize);
    let started = Instant::now();
    let n = cases();
    for k in 0..n {
        let input = mutate(&mut rng, &seeds[k % seeds.len()]);
        let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| parse(&input)));
        match result {
            Ok(Ok(())) => ok += 1,
            Ok(Err(message)) => {
                one_line(what, k, &message);
                err += 1;
            }
            Err(_) => panic!(
                "{what} case {k} panicked on {:?}",
                String::from_utf8_lossy(&input)
            ),
        }
    }
    println!(
        "{what}: {n} cases, {ok} parsed, {err} refused with one line, 0 panics, {:.1} s",
        started.elapsed().as_secs_f64()
    );
}

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn files(dir: &str, ext: &str) -> Vec<Vec<u8>> {
    let mut v: Vec<_> = std::fs::read_dir(root().join(dir))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.to_string_lossy().ends_with(ext))
        .collect();
    v.sort();
    v.into_iter().map(|p| std::fs::read(p).unwrap()).collect()
}

#[test]
#[ignore]
fn scenarios_survive_mutation() {
    fuzz("scenario", &files("scenarios", ".ron"), |b| {
        let text = String::from_utf8_lossy(b);
        clew::scenario::parse(&text, "fuzz.ron")
            .map(|_| ())
            .map_err(|e| e.to_string())
    });
}

#[test]
#[ignore]
fn traces_survive_mutation() {
    // Small traces: each case parses its scenario and every event token.
    let seeds: Vec<Vec<u8>> = files("traces", "cycle-5.ron")
        .into_iter()
        .chain(files("traces", "multi.ron"))
        .collect();
    assert!(seeds.len() >= 10, "{}", seeds.len());
    fuzz("trace", &seeds, |b| {
        let text = String::from_utf8_lossy(b);
        clew::trace::from_str(&text, "fuzz.ron")
            .map(|_| ())
            .map_err(|e| e.to_string())
    });
}

#[test]
#[ignore]
fn planar_code_survives_mutation() {
    fuzz("planar_code", &files("tests/data", ".pc"), |b| {
        clew::scenario::planar_code::parse(b, "fuzz.pc")
            .map(|graphs| {
                for (i, g) in graphs.iter().enumerate() {
                    let _ = g.to_spec(&format!("g{i}"), "fuzz");
                }
            })
            .map_err(|e| e.to_string())
    });
}

#[test]
#[ignore]
fn exchange_json_survives_mutation() {
    let seeds: Vec<Vec<u8>> = ["default.ron", "lattice-4x4.ron", "petersen.ron"]
        .iter()
        .map(|s| {
            let sc = clew::scenario::load(&root().join("scenarios").join(s)).unwrap();
            clew::exchange::Exchange::from_world(&sc.world)
                .to_json()
                .into_bytes()
        })
        .collect();
    fuzz("exchange", &seeds, |b| {
        clew::exchange::Exchange::from_json(&String::from_utf8_lossy(b)).map(|_| ())
    });
}
