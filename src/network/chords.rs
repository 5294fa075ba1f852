//! Chords: classes of block edges that carry one division number. Two
//! edges are linked when two blocks share them, or when they are opposite
//! edges of a block without a template. Every link is kept, so that two
//! different numbers on one chord can be explained edge by edge.

use super::topology::Topology;
use super::{EdgeRef, Link, NetworkError};
use crate::build::{BlockSpec, Internal};
use crate::union_find::UnionFind;
use std::collections::{BTreeMap, VecDeque};

/// The chords of a network. Block edges are numbered by slots:
/// slot = `offset[block] + edge`.
pub(super) struct Chords {
    offset: Vec<usize>,
    /// The chord of every slot: the smallest slot of its class.
    chord: Vec<usize>,
    /// Every link of every slot, both ways, in the order they were made.
    adjacency: Vec<Vec<(usize, Link)>>,
    /// The number given on each slot: the block's divisions, else its
    /// template's numbers from a given `n`.
    source: Vec<Option<u32>>,
    /// Chord → (its first slot with a given number, that number).
    given: BTreeMap<usize, (usize, u32)>,
}

impl Chords {
    /// Links the edges of `specs` into chords and checks that no chord is
    /// given two different numbers.
    pub(super) fn new(specs: &[BlockSpec], topo: &Topology) -> Result<Self, NetworkError> {
        let mut offset = Vec::with_capacity(specs.len() + 1);
        offset.push(0);
        for s in specs {
            offset.push(offset.last().copied().unwrap_or(0) + s.corners.len());
        }
        let total = offset.last().copied().unwrap_or(0);
        let mut links = Links {
            classes: UnionFind::new(total),
            adjacency: vec![Vec::new(); total],
        };
        for (a, b) in topo.shared() {
            links.link(
                offset[a.block] + a.edge,
                offset[b.block] + b.edge,
                Link::Shared,
            );
        }
        for (b, s) in specs.iter().enumerate() {
            if s.refinement.is_none() && s.corners.len() == 4 {
                for e in 0..2 {
                    links.link(offset[b] + e, offset[b] + e + 2, Link::Opposite);
                }
            }
        }
        let source = sources(specs, total, &offset);
        let mut chords = Chords {
            offset,
            chord: links.classes.roots(),
            adjacency: links.adjacency,
            source,
            given: BTreeMap::new(),
        };
        chords.given = chords.given_numbers()?;
        Ok(chords)
    }

    /// How many block edges (slots) there are.
    pub(super) fn slots(&self) -> usize {
        self.chord.len()
    }

    /// The block edge of a slot.
    pub(super) fn edge(&self, slot: usize) -> EdgeRef {
        let block = self.offset.partition_point(|&o| o <= slot) - 1;
        EdgeRef {
            block,
            edge: slot - self.offset[block],
        }
    }

    /// The chord of a slot.
    pub(super) fn chord(&self, slot: usize) -> usize {
        self.chord[slot]
    }

    /// The chord of edge `edge` of block `block`.
    pub(super) fn chord_of(&self, block: usize, edge: usize) -> usize {
        self.chord[self.offset[block] + edge]
    }

    /// The number given on a slot, if any.
    pub(super) fn source(&self, slot: usize) -> Option<u32> {
        self.source[slot]
    }

    /// Chord → (its first slot with a given number, that number), in chord
    /// order.
    pub(super) fn given(&self) -> &BTreeMap<usize, (usize, u32)> {
        &self.given
    }

    /// Every chord with its edges, in chord order, the edges in slot order.
    pub(super) fn members(&self) -> BTreeMap<usize, Vec<EdgeRef>> {
        let mut members: BTreeMap<usize, Vec<EdgeRef>> = BTreeMap::new();
        for (s, &c) in self.chord.iter().enumerate() {
            members.entry(c).or_default().push(self.edge(s));
        }
        members
    }

    /// The number given to every chord, first source first; two different
    /// numbers on one chord are a conflict.
    fn given_numbers(&self) -> Result<BTreeMap<usize, (usize, u32)>, NetworkError> {
        let mut given: BTreeMap<usize, (usize, u32)> = BTreeMap::new();
        for (s, src) in self.source.iter().enumerate() {
            let Some(v) = *src else { continue };
            match given.get(&self.chord[s]) {
                None => {
                    given.insert(self.chord[s], (s, v));
                }
                Some(&(s0, v0)) if v0 != v => {
                    return Err(NetworkError::ChordConflict {
                        chain: self.chain(s0, s),
                        first: (self.edge(s0), v0),
                        second: (self.edge(s), v),
                    });
                }
                Some(_) => {}
            }
        }
        Ok(given)
    }

    /// A shortest chain of links from slot `from` to slot `to` (breadth
    /// first), each edge with how it is linked to the next one.
    fn chain(&self, from: usize, to: usize) -> Vec<(EdgeRef, Option<Link>)> {
        let mut prev: Vec<Option<(usize, Link)>> = vec![None; self.slots()];
        let mut seen = vec![false; self.slots()];
        let mut queue = VecDeque::from([from]);
        seen[from] = true;
        while let Some(x) = queue.pop_front() {
            if x == to {
                break;
            }
            for &(y, why) in &self.adjacency[x] {
                if !seen[y] {
                    seen[y] = true;
                    prev[y] = Some((x, why));
                    queue.push_back(y);
                }
            }
        }
        let mut chain = vec![(self.edge(to), None)];
        let mut cur = to;
        while let Some((p, why)) = prev[cur] {
            chain.push((self.edge(p), Some(why)));
            cur = p;
        }
        chain.reverse();
        chain
    }
}

/// The links while they are being made.
struct Links {
    classes: UnionFind,
    adjacency: Vec<Vec<(usize, Link)>>,
}

impl Links {
    fn link(&mut self, a: usize, b: usize, why: Link) {
        self.adjacency[a].push((b, why));
        self.adjacency[b].push((a, why));
        self.classes.union(a, b);
    }
}

/// The given number of every slot: a block's divisions, else the numbers of
/// its template with given internal numbers `n`.
fn sources(specs: &[BlockSpec], total: usize, offset: &[usize]) -> Vec<Option<u32>> {
    let mut source = vec![None; total];
    for (b, s) in specs.iter().enumerate() {
        let from_n = match &s.refinement {
            Some(r) => match &r.internal {
                Internal::Given(n) => Some(r.orientation.to_block(&r.template.external_numbers(n))),
                Internal::Choose { .. } => None,
            },
            None => None,
        };
        if let Some(v) = s.divisions.clone().or(from_n) {
            for (e, &x) in v.iter().enumerate() {
                source[offset[b] + e] = Some(x);
            }
        }
    }
    source
}
