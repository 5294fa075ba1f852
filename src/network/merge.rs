//! From division numbers to one blocking: one global curve per edge (shared
//! edges meshed once), each block placed on its curves, the blockings
//! merged by identifying vertices on the same curve node, then one fill.

use super::topology::Topology;
use super::{EdgeRef, Network, NetworkError};
use crate::blocking::{self, BlockVertex, Blocking, Curve, CurveId, SubBlock, VertexId};
use crate::build::{self, BlockSpec, BuildError, Built};
use crate::edge_mesh::EdgeMesh;
use crate::mesh;
use crate::quality;
use crate::union_find::UnionFind;
use glam::DVec2;
use std::collections::BTreeMap;

/// The network from its topology and every block's external numbers; the
/// fine mesh only if `with_mesh`.
pub(super) fn merged_network(
    specs: &[BlockSpec],
    topo: &Topology,
    external: Vec<Vec<u32>>,
    with_mesh: bool,
) -> Result<Network, NetworkError> {
    let curves = GlobalCurves::new(specs, topo, &external)?;
    let mut blocks = Vec::with_capacity(specs.len());
    for (b, s) in specs.iter().enumerate() {
        let mut spec = s.clone();
        spec.divisions = Some(external[b].clone());
        let built = build::build_on(&spec, Some(&curves.local(b, s)), true)
            .map_err(|error| NetworkError::Block { block: b, error })?;
        blocks.push(built);
    }
    let (blocking, positions) = merge_blockings(specs, &blocks, curves);
    // errors of the merged blocking belong to no one block: block 0
    let merged_error = |error| NetworkError::Block { block: 0, error };
    blocking
        .edges()
        .map_err(|e| merged_error(BuildError::Topology(e)))?;
    // the element cap, under `blk check` too
    blocking::check_size(blocking.elements()).map_err(|e| merged_error(BuildError::Topology(e)))?;
    let min_block_angle = quality::min_block_angle(&blocking, &positions);
    let (mesh, quality) = if with_mesh {
        let m =
            mesh::fill(&blocking, &positions).map_err(|e| merged_error(BuildError::Topology(e)))?;
        let (q, inverted) = quality::quality_and_inverted(&blocking, &positions, &m);
        if inverted > 0 {
            build::check_elements(&blocking, &m).map_err(merged_error)?;
        }
        (Some(m), Some(q))
    } else {
        (None, None)
    };
    Ok(Network {
        blocks,
        external,
        shared: topo.shared(),
        blocking,
        positions,
        min_block_angle,
        mesh,
        quality,
        assignment_gap: 0.0,
    })
}

/// One curve per topological edge, in first-appearance order.
struct GlobalCurves {
    curves: Vec<Curve>,
    /// (global curve, whether it runs against the block) of every block edge.
    edge_curve: Vec<Vec<(usize, bool)>>,
}

impl GlobalCurves {
    fn new(
        specs: &[BlockSpec],
        topo: &Topology,
        external: &[Vec<u32>],
    ) -> Result<Self, NetworkError> {
        let mut curve_of: BTreeMap<(usize, usize), usize> = BTreeMap::new();
        let mut curves = Vec::new();
        let mut edge_curve: Vec<Vec<(usize, bool)>> = specs
            .iter()
            .map(|s| vec![(0, false); s.corners.len()])
            .collect();
        for (b, ids) in topo.corner_ids.iter().enumerate() {
            let k = ids.len();
            for e in 0..k {
                let (a, c) = (ids[e], ids[(e + 1) % k]);
                let key = (a.min(c), a.max(c));
                if let Some(&g) = curve_of.get(&key) {
                    edge_curve[b][e] = (g, true);
                    continue;
                }
                let here = EdgeRef { block: b, edge: e };
                curves.push(curve(specs, &topo.edges[&key], here, external)?);
                curve_of.insert(key, curves.len() - 1);
                edge_curve[b][e] = (curves.len() - 1, false);
            }
        }
        Ok(GlobalCurves { curves, edge_curve })
    }

    /// Block `b`'s own copies of its curves, in its direction, with its
    /// edge names.
    fn local(&self, b: usize, spec: &BlockSpec) -> Vec<Curve> {
        self.edge_curve[b]
            .iter()
            .enumerate()
            .map(|(e, &(g, rev))| {
                let mut c = self.curves[g].clone();
                if rev {
                    c.nodes.reverse();
                }
                c.name = spec.edge_names[e].clone();
                c
            })
            .collect()
    }

    /// (global curve, its node index) of node `i` of block `b`'s curve `c`.
    fn global_node(&self, b: usize, c: CurveId, i: u32) -> (usize, u32) {
        let (g, rev) = self.edge_curve[b][c.0 as usize];
        let n = self.curves[g].nodes.len() as u32 - 1;
        (g, if rev { n - i } else { i })
    }
}

/// The global curve of the topological edge with block edges `list`, first
/// met as edge `here`, stored in `here`'s direction.
fn curve(
    specs: &[BlockSpec],
    list: &[(EdgeRef, bool)],
    here: EdgeRef,
    external: &[Vec<u32>],
) -> Result<Curve, NetworkError> {
    let definer = defining_edge(specs, list, external)?.unwrap_or(here);
    let ds = &specs[definer.block];
    let (p, q) = (
        ds.corners[definer.edge],
        ds.corners[(definer.edge + 1) % ds.corners.len()],
    );
    let n = external[definer.block][definer.edge];
    let mut nodes = ds.edges[definer.edge]
        .nodes(p, q, n)
        .map_err(|error| NetworkError::Block {
            block: definer.block,
            error: BuildError::EdgeMesh {
                edge: definer.edge,
                error,
            },
        })?;
    if definer.block != here.block {
        nodes.reverse();
    }
    let spec = &specs[here.block];
    let name = if list.len() == 1 {
        outer_name(spec, here.edge)
    } else {
        list.iter()
            .map(|(r, _)| {
                let s = &specs[r.block];
                format!("{}.{}", s.name, s.edge_names[r.edge])
            })
            .collect::<Vec<_>>()
            .join("=")
    };
    Ok(Curve {
        name,
        nodes,
        interior: list.len() == 2,
        named: list.len() == 1 && spec.edge_named.get(here.edge).copied().unwrap_or(false),
    })
}

