//! The evaluator's 3D statements and builtins (a child module of
//! `eval`, so it reaches the session's private helpers; the logic lives in
//! `crate::build::solid`).

use super::*;
use crate::build::solid::{self, HexBlock, HexObjective, HexRefinement, LangError, Member, Solid};
use crate::template::hex::Pair3d;
use glam::DVec3;

pub(super) fn lang_diag(e: LangError, span: Span, label: &str) -> Fail {
    Diagnostic::error(e.code, e.message)
        .label(span, label)
        .help(e.help)
        .into()
}

/// The range of [`MAX_COORDINATE`] and [`MIN_BLOCK_SIZE`], for 3D corners.
pub(super) fn check_hex_range(c: &[DVec3; 8], span: Span) -> R<()> {
    let far = c.iter().map(|p| p.abs().max_element()).fold(0.0, f64::max);
    let size = c
        .iter()
        .flat_map(|a| c.iter().map(move |b| (*a - *b).abs().max_element()))
        .fold(0.0, f64::max);
    if far > MAX_COORDINATE || size < MIN_BLOCK_SIZE {
        return Err(out_of_range(size, far, span));
    }
    Ok(())
}

impl Session {
    pub(super) fn point3(&self, v: &Value, span: Span) -> R<DVec3> {
        match v {
            Value::Point3(p) => Ok(*p),
            other => Err(Diagnostic::error(
                codes::TYPE,
                format!(
                    "expected a 3D point like (0, 1, 2), found {}",
                    other.type_name()
                ),
            )
            .label(span, "expected (x, y, z)")
            .help("3D points are written (x, y, z)")
            .into()),
        }
    }

    /// The 2D source of an extrusion as it is now (a network with the
    /// numbers assigned so far), and its element count.
    pub(super) fn extruded_source(&mut self, v: &Value, span: Span) -> R<(solid::Extruded, u64)> {
        match v {
            Value::Block(b) => {
                let cells = self.ensure_built(b, true)?.elements();
                let spec = self
                    .blocks
                    .get(name_key(b))
                    .ok_or(Fail::Poisoned)?
                    .spec
                    .clone();
                Ok((solid::Extruded::Block(Box::new(spec)), cells))
            }
            Value::Network(names) => {
                let net = self.network(names, span, true)?;
                let mut specs = Vec::with_capacity(names.len());
                for (n, e) in names.iter().zip(&net.external) {
                    let mut spec = self
                        .blocks
                        .get(name_key(n))
                        .ok_or(Fail::Poisoned)?
                        .spec
                        .clone();
                    spec.divisions = Some(e.clone());
                    specs.push(spec);
                }
                Ok((solid::Extruded::Network(specs), net.blocking.elements()))
            }
            _ => Err(Fail::Poisoned),
        }
    }

    /// Sweeps a 2D block or network into hexes (`blk check`: the blocking
    /// only, with the extrusion kept to rebuild it with a mesh on demand).
    pub(super) fn sweep(
        &mut self,
        source: &Value,
        source_span: Span,
        extrusion: solid::Extrusion,
        span: Span,
    ) -> R<Value> {
        let want_mesh = !self.options.check_only;
        let caps = [extrusion.caps[0].as_str(), extrusion.caps[1].as_str()];
        let (layers, height, ratio) = (extrusion.layers, extrusion.height, extrusion.ratio);
        let s = match source {
            Value::Block(b) => {
                let built = self.ensure_built(b, !want_mesh)?;
                solid::extrude(
                    &format!("{b}_extruded"),
                    solid::Sweep::block(&built),
                    layers,
                    height,
                    ratio,
                    caps,
                    want_mesh,
                )
            }
            Value::Network(names) => {
                let net = self.network(names, source_span, !want_mesh)?;
                solid::extrude(
                    "network_extruded",
                    solid::Sweep::network(&net),
                    layers,
                    height,
                    ratio,
                    caps,
                    want_mesh,
                )
            }
            _ => return Err(Fail::Poisoned),
        };
        let mut s = s.map_err(|e| lang_diag(e, span, "cannot extrude"))?;
        if !want_mesh {
            s.extrusion = Some(Rc::new(extrusion));
        }
        Ok(Value::Solid(Rc::new(s)))
    }

    /// `block H = box(...) [divisions [...]]` or `block E = extrude(...)`.
    pub(super) fn define_hex_block(
        &mut self,
        name: &str,
        v: Value,
        divisions: Option<&Expr>,
        stmt_span: Span,
    ) -> R<()> {
        let block = match v {
            Value::HexShape(c) => {
                let div = match divisions {
                    Some(d) => {
                        let (n, _) = self.division_list(d, "external division number", None)?;
                        Some(
                            solid::expand_divisions(&n)
                                .map_err(|e| lang_diag(e, d.span, "wrong number of divisions"))?,
                        )
                    }
                    None => None,
                };
                HexBlock {
                    corners: *c,
                    divisions: div,
                    refinement: None,
                    pattern: 1,
                    edges: Default::default(),
                    face_names: Default::default(),
                    face_surfaces: Default::default(),
                    built: None,
                }
            }
            Value::Solid(s) => {
                if let Some(d) = divisions {
                    return Err(Diagnostic::error(
                        codes::DIVISION,
                        "an extruded block takes its divisions from the 2D block and `layers`",
                    )
                    .label(d.span, "not allowed here")
                    .help("remove `divisions`")
                    .into());
                }
                let mut s = (*s).clone();
                s.name = name.to_string();
                HexBlock {
                    corners: [DVec3::ZERO; 8],
                    divisions: None,
                    refinement: None,
                    pattern: 1,
                    edges: Default::default(),
                    face_names: Default::default(),
                    face_surfaces: Default::default(),
                    built: Some(Rc::new(s)),
                }
            }
            _ => return Err(Fail::Poisoned),
        };
        self.hex_spans.insert(name.to_string().into(), stmt_span);
        self.hex_limits.remove(name_key(name));
        self.blocks.remove(name_key(name));
        self.block_order.retain(|b| b != name);
        self.hex_blocks.insert(name.to_string().into(), block);
        self.bindings.insert(
            name.to_string().into(),
            Binding::Value(Value::HexBlock(name.to_string())),
        );
        Ok(())
    }

