//! A parsed blockMeshDict → the text of a `.blk` script (docs/import.md):
//! named points for the vertices (scaled), a `hex` block per block with
//! its divisions, each distinct edge mesh once (gradings in VTK edge
//! order and direction, arcs), a `face … named` per patch face, the
//! default patch, one `network(…)` and a `write` of `constant/polyMesh`.

use super::dict::{Entry, Files, Kind, Loc, Node};
use crate::codes;
use crate::diag::Diagnostic;
use crate::edge_mesh::sections::{normalise, parameters, Section};
use std::collections::{BTreeMap, HashMap};
use std::fmt::Write as _;

/// VTK edge k joins these corners.
pub const VTK_EDGES: [(usize, usize); 12] = [
    (0, 1),
    (1, 2),
    (2, 3),
    (3, 0),
    (4, 5),
    (5, 6),
    (6, 7),
    (7, 4),
    (0, 4),
    (1, 5),
    (2, 6),
    (3, 7),
];

/// blockMesh's edge i (edgeGrading order) is VTK edge `.0`, run backwards
/// when `.1`.
pub const BLOCKMESH_EDGES: [(usize, bool); 12] = [
    (0, false),
    (2, true),
    (6, true),
    (4, false),
    (3, true),
    (1, false),
    (5, false),
    (7, true),
    (8, false),
    (9, false),
    (10, false),
    (11, false),
];

/// blk face f (0 x-min … 5 z-max) has these corners.
pub const FACES: [[usize; 4]; 6] = [
    [0, 4, 7, 3],
    [1, 2, 6, 5],
    [0, 1, 5, 4],
    [3, 7, 6, 2],
    [0, 3, 2, 1],
    [4, 5, 6, 7],
];

/// The direction (0 x, 1 y, 2 z) of VTK edge k.
fn direction(k: usize) -> usize {
    match k {
        0 | 2 | 4 | 6 => 0,
        1 | 3 | 5 | 7 => 1,
        _ => 2,
    }
}

struct Block {
    corners: [usize; 8],
    n: [usize; 3],
    /// blockMesh's 12 edge gradings (edgeGrading order, +local direction)
    grading: Vec<Vec<Section>>,
    loc: Loc,
}

/// A curved edge of the dict, from vertex `a` to vertex `b`.
struct Arc {
    a: usize,
    b: usize,
    curve: Curve,
    loc: Loc,
    used: bool,
}

/// An arc through a point, or a curve through points from `a` to `b`
/// (blk's builtin for it, scaled points).
enum Curve {
    Through([f64; 3]),
    Path(&'static str, Vec<[f64; 3]>),
}

struct Patch {
    name: String,
    kind: String,
    partner: Option<String>,
    faces: Vec<([usize; 4], Loc)>,
}

/// What the translation made: the script, and warnings (things blk drops
/// that do not change the mesh).
pub struct Output {
    pub script: String,
    pub warnings: Vec<Diagnostic>,
}

struct Tr<'a> {
    files: &'a Files,
    errors: Vec<Diagnostic>,
    warnings: Vec<Diagnostic>,
}

type R<T> = Result<T, ()>;

impl Tr<'_> {
    fn err(&mut self, code: &'static str, loc: Loc, msg: String, label: &str, help: &str) {
        let d = self
            .files
            .label(Diagnostic::error(code, msg), loc, label)
            .help(help.to_string());
        self.errors.push(d);
    }

    fn unsupported(&mut self, loc: Loc, feature: &str, help: &str) {
        let line = self.files.root_line(loc);
        self.err(
            codes::IMPORT_UNSUPPORTED,
            loc,
            format!("{feature} (dict line {line}) has no blk equivalent"),
            "not expressible in blk",
            help,
        );
    }

    fn entry_err(&mut self, loc: Loc, msg: String, label: &str, help: &str) {
        self.err(codes::IMPORT_ENTRY, loc, msg, label, help);
    }

    fn num(&mut self, n: &Node, what: &str) -> R<f64> {
        match n.kind {
            Kind::Num(x) => Ok(x),
            _ => {
                self.entry_err(
                    n.loc,
                    format!("expected a number for {what}"),
                    "not a number",
                    "write a plain number (or $var, #eval{ … })",
                );
                Err(())
            }
        }
    }

    fn count(&mut self, n: &Node, what: &str) -> R<usize> {
        let x = self.num(n, what)?;
        if x >= 0.0 && x.fract() == 0.0 && x < 1e9 {
            Ok(x as usize)
        } else {
            self.entry_err(
                n.loc,
                format!("{what} must be a whole number ≥ 0, not {x}"),
                "not a count",
                "write a whole number",
            );
            Err(())
        }
    }

    fn point(&mut self, n: &Node, what: &str) -> R<[f64; 3]> {
        if let Kind::List(items) = &n.kind {
            if items.len() == 3 {
                let x = self.num(&items[0], what)?;
                let y = self.num(&items[1], what)?;
                let z = self.num(&items[2], what)?;
                return Ok([x, y, z]);
            }
        }
        self.entry_err(
            n.loc,
            format!("expected a point (x y z) for {what}"),
            "not a point",
            "write three numbers in parentheses",
        );
        Err(())
    }

    /// The list of an entry `key ( … );` or `key N ( … );`.
    fn list<'n>(&mut self, e: &'n Entry) -> R<&'n [Node]> {
        match e.value.as_slice() {
            [Node {
                kind: Kind::List(items),
                ..
            }] => Ok(items),
            [Node {
                kind: Kind::Num(_), ..
            }, Node {
                kind: Kind::List(items),
                ..
            }] => Ok(items),
            // `key ( … )` with its `;` missing runs on to the next `;`:
            // OpenFOAM reads the list and ignores the rest, and so do we
            [Node {
                kind: Kind::List(items),
                ..
            }, rest @ ..] => {
                let d = self
                    .files
                    .label(
                        Diagnostic::warning(
                            codes::IMPORT_SYNTAX,
                            format!("`{}` ( … ) has no `;`: everything after it up to the next `;` ({} more values) is part of this entry and ignored, as blockMesh ignores it", e.key, rest.len()),
                        ),
                        rest[0].loc,
                        "ignored",
                    )
                    .help(format!("end the `{}` list with `);`", e.key));
                self.warnings.push(d);
                Ok(items)
            }
            _ => {
                self.entry_err(
                    e.key_loc,
                    format!("`{}` must be a list `( … )`", e.key),
                    "expected a list",
                    "write `key ( … );`",
                );
                Err(())
            }
        }
    }

    fn list_node<'n>(&mut self, n: &'n Node, what: &str) -> R<&'n [Node]> {
        match &n.kind {
            Kind::List(items) => Ok(items),
            _ => {
                self.entry_err(
                    n.loc,
                    format!("expected a list `( … )` for {what}"),
                    "not a list",
                    "write the values in parentheses",
                );
                Err(())
            }
        }
    }
}