/// The block edge whose edge mesh makes the curve (the one with a
/// non-default edge mesh, if any); both blocks giving one is a conflict
/// unless both give the same nodes (each walked from its own first corner),
/// and a shared edge is inside the mesh, so no boundary name can sit there.
fn defining_edge(
    specs: &[BlockSpec],
    list: &[(EdgeRef, bool)],
    external: &[Vec<u32>],
) -> Result<Option<EdgeRef>, NetworkError> {
    let custom: Vec<EdgeRef> = list
        .iter()
        .map(|(r, _)| *r)
        .filter(|r| specs[r.block].edges[r.edge] != EdgeMesh::default())
        .collect();
    let nodes = |r: EdgeRef| {
        let s = &specs[r.block];
        let (p, q) = (s.corners[r.edge], s.corners[(r.edge + 1) % s.corners.len()]);
        s.edges[r.edge]
            .nodes(p, q, external[r.block][r.edge])
            .ok()
            .map(|n| (n, (q - p).length()))
    };
    let same = |a: EdgeRef, b: EdgeRef| match (nodes(a), nodes(b)) {
        (Some((x, len)), Some((y, _))) => {
            x.len() == y.len()
                && x.iter()
                    .zip(y.iter().rev())
                    .all(|(p, q)| (*p - *q).length() <= 1e-9 * len.max(f64::MIN_POSITIVE))
        }
        _ => false,
    };
    if custom.len() == 2 && !same(custom[0], custom[1]) {
        return Err(NetworkError::EdgeMeshConflict {
            a: custom[0],
            b: custom[1],
        });
    }
    if let [(r0, _), (r1, _)] = list[..] {
        for (named, other) in [(r0, r1), (r1, r0)] {
            if specs[named.block].edge_named.get(named.edge) == Some(&true) {
                return Err(NetworkError::NamedInterior { named, other });
            }
        }
    }
    Ok(custom.first().copied())
}

/// The name of a boundary curve: the user's name, or `B.edgeK` for an
/// unnamed edge (such curves go to the default patch).
fn outer_name(spec: &BlockSpec, e: usize) -> String {
    let n = &spec.edge_names[e];
    if spec.edge_named.get(e) == Some(&true) {
        n.clone()
    } else {
        format!("{}.{n}", spec.name)
    }
}

/// One blocking of all blocks: their vertices on one node of a global curve
/// are one vertex (named and placed after the first of them), their
/// sub-blocks are kept, named `B.name`.
fn merge_blockings(
    specs: &[BlockSpec],
    blocks: &[Built],
    curves: GlobalCurves,
) -> (Blocking, Vec<DVec2>) {
    let mut classes = UnionFind::new(0);
    // (global curve, node index) → the first vertex there
    let mut on_node: BTreeMap<(usize, u32), usize> = BTreeMap::new();
    let mut first_name: Vec<String> = Vec::new();
    let mut first_pos: Vec<DVec2> = Vec::new();
    let mut local_ids: Vec<Vec<usize>> = Vec::with_capacity(blocks.len());
    for (b, built) in blocks.iter().enumerate() {
        let mut ids = Vec::with_capacity(built.blocking.vertices.len());
        for (v, bv) in built.blocking.vertices.iter().enumerate() {
            let id = classes.push();
            first_name.push(format!("{}.{}", specs[b].name, bv.name));
            first_pos.push(built.positions[v]);
            for &(c, i) in &bv.on_curves {
                let node = curves.global_node(b, c, i);
                match on_node.get(&node) {
                    Some(&other) => classes.union(id, other),
                    None => {
                        on_node.insert(node, id);
                    }
                }
            }
            ids.push(id);
        }
        local_ids.push(ids);
    }
    // merged vertices numbered in order of their first member
    let mut compact = vec![usize::MAX; classes.len()];
    let mut vertices: Vec<BlockVertex> = Vec::new();
    let mut positions: Vec<DVec2> = Vec::new();
    for (id, r) in classes.roots().into_iter().enumerate() {
        if compact[r] == usize::MAX {
            compact[r] = vertices.len();
            vertices.push(BlockVertex {
                name: first_name[r].clone(),
                on_curves: vec![],
            });
            positions.push(first_pos[r]);
        }
        compact[id] = compact[r];
    }
    for (&(g, gi), &id) in &on_node {
        let entry = (CurveId(g as u32), gi);
        let on_curves = &mut vertices[compact[id]].on_curves;
        if !on_curves.contains(&entry) {
            on_curves.push(entry);
        }
    }
    for v in &mut vertices {
        v.on_curves.sort();
    }
    let mut sub_blocks = Vec::new();
    for (b, built) in blocks.iter().enumerate() {
        for sb in &built.blocking.sub_blocks {
            sub_blocks.push(SubBlock {
                name: format!("{}.{}", specs[b].name, sb.name),
                corners: sb
                    .corners
                    .map(|c| VertexId(compact[local_ids[b][c.0 as usize]] as u32)),
                dims: sb.dims,
            });
        }
    }
    let blocking = Blocking {
        vertices,
        sub_blocks,
        curves: curves.curves,
    };
    (blocking, positions)
}