    /// `refine H with pair3d(n = [7 numbers] | choose = objective)`.
    pub(super) fn refine_hex(&mut self, name: &str, call: &Call, stmt_span: Span) -> R<()> {
        let swept_2d =
            call.func.name == "midpoint" || crate::template::find(&call.func.name).is_some();
        if swept_2d {
            let t = self.swept_template(call)?;
            return self.set_hex_refinement(name, HexRefinement::Swept(t), 1, call, stmt_span);
        }
        if call.func.name != "pair3d" {
            return Err(Diagnostic::error(codes::UNKNOWN_TEMPLATE, format!("`{}` is not a 3D template", call.func.name))
                .label(call.func.span, "not a 3D template")
                .help("3D blocks are refined with pair3d(n = [t_x, t_y, t_z, s_x, s_y, s_z, c]), pair3d(choose = max_min_jacobian), or a 2D template swept through them: pair(n = [...], along = z)")
                .into());
        }
        let mut refinement = None;
        let mut pattern = 1u32;
        for a in &call.args {
            let Some(an) = &a.name else {
                return Err(
                    Diagnostic::error(codes::ARGUMENT, "pair3d takes named arguments")
                        .label(a.value.span, "unnamed")
                        .help("write pair3d(n = [...]) or pair3d(choose = max_min_jacobian)")
                        .into(),
                );
            };
            match an.name.as_str() {
                "n" => {
                    let (n, _) = self.division_list(&a.value, "radial number", None)?;
                    let p = Pair3d::from_numbers(&n).map_err(|e| {
                        lang_diag(
                            LangError {
                                code: codes::DIVISION,
                                message: e.to_string(),
                                help: "n = [t_x, t_y, t_z, s_x, s_y, s_z, c]: t, s ≥ 1, c ≥ 2 (optionally [.., c_t, c_c])".into(),
                            },
                            a.value.span,
                            "invalid radial numbers",
                        )
                    })?;
                    refinement = Some(HexRefinement::Given(p));
                }
                "choose" => {
                    let word = match &a.value.kind {
                        ExprKind::Name(w) => w.clone(),
                        _ => String::new(),
                    };
                    let o = HexObjective::parse(&word).ok_or_else(|| {
                        Fail::from(
                            Diagnostic::error(codes::ARGUMENT, "unknown objective for `choose`")
                                .label(a.value.span, "not an objective")
                                .help(format!(
                                    "objectives: {}",
                                    crate::names::objectives_3d().collect::<Vec<_>>().join(", ")
                                )),
                        )
                    })?;
                    refinement = Some(HexRefinement::Choose(o));
                }
                "pattern" => {
                    let v = self.expr(&a.value)?;
                    let x = self.number(&v, a.value.span)?;
                    if ![1.0, 2.0, 4.0, 8.0].contains(&x) {
                        return Err(Diagnostic::error(
                            codes::ARGUMENT,
                            format!("pattern must be 1, 2, 4 or 8, found {}", fmt_num(x)),
                        )
                        .label(a.value.span, "not a pattern")
                        .help("2: singularities on two outer faces, 4: on one, 8: none (paper §9)")
                        .into());
                    }
                    pattern = x as u32;
                }
                other => {
                    return Err(Diagnostic::error(
                        codes::ARGUMENT,
                        format!("template `pair3d` has no argument `{other}`"),
                    )
                    .label(an.span, "unknown argument")
                    .help("arguments: n, choose, pattern")
                    .into())
                }
            }
        }
        let Some(r) = refinement else {
            return Err(Diagnostic::error(
                codes::ARGUMENT,
                "pair3d needs `n = [...]` or `choose = …`",
            )
            .label(call.span, "no internal numbers")
            .help("e.g. pair3d(n = [4, 3, 3, 3, 4, 3, 4])")
            .into());
        };
        self.set_hex_refinement(name, r, pattern, call, stmt_span)
    }

    /// `refine H with pair(n = [...], along = z, layers = k, corner = c,
    /// mirror = m)`: a 2D template swept through the block along one of its
    /// local axes (x: corner 0 → 1, y: 0 → 3, z: 0 → 4; default z).
    fn swept_template(&mut self, call: &Call) -> R<solid::SweptTemplate> {
        let mut axis = 2usize;
        let mut layers = None;
        let mut rest = call.clone();
        rest.args.clear();
        for a in &call.args {
            match a.name.as_ref().map(|n| n.name.as_str()) {
                Some("along") => {
                    let word = match &a.value.kind {
                        ExprKind::Name(w) => w.as_str(),
                        _ => "",
                    };
                    axis = match word {
                        "x" => 0,
                        "y" => 1,
                        "z" => 2,
                        _ => {
                            return Err(Diagnostic::error(
                                codes::ARGUMENT,
                                "`along` takes the block's local axis x, y or z",
                            )
                            .label(a.value.span, "not an axis")
                            .help("x runs from corner 0 to 1, y from 0 to 3, z from 0 to 4 (e.g. along = z)")
                            .into())
                        }
                    };
                }
                Some("layers") => {
                    let v = self.expr(&a.value)?;
                    let x = self.number(&v, a.value.span)?;
                    match x {
                        x if x >= 1.0 && x.fract() == 0.0 && x <= 1e7 => layers = Some(x as u32),
                        _ => {
                            return Err(Diagnostic::error(
                                codes::ARGUMENT,
                                "`layers` takes one whole number from 1 to 10^7",
                            )
                            .label(a.value.span, "not a layer count")
                            .help("e.g. layers = 4: the divisions across the swept template")
                            .into())
                        }
                    }
                }
                _ => rest.args.push(a.clone()),
            }
        }
        let (r, auto) = self.template_args(&rest, Some(Vec::new()), 4)?;
        if auto.is_some() {
            return Err(Diagnostic::error(
                codes::ARGUMENT,
                "a 2D template in a 3D block takes one orientation",
            )
            .label(call.span, "corner or mirror = auto")
            .help("give corner = 0..3 and mirror = true | false")
            .into());
        }
        let (n, objective, min) = match &r.internal {
            crate::build::Internal::Given(n) => {
                (Some(n.clone()), crate::build::Objective::MaxMinAngle, 1)
            }
            crate::build::Internal::Choose { objective, min } => (None, *objective, *min),
        };
        Ok(solid::SweptTemplate {
            template: r.template.name,
            n,
            objective,
            min,
            orientation: r.orientation,
            axis,
            layers,
        })
    }

