//! The simple graph under a map, the one a straight-line drawing shows: no
//! self-loops, and of parallel edges only one, the same one seen from both
//! ends (so what remains is still an embedding, planar if the map is).

use super::map::Rotation;

pub struct Shape {
    /// Each edge once, as (lower vertex, higher vertex).
    pub edges: Vec<(usize, usize)>,
    /// Whether door i of v is the edge kept for its pair of vertices.
    pub kept: Vec<Vec<bool>>,
    /// Around each vertex, its neighbours by kept doors in clockwise order.
    pub order: Vec<Vec<usize>>,
}

impl Shape {
    pub fn of(rot: &Rotation) -> Shape {
        let n = rot.len();
        let mut kept: Vec<Vec<bool>> = rot.iter().map(|d| vec![false; d.len()]).collect();
        let mut edges = Vec::new();
        for v in 0..n {
            let mut chosen: Vec<usize> = Vec::new();
            for (i, d) in rot[v].iter().enumerate() {
                if let Some((w, j)) = *d
                    && w > v
                    && !chosen.contains(&w)
                {
                    chosen.push(w);
                    kept[v][i] = true;
                    kept[w][j] = true;
                    edges.push((v, w));
                }
            }
        }
        let order: Vec<Vec<usize>> = (0..n)
            .map(|v| {
                rot[v]
                    .iter()
                    .zip(&kept[v])
                    .filter(|(_, k)| **k)
                    .map(|(d, _)| d.unwrap().0)
                    .collect()
            })
            .collect();
        Shape { edges, kept, order }
    }
}
