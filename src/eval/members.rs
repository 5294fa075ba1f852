//! Members of values (`B.N`, `W.elements`, `F.best`) and building blocks on demand.

use super::*;

/// The members of every 2D block (its vertices' names come on top).
pub const BLOCK_MEMBERS: &[&str] = &[
    "N",
    "N0",
    "N1",
    "N2",
    "N3",
    "n",
    "elements",
    "nodes",
    "singular",
    "min_block_angle",
    "min_element_angle",
    "max_element_angle",
    "min_scaled_jacobian",
    "n_regular",
    "corners",
];

impl Session {
    /// Runs `f` with the mesh built also under `blk check`: for a member
    /// only the mesh can answer (node count, element quality).
    pub(super) fn with_mesh<T>(&mut self, f: impl FnOnce(&mut Self) -> R<T>) -> R<T> {
        let check = std::mem::replace(&mut self.options.check_only, false);
        let r = f(self);
        self.options.check_only = check;
        r
    }

    /// Builds (or reuses) a block; maps build errors to diagnostics.
    pub(super) fn ensure_built(&mut self, name: &str, check_only: bool) -> R<Rc<Built>> {
        let st = self.blocks.get(name_key(name)).ok_or(Fail::Poisoned)?;
        let check_only = check_only || self.options.check_only;
        if let Some(b) = &st.built {
            if b.mesh.is_some() || check_only {
                return Ok(b.clone());
            }
        }
        match build::build(&st.spec, check_only) {
            Ok(b) => {
                // hard bounds from `edge B[k] >= n` / `<= n`
                for (k, lim) in st.edge_limits.iter().enumerate() {
                    let n = b.external.get(k).copied().unwrap_or(0);
                    let bad = match (lim.min, lim.max) {
                        (Some((m, sp)), _) if n < m => Some((sp, format!(">= {m}"))),
                        (_, Some((m, sp))) if n > m => Some((sp, format!("<= {m}"))),
                        _ => None,
                    };
                    if let Some((sp, rel)) = bad {
                        return Err(Diagnostic::error(
                            codes::EDGE_BOUND,
                            format!("edge {name}[{k}] has {n} divisions, but it must be {rel}"),
                        )
                        .label(sp, format!("{name}[{k}] {rel}"))
                        .label(st.refine_span.or(st.divisions_span).unwrap_or(st.def_span), format!("this gives {n}"))
                        .help("change the divisions or internal numbers, or put the block in a network so the numbers can be assigned")
                        .into());
                    }
                }
                let b = Rc::new(b);
                if let Some(st) = self.blocks.get_mut(name_key(name)) {
                    st.built = Some(b.clone());
                }
                Ok(b)
            }
            Err(e) => Err(build_diag(st, e).into()),
        }
    }

    pub(super) fn member(
        &mut self,
        v: Value,
        obj_span: Span,
        field: &str,
        field_span: Span,
    ) -> R<Value> {
        match v {
            Value::Point(p) => match field {
                "x" => Ok(Value::Number(p.x)),
                "y" => Ok(Value::Number(p.y)),
                _ => Err(no_member("a point", field, field_span, &["x", "y"])),
            },
            Value::List(items) if field == "len" => Ok(Value::Number(items.len() as f64)),
            Value::Variants(f) => {
                let pick = |i: Option<usize>| -> R<Value> {
                    let i = i.ok_or_else(|| {
                        Fail::from(
                            Diagnostic::error(codes::MEMBER, "no variant of this family can be placed")
                                .label(field_span, "no valid variant")
                                .help("every variant has an inverted sub-block; change the block's divisions"),
                        )
                    })?;
                    Ok(Value::List(
                        f.variants[i]
                            .internal
                            .iter()
                            .map(|&x| Value::Number(x as f64))
                            .collect(),
                    ))
                };
                match field {
                    "best" => pick(f.best),
                    "worst" => pick(f.worst),
                    "count" => Ok(Value::Number(f.variants.len() as f64)),
                    "best_angle" => Ok(Value::Number(
                        f.best
                            .and_then(|i| f.variants[i].min_block_angle_deg)
                            .unwrap_or(f64::NAN),
                    )),
                    "worst_angle" => Ok(Value::Number(
                        f.worst
                            .and_then(|i| f.variants[i].min_block_angle_deg)
                            .unwrap_or(f64::NAN),
                    )),
                    _ => Err(no_member(
                        "a variant family",
                        field,
                        field_span,
                        &["best", "worst", "count", "best_angle", "worst_angle"],
                    )),
                }
            }
            Value::Block(name) => self.block_member(&name, obj_span, field, field_span),
            Value::Network(names) => self.network_member(&names, obj_span, field, field_span),
            Value::UserBlocking(u) => self.user_blocking_member(&u, obj_span, field, field_span),
            Value::HexBlock(_) | Value::Solid(_) => {
                self.hex_member(&v, obj_span, field, field_span)
            }
            Value::Point3(p) => match field {
                "x" => Ok(Value::Number(p.x)),
                "y" => Ok(Value::Number(p.y)),
                "z" => Ok(Value::Number(p.z)),
                _ => Err(no_member("a 3D point", field, field_span, &["x", "y", "z"])),
            },
            other => Err(type_error(
                "a block or a point",
                &other,
                obj_span,
                "has no members",
            )),
        }
    }