    /// Sets the refinement of 3D block `name` and builds it.
    fn set_hex_refinement(
        &mut self,
        name: &str,
        r: HexRefinement,
        pattern: u32,
        call: &Call,
        stmt_span: Span,
    ) -> R<()> {
        let block = self
            .hex_blocks
            .get_mut(name_key(name))
            .ok_or(Fail::Poisoned)?;
        if block.built.is_some() && block.refinement.is_none() && block.corners == [DVec3::ZERO; 8]
        {
            return Err(Diagnostic::error(
                codes::EXTRUDED_REFINE,
                "an extruded block cannot be refined by a template",
            )
            .label(call.span, "not a hex block")
            .help("refine a block defined by box(...) or hex(...)")
            .into());
        }
        block.refinement = Some(r);
        block.pattern = pattern;
        block.built = None;
        let b = block.clone();
        if let Some(HexRefinement::Swept(t)) = &b.refinement {
            // without a number across, the block waits for its network (or
            // for a use that builds it alone and reports what is missing)
            if b.divisions.is_none() && (t.layers.is_none() || t.n.is_none()) {
                return Ok(());
            }
        }
        let s = solid::build_block3(name, &b, !self.options.check_only)
            .map_err(|e| lang_diag(e, stmt_span, "cannot refine"))?;
        if let Some(block) = self.hex_blocks.get_mut(name_key(name)) {
            block.built = Some(Rc::new(s));
        }
        Ok(())
    }

    /// The 3D block of a `face H[k] …` statement: not an extrusion (whose
    /// faces come from its 2D block: `extruded` and `help` say so, with
    /// `code`), and k one of its faces 0..5.
    fn face_block(
        &mut self,
        block: &str,
        k: usize,
        target: Span,
        code: &'static str,
        extruded: &str,
        help: &str,
    ) -> R<&mut crate::build::solid::HexBlock> {
        let b = self
            .hex_blocks
            .get_mut(name_key(block))
            .ok_or(Fail::Poisoned)?;
        if b.built.is_some() && b.refinement.is_none() && b.corners == [DVec3::ZERO; 8] {
            return Err(Diagnostic::error(code, extruded.to_string())
                .label(target, "a face of an extruded block")
                .help(help.to_string())
                .into());
        }
        if k >= 6 {
            return Err(Diagnostic::error(
                code,
                format!("a hex block has faces 0..5, not {k}"),
            )
            .label(target, "no such face")
            .help("faces 0..5 = x-min, x-max, y-min, y-max, z-min, z-max (VTK order, see docs/formats.md)")
            .into());
        }
        Ok(b)
    }

    /// `face H[k] named "…"`: names host face k (VTK order) of a 3D block.
    pub(super) fn name_hex_face(
        &mut self,
        block: &str,
        k: usize,
        target: Span,
        label: &syntax::StrLit,
    ) -> R<()> {
        check_patch_name(&label.value, label.span)?;
        let b = self.face_block(
            block,
            k,
            target,
            codes::FACE_NAME,
            "an extruded block takes its face names from the 2D block",
            "name the 2D block's edges before extruding, and the caps with extrude(…, back = \"…\", front = \"…\")",
        )?;
        b.face_names[k] = Some(label.value.clone());
        b.built = None;
        Ok(())
    }

    /// The surface of `face H[k] = …`: a surface, or `project(S)`.
    pub(super) fn face_surface(&mut self, e: &Expr) -> R<crate::surface::Surface> {
        match self.expr(e)? {
            Value::Surface(s) => Ok(s),
            Value::EdgeMesh(crate::edge_mesh::EdgeMesh {
                shape: crate::edge_mesh::Shape::Projected(s),
                distribution: crate::edge_mesh::Distribution::Uniform,
            }) => Ok(s),
            other => Err(Diagnostic::error(
                codes::TYPE,
                format!(
                    "a face is projected onto a surface, found {}",
                    other.type_name()
                ),
            )
            .label(e.span, "not a surface")
            .help("write face H[k] = project(sphere((x, y, z), r)) (or cylinder, plane, surface(\"wall.stl\")); distributions go on edges")
            .into()),
        }
    }

