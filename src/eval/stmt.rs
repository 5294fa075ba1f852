//! Statements: one method per statement kind.

use super::*;

impl Session {
    pub(super) fn stmt(&mut self, stmt: &Stmt, echo: bool) -> R<()> {
        match &stmt.kind {
            StmtKind::Let { name, value } => self.let_stmt(name, value, echo),
            StmtKind::Block {
                target,
                value,
                divisions,
            } => {
                let name = match self.block_target(target, true) {
                    Ok(n) => n,
                    Err(e) => {
                        // an element whose index failed: nothing to poison
                        // but the whole array's later uses stay quiet
                        if target.indices.is_empty() {
                            self.poison(&target.name.name);
                        }
                        return Err(e);
                    }
                };
                self.block_stmt(&name, value, divisions, stmt.span, echo)
            }
            StmtKind::Face {
                target,
                value,
                label,
                patch_type,
            } => self.face_stmt(target, value.as_ref(), label.as_ref(), patch_type),
            StmtKind::Boundary {
                default,
                name,
                patch_type,
            } => self.boundary_stmt(*default, name, patch_type),
            StmtKind::Edge {
                target,
                value,
                label,
                patch_type,
                limits,
            } => self.edge_stmt(target, value, label, patch_type, limits),
            StmtKind::Refine {
                block,
                template,
                exact,
            } => {
                let block = self.block_target(block, false)?;
                self.refine_stmt(&block, template, *exact, stmt.span, echo)
            }
            StmtKind::Variants { block, template } => {
                let block = self.block_target(block, false)?;
                let r = self.variants(&block, template);
                if r.is_err() {
                    self.failed_variants.insert(block.name.clone());
                } else {
                    self.failed_variants.remove(&block.name);
                }
                r
            }
            StmtKind::Constrain {
                lhs,
                op,
                op_span,
                rhs,
            } => self.constrain_stmt(lhs, *op, *op_span, rhs),
            StmtKind::Print { value } => self.print_stmt(value),
            StmtKind::Write {
                value,
                path,
                mode,
                options,
            } => self.write_stmt(value, path, mode, options),
            StmtKind::Expr(e) => self.expr_stmt(e, echo),
            StmtKind::For { var, source, body } => self.for_stmt(var, source, body),
            StmtKind::Fn(def) => {
                let r = self.fn_stmt(def);
                if r.is_err() {
                    self.poison(&def.name.name);
                }
                r
            }
            StmtKind::Param { name, value } => {
                let r = self.param_stmt(name, value, stmt.span);
                if r.is_err() {
                    self.poison(&name.name);
                }
                r
            }
            StmtKind::Use { path } => self.use_stmt(path, stmt.span),
            StmtKind::Scale { value } => self.scale_stmt(value, stmt.span),
        }
    }

    /// `let x = …`: a failed value poisons the name.
    fn let_stmt(&mut self, name: &syntax::Ident, value: &Expr, echo: bool) -> R<()> {
        let v = self.expr(value);
        match v {
            Ok(v) => {
                if echo {
                    let shown = self.show(&v)?;
                    self.emit(&format!("{} = {}", name.name, shown));
                }
                self.bindings
                    .insert(name.name.clone().into(), Binding::Value(v));
                Ok(())
            }
            Err(e) => {
                self.bindings
                    .insert(name.name.clone().into(), Binding::Poisoned);
                Err(e)
            }
        }
    }

    /// `block B = quad(…) [divisions […]]` (or a 3D shape).
    fn block_stmt(
        &mut self,
        name: &syntax::Ident,
        value: &Expr,
        divisions: &Option<Expr>,
        stmt_span: Span,
        echo: bool,
    ) -> R<()> {
        let r = self.define_block(&name.name, name.span, value, divisions.as_ref(), stmt_span);
        // a block outlives the loop or function that defines it
        self.global_names.insert(name.name.clone().into());
        match r {
            Ok(()) => {
                if let Some(made) = self.defined.last_mut() {
                    made.push(if self.hex_blocks.contains_key(name_key(&name.name)) {
                        Value::HexBlock(name.name.clone())
                    } else {
                        Value::Block(name.name.clone())
                    });
                }
                if echo {
                    let text = self.echo_block(&name.name);
                    self.emit(&text);
                }
                Ok(())
            }
            Err(e) => {
                self.bindings
                    .insert(name.name.clone().into(), Binding::Poisoned);
                self.blocks.remove(name_key(&name.name));
                self.block_order.retain(|b| b != &name.name);
                Err(e)
            }
        }
    }