fn find<'a>(entries: &'a [Entry], key: &str) -> Option<&'a Entry> {
    entries.iter().rev().find(|e| e.key == key)
}

/// Numbers as blk reads them: shortest round trip, `-` as unary minus.
fn num(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    format!("{x}")
}

/// The midpoint of the arc blockMesh makes from `a` to `b` "through" `m`
/// when `m` is not on it: blockMesh takes the circle through the three
/// points and sweeps from `a` towards the side `m` lies on (the angle of
/// `b` from `a`, or 360° minus it when `m` and `b` lie on different sides
/// of the line through the centre and `a`), which misses `m` when `m` is
/// beyond `b`. `None` when `m` is on that arc (blk's arc through `m` is
/// the same).
fn blockmesh_arc_midpoint(a: [f64; 3], m: [f64; 3], b: [f64; 3]) -> Option<[f64; 3]> {
    use glam::DVec3;
    let (a, m, b) = (DVec3::from(a), DVec3::from(m), DVec3::from(b));
    let arc = crate::edge_mesh::arc3::Arc3::through(a, m, b)?;
    let c = arc.centre;
    let (r1, r2, r3) = (a - c, m - c, b - c);
    let mut ang = r1.angle_between(r3);
    let side = r1.cross(r2).dot(r1.cross(r3));
    if side < 0.0 {
        ang = std::f64::consts::TAU - ang;
    }
    // blk's arc through m sweeps arc.sweep; the same arc when the sizes agree
    if (ang - arc.sweep.abs()).abs() <= 1e-9 {
        return None;
    }
    let axis = if side < 0.0 {
        r3.cross(r1)
    } else {
        r1.cross(r3)
    };
    let axis = if axis.length() > 1e-12 * r1.length_squared() {
        axis.normalize()
    } else {
        r1.cross(r2).normalize()
    };
    let half = 0.5 * ang;
    let mid = c + half.cos() * r1 + half.sin() * axis.cross(r1);
    Some(mid.to_array())
}

fn point(p: [f64; 3]) -> String {
    format!("({}, {}, {})", num(p[0]), num(p[1]), num(p[2]))
}

pub fn translate(
    files: &Files,
    entries: &[Entry],
    dict_name: &str,
) -> Result<Output, Vec<Diagnostic>> {
    let mut t = Tr {
        files,
        errors: vec![],
        warnings: vec![],
    };
    let r = translate_inner(&mut t, entries, dict_name);
    match r {
        Ok(script) if t.errors.is_empty() => Ok(Output {
            script,
            warnings: t.warnings,
        }),
        _ => {
            if t.errors.is_empty() {
                t.errors.push(Diagnostic::error(
                    codes::IMPORT_ENTRY,
                    "the dict cannot be imported",
                ));
            }
            Err(t.errors)
        }
    }
}