    /// `face H[k] = project(S)`: the face and its straight edges projected
    /// onto `surface` (its corners must be on it).
    pub(super) fn project_hex_face(
        &mut self,
        block: &str,
        k: usize,
        target: Span,
        surface: crate::surface::Surface,
        span: Span,
    ) -> R<()> {
        let b = self.face_block(
            block,
            k,
            target,
            codes::PROJECTION,
            "an extruded block takes its faces from the 2D block",
            "project the 2D block's edges before extruding: edge B[k] = project(circle(c, r))",
        )?;
        if surface.is_planar() {
            return Err(Diagnostic::error(
                codes::PROJECTION,
                format!(
                    "a {} is 2D: a 3D block face needs a 3D surface",
                    surface.word()
                ),
            )
            .label(span, "a 2D surface")
            .help(
                "project 3D faces onto sphere, cylinder, plane((x, y, z), n) or surface(\"….stl\")",
            )
            .into());
        }
        let corners = crate::mesh::faces::host_face(k);
        let size = (0..4)
            .map(|i| (b.corners[corners[i]] - b.corners[corners[(i + 1) % 4]]).length())
            .fold(0.0, f64::max);
        for &c in &corners {
            let d = surface.distance(b.corners[c]);
            if d > 1e-3 * size {
                let p = b.corners[c];
                return Err(Diagnostic::error(
                    codes::PROJECTION,
                    format!(
                        "corner {c} ({}, {}, {}) of face {k} is {} from the {} (more than 0.1% of the face's size {})",
                        fmt_num(p.x),
                        fmt_num(p.y),
                        fmt_num(p.z),
                        fmt_num(d),
                        surface.word(),
                        fmt_num(size)
                    ),
                )
                .label(span, "the face's corners are not on this surface")
                .help("put the face's corners on the surface, e.g. project((x, y, z), S) for each corner")
                .into());
            }
        }
        for (e, &(p, q)) in crate::blocking::hex::HEX_EDGES.iter().enumerate() {
            if !(corners.contains(&p) && corners.contains(&q)) {
                continue;
            }
            let m = b.edges[e].get_or_insert_with(Default::default);
            if m.shape == crate::edge_mesh::Shape::Line {
                m.shape = crate::edge_mesh::Shape::Projected(surface.clone());
            }
        }
        b.face_surfaces[k] = Some(surface);
        b.built = None;
        Ok(())
    }

    /// `edge H[k] = graded(r) | nodes([...]) | line | arc((x, y, z))` on a
    /// 3D block (edges in VTK order).
    pub(super) fn hex_edge(
        &mut self,
        block: &str,
        k: usize,
        mesh: Option<crate::edge_mesh::EdgeMesh>,
        span: Option<Span>,
        label: Option<&syntax::StrLit>,
        limits: &[(syntax::LimitKind, u32, Span)],
    ) -> R<()> {
        if let Some(l) = label {
            return Err(Diagnostic::error(codes::EDGE_NAME, "an edge of a 3D block is not a boundary patch")
                .label(l.span, "edges of 3D blocks cannot be named")
                .help("name its faces instead: face H[k] named \"inlet\" (faces 0..5 = x-min, x-max, y-min, y-max, z-min, z-max)")
                .into());
        }
        if !limits.is_empty() {
            let mut all = self
                .hex_limits
                .get(name_key(block))
                .cloned()
                .unwrap_or_else(|| vec![EdgeLimits::default(); 12]);
            for &(kind, n, sp) in limits {
                if let Some(l) = all.get_mut(k) {
                    l.set(kind, n, sp);
                }
            }
            self.hex_limits.insert(block.to_string().into(), all);
        }
        let Some(m) = mesh else { return Ok(()) };
        if m.shape.is_2d() {
            return Err(Diagnostic::error(
                codes::EDGE,
                "a 3D block edge needs 3D points (x, y, z)",
            )
            .label(span.unwrap_or_default(), "2D point on a 3D block")
            .help("write arc((x, y, z)) or spline([(x, y, z), …]) (optionally with ratio = r) on 3D blocks")
            .into());
        }
        let b = self
            .hex_blocks
            .get_mut(name_key(block))
            .ok_or(Fail::Poisoned)?;
        if m.shape != crate::edge_mesh::Shape::Line {
            solid::edge_curve(&b.corners, k, &m.shape)
                .map_err(|e| lang_diag(e, span.unwrap_or_default(), "not a curve of this edge"))?;
        }
        if b.built.is_some() && b.refinement.is_none() && b.corners == [DVec3::ZERO; 8] {
            return Err(Diagnostic::error(
                codes::EDGE,
                "an extruded block takes its edges from the 2D block",
            )
            .label(span.unwrap_or_default(), "not allowed here")
            .help("set the 2D block's edges before extruding")
            .into());
        }
        let mut m = m;
        if m.shape == crate::edge_mesh::Shape::Line {
            // a straight edge of a projected face lies on its surface
            if let Some(s) = (0..6)
                .filter(|&f| {
                    let c = crate::mesh::faces::host_face(f);
                    let (p, q) = crate::blocking::hex::HEX_EDGES[k];
                    c.contains(&p) && c.contains(&q)
                })
                .find_map(|f| b.face_surfaces[f].clone())
            {
                m.shape = crate::edge_mesh::Shape::Projected(s);
            }
        }
        b.edges[k] = Some(m);
        b.built = None;
        Ok(())
    }

    /// What the REPL shows for a 3D block: its summary when it can be
    /// built as it is, else its shape.
    pub(super) fn echo_hex(&mut self, name: &str) -> String {
        let Some(b) = self.hex_blocks.get(name_key(name)).cloned() else {
            return format!("3D block {name}");
        };
        if b.built.is_some() || b.divisions.is_some() || b.refinement.is_some() {
            if let Ok(s) = self.solid(&Value::HexBlock(name.to_string()), Span::default()) {
                return solid::describe(&s);
            }
        }
        let shape = self
            .show(&Value::HexShape(Rc::new(b.corners)))
            .unwrap_or_default();
        format!(
            "3D block {name} = {shape} (refine it with pair3d(...) or give divisions [nx, ny, nz])"
        )
    }

