//! Internal division numbers: enumeration of every feasible internal vector
//! of a template for given external numbers, and the nearest feasible
//! external numbers when there is none.
//!
//! The external relations are sums of internal numbers (N_k = Σ n_i). The
//! search assigns internal numbers in order and propagates: an edge with one
//! unassigned number forces it, and two edges whose unassigned sets are
//! equal must have equal remainders. For the paper's templates this makes
//! an infeasible case cost O(N²) steps at most, a feasible one O(#variants).

use crate::template::{Orientation, TemplateDef};

/// What the user asked of one block edge's division number: a soft target
/// count and hard bounds (`edge B[k] count n / >= n / <= n`), for the
/// interval assignment of 2D and 3D networks.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EdgeLimit {
    pub count: Option<f64>,
    pub min: Option<u32>,
    pub max: Option<u32>,
}

/// Lower bound for every free internal number (1 for "all ≥ 1"; 0 also
/// admits the zero-division variants).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Bounds {
    pub min: u32,
}

/// Calls `visit` with every feasible full internal vector (template
/// labelling) for the template-order external numbers `ext`. `visit`
/// returns false to stop early.
pub fn enumerate(
    def: &TemplateDef,
    ext: &[u32],
    bounds: Bounds,
    visit: &mut dyn FnMut(&[u32]) -> bool,
) {
    let mut search = Search::new(def, ext, bounds);
    search.node(visit);
}

/// The same vectors as [`enumerate`], in the same order, cut into chunks
/// by the value of the first internal number the search branches on. The
/// cut depends only on the template and the numbers, never on the number
/// of threads, so a result merged from the chunks in order is the same on
/// every machine.
pub struct Chunks<'a> {
    root: Search<'a>,
    cut: Cut,
}

enum Cut {
    /// Nothing is feasible.
    Empty,
    /// Every number is forced: one vector.
    One,
    /// Number `i` takes each of `values`, a chunk each.
    On { i: usize, values: Vec<u32> },
}

impl<'a> Chunks<'a> {
    pub fn new(def: &'a TemplateDef, ext: &'a [u32], bounds: Bounds) -> Self {
        let mut root = Search::new(def, ext, bounds);
        let cut = if !root.propagate() {
            Cut::Empty
        } else {
            match root.first_unset() {
                None => Cut::One,
                Some(i) => {
                    let upper = root.upper(i);
                    let values: Vec<u32> = (bounds.min as i64..=upper).map(|v| v as u32).collect();
                    if values.is_empty() {
                        Cut::Empty
                    } else {
                        Cut::On { i, values }
                    }
                }
            }
        };
        Chunks { root, cut }
    }

    pub fn len(&self) -> usize {
        match &self.cut {
            Cut::Empty => 0,
            Cut::One => 1,
            Cut::On { values, .. } => values.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Visits chunks `range` in parallel, each with its own state from
    /// `make`; the states come back in enumeration order.
    pub fn run<S: Send>(
        &self,
        range: std::ops::Range<usize>,
        make: &(dyn Fn() -> S + Sync),
        visit: &(dyn Fn(&mut S, &[u32]) + Sync),
    ) -> Vec<S> {
        use rayon::prelude::*;
        match &self.cut {
            Cut::Empty => Vec::new(),
            Cut::One => range
                .map(|_| {
                    let mut state = make();
                    visit(&mut state, &self.root.n);
                    state
                })
                .collect(),
            Cut::On { i, values } => values[range]
                .par_iter()
                .map(|&v| {
                    let mut sub = self.root.clone();
                    sub.n[*i] = v;
                    sub.set[*i] = true;
                    let mut state = make();
                    sub.node(&mut |n| {
                        visit(&mut state, n);
                        true
                    });
                    state
                })
                .collect(),
        }
    }
}

/// The depth-first search over internal numbers, with every buffer it
/// needs allocated once (a choice visits millions of vectors).
#[derive(Clone)]
struct Search<'a> {
    edges: &'a [&'a [usize]],
    ext: &'a [u32],
    min: u32,
    n: Vec<u32>,
    set: Vec<bool>,
    /// Per external edge: its number less the assigned terms, and how many
    /// terms are unassigned (recomputed at every propagation step).
    rem: Vec<i64>,
    free: Vec<usize>,
    /// Numbers set by propagation, undone when their node is left.
    forced: Vec<usize>,
    go: bool,
}