fn translate_inner(t: &mut Tr, entries: &[Entry], dict_name: &str) -> R<String> {
    // ---- refused features at the top level
    for e in entries {
        let nonempty = match e.value.as_slice() {
            [] => false,
            [Node {
                kind: Kind::List(items),
                ..
            }] => !items.is_empty(),
            [Node {
                kind: Kind::Dict(items),
                ..
            }] => !items.is_empty(),
            [Node {
                kind: Kind::Num(_), ..
            }, Node {
                kind: Kind::List(items),
                ..
            }] => !items.is_empty(),
            _ => true,
        };
        match e.key.as_str() {
            "mergePatchPairs" if nonempty => t.unsupported(
                e.key_loc,
                "`mergePatchPairs` with pairs",
                "blk joins blocks only where they share whole faces by their corners; make the blocks meet face to face",
            ),
            "faces" if nonempty => t.unsupported(
                e.key_loc,
                "`faces` (projection of block faces onto geometry)",
                "blk has no projection onto surfaces; remove the projection",
            ),
            "geometry" if nonempty => t.unsupported(
                e.key_loc,
                "`geometry` (surfaces to project onto)",
                "blk has no projection onto surfaces; remove the geometry and what projects onto it",
            ),
            _ => {}
        }
    }

    // ---- scale
    let mut scale = 1.0;
    let mut scale_note = String::new();
    for key in ["convertToMeters", "scale"] {
        if let Some(e) = find(entries, key) {
            match e.value.as_slice() {
                [n] => {
                    scale = t.num(n, key)?;
                    if scale != 1.0 {
                        scale_note = format!(" ({key} {} applied to the coordinates)", num(scale));
                    }
                }
                _ => {
                    t.entry_err(
                        e.key_loc,
                        format!("`{key}` must be one number"),
                        "expected a number",
                        "write e.g. `scale 0.001;`",
                    );
                    return Err(());
                }
            }
            if !(scale.is_finite() && scale > 0.0) {
                t.entry_err(
                    e.key_loc,
                    format!("`{key}` must be positive"),
                    "not a positive number",
                    "write e.g. `scale 0.001;`",
                );
                return Err(());
            }
        }
    }

    // ---- vertices
    let Some(ve) = find(entries, "vertices") else {
        t.errors.push(
            Diagnostic::error(codes::IMPORT_ENTRY, "the dict has no `vertices` list")
                .help("a blockMeshDict needs `vertices ( … );` and `blocks ( … );`"),
        );
        return Err(());
    };
    let items = t.list(ve)?;
    let mut vertices: Vec<([f64; 3], Loc)> = vec![];
    for n in items {
        match &n.kind {
            Kind::List(_) => {
                let p = t.point(n, "a vertex")?;
                vertices.push(([p[0] * scale, p[1] * scale, p[2] * scale], n.loc));
            }
            Kind::Word(w) if w == "project" || w == "projectVertex" => {
                t.unsupported(
                    n.loc,
                    "`project` (a vertex projected onto geometry)",
                    "blk has no projection; give the vertex's projected position",
                );
                return Err(());
            }
            _ => {
                t.entry_err(
                    n.loc,
                    "expected a vertex (x y z)".into(),
                    "not a vertex",
                    "write `(x y z)`",
                );
                return Err(());
            }
        }
    }

    // ---- blocks
    let Some(be) = find(entries, "blocks") else {
        t.errors.push(
            Diagnostic::error(codes::IMPORT_ENTRY, "the dict has no `blocks` list")
                .help("a blockMeshDict needs `vertices ( … );` and `blocks ( … );`"),
        );
        return Err(());
    };
    let items = t.list(be)?;
    let mut blocks: Vec<Block> = vec![];
    let mut i = 0;
    while i < items.len() {
        let head = &items[i];
        match &head.kind {
            Kind::Word(w) if w == "hex" => {}
            _ => {
                t.entry_err(
                    head.loc,
                    "expected `hex (…) (nx ny nz) simpleGrading (…)`".into(),
                    "not a block",
                    "blockMesh's only block shape is `hex`",
                );
                return Err(());
            }
        }
        i += 1;
        let Some(cn) = items.get(i) else {
            t.entry_err(
                head.loc,
                "`hex` without its 8 vertices".into(),
                "incomplete block",
                "write `hex (0 1 2 3 4 5 6 7) (nx ny nz) simpleGrading (1 1 1)`",
            );
            return Err(());
        };
        let cl = t.list_node(cn, "the block's vertices")?;
        if cl.len() != 8 {
            t.entry_err(
                cn.loc,
                format!("a hex has 8 vertices, not {}", cl.len()),
                "wrong count",
                "list the 8 vertex numbers in blockMesh's order",
            );
            return Err(());
        }
        let mut corners = [0usize; 8];
        for (c, n) in corners.iter_mut().zip(cl) {
            *c = t.count(n, "a vertex number")?;
            if *c >= vertices.len() {
                t.entry_err(
                    n.loc,
                    format!("vertex {c} does not exist (there are {})", vertices.len()),
                    "no such vertex",
                    "vertices are numbered from 0 in the order of `vertices`",
                );
                return Err(());
            }
        }
        i += 1;
        // optional zone name
        if let Some(Node {
            kind: Kind::Word(zone),
            loc,
        }) = items.get(i)
        {
            if zone != "simpleGrading" && zone != "edgeGrading" && zone != "hex" {
                let d = t
                    .files
                    .label(
                        Diagnostic::warning(codes::IMPORT_UNSUPPORTED, format!("the cell zone `{zone}` is dropped: blk has no cell zones")),
                        *loc,
                        "cell zone",
                    )
                    .help("the mesh is the same; add the zone afterwards (e.g. topoSet) if a solver needs it");
                t.warnings.push(d);
                i += 1;
            }
        }
        let Some(dn) = items.get(i) else {
            t.entry_err(
                head.loc,
                "the block has no divisions (nx ny nz)".into(),
                "incomplete block",
                "write `(nx ny nz)` after the vertices",
            );
            return Err(());
        };
        let dl = t.list_node(dn, "the divisions")?;
        if dl.len() != 3 {
            t.entry_err(
                dn.loc,
                format!("divisions are 3 numbers (nx ny nz), not {}", dl.len()),
                "wrong count",
                "write `(nx ny nz)`",
            );
            return Err(());
        }
        let mut n = [0usize; 3];
        for (d, node) in n.iter_mut().zip(dl) {
            *d = t.count(node, "a division number")?;
            if *d == 0 {
                t.entry_err(
                    node.loc,
                    "a division number must be at least 1".into(),
                    "zero cells",
                    "give every direction one cell or more",
                );
                return Err(());
            }
        }
        i += 1;
        let mut grading = vec![
            vec![Section {
                length: 1.0,
                cells: 1.0,
                ratio: 1.0
            }];
            12
        ];
        if let Some(Node {
            kind: Kind::Word(g),
            loc,
        }) = items.get(i)
        {
            let g = g.clone();
            let gloc = *loc;
            i += 1;
            let Some(gn) = items.get(i) else {
                t.entry_err(
                    gloc,
                    format!("`{g}` without its values"),
                    "incomplete grading",
                    "write `simpleGrading (1 1 1)`",
                );
                return Err(());
            };
            let gl = t.list_node(gn, "the grading")?;
            let want = match g.as_str() {
                "simpleGrading" => 3,
                "edgeGrading" => 12,
                _ => {
                    t.entry_err(
                        gloc,
                        format!("unknown grading `{g}`"),
                        "not a grading",
                        "use simpleGrading (3 values) or edgeGrading (12 values)",
                    );
                    return Err(());
                }
            };
            if gl.len() != want {
                t.entry_err(
                    gn.loc,
                    format!("`{g}` takes {want} values, not {}", gl.len()),
                    "wrong count",
                    "simpleGrading (gx gy gz); edgeGrading: 4 x edges, 4 y edges, 4 z edges",
                );
                return Err(());
            }
            let mut each = vec![];
            for node in gl {
                each.push(sections(t, node)?);
            }
            for (e, g) in grading.iter_mut().enumerate() {
                *g = if want == 3 {
                    each[e / 4].clone()
                } else {
                    each[e].clone()
                };
            }
            i += 1;
        }
        // collapsed and zero-size blocks
        let mut distinct = corners.to_vec();
        distinct.sort_unstable();
        distinct.dedup();
        if distinct.len() < 8 {
            t.unsupported(
                cn.loc,
                "a hex with a repeated vertex (collapsed to a prism or wedge)",
                "blk's blocks are whole hexes; split the region into hexes",
            );
            return Err(());
        }
        blocks.push(Block {
            corners,
            n,
            grading,
            loc: Loc {
                file: head.loc.file,
                span: head.loc.span.join(cn.loc.span),
            },
        });
    }
    if blocks.is_empty() {
        t.entry_err(
            be.key_loc,
            "the dict has no blocks".into(),
            "empty",
            "add `hex (…) (nx ny nz) simpleGrading (1 1 1)`",
        );
        return Err(());
    }
    // vertices that coincide (blockMesh keeps them apart, blk would join them)
    let mut used: Vec<usize> = blocks.iter().flat_map(|b| b.corners).collect();
    used.sort_unstable();
    used.dedup();
    for (a_i, &a) in used.iter().enumerate() {
        for &b in &used[a_i + 1..] {
            if vertices[a].0 == vertices[b].0 {
                t.unsupported(vertices[b].1, &format!("vertices {a} and {b} at the same point (a collapsed block, or a baffle blockMesh keeps apart)"), "blk joins blocks by coincident corners: use one vertex, or separate the blocks");
                return Err(());
            }
        }
    }

    // ---- edges
    let mut arcs: Vec<Arc> = vec![];
    if let Some(ee) = find(entries, "edges") {
        let items = t.list(ee)?;
        let mut i = 0;
        while i < items.len() {
            let head = &items[i];
            let Kind::Word(kind) = &head.kind else {
                t.entry_err(
                    head.loc,
                    "expected an edge (`arc a b (x y z)`)".into(),
                    "not an edge",
                    "write `arc a b (x y z)`",
                );
                return Err(());
            };
            let (Some(an), Some(bn)) = (items.get(i + 1), items.get(i + 2)) else {
                t.entry_err(
                    head.loc,
                    format!("`{kind}` needs two vertex numbers"),
                    "incomplete edge",
                    "write `arc a b (x y z)`",
                );
                return Err(());
            };
            match kind.as_str() {
                "arc" => {}
                "line" => {
                    i += 3;
                    continue;
                }
                "polyLine" | "spline" | "BSpline" => {}
                "simpleSpline" | "polySpline" | "lineEdge" => {
                    t.unsupported(head.loc, &format!("a `{kind}` edge"), "OpenFOAM v1912's blockMesh has polyLine, spline and BSpline edges; write the curve as one of them");
                    return Err(());
                }
                "project" | "projectCurve" => {
                    t.unsupported(
                        head.loc,
                        &format!("a `{kind}` edge (projection onto geometry)"),
                        "blk has no projection; use an arc through a point on the surface",
                    );
                    return Err(());
                }
                _ => {
                    t.entry_err(
                        head.loc,
                        format!("unknown edge type `{kind}`"),
                        "not an edge type",
                        "blockMesh's edges: arc, line, polyLine, spline, BSpline, project",
                    );
                    return Err(());
                }
            }
            let a = t.count(an, "a vertex number")?;
            let b = t.count(bn, "a vertex number")?;
            for (v, node) in [(a, an), (b, bn)] {
                if v >= vertices.len() {
                    t.entry_err(
                        node.loc,
                        format!("vertex {v} does not exist (there are {})", vertices.len()),
                        "no such vertex",
                        "vertices are numbered from 0",
                    );
                    return Err(());
                }
            }
            let builtin = match kind.as_str() {
                "polyLine" => Some("polyline"),
                "spline" => Some("foam_spline"),
                "BSpline" => Some("foam_bspline"),
                _ => None,
            };
            match (builtin, items.get(i + 3)) {
                (
                    None,
                    Some(Node {
                        kind: Kind::Word(w),
                        loc,
                    }),
                ) if w == "origin" => {
                    t.unsupported(*loc, "`arc … origin …` (an arc by its centre)", "OpenFOAM v1912's blockMesh does not read this form either; give a point on the arc: `arc a b (x y z)`");
                    return Err(());
                }
                (Some(word), Some(pn)) => {
                    let Kind::List(list) = &pn.kind else {
                        t.entry_err(
                            pn.loc,
                            format!("`{kind} a b` needs a list of points ((x y z) …)"),
                            "not a list of points",
                            &format!("write `{kind} a b ((x y z) (x y z))`"),
                        );
                        return Err(());
                    };
                    let mut pts = Vec::with_capacity(list.len());
                    for q in list {
                        let p = t.point(q, "a point of the curve")?;
                        pts.push([p[0] * scale, p[1] * scale, p[2] * scale]);
                    }
                    arcs.push(Arc {
                        a,
                        b,
                        curve: Curve::Path(word, pts),
                        loc: Loc {
                            file: head.loc.file,
                            span: head.loc.span.join(pn.loc.span),
                        },
                        used: false,
                    });
                }
                (None, Some(pn)) => {
                    let p = t.point(pn, "the arc's point")?;
                    arcs.push(Arc {
                        a,
                        b,
                        curve: Curve::Through([p[0] * scale, p[1] * scale, p[2] * scale]),
                        loc: Loc {
                            file: head.loc.file,
                            span: head.loc.span.join(pn.loc.span),
                        },
                        used: false,
                    });
                }
                (_, None) => {
                    t.entry_err(
                        head.loc,
                        format!("`{kind} a b` needs its point(s)"),
                        "incomplete edge",
                        "write `arc a b (x y z)` or `polyLine a b ((x y z) …)`",
                    );
                    return Err(());
                }
            }
            i += 4;
        }
    }

    // ---- patches
    let mut patches: Vec<Patch> = vec![];
    let mut patch_loc: Vec<Loc> = vec![];
    if let Some(e) = find(entries, "boundary") {
        let items = t.list(e)?;
        let mut i = 0;
        while i < items.len() {
            let (name, nloc) = match &items[i].kind {
                Kind::Word(w) | Kind::Str(w) => (w.clone(), items[i].loc),
                _ => {
                    t.entry_err(
                        items[i].loc,
                        "expected a patch `name { type …; faces (…); }`".into(),
                        "not a patch",
                        "write `name { type wall; faces ( (0 4 7 3) ); }`",
                    );
                    return Err(());
                }
            };
            let Some(Node {
                kind: Kind::Dict(body),
                ..
            }) = items.get(i + 1)
            else {
                t.entry_err(
                    nloc,
                    format!("the patch `{name}` needs a dictionary `{{ type …; faces (…); }}`"),
                    "no dictionary",
                    "write `name { type wall; faces ( (0 4 7 3) ); }`",
                );
                return Err(());
            };
            let kind = match find(body, "type").map(|e| e.value.as_slice()) {
                Some(
                    [Node {
                        kind: Kind::Word(w),
                        ..
                    }],
                ) => w.clone(),
                _ => {
                    t.entry_err(
                        nloc,
                        format!("the patch `{name}` has no `type`"),
                        "no type",
                        "add `type patch;` (or wall, symmetryPlane, empty, cyclic …)",
                    );
                    return Err(());
                }
            };
            let partner = match find(body, "neighbourPatch").map(|e| e.value.as_slice()) {
                Some(
                    [Node {
                        kind: Kind::Word(w),
                        ..
                    }],
                ) => Some(w.clone()),
                // a mapped patch carries its entries where a cyclic names
                // its partner
                _ if kind == "mappedPatch" || kind == "mappedWall" => Some(mapped_text(body)),
                _ => None,
            };
            if let Some(tr) = find(body, "transform") {
                if !matches!(tr.value.as_slice(), [Node { kind: Kind::Word(w), .. }] if w == "translational" || w == "none" || w == "unknown")
                {
                    t.unsupported(
                        tr.key_loc,
                        "a cyclic `transform` other than translational",
                        "blk matches cyclic faces by translation only",
                    );
                }
            }
            let faces = match find(body, "faces") {
                Some(fe) => faces(t, fe)?,
                None => vec![],
            };
            patches.push(Patch {
                name,
                kind,
                partner,
                faces,
            });
            patch_loc.push(nloc);
            i += 2;
        }
    } else if let Some(e) = find(entries, "patches") {
        // the old form: `patches ( type name ( faces ) … );`
        let items = t.list(e)?;
        let mut i = 0;
        while i < items.len() {
            let (
                Some(Node {
                    kind: Kind::Word(kind),
                    ..
                }),
                Some(Node {
                    kind: Kind::Word(name),
                    loc,
                }),
                Some(fl),
            ) = (items.get(i), items.get(i + 1), items.get(i + 2))
            else {
                t.entry_err(
                    items[i].loc,
                    "expected `type name ( faces )` in `patches`".into(),
                    "not a patch",
                    "write `wall movingWall ( (3 7 6 2) )`",
                );
                return Err(());
            };
            let fake = Entry {
                key: "faces".into(),
                key_loc: fl.loc,
                value: vec![fl.clone()],
            };
            let faces = faces(t, &fake)?;
            patches.push(Patch {
                name: name.clone(),
                kind: kind.clone(),
                partner: None,
                faces,
            });
            patch_loc.push(*loc);
            i += 3;
        }
    }
    let (mut default_name, mut default_type) = ("defaultFaces".to_string(), "empty".to_string());
    let mut default_loc = None;
    if let Some(e) = find(entries, "defaultPatch") {
        default_loc = Some(e.key_loc);
        if let [Node {
            kind: Kind::Dict(body),
            ..
        }] = e.value.as_slice()
        {
            if let Some(
                [Node {
                    kind: Kind::Word(w),
                    ..
                }],
            ) = find(body, "name").map(|e| e.value.as_slice())
            {
                default_name = w.clone();
            }
            if let Some(
                [Node {
                    kind: Kind::Word(w),
                    ..
                }],
            ) = find(body, "type").map(|e| e.value.as_slice())
            {
                default_type = w.clone();
            }
        }
    }
    // a listed patch with the default patch's name and no faces takes the
    // unlisted faces with its own type (what blockMesh does: TJunction's
    // `defaultFaces { type wall; faces (); }`)
    if let Some(i) = patches
        .iter()
        .position(|p| p.name == default_name && p.faces.is_empty())
    {
        default_type = patches[i].kind.clone();
        default_loc = Some(patch_loc[i]);
        patches.remove(i);
        patch_loc.remove(i);
    }
    for (p, loc) in patches.iter().zip(&patch_loc) {
        check_patch(t, &p.name, &p.kind, p.partner.as_deref(), *loc);
    }
    if let Some(loc) = default_loc {
        check_patch(t, &default_name, &default_type, None, loc);
    }
    if !t.errors.is_empty() {
        return Err(());
    }

    // ---- the script
    let mut s = String::new();
    let _ = writeln!(s, "# imported by `blk import` from {dict_name}{scale_note}");
    let _ = writeln!(
        s,
        "# blocks: hex(…) in blockMesh's vertex order; edges in VTK order (docs/import.md)"
    );
    for (k, (p, _)) in vertices.iter().enumerate() {
        let _ = writeln!(s, "let v{k} = {}", point(*p));
    }
    // each distinct edge mesh once: key = the vertex pair, low first
    let mut edge_seen: HashMap<(usize, usize), (usize, Vec<f64>)> = HashMap::new();
    for (bi, b) in blocks.iter().enumerate() {
        let line = t.files.root_line(b.loc);
        let names: Vec<String> = b.corners.iter().map(|c| format!("v{c}")).collect();
        let _ = writeln!(
            s,
            "block B{bi} = hex({}) divisions [{}, {}, {}]   # dict line {line}",
            names.join(", "),
            b.n[0],
            b.n[1],
            b.n[2]
        );
        // the VTK-direction parameters of each of the 12 edges
        let mut vtk: Vec<Option<(Vec<f64>, Option<f64>)>> = vec![None; 12];
        for (bm, &(k, back)) in BLOCKMESH_EDGES.iter().enumerate() {
            let n = b.n[direction(k)];
            let secs = normalise(&b.grading[bm]);
            let mut x = parameters(&secs, n);
            let mut ratio = if secs.len() == 1 {
                Some(secs[0].ratio)
            } else {
                None
            };
            if back {
                x = x.iter().rev().map(|v| 1.0 - v).collect();
                ratio = ratio.map(|r| 1.0 / r);
            }
            vtk[k] = Some((x, ratio));
        }
        for (k, slot) in vtk.into_iter().enumerate() {
            let Some((x, ratio)) = slot else { continue };
            let (ca, cb) = VTK_EDGES[k];
            let (a, bv) = (b.corners[ca], b.corners[cb]);
            let key = (a.min(bv), a.max(bv));
            let canonical: Vec<f64> = if a < bv {
                x.clone()
            } else {
                x.iter().rev().map(|v| 1.0 - v).collect()
            };
            if let Some((other, theirs)) = edge_seen.get(&key) {
                let same = theirs.len() == canonical.len()
                    && theirs
                        .iter()
                        .zip(&canonical)
                        .all(|(p, q)| (p - q).abs() <= 1e-12);
                if !same {
                    let d = t.files.label(
                        Diagnostic::error(
                            codes::IMPORT_EDGE_CONFLICT,
                            format!(
                                "blocks {other} and {bi} (dict line {line}) share the edge v{}–v{} but mesh it differently ({})",
                                key.0,
                                key.1,
                                if theirs.len() == canonical.len() {
                                    format!("{} cells on both, graded differently", theirs.len() - 1)
                                } else {
                                    format!("{} and {} cells", theirs.len() - 1, canonical.len() - 1)
                                }
                            ),
                        ),
                        b.loc,
                        "this block",
                    );
                    let d = t.files.label(d, blocks[*other].loc, "the other block").help(
                        "blockMesh needs the same cells on both sides of a shared edge too; make the divisions and gradings agree",
                    );
                    t.errors.push(d);
                }
                continue;
            }
            edge_seen.insert(key, (bi, canonical));
            let uniform = x
                .iter()
                .enumerate()
                .all(|(i, v)| (v - i as f64 / (x.len() - 1) as f64).abs() <= 1e-15);
            let arc = arcs
                .iter_mut()
                .find(|r| (r.a, r.b) == key || (r.b, r.a) == key);
            // the curve's text, its points in blk's edge direction (a → bv)
            let shape = arc.map(|r| {
                r.used = true;
                match &r.curve {
                    Curve::Through(p) => {
                        let (pa, pb) = (vertices[a].0, vertices[bv].0);
                        match blockmesh_arc_midpoint(pa, *p, pb) {
                            Some(mid) => {
                                let d = t
                                    .files
                                    .label(
                                        Diagnostic::warning(
                                            codes::IMPORT_UNSUPPORTED,
                                            format!(
                                                "the point {} of the arc {} {} is not on the circle between its ends: blockMesh sweeps from {} towards the point's side and misses it; the script gives that arc (through {})",
                                                point(*p), r.a, r.b, r.a, point(mid)
                                            ),
                                        ),
                                        r.loc,
                                        "point off the arc",
                                    )
                                    .help("the mesh is blockMesh's; put a point between the ends in the dict to silence this");
                                t.warnings.push(d);
                                format!("arc({}", point(mid))
                            }
                            None => format!("arc({}", point(*p)),
                        }
                    }
                    Curve::Path(word, pts) => {
                        let mut pts: Vec<String> = pts.iter().map(|p| point(*p)).collect();
                        if r.a != a {
                            pts.reverse();
                        }
                        format!("{word}([{}]", pts.join(", "))
                    }
                }
            });
            let mesh = if uniform {
                None
            } else if let Some(r) = ratio {
                Some(("ratio", format!("graded({})", num(r)), num(r)))
            } else {
                let list: Vec<String> = x.iter().map(|v| num(*v)).collect();
                let l = format!("[{}]", list.join(", "));
                Some(("nodes", format!("nodes({l})"), l))
            };
            match (shape, mesh) {
                (None, None) => {}
                (None, Some((_, m, _))) => {
                    let _ = writeln!(s, "edge B{bi}[{k}] = {m}");
                }
                (Some(c), None) => {
                    let _ = writeln!(s, "edge B{bi}[{k}] = {c})");
                }
                (Some(c), Some((arg, _, v))) => {
                    let _ = writeln!(s, "edge B{bi}[{k}] = {c}, {arg} = {v})");
                }
            }
        }
    }
    for r in &arcs {
        if !r.used {
            let line = t.files.root_line(r.loc);
            let d = t
                .files
                .label(
                    Diagnostic::error(
                        codes::IMPORT_ENTRY,
                        format!("the curved edge {} {} (dict line {line}) is not an edge of any block", r.a, r.b),
                    ),
                    r.loc,
                    "no block has this edge",
                )
                .help("a curved edge joins the two vertices of a block edge; remove it or fix its vertex numbers");
            t.errors.push(d);
        }
    }

    // ---- faces: which block faces each patch names
    let mut owners: BTreeMap<[usize; 4], Vec<(usize, usize)>> = BTreeMap::new();
    for (bi, b) in blocks.iter().enumerate() {
        for (f, corners) in FACES.iter().enumerate() {
            let mut key = corners.map(|c| b.corners[c]);
            key.sort_unstable();
            owners.entry(key).or_default().push((bi, f));
        }
    }
    let mut named: BTreeMap<[usize; 4], String> = BTreeMap::new();
    // the default patch's line goes before the faces: a listed patch may
    // share a name with blk's own default
    let faces_at = s.len();
    for p in &patches {
        let ty = match (&p.partner, p.kind.as_str()) {
            (Some(q), "cyclic") => format!("cyclic(\"{q}\")"),
            (Some(q), k @ ("mappedPatch" | "mappedWall")) => format!("{k}(\"{q}\")"),
            _ => p.kind.clone(),
        };
        for (face, loc) in &p.faces {
            let mut key = *face;
            key.sort_unstable();
            let line = t.files.root_line(*loc);
            match owners.get(&key).map(|v| v.as_slice()) {
                Some([(bi, f)]) => {
                    if let Some(prev) = named.insert(key, p.name.clone()) {
                        t.entry_err(
                            *loc,
                            format!(
                                "the face ({} {} {} {}) is in the patches `{prev}` and `{}`",
                                face[0], face[1], face[2], face[3], p.name
                            ),
                            "named twice",
                            "a boundary face belongs to one patch",
                        );
                        continue;
                    }
                    let _ = writeln!(
                        s,
                        "face B{bi}[{f}] named \"{}\" type {ty}   # dict line {line}",
                        p.name
                    );
                }
                Some(_) => t.entry_err(
                    *loc,
                    format!(
                        "the face ({} {} {} {}) of the patch `{}` is between two blocks",
                        face[0], face[1], face[2], face[3], p.name
                    ),
                    "an interior face",
                    "only boundary faces can be in a patch",
                ),
                None => t.entry_err(
                    *loc,
                    format!(
                        "({} {} {} {}) is not a face of any block",
                        face[0], face[1], face[2], face[3]
                    ),
                    "no such block face",
                    "a patch face lists the 4 vertices of one block face",
                ),
            }
        }
    }
    let unnamed = owners
        .iter()
        .filter(|(k, v)| v.len() == 1 && !named.contains_key(*k))
        .count();
    if unnamed > 0 {
        // blockMesh refuses to add the unlisted faces to a listed patch of
        // the default patch's name that has faces of its own
        if let Some(i) = patches.iter().position(|p| p.name == default_name) {
            t.entry_err(
                patch_loc[i],
                format!(
                    "the patch `{default_name}` has faces and is also the default patch, which gets the {unnamed} block faces no patch lists"
                ),
                "default patch listed with faces",
                "blockMesh refuses this too; list the remaining faces in the patch, or rename it (or set `defaultPatch { name …; }`)",
            );
        }
        s.insert_str(faces_at, &format!("boundary default \"{default_name}\" type {default_type}   # blockMesh's defaultPatch: {unnamed} block faces\n"));
    } else if patches.iter().any(|p| p.name == "walls") {
        // every face is listed, but blk's own default patch is called
        // `walls` (a wall): give it blockMesh's name so the listed `walls`
        // keeps its type
        s.insert_str(faces_at, &format!("boundary default \"{default_name}\" type {default_type}   # blockMesh's defaultPatch (no block face is left for it)\n"));
    }
    let list: Vec<String> = (0..blocks.len()).map(|b| format!("B{b}")).collect();
    // blocks that share no vertex with the rest (an overset mesh in its
    // background, the sides of a sliding interface) are separate meshes
    // to blockMesh, however they touch: keep them apart in blk too
    let mut groups = crate::union_find::UnionFind::new(blocks.len());
    let mut first_user: BTreeMap<usize, usize> = BTreeMap::new();
    for (bi, b) in blocks.iter().enumerate() {
        for &v in &b.corners {
            match first_user.get(&v) {
                Some(&other) => groups.union(bi, other),
                None => {
                    first_user.insert(v, bi);
                }
            }
        }
    }
    let mut roots = groups.roots();
    roots.sort_unstable();
    roots.dedup();
    if roots.len() > 1 {
        let _ = writeln!(
            s,
            "# {} groups of blocks share no vertex: separate meshes, as blockMesh keeps them",
            roots.len()
        );
        let _ = writeln!(
            s,
            "let mesh = network({}, apart = true, fill = \"blockmesh\")",
            list.join(", ")
        );
    } else {
        let _ = writeln!(
            s,
            "let mesh = network({}, fill = \"blockmesh\")",
            list.join(", ")
        );
    }
    let _ = writeln!(s, "write mesh \"constant/polyMesh\"");
    if t.errors.is_empty() {
        Ok(s)
    } else {
        Err(())
    }
}