    /// `face H[k] [= project(S)] [named "…" [type …]]` on a 3D block.
    fn face_stmt(
        &mut self,
        target: &Expr,
        value: Option<&Expr>,
        label: Option<&syntax::StrLit>,
        patch_type: &Option<syntax::PatchTypeExpr>,
    ) -> R<()> {
        let (block, k) = match self.expr(target)? {
            Value::Edge(b, k) if self.hex_blocks.contains_key(name_key(&b)) => (b, k),
            other => {
                return Err(Diagnostic::error(
                    codes::TYPE,
                    format!(
                        "`face` needs a face of a 3D block like H[0], found {}",
                        other.type_name()
                    ),
                )
                .label(target.span, "not a 3D block face")
                .help("2D blocks name their edges: edge B[k] named \"wall\"; box/hex blocks their faces 0..5")
                .into())
            }
        };
        // everything is checked before anything changes
        let kind = match (patch_type, label) {
            (Some(t), Some(label)) => Some(self.checked_patch_type(&label.value, t)?),
            _ => None,
        };
        if let Some(e) = value {
            // a face that cannot be projected leaves no block to mesh flat
            let projected = self
                .face_surface(e)
                .and_then(|s| self.project_hex_face(&block, k, target.span, s, e.span));
            if let Err(err) = projected {
                // also when the surface's own statement failed (poisoned)
                self.poison(&block);
                self.hex_blocks.remove(name_key(&block));
                return Err(err);
            }
        }
        if let Some(label) = label {
            self.name_hex_face(&block, k, target.span, label)?;
            if let (Some(t), Some(kind)) = (patch_type, kind) {
                self.record_patch_type(&label.value, kind, t.span);
            }
        }
        Ok(())
    }

    /// `boundary [default] "name" [type …]`.
    fn boundary_stmt(
        &mut self,
        default: bool,
        name: &syntax::StrLit,
        patch_type: &Option<syntax::PatchTypeExpr>,
    ) -> R<()> {
        check_patch_name(&name.value, name.span)?;
        if default {
            // the default is a name like any other: one type, no cyclic
            let kind = match patch_type {
                Some(t) => {
                    let kind = self.checked_patch_type_as(&name.value, t, true)?;
                    if matches!(kind, crate::boundary::PatchKind::Cyclic { .. }) {
                        return Err(Diagnostic::error(
                            codes::PATCH_TYPE,
                            "the default patch cannot be cyclic",
                        )
                        .label(t.span, "cyclic default")
                        .help("the default patch takes every unnamed face; name the periodic edges or faces and give them type cyclic(\"partner\")")
                        .into());
                    }
                    self.record_patch_type(&name.value, kind.clone(), t.span);
                    kind
                }
                None => match self.boundary.kinds.get(&name.value) {
                    Some(crate::boundary::PatchKind::Cyclic { .. }) => {
                        return Err(Diagnostic::error(
                            codes::PATCH_TYPE,
                            format!("{:?} is cyclic and cannot be the default patch", name.value),
                        )
                        .label(name.span, "a cyclic name")
                        .help("choose another name for the unnamed boundary")
                        .into())
                    }
                    Some(k) => k.clone(),
                    None => self.boundary.default.kind.clone(),
                },
            };
            self.boundary.default = crate::boundary::Patch {
                name: name.value.clone(),
                kind,
            };
            return Ok(());
        }
        match patch_type {
            Some(t) => self.set_patch_type(&name.value, t),
            None => Err(Diagnostic::error(
                codes::PATCH_TYPE,
                format!("`boundary \"{}\"` needs a type", name.value),
            )
            .label(name.span, "no type given")
            .help(format!("e.g. boundary \"{}\" type empty", name.value))
            .into()),
        }
    }

