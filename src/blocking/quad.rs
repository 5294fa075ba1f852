//! Blocking topology: block vertices and quad sub-blocks, with typed ids and
//! no source spans. Every sub-block edge carries a division number; opposite
//! edges of a sub-block carry the same one.
//!
//! Geometry enters only through *pins*: a block vertex that lies on a
//! boundary curve (an edge mesh of the host block) at node index `i` is fixed
//! at that node; all other vertices are unknowns of the block-vertex solve.

use glam::DVec2;
use std::collections::BTreeMap;

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct VertexId(pub u32);

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct SubBlockId(pub u32);

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct CurveId(pub u32);

/// A boundary curve: the fine nodes of one host-block edge, in order.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    pub name: String,
    pub nodes: Vec<DVec2>,
    /// Shared by two blocks of a network (not on the outer boundary).
    pub interior: bool,
    /// Named by the user (`edge B[k] named "…"`): its own boundary patch;
    /// otherwise its edges go to the default patch.
    pub named: bool,
}

impl Curve {
    pub fn divisions(&self) -> u32 {
        self.nodes.len().saturating_sub(1) as u32
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct BlockVertex {
    pub name: String,
    /// (curve, node index) for every boundary curve this vertex lies on.
    pub on_curves: Vec<(CurveId, u32)>,
}

impl BlockVertex {
    pub fn is_boundary(&self) -> bool {
        !self.on_curves.is_empty()
    }
}

/// A quad sub-block. Corners counter-clockwise; `dims[0]` divisions along
/// corners 0→1 (and 3→2), `dims[1]` along 0→3 (and 1→2).
#[derive(Debug, Clone, PartialEq)]
pub struct SubBlock {
    pub name: String,
    pub corners: [VertexId; 4],
    pub dims: [u32; 2],
}

impl SubBlock {
    /// Division number of side `k` (corner k → corner k+1).
    pub fn side_divisions(&self, k: usize) -> u32 {
        self.dims[k % 2]
    }
    pub fn side(&self, k: usize) -> (VertexId, VertexId) {
        (self.corners[k % 4], self.corners[(k + 1) % 4])
    }
    pub fn elements(&self) -> u64 {
        self.dims[0] as u64 * self.dims[1] as u64
    }
}

#[derive(Debug, Clone, Default, PartialEq)]
pub struct Blocking {
    pub vertices: Vec<BlockVertex>,
    pub sub_blocks: Vec<SubBlock>,
    pub curves: Vec<Curve>,
}

/// An undirected blocking edge, keyed by its (smaller, larger) vertex ids.
pub type EdgeKey = (VertexId, VertexId);

pub fn edge_key(a: VertexId, b: VertexId) -> EdgeKey {
    if a <= b {
        (a, b)
    } else {
        (b, a)
    }
}

/// Topological inconsistencies of a blocking (template data or user input).
#[derive(Debug, Clone, PartialEq)]
pub enum TopologyError {
    /// One edge seen with two different division numbers.
    EdgeDivisions {
        edge: EdgeKey,
        first: u32,
        second: u32,
    },
    /// A sub-block side between two vertices on one curve whose index
    /// difference disagrees with the side's division number.
    CurveSpan {
        edge: EdgeKey,
        curve: CurveId,
        span: u32,
        divisions: u32,
    },
    /// A sub-block uses the same vertex twice.
    RepeatedCorner { sub_block: SubBlockId },
    /// More elements than the element cap allows (checked before any
    /// allocation).
    TooLarge { elements: u64, cap: u64 },
}

/// The largest mesh blk makes unless told otherwise (`--max-elements N`):
/// 200 million elements, about 10 GB of nodes and cells in 2D.
pub const DEFAULT_MAX_ELEMENTS: u64 = 200_000_000;

static MAX_ELEMENTS: std::sync::atomic::AtomicU64 =
    std::sync::atomic::AtomicU64::new(DEFAULT_MAX_ELEMENTS);

/// The element cap of this process.
pub fn max_elements() -> u64 {
    MAX_ELEMENTS.load(std::sync::atomic::Ordering::Relaxed)
}

/// Sets the element cap (the CLI's `--max-elements`).
pub fn set_max_elements(n: u64) {
    MAX_ELEMENTS.store(n, std::sync::atomic::Ordering::Relaxed);
}

/// `Err(TooLarge)` when `elements` exceeds the cap.
pub fn check_size(elements: u64) -> Result<(), TopologyError> {
    let cap = max_elements();
    if elements > cap {
        Err(TopologyError::TooLarge { elements, cap })
    } else {
        Ok(())
    }
}

impl Blocking {
    pub fn vertex(&self, v: VertexId) -> &BlockVertex {
        &self.vertices[v.0 as usize]
    }

    pub fn elements(&self) -> u64 {
        self.sub_blocks
            .iter()
            .map(SubBlock::elements)
            .fold(0u64, u64::saturating_add)
    }

    /// Every edge with its division number, in deterministic order.
    pub fn edges(&self) -> Result<BTreeMap<EdgeKey, u32>, TopologyError> {
        let mut edges = BTreeMap::new();
        for (i, sb) in self.sub_blocks.iter().enumerate() {
            for k in 0..4 {
                let (a, b) = sb.side(k);
                if a == b {
                    return Err(TopologyError::RepeatedCorner {
                        sub_block: SubBlockId(i as u32),
                    });
                }
                let n = sb.side_divisions(k);
                let key = edge_key(a, b);
                match edges.insert(key, n) {
                    Some(old) if old != n => {
                        return Err(TopologyError::EdgeDivisions {
                            edge: key,
                            first: old,
                            second: n,
                        })
                    }
                    _ => {}
                }
            }
        }
        Ok(edges)
    }

    /// Number of distinct blocking edges at each vertex.
    pub fn valences(&self) -> Vec<u32> {
        let mut val = vec![0u32; self.vertices.len()];
        if let Ok(edges) = self.edges() {
            for (a, b) in edges.keys() {
                val[a.0 as usize] += 1;
                val[b.0 as usize] += 1;
            }
        }
        val
    }

    /// Interior vertices whose valence is not 4: the mesh singularities.
    pub fn singular_vertices(&self) -> Vec<VertexId> {
        self.singular_valences()
            .into_iter()
            .map(|(v, _)| v)
            .collect()
    }

    /// The singular vertices with their valence: the number of elements
    /// around them in the mesh. A vertex on the outer boundary is never
    /// singular; one on a network's shared block edges only (curves marked
    /// `interior`) is inside the mesh, and counts too (the corner of an
    /// O-grid in a Cartesian network has 5) — there a sub-block of the
    /// neighbour whose side runs past the vertex puts two elements at it,
    /// which the blocking's edges do not show.
    pub fn singular_valences(&self) -> Vec<(VertexId, u32)> {
        let val = self.valences();
        let outer = |i: usize| {
            self.vertices[i].on_curves.iter().any(|(c, _)| {
                self.curves
                    .get(c.0 as usize)
                    .is_none_or(|curve| !curve.interior)
            })
        };
        let on_shared: Vec<usize> = (0..self.vertices.len())
            .filter(|&i| self.vertices[i].is_boundary() && !outer(i))
            .collect();
        let mut around = vec![0u32; self.vertices.len()];
        if !on_shared.is_empty() {
            // the shared vertices of each curve, by their node index on it
            let mut by_curve: BTreeMap<CurveId, Vec<(u32, usize)>> = BTreeMap::new();
            for &v in &on_shared {
                for &(c, i) in &self.vertices[v].on_curves {
                    by_curve.entry(c).or_default().push((i, v));
                }
            }
            for list in by_curve.values_mut() {
                list.sort_unstable();
            }
            for sb in &self.sub_blocks {
                for &c in &sb.corners {
                    around[c.0 as usize] += 1;
                }
                for k in 0..4 {
                    let (a, b) = sb.side(k);
                    let Some((curve, ia, ib)) = self.shared_curve(a, b) else {
                        continue;
                    };
                    let Some(list) = by_curve.get(&curve) else {
                        continue;
                    };
                    let (lo, hi) = (ia.min(ib), ia.max(ib));
                    let from = list.partition_point(|&(i, _)| i <= lo);
                    for &(_, v) in list[from..].iter().take_while(|&&(i, _)| i < hi) {
                        around[v] += 2;
                    }
                }
            }
        }
        (0..self.vertices.len())
            .filter_map(|i| {
                let n = if !self.vertices[i].is_boundary() {
                    val[i]
                } else if outer(i) {
                    return None;
                } else {
                    around[i]
                };
                (n != 4).then_some((VertexId(i as u32), n))
            })
            .collect()
    }

    /// The common curve of two boundary vertices, if the edge between them
    /// runs along it: returns (curve, index at a, index at b).
    pub fn shared_curve(&self, a: VertexId, b: VertexId) -> Option<(CurveId, u32, u32)> {
        let va = self.vertex(a);
        let vb = self.vertex(b);
        for &(ca, ia) in &va.on_curves {
            for &(cb, ib) in &vb.on_curves {
                if ca == cb {
                    return Some((ca, ia, ib));
                }
            }
        }
        None
    }

    /// Pinned position of a boundary vertex (its node on its first curve).
    pub fn pinned(&self, v: VertexId) -> Option<DVec2> {
        let bv = self.vertex(v);
        bv.on_curves
            .first()
            .map(|&(c, i)| self.curves[c.0 as usize].nodes[i as usize])
    }

    /// Checks that every edge along a curve spans as many curve nodes as its
    /// division number says.
    pub fn check_curve_spans(&self) -> Result<(), TopologyError> {
        for (key, n) in self.edges()? {
            if let Some((c, ia, ib)) = self.shared_curve(key.0, key.1) {
                let span = ia.abs_diff(ib);
                if span != n {
                    return Err(TopologyError::CurveSpan {
                        edge: key,
                        curve: c,
                        span,
                        divisions: n,
                    });
                }
            }
        }
        Ok(())
    }
}
