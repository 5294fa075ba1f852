//! Expressions: names, tuples, lists, operators, members, indexing; numbers, points and division numbers read from values.

use super::*;

pub(super) fn check_len(v: &[u32], len: Option<usize>, span: Span, what: &str) -> R<()> {
    if let Some(n) = len {
        if v.len() != n {
            return Err(Diagnostic::error(
                codes::ARITY,
                format!("expected {n} {what}s, found {}", v.len()),
            )
            .label(span, format!("expected {n} numbers"))
            .help("a quad block has 4 edges: divisions [N0, N1, N2, N3]")
            .into());
        }
    }
    Ok(())
}

pub(super) fn division_number(v: &Value, span: Span, what: &str) -> R<u32> {
    match v {
        Value::Number(x) => {
            if x.fract() != 0.0 || !x.is_finite() {
                Err(Diagnostic::error(
                    codes::DIVISION,
                    format!("{what} must be a whole number, found {}", fmt_num(*x)),
                )
                .label(span, "not a whole number")
                .help(format!("use {} or {}", x.floor(), x.ceil()))
                .into())
            } else if *x < 0.0 {
                Err(Diagnostic::error(
                    codes::DIVISION,
                    format!("{what} must not be negative, found {}", fmt_num(*x)),
                )
                .label(span, "negative")
                .help("division numbers count elements along an edge: 0, 1, 2, …")
                .into())
            } else if *x > 1e7 {
                Err(Diagnostic::error(
                    codes::DIVISION,
                    format!("{what} {} is too large", fmt_num(*x)),
                )
                .label(span, "too large")
                .help("division numbers above 10,000,000 are refused")
                .into())
            } else {
                Ok(*x as u32)
            }
        }
        other => Err(type_error("a division number", other, span, "")),
    }
}

impl Session {
    /// Evaluates `e`; a number that is not finite (1e309, 0 * 1e309, 1 / 0,
    /// sqrt(-1)) is a diagnostic at the expression that made it, so none
    /// reaches geometry or a file.
    pub(super) fn expr(&mut self, e: &Expr) -> R<Value> {
        let v = self.expr_value(e)?;
        if let Value::Number(x) = v {
            if !x.is_finite() {
                return Err(Diagnostic::error(
                    codes::NUMBER,
                    format!("this expression is {}, not a finite number", fmt_non_finite(x)),
                )
                .label(e.span, "not finite")
                .help("numbers must stay within ±1.8e308; check for a division by zero, an overflow or the root or log of a negative number")
                .into());
            }
        }
        Ok(v)
    }

    pub(super) fn expr_value(&mut self, e: &Expr) -> R<Value> {
        match &e.kind {
            ExprKind::Number(x) => Ok(Value::Number(*x)),
            ExprKind::Str(s) => Ok(Value::Str(s.clone())),
            ExprKind::Name(n) => self.lookup(n, e.span),
            ExprKind::Tuple(items) if items.len() == 3 => {
                let mut c = [0.0; 3];
                for (k, it) in items.iter().enumerate() {
                    let v = self.expr(it)?;
                    c[k] = self.number(&v, it.span)?;
                }
                Ok(Value::Point3(glam::DVec3::from(c)))
            }
            ExprKind::Tuple(items) => {
                if items.len() != 2 {
                    return Err(Diagnostic::error(
                        codes::ARITY,
                        format!("a point has 2 or 3 coordinates, found {}", items.len()),
                    )
                    .label(e.span, "expected a point like (0, 1)")
                    .help("points are written (x, y) or (x, y, z)")
                    .into());
                }
                let x = self.expr(&items[0])?;
                let y = self.expr(&items[1])?;
                Ok(Value::Point(DVec2::new(
                    self.number(&x, items[0].span)?,
                    self.number(&y, items[1].span)?,
                )))
            }
            ExprKind::List(items) => {
                let mut out = Vec::with_capacity(items.len());
                let mut diags = Vec::new();
                for it in items {
                    match self.expr(it) {
                        Ok(v) => out.push(v),
                        Err(Fail::Diags(d)) => diags.extend(d),
                        Err(Fail::Poisoned) => return Err(Fail::Poisoned),
                    }
                }
                if !diags.is_empty() {
                    return Err(Fail::Diags(diags));
                }
                Ok(Value::List(out))
            }
            ExprKind::Neg(inner) => {
                let v = self.expr(inner)?;
                match v {
                    Value::Number(x) => Ok(Value::Number(-x)),
                    Value::Point(p) => Ok(Value::Point(-p)),
                    Value::Point3(p) => Ok(Value::Point3(-p)),
                    other => Err(type_error(
                        "a number or a point",
                        &other,
                        inner.span,
                        "cannot be negated",
                    )),
                }
            }
            ExprKind::Binary(op, l, r) => {
                let lv = self.expr(l)?;
                let rv = self.expr(r)?;
                binary(*op, lv, rv, l.span, r.span, e.span)
            }
            ExprKind::Call(call) => self.call(call),
            ExprKind::Member(obj, field) => {
                let v = self.expr(obj)?;
                self.member(v, obj.span, &field.name, field.span)
            }
            ExprKind::Index(obj, idx) => {
                let v = self.expr(obj)?;
                let iv = self.expr(idx)?;
                let i = self.index_number(&iv, idx.span)?;
                match v {
                    Value::List(items) => items.get(i).cloned().ok_or_else(|| {
                        Diagnostic::error(
                            codes::INDEX,
                            format!("index {i} is out of range for a list of {}", items.len()),
                        )
                        .label(idx.span, "out of range")
                        .help(format!(
                            "valid indices are 0..{}",
                            items.len().saturating_sub(1)
                        ))
                        .into()
                    }),
                    Value::HexBlock(name) if i < 12 => Ok(Value::Edge(name, i)),
                    Value::Blocks(base, prefix) => {
                        self.block_array_index(&base, &prefix, i, idx.span)
                    }
                    Value::Block(name) => {
                        let sides = self
                            .blocks
                            .get(name.as_str())
                            .map(|b| b.spec.corners.len())
                            .unwrap_or(4);
                        if i < sides {
                            Ok(Value::Edge(name, i))
                        } else {
                            Err(Diagnostic::error(
                                codes::INDEX,
                                format!("block {name} has edges 0..{}, not {i}", sides - 1),
                            )
                            .label(idx.span, "no such edge")
                            .help("edge k runs from corner k to corner k+1")
                            .into())
                        }
                    }
                    other => Err(type_error(
                        "a list or a block",
                        &other,
                        obj.span,
                        "cannot be indexed",
                    )),
                }
            }
        }
    }