    /// `edge B[k] [= edge mesh] [named "…" [type …]] [count n] [>= n] [<= n]`.
    fn edge_stmt(
        &mut self,
        target: &Expr,
        value: &Option<Expr>,
        label: &Option<syntax::StrLit>,
        patch_type: &Option<syntax::PatchTypeExpr>,
        limits: &[syntax::EdgeLimitExpr],
    ) -> R<()> {
        let (block, k) = match self.expr(target)? {
            Value::Edge(b, k) => (b, k),
            other => {
                return Err(Diagnostic::error(
                    codes::TYPE,
                    format!(
                        "`edge` needs a block edge like B[0], found {}",
                        other.type_name()
                    ),
                )
                .label(target.span, "not a block edge")
                .help("block edges are numbered 0..3: edge k runs from corner k to corner k+1")
                .into())
            }
        };
        let mesh = match value {
            Some(v) => match self.edge_mesh_value(v) {
                Ok(m) => Some(m),
                Err(e) => {
                    // the block would be meshed with another edge: it is
                    // silenced, like a block whose refinement failed
                    self.poison(&block);
                    self.hex_blocks.remove(name_key(&block));
                    return Err(e);
                }
            },
            None => None,
        };
        // `count n`, `>= n`, `<= n`: whole numbers >= 1
        let mut parsed = Vec::with_capacity(limits.len());
        for l in limits {
            let v = self.expr(&l.value)?;
            let n = division_number(&v, l.value.span, "edge division number")?;
            if n == 0 {
                return Err(Diagnostic::error(
                    codes::DIVISION,
                    "an edge needs at least one division",
                )
                .label(l.value.span, "0 here")
                .help("give a count or bound of at least 1")
                .into());
            }
            parsed.push((l.kind, n, l.span));
        }
        if self.hex_blocks.contains_key(name_key(&block)) {
            return self.hex_edge(
                &block,
                k,
                mesh,
                value.as_ref().map(|v| v.span),
                label.as_ref(),
                &parsed,
            );
        }
        if let Some(m) = &mesh {
            if m.shape.is_3d() {
                return Err(Diagnostic::error(
                    codes::EDGE,
                    "a 2D block edge needs 2D points (x, y)",
                )
                .label(value.as_ref().map(|v| v.span).unwrap_or_default(), "3D point on a 2D block")
                .help("write arc((x, y)) or spline([(x, y), …]) on 2D blocks; 3D points are for box(...)/hex(...) blocks")
                .into());
            }
        }
        if let Some(l) = label {
            check_patch_name(&l.value, l.span)?;
            if let Some(t) = patch_type {
                self.set_patch_type(&l.value, t)?;
            }
        }
        let st = self
            .blocks
            .get_mut(name_key(&block))
            .ok_or(Fail::Poisoned)?;
        for &(kind, n, sp) in &parsed {
            st.edge_limits[k].set(kind, n, sp);
        }
        if let Some(m) = mesh {
            if let (crate::edge_mesh::Shape::Projected(_), Some(&a), Some(&b)) = (
                &m.shape,
                st.spec.corners.get(k),
                st.spec.corners.get((k + 1) % st.spec.corners.len().max(1)),
            ) {
                // a projection that cannot be made is this statement's
                // error, and leaves no block to mesh with a straight edge
                if let Err(e) = m.shape.curve(a.extend(0.0), b.extend(0.0)) {
                    self.poison(&block);
                    return Err(Diagnostic::error(codes::PROJECTION, format!("edge {block}[{k}]: {e}"))
                        .label(value.as_ref().map(|v| v.span).unwrap_or_default(), "cannot project this edge")
                        .help("put the edge's corners on the surface (project(p, S) gives the nearest point), and keep its chord off a circle's centre")
                        .into());
                }
            }
            st.spec.edges[k] = m;
        }
        if let Some(l) = label {
            check_patch_name(&l.value, l.span)?;
            st.spec.edge_names[k] = l.value.clone();
            st.spec.edge_named[k] = true;
            if let Some(s) = st.name_spans.get_mut(k) {
                *s = Some(l.span);
            }
        }
        st.built = None;
        Ok(())
    }