    pub(super) fn block_member(
        &mut self,
        name: &str,
        obj_span: Span,
        field: &str,
        field_span: Span,
    ) -> R<Value> {
        let _ = obj_span;
        let st = self
            .blocks
            .get(name_key(name))
            .ok_or(Fail::Poisoned)?
            .clone();
        let num = |x: f64| Ok(Value::Number(x));
        let list = |xs: &[u32]| {
            Ok(Value::List(
                xs.iter().map(|&x| Value::Number(x as f64)).collect(),
            ))
        };
        // a polygon has fewer corners and edges than the names offer
        let sides = st.spec.corners.len();
        let out_of_range = |what: &str| -> Fail {
            Diagnostic::error(
                codes::MEMBER,
                format!(
                    "block {name} has {sides} {what}s, numbered 0..{}",
                    sides.saturating_sub(1)
                ),
            )
            .label(field_span, format!("no such {what}"))
            .help(format!("use {what} numbers below {sides}"))
            .into()
        };
        // corners and given divisions need no build
        match field {
            "C0" | "C1" | "C2" | "C3" => {
                let k = (field.as_bytes()[1] - b'0') as usize;
                return st
                    .spec
                    .corners
                    .get(k)
                    .map(|&p| Value::Point(p))
                    .ok_or_else(|| out_of_range("corner"));
            }
            "corners" => {
                return Ok(Value::List(
                    st.spec.corners.iter().map(|&p| Value::Point(p)).collect(),
                ))
            }
            "variants" => {
                return match &st.variants {
                    Some(f) => Ok(Value::Variants(f.clone())),
                    // the `variants` statement failed and said why
                    None if self.failed_variants.contains(name) => Err(Fail::Poisoned),
                    None => Err(Diagnostic::error(
                        codes::MEMBER,
                        format!("block {name} has no variant family yet"),
                    )
                    .label(field_span, "no family")
                    .help(format!("run `variants {name} with pair()` first"))
                    .into()),
                };
            }
            _ => {}
        }
        // a misspelt member is told before the block is built (whose own
        // errors would only hide the typo)
        let internal_name = field
            .strip_prefix('n')
            .is_some_and(|d| !d.is_empty() && d.bytes().all(|c| c.is_ascii_digit()));
        let template = st
            .spec
            .refinement
            .as_ref()
            .map_or(&template::REGULAR, |r| r.template);
        let template_name = template
            .vertices
            .iter()
            .any(|(v, _)| v.split('=').any(|n| n == field))
            || template.params.contains(&field);
        // polygons and generated templates name their vertices otherwise:
        // only quads of a known layout are checked early
        let known_layout = st.spec.corners.len() == 4;
        if known_layout && !BLOCK_MEMBERS.contains(&field) && !internal_name && !template_name {
            return Err(no_member("a block", field, field_span, BLOCK_MEMBERS));
        }
        let needs_mesh = matches!(
            field,
            "nodes" | "min_element_angle" | "max_element_angle" | "min_scaled_jacobian"
        );
        let b = if needs_mesh {
            self.with_mesh(|s| s.ensure_built(name, false))?
        } else {
            self.ensure_built(name, true)?
        };
        match field {
            "N" => list(&b.external),
            "N0" | "N1" | "N2" | "N3" => {
                let k = (field.as_bytes()[1] - b'0') as usize;
                match b.external.get(k) {
                    Some(&n) => num(n as f64),
                    None => Err(out_of_range("edge")),
                }
            }
            "n" => list(&b.internal),
            "elements" => num(b.elements() as f64),
            "nodes" => num(b.mesh.as_ref().map(|m| m.nodes.len()).unwrap_or(0) as f64),
            "min_block_angle" => num(b.min_block_angle),
            "min_element_angle" => num(b
                .quality
                .map(|q| q.min_element_angle_deg)
                .unwrap_or(f64::NAN)),
            "max_element_angle" => num(b
                .quality
                .map(|q| q.max_element_angle_deg)
                .unwrap_or(f64::NAN)),
            "min_scaled_jacobian" => {
                num(b.quality.map(|q| q.min_scaled_jacobian).unwrap_or(f64::NAN))
            }
            "singular" => Ok(Value::List(
                b.singular().iter().map(|s| Value::Point(s.2)).collect(),
            )),
            "n_regular" => num(build::n_regular(&b.external) as f64),
            _ => {
                if let Some(i) = b.internal_index(field) {
                    return num(b.internal[i] as f64);
                }
                if let Some(v) = b
                    .blocking
                    .vertices
                    .iter()
                    .position(|v| v.name.split('=').any(|n| n == field))
                {
                    return Ok(Value::Point(b.positions[v]));
                }
                let mut fields: Vec<&str> = BLOCK_MEMBERS.to_vec();
                let names: Vec<String> =
                    b.blocking.vertices.iter().map(|v| v.name.clone()).collect();
                fields.extend(names.iter().map(|s| s.as_str()));
                Err(no_member("a block", field, field_span, &fields))
            }
        }
    }

