//! The analyses of one span while the chart fills it: equal analyses merged (the same
//! category and meaning, keeping the lower score) and the best cut to the beam.

use super::{Edge, Origin, merge_key};
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};
use steward_grammar::{Category, Sign, Term};

/// FNV-1a: the merge map hashes a category and a key for every analysis tried, and
/// needs no defence against crafted collisions (SipHash's cost was a tenth of a parse).
#[derive(Default)]
struct Fnv(u64);

impl Hasher for Fnv {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        let mut h = if self.0 == 0 {
            0xcbf2_9ce4_8422_2325
        } else {
            self.0
        };
        for b in bytes {
            h ^= u64::from(*b);
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
        self.0 = h;
    }
}

/// The analyses of one span while it is being filled.
pub(super) struct Cell {
    pub(super) edges: Vec<Edge>,
    seen: HashMap<(Category, String), usize, BuildHasherDefault<Fnv>>,
}

impl Cell {
    pub(super) fn new() -> Cell {
        Cell {
            edges: Vec::new(),
            seen: HashMap::default(),
        }
    }

    /// Adds an analysis, or improves the score of the equal one already there.
    pub(super) fn add(&mut self, sign: Sign<Term>, score: u32, origin: Origin) {
        let key = merge_key(&sign.semantics);
        let id = (sign.category.clone(), key.clone());
        match self.seen.get(&id) {
            Some(&i) => {
                if let Some(e) = self.edges.get_mut(i)
                    && score < e.score
                {
                    e.score = score;
                    e.origin = origin;
                }
            }
            None => {
                self.seen.insert(id, self.edges.len());
                self.edges.push(Edge {
                    sign,
                    key,
                    score,
                    origin,
                });
            }
        }
    }

    /// Keeps the best `beam` analyses, in a deterministic order.
    pub(super) fn prune(&mut self, beam: usize) {
        self.edges
            .sort_by_cached_key(|e| (e.score, e.sign.category.to_string(), e.key.clone()));
        self.edges.truncate(beam);
        self.seen = self
            .edges
            .iter()
            .enumerate()
            .map(|(i, e)| ((e.sign.category.clone(), e.key.clone()), i))
            .collect();
    }
}
