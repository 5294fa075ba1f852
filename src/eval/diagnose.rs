//! Every error of the span-free stages (build, network, templates, writers) turned into a diagnostic with spans and help.

use super::*;

pub(super) fn build_diag(st: &BlockState, e: BuildError) -> Diagnostic {
    let at = st.refine_span.unwrap_or(st.def_span);
    let name = &st.spec.name;
    match e {
        BuildError::NoDivisions => Diagnostic::error(codes::NO_DIVISIONS, format!("block {name} has no division numbers"))
            .label(st.def_span, "no divisions given")
            .help("add `divisions [N0, N1, N2, N3]` or refine it with a template and `n = [...]`"),
        BuildError::PlainMismatch { external } => {
            let mut d = Diagnostic::error(
                codes::DIVISIONS_MISMATCH,
                format!(
                    "block {name} has divisions {} but without a template opposite edges must match (N0 = N2, N1 = N3)",
                    fmt_list(&external)
                ),
            )
            .label(st.divisions_span.unwrap_or(st.def_span), "opposite edges differ");
            let fits: Vec<String> = template::TEMPLATES
                .iter()
                .flat_map(|t| Orientation::all(t.sides).map(move |o| (*t, o)))
                .filter(|(t, o)| t.sides == external.len() && divisions::feasible(t, &o.from_block(&external), Bounds { min: 1 }))
                .map(|(t, o)| format!("`refine {name} with {}(choose = max_min_angle, {o})`", t.name))
                .take(2)
                .collect();
            d = if fits.is_empty() {
                d.help("make opposite edges equal, or refine the block with a template")
            } else {
                d.help(format!("a transition template fits: {}", fits.join(" or ")))
            };
            d
        }
        BuildError::Mismatch { given, from_internal } => Diagnostic::error(
            codes::DIVISIONS_MISMATCH,
            format!(
                "internal numbers give divisions {} but block {name} has {}",
                fmt_list(&from_internal),
                fmt_list(&given)
            ),
        )
        .label(at, "")
        .help("change n or the block's divisions"),
        BuildError::Infeasible { external } => {
            let def = st
                .spec
                .refinement
                .as_ref()
                .map(|r| r.template)
                .unwrap_or_else(|| template::midpoint(external.len()));
            let t: Vec<i64> = external.iter().map(|&x| x as i64).collect();
            let why = relation_failures(def, &t);
            let mut msg = format!("no internal numbers of `{}` fit divisions {}", def.name, fmt_list(&external));
            if !why.is_empty() {
                msg.push_str(&format!(": {}", why.join("; ")));
            }
            Diagnostic::error(codes::INFEASIBLE, msg)
                .label(st.divisions_span.unwrap_or(at), "infeasible divisions")
                .help("change the block's divisions so that the relation holds (e.g. add 1 to one edge)")
        }
        BuildError::EdgeMesh { edge, error } => Diagnostic::error(codes::EDGE_MESH, format!("edge {edge} of block {name}: {error}"))
            .label(at, "while meshing this block")
            .help("fix the edge mesh given with `edge B[k] = ...`"),
        BuildError::Instantiate(template::InstantiateError::MergeConflict { a, b }) => Diagnostic::error(
            codes::ZERO_DIVISIONS,
            format!("zero division numbers would merge vertices {a} and {b}, which sit at different places"),
        )
        .label(at, "this template layout collapses badly")
        .help("use other zero entries, or only positive internal numbers"),
        BuildError::Instantiate(e) => Diagnostic::error(codes::TEMPLATE, format!("template could not be laid out: {e:?}"))
            .label(at, "")
            .help("check the internal numbers"),
        BuildError::Topology(crate::blocking::TopologyError::TooLarge { elements, cap }) => Diagnostic::error(
            codes::TOO_LARGE,
            format!("the mesh would have {elements} elements, more than the limit of {cap}"),
        )
        .label(at, "too many elements")
        .help(format!("use smaller division numbers, or run with --max-elements {elements} if the machine has the memory (about 50 bytes per element)")),
        BuildError::Topology(e) => Diagnostic::error(codes::TOPOLOGY, format!("inconsistent blocking: {e:?}"))
            .label(at, "")
            .help("this is a bug in the template data; please report it"),
        BuildError::Solve(_) => Diagnostic::error(
            codes::SINGULAR_SYSTEM,
            "the block-vertex equations are singular: some interior vertices are not tied to the boundary",
        )
        .label(at, "")
        .help("use positive internal division numbers"),
        BuildError::Inverted { sub_blocks } => {
            let parts: Vec<String> = sub_blocks
                .iter()
                .map(|(n, a)| format!("{n} (corner angle {}°)", fmt_fixed(*a, 1)))
                .collect();
            Diagnostic::error(
                codes::INVERTED,
                format!("block {name}: sub-blocks {} are inverted or not convex", parts.join(", ")),
            )
            .label(at, "these internal numbers place block vertices badly")
            .help("choose other internal numbers (try `choose = max_min_angle`) or another orientation")
        }
        BuildError::ZeroLength { edges } => {
            let parts: Vec<String> = edges.iter().map(|(a, b)| format!("{a}–{b}")).collect();
            Diagnostic::error(
                codes::ZERO_LENGTH,
                format!("block {name}: blocking edges of zero length between distinct vertices: {}", parts.join(", ")),
            )
            .label(at, "degenerate layout")
            .help("a zero-length edge needs a zero division number so that its vertices merge")
        }
        BuildError::InvertedElements { count, sub_blocks } => Diagnostic::error(
            codes::INVERTED_ELEMENTS,
            format!(
                "block {name}: {count} element{} would be inverted or degenerate, in sub-block{} {}",
                if count == 1 { "" } else { "s" },
                if sub_blocks.len() == 1 { "" } else { "s" },
                sub_blocks.join(", ")
            ),
        )
        .label(at, "this layout folds the mesh over")
        .help("a strongly curved or graded edge pulls elements across each other: use more divisions, milder grading or a flatter arc, or other internal numbers"),
        BuildError::Exact(msg) => Diagnostic::error(codes::EXACT, format!("block {name}: the exact fine-level solve failed: {msg}"))
            .label(at, "refined with `exact`")
            .help("drop `exact` to keep the explicit mesh, or use fewer divisions"),
    }
}

