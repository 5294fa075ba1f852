//! Blocks and their refinement: `block`, `refine`, `replica`, `variants`; corner checks.

use super::*;

/// Largest coordinate magnitude blk accepts for a block corner: squares of
/// lengths (areas, Jacobians, the solve's energy) stay far from overflow.
pub const MAX_COORDINATE: f64 = 1e100;

/// Smallest block size accepted, for the same reason at the other end.
pub const MIN_BLOCK_SIZE: f64 = 1e-100;

/// `blk::range` for a block `size` across at distance `far` from the origin
/// (2D and 3D corners).
pub(super) fn out_of_range(size: f64, far: f64, span: Span) -> Fail {
    Diagnostic::error(
        codes::RANGE,
        format!(
            "the block's corners are outside the range blk computes in (coordinates up to {}, blocks at least {} across; this one is {} across, {} from the origin)",
            fmt_num(MAX_COORDINATE),
            fmt_num(MIN_BLOCK_SIZE),
            fmt_num(size),
            fmt_num(far)
        ),
    )
    .label(span, "out of range")
    .help("scale the geometry into the range (e.g. another length unit)")
    .into()
}

/// Corners must be distinct, counter-clockwise and form a convex quad.
pub(super) fn check_corners(c: &[DVec2], value: &Expr) -> R<()> {
    let k = c.len();
    let arg_spans: Vec<Span> = match &value.kind {
        ExprKind::Call(call) if call.args.len() == k => {
            call.args.iter().map(|a| a.value.span).collect()
        }
        _ => vec![value.span; k],
    };
    // tolerances relative to the block's own size, on corners moved to the
    // origin and scaled to unit size (a 1e-12 or a 1e160 square is a square;
    // d² of the latter would overflow); what lies within a few ulps of the
    // coordinates' magnitude cannot be told apart either
    let dist = |a: DVec2, b: DVec2| (a.x - b.x).hypot(a.y - b.y);
    let size = (0..k)
        .flat_map(|i| (0..k).map(move |j| (i, j)))
        .map(|(i, j)| dist(c[i], c[j]))
        .fold(0.0, f64::max);
    let far = c.iter().map(|p| p.abs().max_element()).fold(0.0, f64::max);
    // squared lengths and areas must stay finite in the solve and the
    // quality measures
    if far > MAX_COORDINATE || (size > 0.0 && size < MIN_BLOCK_SIZE) {
        return Err(out_of_range(size, far, value.span));
    }
    let tol = 1e-12_f64.max(64.0 * f64::EPSILON * far / size);
    let u: Vec<DVec2> = c.iter().map(|p| (*p - c[0]) / size).collect();
    for i in 0..k {
        for j in i + 1..k {
            if size == 0.0 || dist(u[i], u[j]) <= tol {
                return Err(Diagnostic::error(
                    codes::DEGENERATE_BLOCK,
                    format!("corners {i} and {j} coincide"),
                )
                .label(arg_spans[i], format!("corner {i}"))
                .label(arg_spans[j], format!("corner {j} is the same point"))
                .help("a block needs distinct corners")
                .into());
            }
        }
    }
    let area = 0.5 * (0..k).map(|i| u[i].perp_dot(u[(i + 1) % k])).sum::<f64>();
    let turns: Vec<f64> = (0..k)
        .map(|i| (u[(i + 1) % k] - u[i]).perp_dot(u[(i + 2) % k] - u[(i + 1) % k]))
        .collect();
    if area.abs() <= tol || turns.iter().all(|t| t.abs() <= tol) {
        return Err(Diagnostic::error(
            codes::DEGENERATE_BLOCK,
            "the block's corners are collinear (zero area)",
        )
        .label(value.span, "zero area")
        .help("give corners that span an area")
        .into());
    }
    if area < 0.0 {
        return Err(
            Diagnostic::error(codes::CLOCKWISE_BLOCK, "the block's corners are clockwise")
                .label(value.span, "corners run clockwise")
                .help("list the corners counter-clockwise, e.g. reverse them: quad(c0, c3, c2, c1)")
                .into(),
        );
    }
    if let Some(i) = turns.iter().position(|&t| t <= 0.0) {
        let corner = (i + 1) % k;
        return Err(Diagnostic::error(
            codes::DEGENERATE_BLOCK,
            format!("the block is not convex at corner {corner}"),
        )
        .label(arg_spans[corner], "re-entrant or straight corner")
        .help("a block needs convex corners; split the region into several blocks")
        .into());
    }
    Ok(())
}

