//! Networks and user blockings: building them from the session's blocks, size fields.

use super::*;

/// Builds a user blocking, mapping its errors to diagnostics at `span`.
pub(super) fn user_build(
    u: &UserBlocking,
    span: Span,
    check_only: bool,
) -> R<user_blocking::PlacedBlocking> {
    use UserBlockingError as E;
    user_blocking::build_user(u, check_only).map_err(|e| {
        let (code, msg, help) = match e {
            E::BadIndex { quad, index } => (
                codes::INDEX,
                format!("sub-block {quad} uses vertex {index}, but there are only {} vertices", u.vertices.len()),
                "vertex indices count from 0".to_string(),
            ),
            E::RepeatedCorner { quad } => (codes::DEGENERATE_BLOCK, format!("sub-block {quad} uses a vertex twice"), "give four distinct vertices".into()),
            E::ZeroDims { quad } => (codes::DIVISION, format!("sub-block {quad} has a zero division number"), "every sub-block needs at least 1 × 1 elements".into()),
            E::Clockwise { quad } => (
                codes::CLOCKWISE_BLOCK,
                format!("sub-block {quad} is clockwise at the given vertex positions"),
                "list its vertices counter-clockwise".into(),
            ),
            E::EdgeDivisions { a, b } => (
                codes::DIVISIONS_MISMATCH,
                format!(
                    "the edge shared by sub-block {} (side {}) and sub-block {} (side {}) has {} and {} divisions",
                    a.0, a.1, b.0, b.1, a.2, b.2
                ),
                "opposite sides of a sub-block share a division number; make the chord's numbers equal".into(),
            ),
            E::NonManifold { quads } => (
                codes::OVERLAP,
                format!("sub-blocks {quads:?} meet at one edge from the same side or more than two at once"),
                "every interior edge joins exactly two sub-blocks from opposite sides".into(),
            ),
            E::Unused { vertex } => (codes::UNUSED_VERTEX, format!("vertex {vertex} is in no sub-block"), "remove it or use it".into()),
            E::Singular => (
                codes::SINGULAR_SYSTEM,
                "the block-vertex equations are singular".to_string(),
                "fix at least the boundary vertices".into(),
            ),
            E::Inverted { quads } => (
                codes::INVERTED,
                format!("sub-blocks {quads:?} come out inverted or non-convex after the solve"),
                "change division numbers or fix more vertices".into(),
            ),
            E::Topology(crate::blocking::TopologyError::TooLarge { elements, cap }) => (
                codes::TOO_LARGE,
                format!("the mesh would have {elements} elements, more than the limit of {cap}"),
                format!("use smaller dims, or run with --max-elements {elements} if the machine has the memory"),
            ),
            E::Topology(t) => (codes::TOPOLOGY, format!("inconsistent blocking: {t:?}"), "check the quads".into()),
        };
        Fail::from(Diagnostic::error(code, msg).label(span, "in this blocking").help(help))
    })
}

/// An edge graded by end sizes with a `max_ratio` needs at least the fewest
/// cells that keep the growth within it: a hard lower bound, and the wanted
/// count when the edge has none (the interval assignment then gives the
/// edge the fewest cells that meet both the sizes and the growth bound).
pub(super) fn size_limit(
    m: &crate::edge_mesh::EdgeMesh,
    a: glam::DVec3,
    b: glam::DVec3,
    lim: &mut network::EdgeLimit,
) {
    let crate::edge_mesh::Distribution::Sized {
        first,
        last,
        max_ratio: Some(q),
    } = m.distribution
    else {
        return;
    };
    let Ok(curve) = m.shape.curve(a, b) else {
        return;
    };
    let Some(n) = crate::edge_mesh::sizing::min_cells(curve.length(), first, last, q) else {
        return;
    };
    lim.min = Some(lim.min.map_or(n, |m| m.max(n)));
    if lim.count.is_none() {
        lim.count = Some(n as f64);
    }
}

impl Session {
    /// Builds a network of the named blocks; errors get the blocks' spans.
    pub(super) fn network(
        &mut self,
        names: &[String],
        use_span: Span,
        check_only: bool,
    ) -> R<Rc<network::Network>> {
        let mut specs = Vec::with_capacity(names.len());
        for n in names {
            specs.push(
                self.blocks
                    .get(name_key(n))
                    .ok_or(Fail::Poisoned)?
                    .spec
                    .clone(),
            );
        }
        let targets = match self.network_sizes.get(&names.join(",")).cloned() {
            Some((size, span)) => Some(self.edge_targets(&specs, &size, span)?),
            None => None,
        };
        if let (Some(t), Some(ratio)) = (
            &targets,
            self.network_transitions.get(&names.join(",")).copied(),
        ) {
            network::auto_transitions(&mut specs, t, ratio);
        }
        // a network is rebuilt only when one of its blocks changed
        let key = names.join(",");
        let want_mesh = !(check_only || self.options.check_only);
        let mut resolved_specs = specs.clone();
        let mut assigned_gap = None;
        if let Some((cached_specs, net)) = self.network_cache.get(&key) {
            if *cached_specs == specs {
                if net.mesh.is_some() || !want_mesh {
                    return Ok(net.clone());
                }
                // same blocks: keep the division numbers already assigned
                // (and how close to the optimum they were)
                for (s, e) in resolved_specs.iter_mut().zip(&net.external) {
                    s.divisions = Some(e.clone());
                }
                assigned_gap = Some(net.assignment_gap);
            }
        }
        let limits: Vec<Vec<network::EdgeLimit>> = names
            .iter()
            .zip(&specs)
            .map(|(n, spec)| {
                let mut l: Vec<network::EdgeLimit> = self.blocks[name_key(n)]
                    .edge_limits
                    .iter()
                    .map(EdgeLimits::plain)
                    .collect();
                l.resize(spec.corners.len(), Default::default());
                let k = spec.corners.len();
                for (e, lim) in l.iter_mut().enumerate() {
                    let (a, b) = (spec.corners[e], spec.corners[(e + 1) % k]);
                    size_limit(&spec.edges[e], a.extend(0.0), b.extend(0.0), lim);
                }
                l
            })
            .collect();
        let options = network::NetworkOptions {
            targets: targets.as_deref(),
            limits: Some(&limits),
            mesh: want_mesh,
        };
        let mut net = network::build(&resolved_specs, &options)
            .map_err(|e| Fail::from(self.network_diag(names, e, use_span)))?;
        if let Some(gap) = assigned_gap {
            net.assignment_gap = gap;
        }
        let net = Rc::new(net);
        self.network_cache.insert(key, (specs, net.clone()));
        Ok(net)
    }