pub(super) fn type_error(expected: &str, found: &Value, span: Span, extra: &str) -> Fail {
    let label = if extra.is_empty() {
        format!("expected {expected}")
    } else {
        format!("{} {extra}", found.type_name())
    };
    Diagnostic::error(
        codes::TYPE,
        format!("expected {expected}, found {}", found.type_name()),
    )
    .label(span, label)
    .help(format!("this needs {expected}"))
    .into()
}

pub(super) fn no_member(what: &str, field: &str, span: Span, fields: &[&str]) -> Fail {
    let mut d = Diagnostic::error(codes::MEMBER, format!("{what} has no member `{field}`"))
        .label(span, "unknown member");
    d = match did_you_mean(field, fields.iter().copied()) {
        Some(s) => d.help(format!("did you mean `{s}`?")).fix_word(span, s),
        None => d.help(format!("members: {}", fields.join(", "))),
    };
    d.into()
}

pub(super) fn constraint_help(op: CmpOp, l: f64, r: f64) -> String {
    match op {
        CmpOp::Eq => format!("the two sides differ by {}", fmt_num(l - r)),
        CmpOp::Le | CmpOp::Lt => format!("the left side is {} too large", fmt_num(l - r)),
        CmpOp::Ge | CmpOp::Gt => format!("the left side is {} too small", fmt_num(r - l)),
        CmpOp::Ne => "both sides are equal".into(),
    }
}

/// A failed write as a diagnostic: boundary types the mesh or the format
/// cannot carry get their own code; anything else is an I/O failure.
pub(super) fn write_failure(e: std::io::Error, path: &syntax::StrLit, value: Option<Span>) -> Fail {
    write_failure_with(
        e,
        path,
        value,
        "check that the output directory exists and is writable; nothing was left half-written",
    )
}