    /// The built 3D result of a `HexBlock` or `Solid` value.
    /// The solid of a 3D value: with its mesh, or under `blk check` without.
    pub(super) fn solid(&mut self, v: &Value, span: Span) -> R<Rc<Solid>> {
        self.solid_with(v, span, !self.options.check_only)
    }

    /// The solid of a 3D value, built with its mesh if `want_mesh` (a member
    /// only the mesh can answer asks for it under `blk check` too).
    fn solid_with(&mut self, v: &Value, span: Span, want_mesh: bool) -> R<Rc<Solid>> {
        let have = match v {
            Value::Solid(s) => Some(s.clone()),
            Value::HexBlock(name) => self
                .hex_blocks
                .get(name_key(name))
                .ok_or(Fail::Poisoned)?
                .built
                .clone(),
            other => return Err(type_error("a 3D block", other, span, "")),
        };
        if let Some(s) = have {
            if s.mesh.is_some() || !want_mesh {
                return Ok(s);
            }
            if let Some(source) = s.network.clone() {
                return self.hex_network_from(&source, span, true);
            }
            if let Some(x) = s.extrusion.clone() {
                let mut meshed = self.extrude_again(&x, span)?;
                meshed.name = s.name.clone();
                let meshed = Rc::new(meshed);
                if let Value::HexBlock(name) = v {
                    if let Some(block) = self.hex_blocks.get_mut(name_key(name)) {
                        block.built = Some(meshed.clone());
                    }
                }
                return Ok(meshed);
            }
        }
        match v {
            Value::HexBlock(name) => {
                let block = self.hex_blocks.get(name_key(name)).ok_or(Fail::Poisoned)?;
                let s = Rc::new(
                    solid::build_block3(name, block, want_mesh)
                        .map_err(|e| lang_diag(e, span, "cannot be built"))?,
                );
                if let Some(block) = self.hex_blocks.get_mut(name_key(name)) {
                    block.built = Some(s.clone());
                }
                Ok(s)
            }
            other => Err(type_error("a 3D block", other, span, "")),
        }
    }

    /// An extrusion recorded under `blk check`, rebuilt with its mesh.
    fn extrude_again(&mut self, x: &solid::Extrusion, span: Span) -> R<Solid> {
        let caps = [x.caps[0].as_str(), x.caps[1].as_str()];
        let fail = |message: String| -> Fail {
            Diagnostic::error(codes::EXTRUSION, message)
                .label(span, "its mesh is needed here")
                .help("check the 2D block with `blk run`")
                .into()
        };
        let s = match &x.of {
            solid::Extruded::Block(spec) => {
                let built = crate::build::build(spec, false)
                    .map_err(|e| fail(format!("the extruded block cannot be built: {e:?}")))?;
                solid::extrude(
                    "",
                    solid::Sweep::block(&built),
                    x.layers,
                    x.height,
                    x.ratio,
                    caps,
                    true,
                )
            }
            solid::Extruded::Network(specs) => {
                let net = network::build(specs, &network::NetworkOptions::default())
                    .map_err(|e| fail(format!("the extruded network cannot be built: {e:?}")))?;
                solid::extrude(
                    "",
                    solid::Sweep::network(&net),
                    x.layers,
                    x.height,
                    x.ratio,
                    caps,
                    true,
                )
            }
        };
        s.map_err(|e| lang_diag(e, span, "cannot extrude"))
    }

    pub(super) fn hex_member(
        &mut self,
        v: &Value,
        span: Span,
        field: &str,
        field_span: Span,
    ) -> R<Value> {
        let s = self.solid_with(
            v,
            span,
            !self.options.check_only || solid::needs_mesh(field),
        )?;
        match solid::member(&s, field) {
            Some(Member::Num(x)) => Ok(Value::Number(x)),
            Some(Member::List(xs)) => Ok(Value::List(xs.into_iter().map(Value::Number).collect())),
            Some(Member::Point(p)) => Ok(Value::Point3(p)),
            None => Err(no_member("a 3D block", field, field_span, solid::MEMBERS)),
        }
    }

    pub(super) fn write_hex_block(
        &mut self,
        v: &Value,
        span: Span,
        path: &syntax::StrLit,
        mode: Option<&syntax::Ident>,
        options: output::WriteOptions,
    ) -> R<()> {
        let t = self.write_target(path, mode, options)?;
        let s = self.solid(v, span)?;
        if self.options.check_only {
            return Ok(());
        }
        let Some(mesh) = s.mesh.as_ref() else {
            return Err(Fail::Poisoned);
        };
        let boundary = self.boundary.clone();
        let out = write::HexOutput {
            name: &s.name,
            template: &s.template,
            external: &s.external,
            internal: &s.internal,
            mesh,
            blocking: &s.blocking,
            positions: &s.positions,
            names: &boundary,
        };
        self.write_view_to(&t, &out.view(), path, Some(span), "3D blocks write …/polyMesh, .vtk, .vtu, .msh, .inp, .xyz, blockMeshDict, .csv and .json; nothing was left half-written")
    }
}

