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
    maps_of(
        s,
        &Choice::new(algo, info.takes_length.then_some(4)).unwrap(),
    )
}

fn maps_of(s: &Scenario, choice: &Choice) -> Vec<Rotation> {
    let algo = choice.label();
    let mut events: Vec<Event> = Vec::new();
    let out = run(&s.world, choice, None, &mut events);
    assert!(out.correct(), "{algo} on {}", s.spec.name);
    let mut obs: Observer = Observer::new(Arc::clone(&s.world), choice.string());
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

fn grid_edges(rot: &Rotation, pos: &[(f64, f64)]) -> (usize, usize) {
    let (mut unit, mut all) = (0, 0);
    for v in 0..rot.len() {
        for &(w, _) in rot[v].iter().flatten() {
            if w > v {
                all += 1;
                let (dx, dy) = (pos[w].0 - pos[v].0, pos[w].1 - pos[v].1);
                let axis = (dx.abs() < 1e-6 && (dy.abs() - 1.0).abs() < 1e-6)
                    || (dy.abs() < 1e-6 && (dx.abs() - 1.0).abs() < 1e-6);
                unit += axis as usize;
            }
        }
    }
    (unit, all)
}

/// Every step of a run of each algorithm on every shipped scenario: a planar
/// map never has a crossing and always has its doors clockwise; the final
/// one keeps its vertices apart. Prints the crossing table.
#[test]
fn every_planar_step_is_drawn_without_crossings_in_door_order() {
    let mut failures = Vec::new();
    for (name, s) in shipped() {
        // The 20 × 20 worlds take most of the time: full sizes only.
        if s.world.n() > 100 && !crate::size::large() {
            continue;
        }
        for algo in ["movable-epsilon", "knots-door"] {
            let maps = maps(&s, algo);
            let mut layout = MapLayout::new();
            for (k, rot) in maps.iter().enumerate() {
                let pos = layout.update(rot).to_vec();
                if genus(rot) > 0 {
                    continue;
                }
                if crossings(rot, &pos) > 0 {
                    failures.push(format!(
                        "{name} {algo} step {k}: {} crossings",
                        crossings(rot, &pos)
                    ));
                }
                if let Some(v) = (0..rot.len()).find(|&v| !clockwise(rot, &layout, v)) {
                    failures.push(format!("{name} {algo} step {k}: doors of {v} out of order"));
                }
            }
            let last = maps.last().unwrap();
            let pos = layout.positions();
            let (unit, all) = grid_edges(last, pos);
            println!(
                "{name:14} {algo:16} n={:3} genus {} final crossings {:2} closest {:.2} grid edges {unit}/{all}",
                last.len(),
                genus(last),
                crossings(last, pos),
                closest(pos)
            );
            if genus(last) == 0 && closest(pos) < 0.5 {
                failures.push(format!(
                    "{name} {algo}: final vertices {:.2} apart",
                    closest(pos)
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

fn final_layout(name: &str, algo: &str) -> (Rotation, MapLayout) {
    let (_, s) = shipped().into_iter().find(|(n, _)| n == name).unwrap();
    let maps = maps(&s, algo);
    let mut layout = MapLayout::new();
    for rot in &maps {
        layout.update(rot);
    }
    (maps.last().unwrap().clone(), layout)
}

/// Lattices with holes too: the completed map is searched for a unit grid
/// drawing (`layout::lattice`), which the corner angles alone did not find.
#[test]
fn complete_lattices_are_exact_grids() {
    let mut names = vec!["lattice-4x4", "lattice-8x8", "default", "holes-10x10"];
    if crate::size::large() {
        names.extend(["lattice-20x20", "holes-20x20"]);
    }
    for name in names {
        for algo in ["movable-epsilon", "knots-door"] {
            let (rot, layout) = final_layout(name, algo);
            let pos = layout.positions();
            let (unit, all) = grid_edges(&rot, pos);
            assert_eq!(unit, all, "{name} {algo}: edges off the grid");
            assert!((closest(pos) - 1.0).abs() < 1e-6, "{name} {algo}");
            // Start at the origin, door 0 of v0 north.
            assert!(pos[0].0.abs() < 1e-9 && pos[0].1.abs() < 1e-9);
            let p = layout.stub(0, 0);
            assert!(
                p.0.abs() < 1e-9 && p.1 > 0.0,
                "{name}: door 0 of v0 points north"
            );
        }
    }
}

/// A lattice with holes is drawn as a piece of the grid while the robot
/// maps it, not only once it is complete: on the 10 × 10 one, at least
/// four updates in five (measured 89 to 100 %, against 10 % when only
/// complete maps were searched and 76 to 100 % before the last drawing
/// was repaired rather than searched anew).
#[test]
fn partial_maps_of_a_lattice_with_holes_are_mostly_grids() {
    let (_, s) = shipped()
        .into_iter()
        .find(|(n, _)| n == "holes-10x10")
        .unwrap();
    for algo in [
        "movable-epsilon",
        "knots-door",
        "circumference",
        "knots-greedy",
    ] {
        let maps = maps(&s, algo);
        let (grids, _) = drawn(&maps);
        println!(
            "holes-10x10 {algo}: {grids} grids of {} updates",
            maps.len()
        );
        assert!(
            5 * grids >= 4 * maps.len(),
            "{algo}: {grids} grid drawings in {} updates",
            maps.len()
        );
    }
}

/// Past the size where a partial map is searched whole, the last grid
/// drawing is repaired near each change: a string search with a short
/// string, which maps one neighbourhood after another, keeps the 20 × 20
/// lattice with holes a grid throughout, and its vertices where they were
/// (measured: every one of 483 updates a grid, a mean shift of 0.006 edge
/// lengths; 171 grids and 0.42 before repairs).
#[test]
fn a_large_lattice_with_holes_stays_a_grid_by_repairs() {
    let (_, s) = shipped()
        .into_iter()
        .find(|(n, _)| n == "holes-20x20")
        .unwrap();
    let choice = Choice::new("bounded", Some(8)).unwrap();
    let maps = maps_of(&s, &choice);
    assert!(
        maps.last().unwrap().len() > 300,
        "past the whole-map search"
    );
    let (grids, shift) = drawn(&maps);
    println!(
        "holes-20x20 bounded: {grids} grids of {}, shift {shift:.3}",
        maps.len()
    );
    assert!(
        20 * grids >= 19 * maps.len(),
        "{grids} grids of {}",
        maps.len()
    );
    assert!(shift < 0.1, "vertices move {shift:.3} per augmentation");
}

/// Mean distance a vertex already drawn moves from one augmentation to the
/// next, in edge lengths.
fn mean_shift(name: &str, algo: &str) -> f64 {
    let (_, s) = shipped().into_iter().find(|(n, _)| n == name).unwrap();
    drawn(&maps(&s, algo)).1
}

/// Lays out each map in turn as the stepper does: how many of the drawings
/// are grids, and the mean distance a vertex already drawn moves from one
/// to the next.
fn drawn(maps: &[Rotation]) -> (usize, f64) {
    let mut layout = MapLayout::new();
    let mut before: Vec<(f64, f64)> = Vec::new();
    let (mut grids, mut total, mut count) = (0, 0.0, 0);
    for rot in maps {
        let pos = layout.update(rot);
        let (unit, all) = grid_edges(rot, pos);
        grids += usize::from(unit == all);
        for (a, b) in before.iter().zip(pos) {
            total += ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt();
            count += 1;
        }
        before = pos.to_vec();
    }
    (grids, total / count.max(1) as f64)
}

#[test]
fn drawn_vertices_move_little_per_augmentation() {
    // Lattices stay grids as they grow; maps with holes still jump where a
    // closing face shows a guessed corner wrong (measured 0.27 to 0.66;
    // 0.33 to 0.66 before the last grid was repaired, and 0.74 to 1.12
    // before partial maps were searched for grid drawings).
    for (name, bound) in [
        ("lattice-8x8", 0.1),
        ("lattice-20x20", 0.1),
        ("default", 0.8),
        ("office", 0.2),
        ("holes-10x10", 0.45),
    ] {
        for algo in ["movable-epsilon", "knots-door"] {
            let shift = mean_shift(name, algo);
            println!("{name} {algo}: mean shift {shift:.4}");
            assert!(
                shift <= bound,
                "{name} {algo}: vertices move {shift:.3} per augmentation"
            );
        }
    }
}

#[test]
fn the_same_maps_give_the_same_drawing() {
    for name in ["torus-4x4", "petersen", "holes-10x10"] {
        let (_, s) = shipped().into_iter().find(|(n, _)| n == name).unwrap();
        let maps = maps(&s, "knots-door");
        let (mut a, mut b) = (MapLayout::new(), MapLayout::new());
        for rot in &maps {
            assert_eq!(a.update(rot), b.update(rot), "{name}");
        }
    }
}

#[test]
fn genus_and_crossings_see_what_the_scenarios_are() {
    for (name, want) in [
        ("torus-4x4", 1),
        ("petersen", 2),
        ("lattice-8x8", 0),
        ("self-loop", 0),
        ("parallel", 0),
    ] {
        let (rot, _) = final_layout(name, "movable-epsilon");
        assert_eq!(genus(&rot), want, "{name}");
    }
    // A square with both diagonals, drawn as a square: they cross once.
    let rot: Rotation = vec![
        vec![Some((1, 0)), Some((2, 0)), Some((3, 0))],
        vec![Some((0, 0)), Some((3, 1)), Some((2, 1))],
        vec![Some((0, 1)), Some((1, 2)), Some((3, 2))],
        vec![Some((0, 2)), Some((1, 1)), Some((2, 2))],
    ];
    let square = [(0.0, 0.0), (0.0, 1.0), (1.0, 1.0), (1.0, 0.0)];
    assert_eq!(crossings(&rot, &square), 1);
}

/// A map of genus > 0 cannot be drawn without crossings, but its vertices
/// must not merge: the torus's map once folded onto a few points, since a
/// fit of the door directions pulls its wrap-around cycles shut.
#[test]
fn non_planar_maps_keep_their_vertices_apart() {
    for (name, s) in shipped() {
        // The 20 × 20 worlds are planar and slow to lay out: full sizes only.
        if s.world.n() > 100 && !crate::size::large() {
            continue;
        }
        for algo in ["movable-epsilon", "knots-door"] {
            let maps = maps(&s, algo);
            let mut layout = MapLayout::new();
            for rot in &maps {
                layout.update(rot);
            }
            let last = maps.last().unwrap();
            if genus(last) == 0 {
                continue;
            }
            let pos = layout.positions();
            assert!(
                closest(pos) >= 0.5,
                "{name} {algo}: vertices {:.2} apart in the final map",
                closest(pos)
            );
        }
    }
}