/// As [`write_failure`], with the help line for plain I/O failures.
pub(super) fn write_failure_with(
    e: std::io::Error,
    path: &syntax::StrLit,
    value: Option<Span>,
    io_help: &str,
) -> Fail {
    use write::polymesh::PolyMeshError;
    let inner = e.get_ref();
    let help = if inner.is_some_and(|r| r.is::<write::Unsupported>()) {
        Some("write the periodic pair to …/constant/polyMesh or system/blockMeshDict, or give the names another type; nothing was written")
    } else {
        match inner.and_then(|r| r.downcast_ref::<PolyMeshError>()) {
            Some(PolyMeshError::Cyclic { .. }) => Some("a cyclic pair needs as many faces on both sides, each the translate of its partner: give both edges the same divisions and edge mesh; nothing was written"),
            Some(PolyMeshError::Empty { .. }) => Some("`empty` is for the front and back caps of a one-layer extrusion (e.g. extrude(…, layers = 1, back = \"frontAndBack\", front = \"frontAndBack\")); use symmetryPlane or patch elsewhere; nothing was written"),
            Some(PolyMeshError::Reserved { .. }) => Some("`frontAndBack` holds the two caps of a one-cell-thick 2D mesh; give the edge another name; nothing was written"),
            Some(PolyMeshError::NotPlanar { .. }) => Some("OpenFOAM needs a symmetryPlane to be flat: split it into planar names, or use type symmetry; nothing was written"),
            Some(PolyMeshError::Unlabelled { .. }) => Some("this is a bug: every boundary face should have a patch; nothing was written"),
            None => None,
        }
    };
    let mut d = if let Some(help) = help {
        Diagnostic::error(
            codes::PATCH_TYPE,
            format!("cannot write {}: {e}", path.value),
        )
        .label(path.span, "not written")
        .help(help)
    } else {
        Diagnostic::error(codes::WRITE, format!("could not write {}: {e}", path.value))
            .label(path.span, "write failed")
            .help(io_help)
    };
    if let Some(v) = value {
        d = d.label(v, "");
    }
    Fail::from(d)
}

pub(super) fn path_failure(e: write::PathError, path: &syntax::StrLit) -> Fail {
    let (label, help) = match e {
        write::PathError::Symlink(_) => (
            "through a symbolic link",
            "write to a real directory inside the output directory (remove the link), or run with --allow-outside-out",
        ),
        _ => (
            "outside the output directory",
            "give a path relative to the output directory, or run with --allow-outside-out",
        ),
    };
    Fail::from(
        Diagnostic::error(codes::PATH, e.to_string())
            .label(path.span, label)
            .help(help),
    )
}

