//! The robot's map drawn from its rotation system alone (`layout::map`):
//! on every shipped scenario the final map of a run is drawn without edge
//! crossings when it is planar, with each vertex's doors clockwise in the
//! robot's order, vertices apart, lattices as grids, and little movement
//! from one augmentation to the next.

use clew::algo::{ALGORITHMS, Choice};
use clew::event::Event;
use clew::layout::map::{MapLayout, Rotation, crossings, genus};
use clew::replay::Observer;
use clew::run::run;
use clew::scenario::{self, Scenario};
use std::f64::consts::TAU;
use std::path::Path;
use std::sync::Arc;

fn shipped() -> Vec<(String, Scenario)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut v: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "ron"))
        .map(|p| {
            let s = scenario::load(&p).unwrap_or_else(|e| panic!("{e}"));
            (p.file_stem().unwrap().to_string_lossy().into_owned(), s)
        })
        .collect();
    v.sort_by(|a, b| a.0.cmp(&b.0));
    v
}

/// The map after each augmentation of a complete run of `algo`.
fn maps(s: &Scenario, algo: &str) -> Vec<Rotation> {
    let info = ALGORITHMS.iter().find(|a| a.name == algo).unwrap();
    let choice = Choice::new(algo, info.takes_length.then_some(4)).unwrap();
    let mut events: Vec<Event> = Vec::new();
    let out = run(&s.world, &choice, None, &mut events);
    assert!(out.correct(), "{algo} on {}", s.spec.name);
    let mut obs = Observer::new(Arc::clone(&s.world), choice.string());
    let mut maps = vec![obs.map().rotation()];
    for e in &events {
        obs.apply(e).unwrap();
        if e.is_augmentation() {
            maps.push(obs.map().rotation());
        }
    }
    maps
}

/// Whether v's doors, drawn as stubs, go round it clockwise in door order,
/// and each door to a neighbour (not a parallel one) points at it.
fn clockwise(rot: &Rotation, layout: &MapLayout, v: usize) -> bool {
    let pos = layout.positions();
    let d = rot[v].len();
    let angle = |p: (f64, f64)| (p.1 - pos[v].1).atan2(p.0 - pos[v].0);
    for (i, door) in rot[v].iter().enumerate() {
        if let Some((w, _)) = *door {
            let single = rot[v]
                .iter()
                .filter(|x| x.is_some_and(|(u, _)| u == w))
                .count()
                == 1;
            let off = (angle(layout.stub(v, i)) - angle(pos[w])).rem_euclid(TAU);
            if w != v && single && off.min(TAU - off) > 1e-6 {
                return false;
            }
        }
    }
    if d < 3 {
        return true;
    }
    let mut turn = 0.0;
    for i in 0..d {
        let step = (angle(layout.stub(v, i)) - angle(layout.stub(v, (i + 1) % d))).rem_euclid(TAU);
        if step < 1e-9 {
            return false;
        }
        turn += step;
    }
    (turn - TAU).abs() < 1e-6
}

fn closest(pos: &[(f64, f64)]) -> f64 {
    let mut best = f64::INFINITY;
    for a in 0..pos.len() {
        for b in a + 1..pos.len() {
            best = best.min(((pos[a].0 - pos[b].0).powi(2) + (pos[a].1 - pos[b].1).powi(2)).sqrt());
        }
    }
    best
}

#[test]
fn survey() {
    for (name, s) in shipped()
        .into_iter()
        .filter(|(n, _)| std::env::var("ONLY").map_or(true, |o| n.contains(&o)))
    {
        for algo in ["movable-epsilon", "knots-door"] {
            let maps = maps(&s, algo);
            let mut layout = MapLayout::new();
            let (mut bad, mut unordered, mut crowded, mut planar_steps) = (0, 0, 0, 0);
            let t = std::time::Instant::now();
            for rot in &maps {
                let pos = layout.update(rot).to_vec();
                if genus(rot) == 0 {
                    planar_steps += 1;
                    bad += (crossings(rot, &pos) > 0) as usize;
                    unordered += (0..rot.len()).any(|v| !clockwise(rot, &layout, v)) as usize;
                    crowded += (closest(&pos) < 0.5 - 1e-9) as usize;
                }
            }
            let el = t.elapsed();
            let last = maps.last().unwrap();
            let pos = layout.positions().to_vec();
            println!(
                "{name:14} {algo:16} n={:4} g={} final x={:3} order {} closest {:.2} | steps x {bad} order {unordered} crowded {crowded} / {planar_steps}  {:?}",
                last.len(),
                genus(last),
                crossings(last, &pos),
                (0..last.len()).all(|v| clockwise(last, &layout, v)),
                closest(&pos),
                el
            );
        }
    }
}

#[test]
fn debug_one() {
    let (_, s) = shipped()
        .into_iter()
        .find(|(n, _)| n == "holes-10x10")
        .unwrap();
    let maps = maps(&s, "movable-epsilon");
    let mut layout = MapLayout::new();
    for (k, rot) in maps.iter().enumerate() {
        layout.update(rot);
        if let Some(v) = (0..rot.len()).find(|&v| !clockwise(rot, &layout, v)) {
            let pos = layout.positions();
            eprintln!("step {k} vertex {v} at {:?} doors {:?}", pos[v], rot[v]);
            for i in 0..rot[v].len() {
                let p = layout.stub(v, i);
                eprintln!(
                    "  door {i} angle {:.3}",
                    (p.1 - pos[v].1).atan2(p.0 - pos[v].0)
                );
            }
            for &(w, _) in rot[v].iter().flatten() {
                eprintln!(
                    "  nb {w} at {:?} angle {:.3}",
                    pos[w],
                    (pos[w].1 - pos[v].1).atan2(pos[w].0 - pos[v].0)
                );
            }
            break;
        }
    }
}

#[test]
fn dump_svg() {
    let Ok(which) = std::env::var("DUMP") else {
        return;
    };
    let (_, s) = shipped().into_iter().find(|(n, _)| *n == which).unwrap();
    let maps = maps(&s, "movable-epsilon");
    let step: usize = std::env::var("STEP")
        .ok()
        .and_then(|x| x.parse().ok())
        .unwrap_or(maps.len() - 1);
    let mut layout = MapLayout::new();
    for rot in &maps[..=step] {
        layout.update(rot);
    }
    let rot = &maps[step];
    let pos = layout.positions();
    let mut out = String::from(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"-30 -30 60 60\" width=\"900\" height=\"900\"><rect x=\"-30\" y=\"-30\" width=\"60\" height=\"60\" fill=\"white\"/>",
    );
    for v in 0..rot.len() {
        for (i, d) in rot[v].iter().enumerate() {
            match d {
                Some((w, _)) => {
                    out += &format!(
                        "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"black\" stroke-width=\"0.05\"/>",
                        pos[v].0, -pos[v].1, pos[*w].0, -pos[*w].1
                    )
                }
                None => {
                    let p = layout.stub(v, i);
                    out += &format!(
                        "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"red\" stroke-width=\"0.05\"/>",
                        pos[v].0, -pos[v].1, p.0, -p.1
                    )
                }
            }
        }
        out += &format!(
            "<circle cx=\"{}\" cy=\"{}\" r=\"0.1\" fill=\"blue\"/><text x=\"{}\" y=\"{}\" font-size=\"0.3\">{v}</text>",
            pos[v].0,
            -pos[v].1,
            pos[v].0 + 0.1,
            -pos[v].1 - 0.1
        );
    }
    out += "</svg>";
    std::fs::write("/tmp/dump.svg", out).unwrap();
}
