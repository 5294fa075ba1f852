//! The argument list of a template call (`pair(n = [...], choose = ..., corner = ..., mirror = ..., zeros = ...)`).

use super::*;

impl Session {
    /// Parses the template call of `refine`/`variants`.
    pub(super) fn template_args(
        &mut self,
        call: &Call,
        divisions: Option<Vec<u32>>,
        sides: usize,
    ) -> R<(Refinement, Option<Vec<Orientation>>)> {
        let name = call.func.name.as_str();
        let found = if name == "midpoint" {
            Some(template::midpoint(sides))
        } else {
            template::find(name)
        };
        let Some(def) = found else {
            let names: Vec<&str> = template::template_names();
            let mut d = Diagnostic::error(
                "blk::unknown-template",
                format!("unknown template `{name}`"),
            )
            .label(call.func.span, "no such template");
            d = match did_you_mean(name, names.iter().copied()) {
                Some(s) => d.help(format!(
                    "did you mean `{s}`? templates: {}",
                    names.join(", ")
                )),
                None => d.help(format!("templates: {}", names.join(", "))),
            };
            return Err(d.into());
        };
        if def.sides != sides {
            return Err(Diagnostic::error(
                "blk::template-sides",
                format!("template `{}` needs a {}-sided block, but this block has {sides} sides", def.name, def.sides),
            )
            .label(call.func.span, "wrong template for this block")
            .help(if sides == 4 {
                "quad blocks take pair, pair_apart, refine3, refine2, quadtree or midpoint".to_string()
            } else {
                format!("a {sides}-sided polygon block takes `midpoint(n = [...])` ({sides} radial numbers)")
            })
            .into());
        }
        let mut n_arg: Option<(Vec<u32>, Span, Vec<Span>)> = None;
        let mut choose: Option<(Objective, Span)> = None;
        let mut corner: Option<(Option<u8>, Span)> = None;
        let mut mirror: Option<(Option<bool>, Span)> = None;
        let mut min = 1u32;
        let mut diags = vec![];
        for a in &call.args {
            let Some(an) = &a.name else {
                diags.push(
                    Diagnostic::error(
                        "blk::argument",
                        format!("`{name}` takes named arguments only"),
                    )
                    .label(a.value.span, "unnamed argument")
                    .help(format!(
                        "write `{name}(n = [...])` or `{name}(choose = max_min_angle)`"
                    )),
                );
                continue;
            };
            match an.name.as_str() {
                "n" => match self.division_list(&a.value, "internal division number", None) {
                    Ok((v, spans)) => n_arg = Some((v, a.value.span, spans)),
                    Err(Fail::Diags(d)) => diags.extend(d),
                    Err(p) => return Err(p),
                },
                "choose" => {
                    let word = match &a.value.kind {
                        ExprKind::Name(w) => w.clone(),
                        _ => String::new(),
                    };
                    match Objective::parse(&word) {
                        Some(o) => choose = Some((o, a.value.span)),
                        None => diags.push(
                            Diagnostic::error("blk::argument", "unknown objective for `choose`")
                                .label(a.value.span, "not an objective")
                                .help(format!("objectives: {}", Objective::ALL.join(", "))),
                        ),
                    }
                }
                "corner" => match &a.value.kind {
                    ExprKind::Name(w) if w == "auto" => corner = Some((None, a.value.span)),
                    _ => match self
                        .expr(&a.value)
                        .and_then(|v| self.number(&v, a.value.span))
                    {
                        Ok(x) if (0.0..4.0).contains(&x) && x.fract() == 0.0 => {
                            corner = Some((Some(x as u8), a.value.span))
                        }
                        Ok(x) => diags.push(
                            Diagnostic::error(
                                "blk::argument",
                                format!("corner must be 0, 1, 2, 3 or auto, found {}", fmt_num(x)),
                            )
                            .label(a.value.span, "not a corner")
                            .help("corner = k puts the template's corner 0 at block corner k"),
                        ),
                        Err(Fail::Diags(d)) => diags.extend(d),
                        Err(p) => return Err(p),
                    },
                },
                "mirror" => match &a.value.kind {
                    ExprKind::Name(w) if w == "auto" => mirror = Some((None, a.value.span)),
                    ExprKind::Name(w) if w == "true" || w == "yes" => {
                        mirror = Some((Some(true), a.value.span))
                    }
                    ExprKind::Name(w) if w == "false" || w == "no" => {
                        mirror = Some((Some(false), a.value.span))
                    }
                    _ => match self
                        .expr(&a.value)
                        .and_then(|v| self.number(&v, a.value.span))
                    {
                        Ok(x) if x == 0.0 || x == 1.0 => {
                            mirror = Some((Some(x == 1.0), a.value.span))
                        }
                        _ => diags.push(
                            Diagnostic::error(
                                "blk::argument",
                                "mirror must be true, false or auto",
                            )
                            .label(a.value.span, "not a mirror flag")
                            .help("mirror = true reverses the template's winding"),
                        ),
                    },
                },
                "zeros" => match &a.value.kind {
                    ExprKind::Name(w) if w == "true" => min = 0,
                    ExprKind::Name(w) if w == "false" => min = 1,
                    _ => diags.push(
                        Diagnostic::error("blk::argument", "zeros must be true or false")
                            .label(a.value.span, "not a flag")
                            .help("zeros = true also considers internal numbers equal to 0"),
                    ),
                },
                other => {
                    let allowed = ["n", "choose", "corner", "mirror", "zeros"];
                    let mut d = Diagnostic::error(
                        "blk::argument",
                        format!("template `{name}` has no argument `{other}`"),
                    )
                    .label(an.span, "unknown argument");
                    d = match did_you_mean(other, allowed.iter().copied()) {
                        Some(s) => d.help(format!("did you mean `{s}`?")),
                        None => d.help("arguments: n, choose, corner, mirror, zeros"),
                    };
                    diags.push(d);
                }
            }
        }
        if !diags.is_empty() {
            return Err(Fail::Diags(diags));
        }
        let free = def.free_params();
        let internal = match (n_arg, choose) {
            (Some(_), Some((_, sp))) => {
                return Err(Diagnostic::error(
                    "blk::argument",
                    "give either `n` or `choose`, not both",
                )
                .label(sp, "remove this or `n`")
                .help(
                    "`n` fixes the internal numbers; `choose` picks them for the block's divisions",
                )
                .into())
            }
            (Some((v, sp, _)), None) => {
                let full_len = def.params.len();
                let n = if v.len() == free.len() {
                    def.expand(&v)
                } else if v.len() == full_len && !def.fixed.is_empty() {
                    // full vector given: fixed entries must match
                    for &(i, fv) in def.fixed {
                        if v[i] != fv {
                            return Err(Diagnostic::error(
                                "blk::template-fixed",
                                format!(
                                    "`{name}` fixes {} = {fv}, but n gives {}",
                                    def.params[i], v[i]
                                ),
                            )
                            .label(sp, "conflicting internal numbers")
                            .help(format!(
                                "give the {} free numbers [{}]",
                                free.len(),
                                free.iter()
                                    .map(|&i| def.params[i])
                                    .collect::<Vec<_>>()
                                    .join(", ")
                            ))
                            .into());
                        }
                    }
                    v.clone()
                } else {
                    let names: Vec<&str> = free.iter().map(|&i| def.params[i]).collect();
                    return Err(Diagnostic::error(
                        "blk::arity",
                        format!(
                            "`{name}` has {} internal numbers, found {}",
                            free.len(),
                            v.len()
                        ),
                    )
                    .label(sp, format!("expected [{}]", names.join(", ")))
                    .help(format!("write {name}(n = [{}])", names.join(", ")))
                    .into());
                };
                // zeros allowed only where a template can collapse them
                Internal::Given(n)
            }
            (None, Some((o, _))) => Internal::Choose { objective: o, min },
            (None, None) => {
                if divisions.is_none() {
                    return Err(Diagnostic::error(
                        "blk::argument",
                        format!("`{name}` needs internal numbers `n = [...]`, or block divisions to choose them from"),
                    )
                    .label(call.span, "no internal numbers")
                    .help(format!("write {name}(n = [...]) or give the block `divisions [N0, N1, N2, N3]`"))
                    .into());
                }
                Internal::Choose {
                    objective: Objective::MaxMinAngle,
                    min,
                }
            }
        };
        let corners: Vec<u8> = match corner {
            Some((Some(k), _)) => vec![k],
            Some((None, _)) => vec![0, 1, 2, 3],
            None => vec![0],
        };
        let mirrors: Vec<bool> = match mirror {
            Some((Some(m), _)) => vec![m],
            Some((None, _)) => vec![false, true],
            None => vec![false],
        };
        let orients: Vec<Orientation> = mirrors
            .iter()
            .flat_map(|&m| corners.iter().map(move |&c| Orientation::new(c, m, sides)))
            .collect();
        let auto = if orients.len() > 1 {
            Some(orients.clone())
        } else {
            None
        };
        Ok((
            Refinement {
                template: def,
                internal,
                orientation: orients[0],
                exact: false,
            },
            auto,
        ))
    }
}