    /// `refine B with template(…) [exact]`; a failed refinement silences the block.
    fn refine_stmt(
        &mut self,
        block: &syntax::Ident,
        template: &Call,
        exact: bool,
        stmt_span: Span,
        echo: bool,
    ) -> R<()> {
        // a block whose refinement failed is silenced afterwards:
        // its later uses would only repeat the cause (or report a
        // consequence, like the divisions the template was to give)
        if let Err(e) = self.refine(block, template, stmt_span, exact) {
            if !matches!(e, Fail::Poisoned) {
                self.poison(&block.name);
                self.hex_blocks.remove(name_key(&block.name));
            }
            return Err(e);
        }
        if echo {
            let text = if self.hex_blocks.contains_key(name_key(&block.name)) {
                self.echo_hex(&block.name)
            } else {
                self.describe_block(&block.name)?
            };
            self.emit(&text);
        }
        Ok(())
    }

    /// `constrain a op b`: numbers with a relative tolerance, lists and points element-wise.
    fn constrain_stmt(&mut self, lhs: &Expr, op: CmpOp, op_span: Span, rhs: &Expr) -> R<()> {
        let l = self.expr(lhs);
        let r = self.expr(rhs);
        let (l, r) = match (l, r) {
            (Ok(l), Ok(r)) => (l, r),
            (Err(Fail::Diags(mut a)), Err(Fail::Diags(b))) => {
                a.extend(b);
                return Err(Fail::Diags(a));
            }
            (Err(e), _) | (_, Err(e)) => return Err(e),
        };
        // lists and points compare element-wise with == and !=
        if !matches!(l, Value::Number(_)) && matches!(op, CmpOp::Eq | CmpOp::Ne) {
            let (a, b) = (flatten_numbers(&l), flatten_numbers(&r));
            if let (Some(a), Some(b)) = (a, b) {
                let equal = a.len() == b.len()
                    && a.iter()
                        .zip(&b)
                        .all(|(x, y)| (x - y).abs() <= 1e-9 * (1.0 + x.abs().max(y.abs())));
                if equal == (op == CmpOp::Eq) {
                    return Ok(());
                }
                let ls = self.show(&l)?;
                let rs = self.show(&r)?;
                return Err(Diagnostic::error(
                    codes::CONSTRAINT,
                    format!("constraint violated: {ls} {} {rs} is false", op.symbol()),
                )
                .label(lhs.span, format!("this is {ls}"))
                .label(rhs.span, format!("this is {rs}"))
                .help(if equal {
                    "both sides are equal".to_string()
                } else {
                    "the two sides differ".to_string()
                })
                .into());
            }
        }
        let lv = self.number(&l, lhs.span)?;
        let rv = self.number(&r, rhs.span)?;
        let eps = 1e-9 * (1.0 + lv.abs().max(rv.abs()));
        let holds = match op {
            CmpOp::Eq => (lv - rv).abs() <= eps,
            CmpOp::Ne => (lv - rv).abs() > eps,
            CmpOp::Le => lv <= rv + eps,
            CmpOp::Ge => lv + eps >= rv,
            CmpOp::Lt => lv < rv - eps,
            CmpOp::Gt => lv > rv + eps,
        };
        if holds {
            return Ok(());
        }
        Err(Diagnostic::error(
            codes::CONSTRAINT,
            format!(
                "constraint violated: {} {} {} is false",
                fmt_num(lv),
                op.symbol(),
                fmt_num(rv)
            ),
        )
        .label(lhs.span, format!("this is {}", fmt_num(lv)))
        .label(rhs.span, format!("this is {}", fmt_num(rv)))
        .label(op_span, "")
        .help(constraint_help(op, lv, rv))
        .into())
    }