impl Session {
    /// `network(H1, H2, …)` of 3D blocks: built now (under `blk check`
    /// without its mesh, with its blocks kept to rebuild it with one).
    pub(super) fn hex_network(
        &mut self,
        names: &[String],
        size: Option<Value>,
        apart: bool,
        fill: crate::mesh::blockmesh_fill::HexFill,
        span: Span,
    ) -> R<Rc<Solid>> {
        let mut blocks = Vec::with_capacity(names.len());
        for n in names {
            let b = self.hex_blocks.get(name_key(n)).ok_or(Fail::Poisoned)?;
            if b.built.is_some() && b.refinement.is_none() && b.corners == [DVec3::ZERO; 8] {
                return Err(Diagnostic::error(
                    codes::NETWORK,
                    format!("{n} is an extruded block; a 3D network joins box/hex blocks"),
                )
                .label(self.hex_span(n).unwrap_or(span), "extruded here")
                .label(span, "in this network")
                .help("extrude the whole 2D network instead: extrude(network(A, B, …), layers = n)")
                .into());
            }
            blocks.push((n.clone(), b.clone()));
        }
        let targets = match &size {
            Some(Value::Field(expr)) => {
                let expr = expr.clone();
                Some(self.hex_edge_targets(&blocks, &expr, span)?)
            }
            _ => None,
        };
        let size = match size {
            Some(Value::Number(x)) => Some(x),
            _ => None,
        };
        let limits = names
            .iter()
            .zip(&blocks)
            .map(|(n, (_, b))| {
                let l = self.hex_limits.get(name_key(n));
                std::array::from_fn(|e| {
                    let mut lim = l
                        .and_then(|l| l.get(e))
                        .map(|l| l.plain())
                        .unwrap_or_default();
                    if let Some(m) = &b.edges[e] {
                        let (i, j) = crate::blocking::hex::HEX_EDGES[e];
                        super::networks::size_limit(m, b.corners[i], b.corners[j], &mut lim);
                    }
                    lim
                })
            })
            .collect();
        let source = solid::HexNetworkSource {
            blocks,
            size,
            targets,
            limits,
            apart,
            fill,
        };
        self.hex_network_from(&source, span, !self.options.check_only)
    }

    /// Wanted counts on every block edge of a 3D network: the edge's length
    /// over the mean of the size field at five points along it.
    fn hex_edge_targets(
        &mut self,
        blocks: &[(String, HexBlock)],
        field: &Expr,
        span: Span,
    ) -> R<Vec<[f64; 12]>> {
        let mut out = Vec::with_capacity(blocks.len());
        for (name, b) in blocks {
            let mut t = [0.0; 12];
            for (e, want) in t.iter_mut().enumerate() {
                let (i, j) = crate::blocking::hex::HEX_EDGES[e];
                let curve = match b.edges[e].as_ref().map(|m| &m.shape) {
                    Some(shape) if *shape != crate::edge_mesh::Shape::Line => {
                        solid::edge_curve(&b.corners, e, shape).ok()
                    }
                    _ => None,
                };
                let at = |u: f64| match &curve {
                    Some(c) => c.at(u),
                    None => b.corners[i].lerp(b.corners[j], u),
                };
                let length = match &curve {
                    Some(c) => c.length(),
                    None => (b.corners[j] - b.corners[i]).length(),
                };
                let mut h = 0.0;
                for k in 0..5 {
                    h += self.eval_field3(field, at((k as f64 + 0.5) / 5.0))? / 5.0;
                }
                let n = length / h;
                if !(n.is_finite() && n <= 1e7) {
                    return Err(Diagnostic::error(
                        codes::SIZE_FIELD,
                        format!(
                            "the element size asks for {} divisions on edge {name}[{e}], more than the 10^7 an edge may have",
                            if n.is_finite() { fmt_num(n.round()) } else { "infinitely many".to_string() },
                        ),
                    )
                    .label(span, "element size too small for this edge")
                    .help("give a size of at least the edge length / 10^7")
                    .into());
                }
                *want = n;
            }
            out.push(t);
        }
        Ok(out)
    }

    fn hex_network_from(
        &self,
        source: &solid::HexNetworkSource,
        span: Span,
        want_mesh: bool,
    ) -> R<Rc<Solid>> {
        let refs: Vec<(&str, &HexBlock)> =
            source.blocks.iter().map(|(n, b)| (n.as_str(), b)).collect();
        let options = network::hex::HexNetworkOptions {
            size: source.size,
            wants: network::hex::SheetWants {
                targets: source.targets.as_deref(),
                limits: Some(&source.limits),
            },
            mesh: want_mesh,
            apart: source.apart,
            fill: source.fill,
        };
        let net = network::hex::build(&refs, &options)
            .map_err(|e| self.hex_network_diag(e, &source.blocks, span))?;
        let parts: Vec<(String, Vec<u32>)> = source
            .blocks
            .iter()
            .zip(&net.external)
            .map(|((n, _), e)| (n.clone(), e.to_vec()))
            .collect();
        Ok(Rc::new(Solid {
            name: "network".to_string(),
            template: "network".to_string(),
            external: net.external.iter().flatten().copied().collect(),
            internal: Vec::new(),
            blocking: net.blocking,
            positions: net.positions,
            mesh: net.mesh,
            jacobian: net.jacobian,
            faces: Default::default(),
            variants: None,
            extrusion: None,
            network: (!want_mesh).then(|| Rc::new(source.clone())),
            parts,
        }))
    }

    fn hex_span(&self, name: &str) -> Option<Span> {
        self.hex_spans.get(name_key(name)).copied()
    }