impl Session {
    pub(super) fn define_block(
        &mut self,
        name: &str,
        name_span: Span,
        value: &Expr,
        divisions: Option<&Expr>,
        stmt_span: Span,
    ) -> R<()> {
        let shape = self.expr(value);
        if let Ok(Value::HexShape(_) | Value::Solid(_)) = &shape {
            let v = shape?;
            return self.define_hex_block(name, v, divisions, stmt_span);
        }
        // a shape that failed has no known number of sides: its divisions
        // are checked as numbers only (no arity error caused by the shape)
        let sides = match &shape {
            Ok(Value::Shape(c)) => Some(c.len()),
            Ok(_) => Some(4),
            Err(_) => None,
        };
        let div = divisions.map(|d| self.division_list(d, "external division number", sides));
        let corners = match shape {
            Ok(Value::Shape(c)) => c,
            Ok(other) => {
                return Err(Diagnostic::error(
                    codes::TYPE,
                    format!(
                        "a block is defined by quad(...), found {}",
                        other.type_name()
                    ),
                )
                .label(value.span, "not a block shape")
                .help("write `block B = quad((0, 0), (1, 0), (1, 1), (0, 1))`")
                .into())
            }
            Err(e) => {
                if let Some(Err(Fail::Diags(d2))) = div {
                    if let Fail::Diags(mut d1) = e {
                        d1.extend(d2);
                        return Err(Fail::Diags(d1));
                    }
                }
                return Err(e);
            }
        };
        check_corners(&corners, value)?;
        let (divisions, divisions_span) = match div {
            Some(Ok((n, _))) => {
                if let Some(k) = n.iter().position(|&x| x == 0) {
                    let d = divisions.map(|d| d.span).unwrap_or(stmt_span);
                    return Err(Diagnostic::error(
                        codes::DIVISION,
                        format!("external division number N{k} is 0; a block edge needs at least one division"),
                    )
                    .label(d, "N contains 0")
                    .help("give every block edge at least 1 division")
                    .into());
                }
                (Some(n), divisions.map(|d| d.span))
            }
            Some(Err(e)) => return Err(e),
            None => (None, None),
        };
        let sides_of_block = corners.len();
        let spec = BlockSpec {
            name: name.to_string(),
            edges: vec![EdgeMesh::default(); corners.len()],
            edge_names: (0..corners.len()).map(|k| format!("edge{k}")).collect(),
            edge_named: vec![false; corners.len()],
            corners,
            divisions,
            refinement: None,
        };
        let _ = name_span;
        if !self.blocks.contains_key(name_key(name)) {
            self.block_order.push_back(name.to_string());
        }
        self.blocks.insert(
            name.to_string().into(),
            BlockState {
                spec,
                def_span: stmt_span,
                divisions_span,
                refine_span: None,
                built: None,
                variants: None,
                edge_limits: vec![EdgeLimits::default(); sides_of_block],
                name_spans: vec![None; sides_of_block],
            },
        );
        self.bindings.insert(
            name.to_string().into(),
            Binding::Value(Value::Block(name.to_string())),
        );
        Ok(())
    }

    pub(super) fn block_state(&self, ident: &syntax::Ident) -> R<&BlockState> {
        match self.lookup(&ident.name, ident.span)? {
            Value::Block(b) => self.blocks.get(name_key(&b)).ok_or(Fail::Poisoned),
            other => Err(type_error("a block", &other, ident.span, "")),
        }
    }