    /// Wanted element counts on every block edge: its length over the
    /// element size at its midpoint (a number or a field of x, y).
    pub(super) fn edge_targets(
        &mut self,
        specs: &[BlockSpec],
        size: &Value,
        span: Span,
    ) -> R<Vec<Vec<f64>>> {
        let mut out = Vec::with_capacity(specs.len());
        for s in specs {
            let k = s.corners.len();
            let mut t = Vec::with_capacity(k);
            for e in 0..k {
                let (a, b) = (s.corners[e], s.corners[(e + 1) % k]);
                // mean of the size at five points along the edge
                let mut h = 0.0;
                for i in 0..5 {
                    let p = a.lerp(b, (i as f64 + 0.5) / 5.0);
                    h += match size {
                        Value::Field(expr) => {
                            let expr = expr.clone();
                            self.eval_field(&expr, p)?
                        }
                        Value::Number(x) => *x,
                        _ => 1.0,
                    } / 5.0;
                }
                // a size so small that the count leaves the representable
                // division numbers would otherwise become N = 1 silently
                let want = (b - a).length() / h;
                if !(want.is_finite() && want <= 1e7) {
                    return Err(Diagnostic::error(
                        codes::SIZE_FIELD,
                        format!(
                            "the element size asks for {} divisions on edge {}[{e}], more than the 10^7 an edge may have",
                            if want.is_finite() { fmt_num(want.round()) } else { "infinitely many".to_string() },
                            s.name
                        ),
                    )
                    .label(span, "element size too small for this edge")
                    .help("give a size of at least the edge length / 10^7")
                    .into());
                }
                t.push(want);
            }
            out.push(t);
        }
        Ok(out)
    }

    /// Evaluates a field expression at a point: a positive number.
    pub(super) fn eval_field(&mut self, expr: &Expr, p: DVec2) -> R<f64> {
        self.eval_field_at(
            expr,
            &[("x", p.x), ("y", p.y)],
            &fmt_point(p),
            "(x, y), e.g. field(0.02 + 0.1 * y)",
        )
    }

    /// A field expression's names and types, checked once (at x = y = z =
    /// 0, whatever the sign of the size there: the domain may be elsewhere).
    pub(super) fn check_field(&mut self, expr: &Expr) -> R<()> {
        let v = self.at_coordinates(&[("x", 0.0), ("y", 0.0), ("z", 0.0)], |s| {
            s.expr_value(expr)
        })?;
        self.number(&v, expr.span).map(|_| ())
    }

    /// Runs `f` with the coordinates `at` bound (as numbers), then puts back
    /// whatever those names were bound to before.
    fn at_coordinates<T>(&mut self, at: &[(&str, f64)], f: impl FnOnce(&mut Self) -> T) -> T {
        let saved: Vec<(&str, Option<Binding>)> = at
            .iter()
            .map(|&(k, _)| (k, self.bindings.get(k).cloned()))
            .collect();
        for &(k, x) in at {
            self.bindings
                .insert(Name::from(k), Binding::Value(Value::Number(x)));
        }
        let r = f(self);
        for (k, v) in saved {
            match v {
                Some(v) => {
                    self.bindings.insert(Name::from(k), v);
                }
                None => {
                    self.bindings.remove(name_key(k));
                }
            }
        }
        r
    }

    /// Evaluates a field expression at a 3D point (x, y and z bound).
    pub(super) fn eval_field3(&mut self, expr: &Expr, p: glam::DVec3) -> R<f64> {
        let shown = format!("({}, {}, {})", fmt_num(p.x), fmt_num(p.y), fmt_num(p.z));
        self.eval_field_at(
            expr,
            &[("x", p.x), ("y", p.y), ("z", p.z)],
            &shown,
            "(x, y, z), e.g. field(0.02 + 0.1 * z)",
        )
    }

    /// The field at the coordinates `at` (bound for the evaluation only).
    fn eval_field_at(
        &mut self,
        expr: &Expr,
        at: &[(&str, f64)],
        shown: &str,
        form: &str,
    ) -> R<f64> {
        let v = self.at_coordinates(at, |s| s.expr(expr))?;
        let h = self.number(&v, expr.span)?;
        if !(h.is_finite() && h > 0.0) {
            return Err(Diagnostic::error(
                codes::SIZE_FIELD,
                format!(
                    "the element size is {} at {shown}; it must be positive",
                    fmt_num(h)
                ),
            )
            .label(expr.span, "not a positive size here")
            .help(format!(
                "a size field gives the wanted element length at {form}"
            ))
            .into());
        }
        Ok(h)
    }
}