    pub(super) fn network_member(
        &mut self,
        names: &[String],
        span: Span,
        field: &str,
        field_span: Span,
    ) -> R<Value> {
        let needs_mesh = matches!(
            field,
            "nodes" | "min_element_angle" | "max_element_angle" | "min_scaled_jacobian"
        );
        let net = if needs_mesh {
            self.with_mesh(|s| s.network(names, span, false))?
        } else {
            self.network(names, span, true)?
        };
        let num = |x: f64| Ok(Value::Number(x));
        let q = net.quality;
        match field {
            "elements" => num(net.blocking.elements() as f64),
            "nodes" => num(net.mesh.as_ref().map(|m| m.nodes.len()).unwrap_or(0) as f64),
            "blocks" => num(names.len() as f64),
            "shared" => num(net.shared.len() as f64),
            "min_block_angle" => num(net.min_block_angle),
            "min_element_angle" => num(q.map(|q| q.min_element_angle_deg).unwrap_or(f64::NAN)),
            "max_element_angle" => num(q.map(|q| q.max_element_angle_deg).unwrap_or(f64::NAN)),
            "min_scaled_jacobian" => num(q.map(|q| q.min_scaled_jacobian).unwrap_or(f64::NAN)),
            "singular" => Ok(Value::List(
                net.blocking
                    .singular_vertices()
                    .iter()
                    .map(|v| Value::Point(net.positions[v.0 as usize]))
                    .collect(),
            )),
            "N" => Ok(Value::List(
                net.external
                    .iter()
                    .map(|e| Value::List(e.iter().map(|&x| Value::Number(x as f64)).collect()))
                    .collect(),
            )),
            _ => Err(no_member(
                "a network",
                field,
                field_span,
                &[
                    "elements",
                    "nodes",
                    "blocks",
                    "shared",
                    "singular",
                    "N",
                    "min_block_angle",
                    "min_element_angle",
                    "max_element_angle",
                    "min_scaled_jacobian",
                ],
            )),
        }
    }

    pub(super) fn user_blocking_member(
        &mut self,
        u: &UserBlocking,
        span: Span,
        field: &str,
        field_span: Span,
    ) -> R<Value> {
        let p = user_build(u, span, false)?;
        let num = |x: f64| Ok(Value::Number(x));
        let q = p.quality;
        match field {
            "elements" => num(p.blocking.elements() as f64),
            "nodes" => num(p.mesh.as_ref().map(|m| m.nodes.len()).unwrap_or(0) as f64),
            "vertices" => Ok(Value::List(
                p.positions.iter().map(|&x| Value::Point(x)).collect(),
            )),
            "singular" => Ok(Value::List(
                p.blocking
                    .singular_vertices()
                    .iter()
                    .map(|v| Value::Point(p.positions[v.0 as usize]))
                    .collect(),
            )),
            "min_block_angle" => num(p.min_block_angle),
            "min_element_angle" => num(q.map(|q| q.min_element_angle_deg).unwrap_or(f64::NAN)),
            "max_element_angle" => num(q.map(|q| q.max_element_angle_deg).unwrap_or(f64::NAN)),
            "min_scaled_jacobian" => num(q.map(|q| q.min_scaled_jacobian).unwrap_or(f64::NAN)),
            _ => Err(no_member(
                "a blocking",
                field,
                field_span,
                &[
                    "elements",
                    "nodes",
                    "vertices",
                    "singular",
                    "min_block_angle",
                    "min_element_angle",
                    "max_element_angle",
                    "min_scaled_jacobian",
                ],
            )),
        }
    }
}

impl Built {
    pub(super) fn internal_index(&self, field: &str) -> Option<usize> {
        self.template.params.iter().position(|p| *p == field)
    }
}