    pub(super) fn refine(
        &mut self,
        block: &syntax::Ident,
        call: &Call,
        stmt_span: Span,
        exact: bool,
    ) -> R<()> {
        if let Ok(Value::HexBlock(b)) = self.lookup(&block.name, block.span) {
            return self.refine_hex(&b, call, stmt_span);
        }
        let st = self.block_state(block)?.clone();
        let (mut refinement, auto) = if call.func.name == "replica" {
            (self.replica(&st, call)?, None)
        } else {
            self.template_args(call, st.spec.divisions.clone(), st.spec.corners.len())?
        };
        refinement.exact = exact;
        let def = refinement.template;
        // resolve automatic orientation: the first feasible one (or the best
        // one when choosing) in the order corner 0..3, unmirrored first
        if let Some(orients) = auto {
            let ext = st.spec.divisions.clone();
            let mut best: Option<(f64, Orientation, Internal)> = None;
            for o in orients {
                let mut spec = st.spec.clone();
                spec.refinement = Some(Refinement {
                    orientation: o,
                    ..refinement.clone()
                });
                if let Internal::Given(n) = &refinement.internal {
                    if let Some(e) = &ext {
                        if &o.to_block(&def.external_numbers(n)) != e {
                            continue;
                        }
                    }
                }
                if let Ok(b) = build::build(&spec, true) {
                    let s = b.min_block_angle;
                    if best.as_ref().is_none_or(|(bs, _, _)| s > *bs + 1e-9) {
                        best = Some((s, o, Internal::Given(b.internal.clone())));
                    }
                }
            }
            match best {
                Some((_, o, _)) => refinement.orientation = o,
                None => {
                    return Err(self.infeasible_diag(&st, def, None, call, stmt_span));
                }
            }
        }
        // validate now, so errors point at this statement
        if let (Internal::Given(n), Some(given)) = (&refinement.internal, st.spec.divisions.clone())
        {
            let ext = refinement.orientation.to_block(&def.external_numbers(n));
            if ext != given {
                return Err(self.mismatch_diag(
                    &st,
                    def,
                    refinement.orientation,
                    n,
                    ext,
                    given,
                    call,
                ));
            }
        }
        if let Internal::Choose { min, .. } = refinement.internal {
            if let Some(given) = st.spec.divisions.clone() {
                if !divisions::feasible(
                    def,
                    &refinement.orientation.from_block(&given),
                    Bounds { min },
                ) {
                    return Err(self.infeasible_diag(
                        &st,
                        def,
                        Some(refinement.orientation),
                        call,
                        stmt_span,
                    ));
                }
            }
        }
        let state = self
            .blocks
            .get_mut(name_key(&block.name))
            .ok_or(Fail::Poisoned)?;
        state.spec.refinement = Some(refinement);
        state.refine_span = Some(stmt_span);
        state.built = None;
        // build once now (without the mesh) to report invalid blockings
        // here — unless the divisions are to come from a network's chords
        let deferred = st.spec.divisions.is_none()
            && matches!(
                self.blocks
                    .get(block.name.as_str())
                    .and_then(|b| b.spec.refinement.as_ref())
                    .map(|r| &r.internal),
                Some(Internal::Choose { .. })
            );
        if !deferred {
            self.ensure_built(&block.name, true)?;
        }
        Ok(())
    }