/// A mapped patch's entries as OpenFOAM text (`sampleMode nearestCell;
/// offset (0 0.1 0);`): every entry but the type, the faces and the groups.
fn mapped_text(body: &[Entry]) -> String {
    fn node(n: &Node, out: &mut String) {
        match &n.kind {
            Kind::Num(x) => out.push_str(format!("{x:?}").trim_end_matches(".0")),
            Kind::Word(w) => out.push_str(w),
            Kind::Str(s) => out.push_str(&format!("\"{s}\"")),
            Kind::List(items) => {
                out.push('(');
                for (i, it) in items.iter().enumerate() {
                    if i > 0 {
                        out.push(' ');
                    }
                    node(it, out);
                }
                out.push(')');
            }
            Kind::Dict(_) => out.push('{'),
        }
    }
    let mut out = String::new();
    for e in body {
        if matches!(
            e.key.as_str(),
            "type" | "faces" | "inGroups" | "physicalType"
        ) {
            continue;
        }
        if !out.is_empty() {
            out.push(' ');
        }
        out.push_str(&e.key);
        for n in &e.value {
            out.push(' ');
            node(n, &mut out);
        }
        out.push(';');
    }
    out
}

fn check_patch(t: &mut Tr, name: &str, kind: &str, partner: Option<&str>, loc: Loc) {
    let ok_name = name
        .chars()
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !ok_name {
        t.unsupported(loc, &format!("the patch name `{name}`"), "blk's boundary names use letters, digits and `_` and start with a letter; rename the patch");
    }
    match kind {
        "patch" | "wall" | "symmetry" | "symmetryPlane" | "empty" | "overset" => {}
        "cyclic" if partner.is_some() => {}
        "mappedPatch" | "mappedWall" => {
            if let Err(why) = crate::boundary::mapped_entries(partner.unwrap_or_default()) {
                t.unsupported(
                    loc,
                    &format!("the entries of the mapped patch `{name}` ({why})"),
                    "blk writes a mapped patch's plain `key value;` entries as they are",
                );
            }
        }
        "cyclic" => t.entry_err(
            loc,
            format!("the cyclic patch `{name}` has no `neighbourPatch`"),
            "no partner",
            "add `neighbourPatch NAME;`",
        ),
        _ => t.unsupported(
            loc,
            &format!("the patch type `{kind}` of `{name}`"),
            "blk writes patch, wall, symmetry, symmetryPlane, empty, overset, cyclic, mappedPatch and mappedWall patches",
        ),
    }
}