    pub(super) fn number(&self, v: &Value, span: Span) -> R<f64> {
        match v {
            Value::Number(x) => Ok(*x),
            other => Err(type_error("a number", other, span, "")),
        }
    }

    pub(super) fn index_number(&self, v: &Value, span: Span) -> R<usize> {
        let x = self.number(v, span)?;
        if x < 0.0 || x.fract() != 0.0 {
            return Err(Diagnostic::error(
                codes::INDEX,
                format!("index must be a whole number ≥ 0, found {}", fmt_num(x)),
            )
            .label(span, "not a valid index")
            .help("indices count from 0")
            .into());
        }
        Ok(x as usize)
    }

    pub(super) fn point(&self, v: &Value, span: Span) -> R<DVec2> {
        match v {
            Value::Point(p) => Ok(*p),
            other => Err(Diagnostic::error(
                codes::TYPE,
                format!("expected a point like (0, 1), found {}", other.type_name()),
            )
            .label(span, "expected a point like (0, 1)")
            .help("points are written (x, y)")
            .into()),
        }
    }

    /// Whole non-negative numbers (division numbers).
    pub(super) fn division_list(
        &mut self,
        e: &Expr,
        what: &str,
        len: Option<usize>,
    ) -> R<(Vec<u32>, Vec<Span>)> {
        let items: Vec<&Expr> = match &e.kind {
            ExprKind::List(items) => items.iter().collect(),
            _ => {
                let v = self.expr(e)?;
                return match v {
                    Value::List(vals) => {
                        let mut out = vec![];
                        for x in &vals {
                            out.push(division_number(x, e.span, what)?);
                        }
                        check_len(&out, len, e.span, what)?;
                        Ok((out, vec![e.span; vals.len()]))
                    }
                    other => Err(type_error(
                        "a list of division numbers like [4, 3, 1]",
                        &other,
                        e.span,
                        "",
                    )),
                };
            }
        };
        let mut out = vec![];
        let mut spans = vec![];
        let mut diags = vec![];
        for it in items {
            match self.expr(it) {
                Ok(v) => match division_number(&v, it.span, what) {
                    Ok(n) => {
                        out.push(n);
                        spans.push(it.span);
                    }
                    Err(Fail::Diags(d)) => diags.extend(d),
                    Err(p) => return Err(p),
                },
                Err(Fail::Diags(d)) => diags.extend(d),
                Err(p) => return Err(p),
            }
        }
        if !diags.is_empty() {
            return Err(Fail::Diags(diags));
        }
        check_len(&out, len, e.span, what)?;
        Ok((out, spans))
    }

    pub(super) fn edge_mesh_value(&mut self, e: &Expr) -> R<EdgeMesh> {
        match self.expr(e)? {
            Value::EdgeMesh(m) => Ok(m),
            other => Err(type_error(
                "an edge mesh like graded(2), arc((0.5, 1.2)) or nodes([...])",
                &other,
                e.span,
                "",
            )),
        }
    }
}