impl Session {
    pub(super) fn network_diag(
        &self,
        names: &[String],
        e: network::NetworkError,
        use_span: Span,
    ) -> Diagnostic {
        use network::NetworkError as E;
        let st = |b: usize| &self.blocks[name_key(&names[b])];
        let edge = |r: network::EdgeRef| format!("{}[{}]", names[r.block], r.edge);
        match e {
            E::Block { block, error } => {
                let mut d = build_diag(st(block), error);
                d.message = format!("in the network, {}", d.message);
                d.label(use_span, "network used here")
            }
            E::Unresolved { edges } => self.unresolved_diag(names, edges, use_span),
            E::ChordConflict { chain, first, second } => {
                self.chord_conflict_diag(names, chain, first, second, use_span)
            }
            E::NamedInterior { named, other } => {
                let s = st(named.block);
                let span = s
                    .name_spans
                    .get(named.edge)
                    .copied()
                    .flatten()
                    .unwrap_or(s.def_span);
                Diagnostic::error(
                    codes::INTERIOR_NAME,
                    format!(
                        "edge {} is named {:?} but lies inside the network: it is shared with {}",
                        edge(named),
                        s.spec.edge_names[named.edge],
                        edge(other)
                    ),
                )
                .label(span, "boundary name on an interior edge")
                .label(st(other.block).def_span, format!("block {} on the other side", names[other.block]))
                .label(use_span, "network used here")
                .help("names mark boundary patches; remove this one, or name an edge on the outer boundary")
            }
            E::EdgeMeshConflict { a, b } => Diagnostic::error(
                codes::NETWORK_EDGE_MESH,
                format!("shared edge {} = {} has different edge meshes on its two sides", edge(a), edge(b)),
            )
            .label(st(a.block).def_span, format!("block {}", names[a.block]))
            .label(st(b.block).def_span, format!("block {}", names[b.block]))
            .label(use_span, "network used here")
            .help("give the edge mesh on one side only (the other block uses it), or the same nodes from both sides: from its other end, a `first` size is the other side's `last`"),
            E::TJunction {
                edge: er,
                block,
                corner,
            } => Diagnostic::error(
                codes::NON_MATCHING_EDGE,
                format!(
                    "corner {corner} of block {} lies inside edge {} of block {}: the edges do not match",
                    names[block], er.edge, names[er.block]
                ),
            )
            .label(st(er.block).def_span, format!("edge {} of {}", er.edge, names[er.block]))
            .label(st(block).def_span, format!("corner {corner} of {}", names[block]))
            .label(use_span, "network used here")
            .help("split the longer edge's block so that blocks meet corner to corner"),
            E::Overlap { a, b } => {
                Diagnostic::error(codes::OVERLAP, format!("blocks {} and {} overlap", names[a], names[b]))
                    .label(st(a).def_span, format!("block {}", names[a]))
                    .label(st(b).def_span, format!("block {}", names[b]))
                    .label(use_span, "network used here")
                    .help("blocks of a network may touch along edges but not overlap")
            }
            E::Gap { a, b, distance } => Diagnostic::error(
                codes::GAP,
                format!(
                    "corner {} of {} and corner {} of {} are {} apart: a gap between the blocks",
                    a.1,
                    names[a.0],
                    b.1,
                    names[b.0],
                    fmt_num(distance)
                ),
            )
            .label(st(a.0).def_span, format!("block {}", names[a.0]))
            .label(st(b.0).def_span, format!("block {}", names[b.0]))
            .label(use_span, "network used here")
            .help("give shared corners exactly the same coordinates (e.g. bind them with `let`)"),
            E::Infeasible {
                templates,
                fixed,
                bounds,
                minimal,
            } => self.interval_infeasible_diag(names, templates, fixed, bounds, minimal, use_span),
            E::TooLarge => Diagnostic::error(codes::INTERVAL_TOO_LARGE, "the interval assignment is too large to solve")
                .label(use_span, "network used here")
                .help("give more division numbers explicitly"),
            E::BadSharing { edges } => {
                let list: Vec<String> = edges.iter().map(|r| edge(*r)).collect();
                let mut d = Diagnostic::error(
                    codes::OVERLAP,
                    format!(
                        "edges {} coincide but the blocks do not lie on opposite sides",
                        list.join(", ")
                    ),
                );
                for r in &edges {
                    d = d.label(st(r.block).def_span, format!("block {}", names[r.block]));
                }
                d.label(use_span, "network used here").help(
                    "two blocks may share an edge only from opposite sides (both counter-clockwise)",
                )
            }
        }
    }

    /// No division number reaches a chord.
    fn unresolved_diag(
        &self,
        names: &[String],
        edges: Vec<network::EdgeRef>,
        use_span: Span,
    ) -> Diagnostic {
        let st = |b: usize| &self.blocks[name_key(&names[b])];
        let edge = |r: network::EdgeRef| format!("{}[{}]", names[r.block], r.edge);
        let list: Vec<String> = edges.iter().map(|r| edge(*r)).collect();
        let mut d = Diagnostic::error(
            codes::UNRESOLVED_DIVISIONS,
            format!(
                "no division number reaches edges {} (one chord)",
                list.join(", ")
            ),
        );
        let mut seen = vec![];
        for r in &edges {
            if !seen.contains(&r.block) {
                seen.push(r.block);
                d = d.label(
                    st(r.block).def_span,
                    format!("block {} has no number on this chord", names[r.block]),
                );
            }
        }
        d.label(use_span, "network used here").help(
            "give `divisions [...]` to one block on the chord, or `n = [...]` to a template block",
        )
    }