/// The sections of one grading value: a ratio, or `((l c r) …)`.
fn sections(t: &mut Tr, n: &Node) -> R<Vec<Section>> {
    let bad = |t: &mut Tr, loc: Loc| {
        t.entry_err(
            loc,
            "a grading is a ratio or a list of sections ((length cells ratio) …)".into(),
            "not a grading",
            "e.g. 4, or ((0.2 0.3 4) (0.6 0.4 1) (0.2 0.3 0.25))",
        );
    };
    let check = |t: &mut Tr, s: Section, loc: Loc| -> R<Section> {
        if s.ratio > 0.0 && s.length > 0.0 && s.cells > 0.0 {
            Ok(s)
        } else {
            t.entry_err(
                loc,
                "grading fractions and ratios must be positive".into(),
                "not positive",
                "blockMesh's expansion ratios are last cell / first cell > 0",
            );
            Err(())
        }
    };
    match &n.kind {
        Kind::Num(r) => check(
            t,
            Section {
                length: 1.0,
                cells: 1.0,
                ratio: *r,
            },
            n.loc,
        )
        .map(|s| vec![s]),
        Kind::List(items) if !items.is_empty() => {
            let mut out = vec![];
            for it in items {
                let Kind::List(v) = &it.kind else {
                    bad(t, it.loc);
                    return Err(());
                };
                if v.len() != 3 {
                    bad(t, it.loc);
                    return Err(());
                }
                let l = t.num(&v[0], "a length fraction")?;
                let c = t.num(&v[1], "a cell fraction")?;
                let r = t.num(&v[2], "an expansion ratio")?;
                out.push(check(
                    t,
                    Section {
                        length: l,
                        cells: c,
                        ratio: r,
                    },
                    it.loc,
                )?);
            }
            Ok(out)
        }
        _ => {
            bad(t, n.loc);
            Err(())
        }
    }
}

