//! Calls of builtin functions.

use super::*;

impl Session {
    pub(super) fn call(&mut self, call: &Call) -> R<Value> {
        let name = call.func.name.as_str();
        if name == "field" {
            // kept unevaluated: x and y are bound where the field is used
            return match call.args.as_slice() {
                [a] if a.name.is_none() => {
                    // evaluate once at the origin to report errors here
                    self.eval_field(&a.value, DVec2::ZERO)?;
                    Ok(Value::Field(Rc::new(a.value.clone())))
                }
                _ => Err(Diagnostic::error(
                    "blk::arity",
                    "`field` takes one expression in x and y",
                )
                .label(call.span, "expected field(expression)")
                .help("write e.g. field(0.02 + 0.1 * y)")
                .into()),
            };
        }
        let mut pos = Vec::new();
        let mut named: BTreeMap<String, (Value, Span, Span)> = BTreeMap::new();
        let mut diags = Vec::new();
        for a in &call.args {
            match self.expr(&a.value) {
                Ok(v) => match &a.name {
                    Some(n) => {
                        named.insert(n.name.clone(), (v, a.value.span, n.span));
                    }
                    None => pos.push((v, a.value.span)),
                },
                Err(Fail::Diags(d)) => diags.extend(d),
                Err(p) => return Err(p),
            }
        }
        if !diags.is_empty() {
            return Err(Fail::Diags(diags));
        }
        let arity = |n: usize, form: &str| -> R<()> {
            if pos.len() != n {
                Err(Diagnostic::error(
                    "blk::arity",
                    format!(
                        "`{name}` takes {n} argument{}, found {}",
                        if n == 1 { "" } else { "s" },
                        pos.len()
                    ),
                )
                .label(call.span, format!("expected {form}"))
                .help(format!("write {form}"))
                .into())
            } else {
                Ok(())
            }
        };
        let unknown_named = |allowed: &[&str]| -> R<()> {
            for (k, (_, _, ns)) in &named {
                if !allowed.contains(&k.as_str()) {
                    let mut d = Diagnostic::error(
                        "blk::argument",
                        format!("`{name}` has no argument `{k}`"),
                    )
                    .label(*ns, "unknown argument");
                    d = match did_you_mean(k, allowed.iter().copied()) {
                        Some(s) => d.help(format!("did you mean `{s}`?")),
                        None if allowed.is_empty() => {
                            d.help(format!("`{name}` takes no named arguments"))
                        }
                        None => d.help(format!("`{name}` takes {}", allowed.join(", "))),
                    };
                    return Err(d.into());
                }
            }
            Ok(())
        };
        match name {
            "box" | "hex" | "extrude" => self.call3(name, &pos, &named, call.span),
            "quad" | "polygon" => {
                if name == "quad" {
                    arity(4, "quad((x0, y0), (x1, y1), (x2, y2), (x3, y3))")?;
                } else if pos.len() < 3 {
                    return Err(Diagnostic::error(
                        "blk::arity",
                        format!("a polygon needs at least 3 corners, found {}", pos.len()),
                    )
                    .label(call.span, "too few corners")
                    .help("write polygon((x0, y0), (x1, y1), (x2, y2), ...) counter-clockwise")
                    .into());
                } else if pos.len() > 32 {
                    return Err(Diagnostic::error(
                        "blk::arity",
                        format!("a polygon has at most 32 corners, found {}", pos.len()),
                    )
                    .label(call.span, "too many corners")
                    .help("split the region into several blocks")
                    .into());
                }
                unknown_named(&[])?;
                let mut c = vec![DVec2::ZERO; pos.len()];
                let mut diags = vec![];
                for (k, (v, sp)) in pos.iter().enumerate() {
                    match self.point(v, *sp) {
                        Ok(p) => c[k] = p,
                        Err(Fail::Diags(d)) => diags.extend(d),
                        Err(p) => return Err(p),
                    }
                }
                if !diags.is_empty() {
                    return Err(Fail::Diags(diags));
                }
                Ok(Value::Shape(c.to_vec()))
            }
            "uniform" | "graded" | "nodes" | "arc" | "line" => {
                let mut em = EdgeMesh::default();
                let allowed: &[&str] = match name {
                    "arc" => &["through", "ratio", "nodes"],
                    "line" => &["ratio", "nodes"],
                    "graded" => &["ratio"],
                    "nodes" => &[],
                    _ => &[],
                };
                unknown_named(allowed)?;
                let mut ratio: Option<(Value, Span)> =
                    named.get("ratio").map(|(v, s, _)| (v.clone(), *s));
                let mut list: Option<(Value, Span)> =
                    named.get("nodes").map(|(v, s, _)| (v.clone(), *s));
                match name {
                    "uniform" => arity(0, "uniform()")?,
                    "line" => arity(0, "line(ratio = 2) or line(nodes = [...])")?,
                    "graded" => {
                        if ratio.is_none() {
                            arity(1, "graded(2.0)")?;
                            ratio = Some(pos[0].clone());
                        } else {
                            arity(0, "graded(ratio = 2.0)")?;
                        }
                    }
                    "nodes" => {
                        arity(1, "nodes([0, 0.2, 0.5, 1])")?;
                        list = Some(pos[0].clone());
                    }
                    _ => {
                        let (v, s) = match named.get("through") {
                            Some((v, s, _)) => {
                                arity(0, "arc(through = (x, y))")?;
                                (v.clone(), *s)
                            }
                            None => {
                                arity(1, "arc((x, y))")?;
                                pos[0].clone()
                            }
                        };
                        em.shape = match v {
                            // 3D block edges: an arc through (x, y, z)
                            Value::Point3(through) => Shape::Arc3 { through },
                            v => Shape::Arc {
                                through: self.point(&v, s)?,
                            },
                        };
                    }
                }
                if let Some((v, sp)) = ratio {
                    let r = self.number(&v, sp)?;
                    if !(r.is_finite() && r > 0.0) {
                        return Err(Diagnostic::error(
                            "blk::edge-mesh",
                            format!("grading ratio must be positive, found {}", fmt_num(r)),
                        )
                        .label(sp, "not a positive ratio")
                        .help("ratio = last cell length / first cell length, e.g. 2 or 0.5")
                        .into());
                    }
                    em.distribution = Distribution::Geometric { ratio: r };
                }
                if let Some((v, sp)) = list {
                    let Value::List(items) = v else {
                        return Err(type_error(
                            "a list of parameters like [0, 0.3, 1]",
                            &v,
                            sp,
                            "",
                        ));
                    };
                    let mut ts = vec![];
                    for it in &items {
                        ts.push(self.number(it, sp)?);
                    }
                    let ok = ts.first() == Some(&0.0)
                        && ts.last() == Some(&1.0)
                        && ts.windows(2).all(|w| w[1] > w[0]);
                    if !ok {
                        return Err(Diagnostic::error(
                            "blk::edge-mesh",
                            "explicit node parameters must start at 0, end at 1 and increase strictly",
                        )
                        .label(sp, "not an increasing list from 0 to 1")
                        .help("e.g. nodes([0, 0.1, 0.3, 0.6, 1]) for 4 divisions")
                        .into());
                    }
                    em.distribution = Distribution::Explicit(ts);
                }
                Ok(Value::EdgeMesh(em))
            }
            "sqrt" | "sin" | "cos" | "tan" | "abs" | "round" | "floor" | "ceil" => {
                arity(1, &format!("{name}(x)"))?;
                unknown_named(&[])?;
                let x = self.number(&pos[0].0, pos[0].1)?;
                let y = match name {
                    "sqrt" => {
                        if x < 0.0 {
                            return Err(Diagnostic::error(
                                "blk::domain",
                                format!("sqrt of a negative number ({})", fmt_num(x)),
                            )
                            .label(pos[0].1, "negative")
                            .help("sqrt needs x ≥ 0")
                            .into());
                        }
                        x.sqrt()
                    }
                    // angles in degrees, as engineers give them
                    "sin" => x.to_radians().sin(),
                    "cos" => x.to_radians().cos(),
                    "tan" => x.to_radians().tan(),
                    "abs" => x.abs(),
                    "round" => x.round(),
                    "floor" => x.floor(),
                    _ => x.ceil(),
                };
                Ok(Value::Number(y))
            }
            "atan2" => {
                arity(2, "atan2(y, x)")?;
                unknown_named(&[])?;
                let y = self.number(&pos[0].0, pos[0].1)?;
                let x = self.number(&pos[1].0, pos[1].1)?;
                Ok(Value::Number(y.atan2(x).to_degrees()))
            }
            "min" | "max" => {
                unknown_named(&[])?;
                let mut xs = vec![];
                for (v, s) in &pos {
                    match v {
                        Value::List(items) => {
                            for it in items {
                                xs.push(self.number(it, *s)?);
                            }
                        }
                        _ => xs.push(self.number(v, *s)?),
                    }
                }
                if xs.is_empty() {
                    return Err(Diagnostic::error(
                        "blk::arity",
                        format!("`{name}` needs at least one number"),
                    )
                    .label(call.span, "no numbers")
                    .help(format!("write {name}(a, b) or {name}([a, b, c])"))
                    .into());
                }
                let r = if name == "min" {
                    xs.iter().cloned().fold(f64::INFINITY, f64::min)
                } else {
                    xs.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
                };
                Ok(Value::Number(r))
            }
            "blocking" => {
                unknown_named(&["vertices", "quads", "dims", "fixed"])?;
                arity(0, "blocking(vertices = [...], quads = [...], dims = [...])")?;
                let get = |k: &str| named.get(k).map(|(v, s, _)| (v.clone(), *s));
                let need = |k: &str| -> R<(Value, Span)> {
                    get(k).ok_or_else(|| {
                        Fail::from(
                            Diagnostic::error("blk::argument", format!("`blocking` needs `{k} = [...]`"))
                                .label(call.span, format!("no {k}"))
                                .help("write blocking(vertices = [(0, 0), …], quads = [[0, 1, 4, 3], …], dims = [4, 4])"),
                        )
                    })
                };
                let (vs, vspan) = need("vertices")?;
                let (qs, qspan) = need("quads")?;
                let Value::List(vs) = vs else {
                    return Err(type_error("a list of points", &vs, vspan, ""));
                };
                let mut vertices = vec![];
                for v in &vs {
                    vertices.push(self.point(v, vspan)?);
                }
                let Value::List(qs) = qs else {
                    return Err(type_error(
                        "a list of quads like [[0, 1, 4, 3]]",
                        &qs,
                        qspan,
                        "",
                    ));
                };
                let idx = |v: &Value| -> R<Vec<usize>> {
                    match v {
                        Value::List(items) => {
                            items.iter().map(|x| self.index_number(x, qspan)).collect()
                        }
                        other => Err(type_error("a list of vertex indices", other, qspan, "")),
                    }
                };
                let mut quads = vec![];
                for q in &qs {
                    let c = idx(q)?;
                    if c.len() != 4 {
                        return Err(Diagnostic::error(
                            "blk::arity",
                            format!("a sub-block has 4 corners, found {}", c.len()),
                        )
                        .label(qspan, "expected [v0, v1, v2, v3]")
                        .help("list each sub-block's vertex indices counter-clockwise")
                        .into());
                    }
                    quads.push([c[0], c[1], c[2], c[3]]);
                }
                // dims: one number for all, [a, b] for all, or one [a, b] per quad
                let dims: Vec<[u32; 2]> = match get("dims") {
                    None => vec![[4, 4]; quads.len()],
                    Some((Value::Number(x), s)) => {
                        let n = division_number(&Value::Number(x), s, "division number")?;
                        vec![[n, n]; quads.len()]
                    }
                    Some((Value::List(items), s)) => {
                        if items.len() == 2 && items.iter().all(|x| matches!(x, Value::Number(_))) {
                            let a = division_number(&items[0], s, "division number")?;
                            let b = division_number(&items[1], s, "division number")?;
                            vec![[a, b]; quads.len()]
                        } else if items.len() == quads.len() {
                            let mut out = vec![];
                            for it in &items {
                                match it {
                                    Value::List(ab) if ab.len() == 2 => out.push([
                                        division_number(&ab[0], s, "division number")?,
                                        division_number(&ab[1], s, "division number")?,
                                    ]),
                                    other => {
                                        return Err(type_error(
                                            "[a, b] divisions of a sub-block",
                                            other,
                                            s,
                                            "",
                                        ))
                                    }
                                }
                            }
                            out
                        } else {
                            return Err(Diagnostic::error(
                                "blk::arity",
                                format!(
                                    "dims has {} entries but there are {} sub-blocks",
                                    items.len(),
                                    quads.len()
                                ),
                            )
                            .label(s, "wrong count")
                            .help("give one [a, b] per sub-block, or one [a, b] for all")
                            .into());
                        }
                    }
                    Some((other, s)) => return Err(type_error("division numbers", &other, s, "")),
                };
                let fixed = match get("fixed") {
                    None => None,
                    Some((v, _)) => Some(idx(&v)?),
                };
                let u = UserBlocking {
                    vertices,
                    quads,
                    dims,
                    fixed,
                };
                user_build(&u, call.span, true)?;
                Ok(Value::UserBlocking(Rc::new(u)))
            }
            "network" => {
                unknown_named(&["size", "transitions"])?;
                let mut names: Vec<String> = Vec::new();
                let add = |v: &Value, sp: Span, names: &mut Vec<String>| -> R<()> {
                    match v {
                        Value::Block(b) => {
                            if names.contains(b) {
                                return Err(Diagnostic::error(
                                    "blk::network",
                                    format!("block {b} is listed twice"),
                                )
                                .label(sp, "again")
                                .help("list every block of the network once")
                                .into());
                            }
                            names.push(b.clone());
                            Ok(())
                        }
                        other => Err(type_error("a block", other, sp, "")),
                    }
                };
                for (v, sp) in &pos {
                    match v {
                        Value::List(items) => {
                            for it in items {
                                add(it, *sp, &mut names)?;
                            }
                        }
                        _ => add(v, *sp, &mut names)?,
                    }
                }
                if names.is_empty() {
                    return Err(Diagnostic::error(
                        "blk::arity",
                        "a network needs at least one block",
                    )
                    .label(call.span, "no blocks")
                    .help("write network(A, B, C)")
                    .into());
                }
                if let Some((v, sp, _)) = named.get("size") {
                    match v {
                        Value::Number(x) if *x > 0.0 => {}
                        Value::Field(_) => {}
                        other => {
                            return Err(type_error(
                                "a positive element size or a field(…) of x and y",
                                other,
                                *sp,
                                "",
                            ));
                        }
                    }
                    self.network_sizes.insert(names.join(","), (v.clone(), *sp));
                } else {
                    self.network_sizes.remove(&names.join(","));
                }
                match named.get("transitions") {
                    Some((Value::Number(r), sp, _)) => {
                        if r.is_nan() || *r <= 1.0 {
                            return Err(Diagnostic::error("blk::argument", "transitions must be a size ratio above 1")
                                .label(*sp, "not a ratio above 1")
                                .help("transitions = 1.5 inserts a transition where opposite edges want counts differing by more than 1.5×")
                                .into());
                        }
                        if !named.contains_key("size") {
                            return Err(Diagnostic::error(
                                "blk::argument",
                                "automatic transitions need a size",
                            )
                            .label(*sp, "no size field")
                            .help("write network(..., size = field(...), transitions = 1.5)")
                            .into());
                        }
                        self.network_transitions.insert(names.join(","), *r);
                    }
                    Some((other, sp, _)) => {
                        return Err(type_error("a size ratio like 1.5", other, *sp, ""))
                    }
                    None => {
                        self.network_transitions.remove(&names.join(","));
                    }
                }
                // build it now (no mesh), so errors point at this call
                self.network(&names, call.span, true)?;
                Ok(Value::Network(Rc::new(names)))
            }
            "len" => {
                arity(1, "len(list)")?;
                match &pos[0].0 {
                    Value::List(items) => Ok(Value::Number(items.len() as f64)),
                    other => Err(type_error("a list", other, pos[0].1, "")),
                }
            }
            _ => {
                if let Some(t) = template::find(name) {
                    return Err(Diagnostic::error(
                        "blk::template-use",
                        format!("`{}` is a refinement template, not a value", t.name),
                    )
                    .label(call.span, "template used as a value")
                    .help(format!(
                        "use it in a refine statement: `refine B with {}(...)`",
                        t.name
                    ))
                    .into());
                }
                let mut d = Diagnostic::error(
                    "blk::unknown-function",
                    format!("unknown function `{name}`"),
                )
                .label(call.func.span, "no such function");
                d = match did_you_mean(name, BUILTINS.iter().copied()) {
                    Some(s) => d.help(format!("did you mean `{s}`?")),
                    None => d.help(format!("functions: {}", BUILTINS.join(", "))),
                };
                Err(d.into())
            }
        }
    }
}