impl<'a> Search<'a> {
    fn new(def: &'a TemplateDef, ext: &'a [u32], bounds: Bounds) -> Self {
        let np = def.params.len();
        let ne = def.external.len();
        let mut search = Search {
            edges: def.external,
            ext,
            min: bounds.min,
            n: vec![0; np],
            set: vec![false; np],
            rem: vec![0; ne],
            free: vec![0; ne],
            forced: Vec::with_capacity(np),
            go: true,
        };
        for &(i, v) in def.fixed {
            search.n[i] = v;
            search.set[i] = true;
        }
        search
    }

    fn unassigned(&self, k: usize) -> impl Iterator<Item = usize> + '_ {
        self.edges[k].iter().copied().filter(|&i| !self.set[i])
    }

    /// Sets forced values (an edge with one unassigned term) until nothing
    /// changes; false when the assigned numbers cannot be completed.
    fn propagate(&mut self) -> bool {
        let ne = self.edges.len();
        loop {
            for k in 0..ne {
                let mut assigned = 0i64;
                let mut free = 0usize;
                for &i in self.edges[k] {
                    if self.set[i] {
                        assigned += self.n[i] as i64;
                    } else {
                        free += 1;
                    }
                }
                self.rem[k] = self.ext[k] as i64 - assigned;
                self.free[k] = free;
                if self.rem[k] < free as i64 * self.min as i64 {
                    return false;
                }
            }
            for a in 0..ne {
                if self.free[a] == 0 {
                    if self.rem[a] != 0 {
                        return false;
                    }
                    continue;
                }
                for b in a + 1..ne {
                    if self.free[a] == self.free[b]
                        && self.rem[a] != self.rem[b]
                        && self.unassigned(a).eq(self.unassigned(b))
                    {
                        return false;
                    }
                }
            }
            let mut changed = false;
            for k in 0..ne {
                if self.free[k] == 1 {
                    let first = self.unassigned(k).next();
                    if let Some(i) = first {
                        self.n[i] = self.rem[k] as u32;
                        self.set[i] = true;
                        self.forced.push(i);
                        changed = true;
                    }
                }
            }
            if !changed {
                return true;
            }
        }
    }

    fn first_unset(&self) -> Option<usize> {
        (0..self.n.len()).find(|&i| !self.set[i])
    }

    /// The largest value number `i` can take with the others at least `min`.
    fn upper(&self, i: usize) -> i64 {
        let mut upper: Option<i64> = None;
        for (k, e) in self.edges.iter().enumerate() {
            if !e.contains(&i) {
                continue;
            }
            let mut assigned = 0i64;
            let mut others = 0i64;
            for &j in e.iter() {
                if self.set[j] {
                    assigned += self.n[j] as i64;
                } else if j != i {
                    others += 1;
                }
            }
            let u = self.ext[k] as i64 - assigned - others * self.min as i64;
            upper = Some(upper.map_or(u, |x| x.min(u)));
        }
        upper.unwrap_or(self.min as i64)
    }

    fn unforce(&mut self, mark: usize) {
        while self.forced.len() > mark {
            if let Some(i) = self.forced.pop() {
                self.set[i] = false;
            }
        }
    }

    fn node(&mut self, visit: &mut dyn FnMut(&[u32]) -> bool) {
        if !self.go {
            return;
        }
        let mark = self.forced.len();
        if self.propagate() {
            match self.first_unset() {
                None => {
                    if !visit(&self.n) {
                        self.go = false;
                    }
                }
                Some(i) => {
                    let upper = self.upper(i);
                    let mut v = self.min as i64;
                    while v <= upper && self.go {
                        self.n[i] = v as u32;
                        self.set[i] = true;
                        self.node(visit);
                        self.set[i] = false;
                        v += 1;
                    }
                }
            }
        }
        self.unforce(mark);
    }
}

/// Whether some internal vector fits.
pub fn feasible(def: &TemplateDef, ext: &[u32], bounds: Bounds) -> bool {
    let mut found = false;
    enumerate(def, ext, bounds, &mut |_| {
        found = true;
        false
    });
    found
}

/// All feasible vectors (template labelling).
pub fn all_variants(def: &TemplateDef, ext: &[u32], bounds: Bounds) -> Vec<Vec<u32>> {
    let mut out = Vec::new();
    enumerate(def, ext, bounds, &mut |n| {
        out.push(n.to_vec());
        true
    });
    out
}