/// The faces `( (a b c d) … )` of a patch.
fn faces(t: &mut Tr, e: &Entry) -> R<Vec<([usize; 4], Loc)>> {
    let items = t.list(e)?;
    let mut out = vec![];
    for n in items {
        match &n.kind {
            Kind::List(v) if v.len() == 4 => {
                let mut f = [0usize; 4];
                for (x, m) in f.iter_mut().zip(v) {
                    *x = t.count(m, "a vertex number")?;
                }
                out.push((f, n.loc));
            }
            Kind::Word(w) if w == "project" => {
                t.unsupported(
                    n.loc,
                    "a projected patch face",
                    "blk has no projection onto surfaces",
                );
                return Err(());
            }
            _ => {
                t.entry_err(
                    n.loc,
                    "a patch face is 4 vertex numbers (a b c d)".into(),
                    "not a face",
                    "write `(0 4 7 3)`",
                );
                return Err(());
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod arc_tests {
    use super::blockmesh_arc_midpoint;

    #[test]
    fn blockmesh_sweeps_towards_the_points_side() {
        let s = std::f64::consts::FRAC_1_SQRT_2 * 4.0;
        let a = [-s, -s, 0.0]; // 225°
        let b = [
            -4.0 * 15f64.to_radians().cos(),
            -4.0 * 15f64.to_radians().sin(),
            0.0,
        ]; // 195°
           // a point between the ends: blk's arc is blockMesh's
        let between = [
            -4.0 * 30f64.to_radians().cos(),
            -4.0 * 30f64.to_radians().sin(),
            0.0,
        ];
        assert_eq!(blockmesh_arc_midpoint(a, between, b), None);
        // the tutorial's point at 150°: blockMesh sweeps the 30° arc clockwise
        let off = [-3.46410161513775, 2.0, 0.0];
        let mid = blockmesh_arc_midpoint(a, off, b).expect("off the arc");
        let ang = mid[1].atan2(mid[0]).to_degrees();
        assert!((ang - (-150.0)).abs() < 1e-9, "{ang}");
        assert!(((mid[0] * mid[0] + mid[1] * mid[1]).sqrt() - 4.0).abs() < 1e-12);
    }
}