    /// `print v`: blocks, networks and blockings described, other values shown.
    fn print_stmt(&mut self, value: &Expr) -> R<()> {
        let v = self.expr(value)?;
        let text = match &v {
            Value::Block(name) => self.describe_block(name)?,
            Value::Network(names) => self.describe_network(names, value.span)?,
            Value::UserBlocking(u) => self.describe_user_blocking(u, value.span)?,
            Value::HexBlock(_) | Value::Solid(_) => {
                let s = self.solid(&v, value.span)?;
                crate::build::solid::describe(&s)
            }
            _ => self.show(&v)?,
        };
        self.emit(&text);
        Ok(())
    }

    /// `write v "file" [mode]`: the format from the file name.
    fn write_stmt(
        &mut self,
        value: &Expr,
        path: &syntax::StrLit,
        mode: &Option<syntax::Ident>,
        options: &[(syntax::Ident, Expr)],
    ) -> R<()> {
        let v = self.expr(value)?;
        let options = self.write_options(options)?;
        if self.options.preview {
            // checked as a write would be, recorded for the picture
            if !matches!(v, Value::Variants(_)) {
                self.write_target(path, mode.as_ref(), options)?;
            }
            if matches!(
                v,
                Value::Block(_)
                    | Value::Network(_)
                    | Value::UserBlocking(_)
                    | Value::HexBlock(_)
                    | Value::Solid(_)
            ) {
                self.previewed.push_back((v, value.span));
            }
            return Ok(());
        }
        if let Value::Variants(f) = &v {
            if let Some((_, at)) = options.partitions {
                let e = write::polymesh::PartitionError::Format {
                    format: "variant family".to_string(),
                };
                return Err(output::partition_failure(&e, path, at));
            }
            if let Some((_, at)) = options.picture {
                return Err(Diagnostic::error(
                    codes::FORMAT,
                    "picture options are for pictures of meshes, not for a variant family's chart",
                )
                .label(at, "a picture option")
                .help("leave the options out: the chart has one layout")
                .into());
            }
            return self.write_family(f, path);
        }
        if let Value::Network(names) = &v {
            return self.write_network(names, value.span, path, mode.as_ref(), options);
        }
        if let Value::UserBlocking(u) = &v {
            let u = u.clone();
            let t = self.write_target(path, mode.as_ref(), options)?;
            let placed = user_build(&u, value.span, self.options.check_only)?;
            if self.options.check_only {
                return Ok(());
            }
            let merged = output::Merged {
                name: "blocking",
                blocking: &placed.blocking,
                positions: &placed.positions,
                mesh: placed.mesh.as_ref(),
                quality: placed.quality,
            };
            return self.write_merged(merged, &t, path);
        }
        if let Value::HexBlock(_) | Value::Solid(_) = &v {
            return self.write_hex_block(&v, value.span, path, mode.as_ref(), options);
        }
        let Value::Block(name) = v else {
            return Err(Diagnostic::error(
                codes::TYPE,
                format!("`write` needs a block, found {}", v.type_name()),
            )
            .label(value.span, "not a block")
            .help("write a block defined with `block B = quad(...)`")
            .into());
        };
        self.write_block(&name, value.span, path, mode.as_ref(), options)
    }

    /// A bare expression: shown in the REPL, an error in a script.
    fn expr_stmt(&mut self, e: &Expr, echo: bool) -> R<()> {
        // a call of a script function is a statement: it defines blocks
        if let ExprKind::Call(c) = &e.kind {
            if !echo && self.functions.contains_key(c.func.name.as_str()) {
                return self.expr(e).map(|_| ());
            }
        }
        if !echo {
            // in a script a value on its own does nothing: most likely
            // a typo such as `let x = 3 3`
            return Err(Diagnostic::error(
                codes::BARE_EXPRESSION,
                "a value on its own does nothing in a script",
            )
            .label(e.span, "this value is not used")
            .help("write `print …` to show it, or join it to the previous line with an operator")
            .into());
        }
        let v = self.expr(e)?;
        if echo {
            let text = match &v {
                Value::Block(name) => self.describe_block(name)?,
                Value::HexBlock(name) => self.echo_hex(name),
                _ => self.show(&v)?,
            };
            self.emit(&text);
        }
        Ok(())
    }
}