/// The feasible block-order external numbers nearest to `block_ext` (in
/// total absolute change), for one template and orientation; all at the
/// smallest distance found, up to `max_change`.
pub fn nearest_feasible(
    def: &TemplateDef,
    orient: Orientation,
    block_ext: &[u32],
    bounds: Bounds,
    max_change: u32,
) -> Option<(u32, Vec<Vec<u32>>)> {
    if block_ext.len() != 4 {
        return None;
    }
    for dist in 1..=max_change as i64 {
        let mut found = Vec::new();
        let r = dist;
        for d0 in -r..=r {
            for d1 in -(r - d0.abs())..=(r - d0.abs()) {
                let rest = r - d0.abs() - d1.abs();
                for d2 in -rest..=rest {
                    let left = rest - d2.abs();
                    let d3s: Vec<i64> = if left == 0 {
                        vec![0]
                    } else {
                        vec![-left, left]
                    };
                    for d3 in d3s {
                        let cand = [
                            block_ext[0] as i64 + d0,
                            block_ext[1] as i64 + d1,
                            block_ext[2] as i64 + d2,
                            block_ext[3] as i64 + d3,
                        ];
                        if cand.iter().any(|&c| c < 1) {
                            continue;
                        }
                        let cand: Vec<u32> = cand.iter().map(|&c| c as u32).collect();
                        if feasible(def, &orient.from_block(&cand), bounds) {
                            found.push(cand);
                        }
                    }
                }
            }
        }
        if !found.is_empty() {
            found.sort();
            found.dedup();
            return Some((dist as u32, found));
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::template::{PAIR, PAIR_APART};

    #[test]
    fn pair_family_for_paper_numbers() {
        // N = [12, 6, 7, 11]: n0 in 1..=6, n1 in 1..=5, n2 in 1..=4
        let v = all_variants(&PAIR, &[12, 6, 7, 11], Bounds { min: 1 });
        assert_eq!(v.len(), 6 * 5 * 4);
        assert!(v.contains(&vec![4, 3, 1, 4, 3, 3]));
        for n in &v {
            assert_eq!(PAIR.external_numbers(n), [12, 6, 7, 11]);
        }
    }

    #[test]
    fn chunks_give_the_vectors_of_enumerate_in_its_order() {
        let five = crate::template::midpoint(5);
        for (def, ext, min) in [
            (&PAIR, vec![40, 18, 22, 36], 1),
            (&PAIR, vec![14, 6, 7, 13], 0),
            (&PAIR_APART, vec![12, 8, 7, 11], 1),
            (&PAIR_APART, vec![12, 8, 7, 10], 1),
            (five, vec![6, 7, 8, 6, 7], 1),
        ] {
            let bounds = Bounds { min };
            let all = all_variants(def, &ext, bounds);
            let chunks = Chunks::new(def, &ext, bounds);
            let mut got = Vec::new();
            // in uneven rounds, as a caller may take them
            let mut start = 0;
            while start < chunks.len() {
                let end = (start + 3).min(chunks.len());
                for part in chunks.run(start..end, &Vec::new, &|v: &mut Vec<Vec<u32>>, n| {
                    v.push(n.to_vec())
                }) {
                    got.extend(part);
                }
                start = end;
            }
            assert_eq!(got, all, "{} {ext:?}", def.name);
        }
    }

    #[test]
    fn pair_infeasible_when_differences_disagree() {
        assert!(!feasible(&PAIR, &[12, 6, 7, 12], Bounds { min: 1 }));
        let (d, near) = nearest_feasible(
            &PAIR,
            Orientation::default(),
            &[12, 6, 7, 12],
            Bounds { min: 1 },
            4,
        )
        .unwrap();
        assert_eq!(d, 1);
        assert!(near.contains(&vec![12, 6, 7, 11]));
        assert!(near.contains(&vec![13, 6, 7, 12]));
    }

    #[test]
    fn pair_apart_parity() {
        assert!(!feasible(&PAIR_APART, &[12, 8, 7, 10], Bounds { min: 1 }));
        assert!(feasible(&PAIR_APART, &[12, 8, 7, 11], Bounds { min: 1 }));
    }
}