    /// Two numbers on one chord, with the chain of links between them.
    fn chord_conflict_diag(
        &self,
        names: &[String],
        chain: Vec<(network::EdgeRef, Option<network::Link>)>,
        first: (network::EdgeRef, u32),
        second: (network::EdgeRef, u32),
        use_span: Span,
    ) -> Diagnostic {
        let st = |b: usize| &self.blocks[name_key(&names[b])];
        let edge = |r: network::EdgeRef| format!("{}[{}]", names[r.block], r.edge);
        let steps: Vec<String> = chain
            .iter()
            .map(|(r, l)| match l {
                Some(network::Link::Shared) => format!("{} =shared=", edge(*r)),
                Some(network::Link::Opposite) => format!("{} =opposite=", edge(*r)),
                None => edge(*r),
            })
            .collect();
        let mut d = Diagnostic::error(
            codes::CHORD_CONFLICT,
            format!(
                "two division numbers on one chord: {} has {} but {} has {}; the chord: {}",
                edge(first.0),
                first.1,
                edge(second.0),
                second.1,
                steps.join(" ")
            ),
        );
        let mut seen = vec![];
        for (r, _) in &chain {
            if seen.contains(&r.block) {
                continue;
            }
            seen.push(r.block);
            let s = st(r.block);
            let text = if r.block == first.0.block {
                format!("{} = {} here", edge(first.0), first.1)
            } else if r.block == second.0.block {
                format!("{} = {} here", edge(second.0), second.1)
            } else {
                format!("block {} carries the chord", names[r.block])
            };
            d = d.label(
                s.divisions_span.or(s.refine_span).unwrap_or(s.def_span),
                text,
            );
        }
        d.label(use_span, "network used here").help(format!(
            "give both the same number (e.g. {}), or refine a block on the chord with a transition template",
            first.1.min(second.1)
        ))
    }

    #[allow(clippy::too_many_arguments)]
    /// The interval assignment has no solution: the (smallest) conflicting set.
    fn interval_infeasible_diag(
        &self,
        names: &[String],
        templates: Vec<usize>,
        fixed: Vec<(network::EdgeRef, u32)>,
        bounds: Vec<(network::EdgeRef, bool, u32)>,
        minimal: bool,
        use_span: Span,
    ) -> Diagnostic {
        let st = |b: usize| &self.blocks[name_key(&names[b])];
        let edge = |r: network::EdgeRef| format!("{}[{}]", names[r.block], r.edge);
        let mut parts: Vec<String> = templates
            .iter()
            .map(|&b| {
                let t = self.blocks[name_key(&names[b])]
                    .spec
                    .refinement
                    .as_ref()
                    .map(|r| r.template.name)
                    .unwrap_or("template");
                format!("the {t} template of {}", names[b])
            })
            .collect();
        parts.extend(fixed.iter().map(|(e, v)| format!("{} = {v}", edge(*e))));
        parts.extend(
            bounds.iter().map(|(e, lower, v)| {
                format!("{} {} {v}", edge(*e), if *lower { ">=" } else { "<=" })
            }),
        );
        let mut d = Diagnostic::error(
            codes::INTERVAL_INFEASIBLE,
            conflict_message(&parts, minimal),
        );
        let mut seen = vec![];
        for &b in &templates {
            if !seen.contains(&b) {
                seen.push(b);
                let st = st(b);
                d = d.label(
                    st.refine_span.unwrap_or(st.def_span),
                    format!("template of {}", names[b]),
                );
            }
        }
        for (e, lower, v) in &bounds {
            let lim = &self.blocks[name_key(&names[e.block])].edge_limits[e.edge];
            let sp = if *lower { lim.min } else { lim.max }
                .map(|x| x.1)
                .unwrap_or(use_span);
            d = d.label(
                sp,
                format!("{} {} {v}", edge(*e), if *lower { ">=" } else { "<=" }),
            );
        }
        for (e, v) in &fixed {
            if !seen.contains(&e.block) {
                seen.push(e.block);
                let st = st(e.block);
                d = d.label(
                    st.divisions_span.unwrap_or(st.def_span),
                    format!("{} = {v}", edge(*e)),
                );
            }
        }
        d.label(use_span, "network used here")
            .help("change one of these numbers, or give a transition template another orientation")
    }