    /// `replica(A)`: A's template and internal numbers, reflected across the
    /// edge this block shares with A (a mirror image of A's refinement, so
    /// that the pair can confine a refinement to their interface).
    pub(super) fn replica(&mut self, st: &BlockState, call: &Call) -> R<Refinement> {
        let arg = match call.args.as_slice() {
            [a] if a.name.is_none() => a,
            _ => {
                return Err(Diagnostic::error(
                    codes::ARITY,
                    "`replica` takes one block: replica(A)",
                )
                .label(call.span, "expected replica(A)")
                .help("name the refined neighbour whose template is mirrored onto this block")
                .into())
            }
        };
        let Value::Block(other) = self.expr(&arg.value)? else {
            return Err(type_error(
                "a block",
                &self.expr(&arg.value)?,
                arg.value.span,
                "",
            ));
        };
        let a = self
            .blocks
            .get(name_key(&other))
            .ok_or(Fail::Poisoned)?
            .clone();
        // A's resolved refinement (with chosen internal numbers)
        let built = self.ensure_built(&other, true)?;
        let Some(ar) = a.spec.refinement.clone() else {
            return Err(Diagnostic::error(
                codes::REPLICA,
                format!("block {other} has no template to mirror"),
            )
            .label(arg.value.span, "not refined")
            .help(format!(
                "refine {other} first, e.g. `refine {other} with pair(...)`"
            ))
            .into());
        };
        let (ka, kb) = (a.spec.corners.len(), st.spec.corners.len());
        // relative to the two blocks' extent (and the coordinates' precision)
        let corners: Vec<DVec2> = a
            .spec
            .corners
            .iter()
            .chain(&st.spec.corners)
            .copied()
            .collect();
        let (lo, hi) = corners.iter().fold(
            (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
            |(lo, hi), p| (lo.min(*p), hi.max(*p)),
        );
        let far = corners
            .iter()
            .map(|p| p.abs().max_element())
            .fold(0.0, f64::max);
        let tol = 1e-9 * (hi - lo).max_element() + 64.0 * f64::EPSILON * far;
        let same = |p: DVec2, q: DVec2| (p - q).length() <= tol;
        let mut shared = None;
        for k in 0..ka {
            for j in 0..kb {
                let (a0, a1) = (a.spec.corners[k], a.spec.corners[(k + 1) % ka]);
                let (b0, b1) = (st.spec.corners[j], st.spec.corners[(j + 1) % kb]);
                if same(a0, b1) && same(a1, b0) {
                    shared = Some((k, j));
                }
            }
        }
        let Some((k, j)) = shared else {
            return Err(Diagnostic::error(
                codes::REPLICA,
                format!("blocks {other} and {} share no edge", st.spec.name),
            )
            .label(arg.value.span, "not a neighbour")
            .label(st.def_span, "this block")
            .help("a replica mirrors a template across a shared edge; the blocks must meet edge to edge")
            .into());
        };
        if ka != kb {
            return Err(Diagnostic::error(
                codes::REPLICA,
                "a replica needs a block with as many sides",
            )
            .label(arg.value.span, "different number of sides")
            .help("mirror onto a block of the same kind")
            .into());
        }
        // reflection across the shared edge: A's corner i ↦ B's corner j+1+k−i
        let oa = ar.orientation;
        let n = kb as i64;
        let corner = (j as i64 + 1 + k as i64 - oa.corner as i64).rem_euclid(n) as u8;
        Ok(Refinement {
            template: ar.template,
            internal: Internal::Given(built.internal.clone()),
            orientation: Orientation::new(corner, !oa.mirror, kb),
            exact: false,
        })
    }

    pub(super) fn variants(&mut self, block: &syntax::Ident, call: &Call) -> R<()> {
        let st = self.block_state(block)?.clone();
        if st.spec.divisions.is_none() {
            return Err(Diagnostic::error(
                codes::NO_DIVISIONS,
                format!(
                    "`variants` needs block {}'s external divisions",
                    st.spec.name
                ),
            )
            .label(block.span, "no divisions")
            .help("give the block `divisions [N0, N1, N2, N3]`")
            .into());
        }
        let (refinement, auto) =
            self.template_args(call, st.spec.divisions.clone(), st.spec.corners.len())?;
        if auto.is_some() {
            return Err(Diagnostic::error(
                codes::ARGUMENT,
                "`variants` takes one orientation, not `auto`",
            )
            .label(call.span, "automatic orientation")
            .help("give corner = k (and mirror = true) explicitly")
            .into());
        }
        let min = match refinement.internal {
            Internal::Choose { min, .. } => min,
            Internal::Given(_) => {
                return Err(Diagnostic::error(
                    codes::ARGUMENT,
                    "`variants` enumerates internal numbers; do not give `n`",
                )
                .label(call.span, "n given")
                .help(format!(
                    "write `variants {} with {}()`",
                    st.spec.name, refinement.template.name
                ))
                .into())
            }
        };
        let def = refinement.template;
        let orient = refinement.orientation;
        let fam = match build::family(&st.spec, def, orient, min) {
            Ok(f) => Rc::new(f),
            Err(BuildError::Infeasible { .. }) => {
                return Err(self.infeasible_diag(&st, def, Some(orient), call, call.span));
            }
            Err(e) => return Err(build_diag(&st, e).into()),
        };
        let table = family_table(&fam, 200);
        self.emit(&table);
        if let Some(s) = self.blocks.get_mut(name_key(&block.name)) {
            s.variants = Some(fam);
        }
        Ok(())
    }
}