    /// A 3D network error as a diagnostic naming the blocks, edges and faces.
    fn hex_network_diag(
        &self,
        e: network::hex::HexNetworkError,
        blocks: &[(String, HexBlock)],
        span: Span,
    ) -> Fail {
        use network::hex::{Contact, HexNetworkError as E};
        let name = |b: usize| blocks[b].0.as_str();
        let at = |b: usize| self.hex_span(name(b)).unwrap_or(span);
        let edge = |r: network::hex::HexEdgeRef| format!("{}[{}]", name(r.block), r.edge);
        const FACES: [&str; 6] = ["x-min", "x-max", "y-min", "y-max", "z-min", "z-max"];
        let face = |b: usize, f: usize| format!("face {f} ({}) of {}", FACES[f], name(b));
        let d = match e {
            E::Block { block, error } => Diagnostic::error(
                error.code,
                format!("block {} in the network: {}", name(block), error.message),
            )
            .label(at(block), format!("block {}", name(block)))
            .label(span, "in this network")
            .help(error.help),
            E::Pattern { block } => Diagnostic::error(
                codes::NETWORK,
                format!("block {} uses a pair3d pattern of 2 or 4 parts, whose singularities lie on outer faces", name(block)),
            )
            .label(at(block), "pattern here")
            .label(span, "in this network")
            .help("in a network use pattern = 8 (every outer face regular) or pattern = 1 with corner 0 on the boundary"),
            E::PatternEdges { block, edge: e } => Diagnostic::error(
                codes::NETWORK,
                format!("edge {} of the 8-part pattern block {} is graded or curved", e, name(block)),
            )
            .label(at(block), "pattern = 8 here")
            .label(span, "in this network")
            .help("a mirrored pattern needs straight uniform edges; give the grading to a neighbour's other edges, or use pattern = 1"),
            E::Gap { a, b, distance } => Diagnostic::error(
                codes::GAP,
                format!(
                    "corner {} of {} and corner {} of {} are {} apart: a gap between the blocks",
                    a.1, name(a.0), b.1, name(b.0), fmt_num(distance)
                ),
            )
            .label(at(a.0), format!("block {}", name(a.0)))
            .label(at(b.0), format!("block {}", name(b.0)))
            .help("blocks join where their corners coincide; give both the same point (a named `let` point helps)"),
            E::TJunction { block, corner, other, on } => {
                let where_ = match on {
                    Contact::Edge(k) => format!("edge {k} of {}", name(other)),
                    Contact::Face(f) => face(other, f),
                };
                Diagnostic::error(
                    codes::NON_MATCHING_EDGE,
                    format!(
                        "corner {corner} of {} lies inside {where_}: the blocks do not meet face to face (a T-junction)",
                        name(block)
                    ),
                )
                .label(at(block), format!("block {}", name(block)))
                .label(at(other), format!("block {}", name(other)))
                .help(format!("split {} so that it has a corner there, or move the corner to one of its corners", name(other)))
            }
            E::Overlap { a, b } => Diagnostic::error(
                codes::OVERLAP,
                format!("blocks {} and {} overlap", name(a), name(b)),
            )
            .label(at(a), format!("block {}", name(a)))
            .label(at(b), format!("block {}", name(b)))
            .help("blocks of a network meet at shared faces from opposite sides; move one of them"),
            E::CrowdedFace { blocks: bs } => Diagnostic::error(
                codes::OVERLAP,
                format!(
                    "{} blocks meet at one face: {}",
                    bs.len(),
                    bs.iter().map(|&b| name(b)).collect::<Vec<_>>().join(", ")
                ),
            )
            .label(span, "in this network")
            .help("a face joins at most two blocks, one on each side"),
            E::SplitFace { block, face: f, other, other_face } => {
                let (what, help) = match &blocks[block].1.refinement {
                    Some(HexRefinement::Swept(t)) => (
                        format!("is a cap of the swept template ({}): it carries the 2D template's blocking, which no grid meets", t.describe()),
                        "a swept template joins other blocks with its four faces along the sweep; keep its caps on the boundary, or sweep it along another axis (along = x | y | z)",
                    ),
                    _ => (
                        "carries pair3d's singularity pair (it is at corner 0)".to_string(),
                        "a pair3d block joins other blocks with its faces away from corner 0 (x-max, y-max, z-max); list its corners so that corner 0 is on the boundary",
                    ),
                };
                Diagnostic::error(
                    codes::NETWORK,
                    format!(
                        "{} {what}, but {} meets it with its {} face",
                        face(block, f),
                        name(other),
                        FACES[other_face]
                    ),
                )
                .label(at(block), format!("block {} is refined", name(block)))
                .label(at(other), format!("block {}", name(other)))
                .label(span, "in this network")
                .help(help)
            }
            E::UnmatchedFace { block, face: f } => Diagnostic::error(
                codes::NETWORK,
                format!("the sub-block faces of {} do not lie on one grid of the shared face", face(block, f)),
            )
            .label(at(block), format!("block {}", name(block)))
            .label(span, "in this network")
            .help("share this face with a plain block or keep it on the boundary"),
            E::SheetConflict { chain, first, second } => {
                let steps: Vec<String> = chain.iter().map(|r| edge(*r)).collect();
                Diagnostic::error(
                    codes::CHORD_CONFLICT,
                    format!(
                        "edge {} has {} divisions but edge {} has {}, and one sheet joins them: {}",
                        edge(first.0),
                        first.1,
                        edge(second.0),
                        second.1,
                        steps.join(" → ")
                    ),
                )
                .label(at(first.0.block), format!("{} divisions here", first.1))
                .label(at(second.0.block), format!("{} divisions here", second.1))
                .label(span, "in this network")
                .help(format!(
                    "parallel edges of a plain hex and edges shared by two blocks carry one number; make them equal ({} or {}), or refine a block on the chain with a template (pair3d, or a 2D template swept through it) that changes the number",
                    first.1, second.1
                ))
            }
            E::Infeasible {
                templates,
                fixed,
                bounds,
                minimal,
            } => {
                let mut parts: Vec<String> = templates
                    .iter()
                    .map(|&b| {
                        let t = match &blocks[b].1.refinement {
                            Some(HexRefinement::Swept(t)) => t.describe(),
                            _ => "pair3d".to_string(),
                        };
                        format!("the {t} template of {}", name(b))
                    })
                    .collect();
                parts.extend(fixed.iter().map(|(e, v)| format!("{} = {v}", edge(*e))));
                parts.extend(bounds.iter().map(|(e, lower, v)| {
                    format!("{} {} {v}", edge(*e), if *lower { ">=" } else { "<=" })
                }));
                let mut d = Diagnostic::error(
                    codes::INTERVAL_INFEASIBLE,
                    super::diagnose::conflict_message(&parts, minimal),
                );
                let mut seen = Vec::new();
                for b in templates
                    .iter()
                    .copied()
                    .chain(fixed.iter().map(|(e, _)| e.block))
                {
                    if !seen.contains(&b) {
                        seen.push(b);
                        d = d.label(at(b), format!("block {}", name(b)));
                    }
                }
                for (e, lower, v) in &bounds {
                    let lim = self
                        .hex_limits
                        .get(name_key(name(e.block)))
                        .and_then(|l| l.get(e.edge))
                        .and_then(|l| if *lower { l.min } else { l.max });
                    if let Some((_, sp)) = lim {
                        d = d.label(sp, format!("{} {} {v}", edge(*e), if *lower { ">=" } else { "<=" }));
                    }
                }
                d.label(span, "in this network")
                    .help("change one of these numbers or bounds, or turn a template (corner = …) so that it meets its neighbours")
            }
            E::SizeTooSmall { edge: e, want } => Diagnostic::error(
                codes::SIZE_FIELD,
                format!(
                    "the element size asks for {} divisions on edge {}, more than the 10^7 an edge may have",
                    if want.is_finite() { fmt_num(want.round()) } else { "infinitely many".to_string() },
                    edge(e)
                ),
            )
            .label(span, "element size too small for this edge")
            .help("give a size of at least the edge length / 10^7"),
            E::AssignmentTooLarge => Diagnostic::error(
                codes::INTERVAL_TOO_LARGE,
                "the interval assignment of this 3D network is too large to solve",
            )
            .label(span, "in this network")
            .help("give more division numbers explicitly"),
            E::Unresolved { edges } => {
                let list: Vec<String> = edges.iter().take(8).map(|r| edge(*r)).collect();
                let b = edges.first().map_or(0, |r| r.block);
                Diagnostic::error(
                    codes::UNRESOLVED_DIVISIONS,
                    format!(
                        "no division number reaches the sheet of edges {}{}",
                        list.join(", "),
                        if edges.len() > 8 { ", …" } else { "" }
                    ),
                )
                .label(at(b), format!("block {} has no number along this direction", name(b)))
                .label(span, "in this network")
                .help(format!("give {} divisions, or the network a size: network(…, size = h)", name(b)))
            }
            E::EdgeMeshConflict { a, b } => Diagnostic::error(
                codes::NETWORK_EDGE_MESH,
                format!("shared edge {} = {} has different edge meshes on the two sides", edge(a), edge(b)),
            )
            .label(at(a.block), format!("block {}", name(a.block)))
            .label(at(b.block), format!("block {}", name(b.block)))
            .help("give the edge mesh on one side only; the other block uses it"),
            E::EdgeMesh { edge: r, message } => Diagnostic::error(
                codes::EDGE_MESH,
                format!("edge {}: {message}", edge(r)),
            )
            .label(at(r.block), format!("block {}", name(r.block)))
            .help("give the edge mesh as many nodes as its sheet has divisions + 1"),
            E::NamedInterior { block, face: f, other } => Diagnostic::error(
                codes::INTERIOR_NAME,
                format!(
                    "{} is named {:?} but lies inside the network: it is shared with {}",
                    face(block, f),
                    blocks[block].1.face_names[f].clone().unwrap_or_default(),
                    name(other)
                ),
            )
            .label(at(block), "boundary name on an interior face")
            .label(at(other), format!("block {} on the other side", name(other)))
            .help("names mark boundary patches; remove this one, or name a face on the outer boundary"),
            E::ProjectedInterior { block, face: f, other } => Diagnostic::error(
                codes::PROJECTION,
                format!(
                    "{} is projected onto a surface but lies inside the network: it is shared with {}",
                    face(block, f),
                    name(other)
                ),
            )
            .label(at(block), "projected face inside the network")
            .label(at(other), format!("block {} on the other side", name(other)))
            .help("project faces on the outer boundary only (a shared face follows its edges)"),
            E::ProjectedBlockmeshFill { block, face: f } => Diagnostic::error(
                codes::PROJECTION,
                format!(
                    "{} is projected onto a surface, which fill = \"blockmesh\" cannot keep (it interpolates faces from their edges)",
                    face(block, f)
                ),
            )
            .label(at(block), "projected face")
            .label(span, "fill = \"blockmesh\"")
            .help("leave out fill = \"blockmesh\" (blk's fill projects the face), or the projection"),
            E::Topology(message) => Diagnostic::error(
                codes::TOPOLOGY,
                format!("the network's blocking is inconsistent: {message}"),
            )
            .label(span, "in this network")
            .help("this is a bug; please report the script"),
            E::TooLarge { elements } => Diagnostic::error(
                codes::TOO_LARGE,
                format!(
                    "the network would have {elements} hexes, more than the limit of {}",
                    crate::blocking::max_elements()
                ),
            )
            .label(span, "this network")
            .help(format!("use smaller division numbers, or run with --max-elements {elements} if the machine has the memory (about 100 bytes per hex)")),
            E::Inverted { hexes, of, min } => Diagnostic::error(
                codes::INVERTED_ELEMENTS,
                format!("{hexes} of {of} hexes of the network are inverted (minimum scaled Jacobian {min:.3}); nothing is written"),
            )
            .label(span, "this network")
            .help("check the blocks' corners and arc through-points"),
        };
        d.into()
    }
}