    #[allow(clippy::too_many_arguments)]
    pub(super) fn mismatch_diag(
        &self,
        st: &BlockState,
        def: &TemplateDef,
        orient: Orientation,
        n: &[u32],
        ext: Vec<u32>,
        given: Vec<u32>,
        call: &Call,
    ) -> Fail {
        let diffs: Vec<String> = (0..4)
            .filter(|&k| ext[k] != given[k])
            .map(|k| {
                let te = (0..4u8)
                    .find(|&e| orient.block_edge(e).0 as usize == k)
                    .unwrap_or(0) as usize;
                let f = def
                    .external_formula(te)
                    .replacen(&format!("N{te}"), &format!("N{k}"), 1);
                let vals: Vec<String> =
                    def.external[te].iter().map(|&i| n[i].to_string()).collect();
                format!(
                    "{f} = {} = {} (block has {})",
                    vals.join(" + "),
                    ext[k],
                    given[k]
                )
            })
            .collect();
        let mut d = Diagnostic::error(
            codes::DIVISIONS_MISMATCH,
            format!(
                "{}(n = {}) gives external divisions {} but block {} has divisions {}",
                def.name,
                fmt_list(n),
                fmt_list(&ext),
                st.spec.name,
                fmt_list(&given)
            ),
        )
        .label(call.span, diffs.join("; "));
        if let Some(s) = st.divisions_span {
            d = d.label(s, "block divisions given here").fix(
                s,
                fmt_list(&ext),
                format!("change the block's divisions to {}", fmt_list(&ext)),
            );
        }
        d.help(format!(
            "change n, drop it to let blk choose (`{}(choose = max_min_angle)`), or change the block's divisions to {}",
            def.name,
            fmt_list(&ext)
        ))
        .into()
    }

    pub(super) fn infeasible_diag(
        &self,
        st: &BlockState,
        def: &TemplateDef,
        orient: Option<Orientation>,
        call: &Call,
        stmt_span: Span,
    ) -> Fail {
        let given = st.spec.divisions.clone().unwrap_or_default();
        let o = orient.unwrap_or_default();
        let t: Vec<i64> = o.from_block(&given).iter().map(|&x| x as i64).collect();
        let relations = relation_failures(def, &t);
        let mut msg = format!(
            "no internal division numbers of `{}` ({}) fit block {}'s divisions {}",
            def.name,
            if orient.is_some() {
                o.to_string()
            } else {
                "any orientation".to_string()
            },
            st.spec.name,
            fmt_list(&given)
        );
        if !relations.is_empty() {
            msg.push_str(&format!(": {}", relations.join("; ")));
        }
        let mut d = Diagnostic::error(codes::INFEASIBLE, msg)
            .label(call.span, "infeasible for these divisions");
        if let Some(s) = st.divisions_span {
            d = d.label(s, "external divisions");
        }
        let _ = stmt_span;
        let mut help = vec![];
        // other orientations and templates that fit as they are
        let fits: Vec<String> = template::TEMPLATES
            .iter()
            .flat_map(|t| Orientation::all(given.len()).map(move |o| (*t, o)))
            .filter(|(t, o)| {
                t.sides == given.len()
                    && divisions::feasible(t, &o.from_block(&given), Bounds { min: 1 })
            })
            .map(|(t, o)| format!("{}({o})", t.name))
            .take(4)
            .collect();
        if !fits.is_empty() {
            help.push(format!(
                "these fit the divisions as they are: {}",
                fits.join(", ")
            ));
        }
        if let Some((dist, near)) =
            divisions::nearest_feasible(def, o, &given, Bounds { min: 1 }, 6)
        {
            let list: Vec<String> = near.iter().take(4).map(|n| fmt_list(n)).collect();
            if let Some(s) = st.divisions_span {
                for n in &list {
                    d = d.fix(
                        s,
                        n.clone(),
                        format!("use the nearest feasible divisions {n}"),
                    );
                }
            }
            help.push(format!(
                "nearest feasible divisions for {}({o}) (total change {dist}): {}",
                def.name,
                list.join(" or ")
            ));
        }
        if help.is_empty() {
            help.push("change the block's divisions".into());
        }
        d.help(help.join("\n")).into()
    }
}

/// The message of an infeasible interval assignment (2D or 3D): what
/// conflicts, and whether the set is proven smallest.
pub(super) fn conflict_message(parts: &[String], minimal: bool) -> String {
    format!(
        "no division numbers satisfy {}: {}",
        if minimal {
            "this smallest set of conflicting constraints"
        } else {
            "these conflicting constraints"
        },
        parts.join(", ")
    )
}
