//! The argument list of a template call:
//! `pair(n = [...] | choose = objective, corner = k | auto, mirror = true | false | auto, zeros = true)`.

use super::*;

/// The named arguments of a template call, as given (each with its span).
struct TemplateCall {
    n: Option<(Vec<u32>, Span)>,
    choose: Option<(Objective, Span)>,
    /// `Some(None)`: `corner = auto`.
    corner: Option<Option<u8>>,
    /// `Some(None)`: `mirror = auto`.
    mirror: Option<Option<bool>>,
    /// The smallest internal number considered (`zeros = true` gives 0).
    min: u32,
}

/// The argument names a template call takes.
const TEMPLATE_ARGS: [&str; 5] = ["n", "choose", "corner", "mirror", "zeros"];

impl Session {
    /// Parses the template call of `refine`/`variants`: the refinement, and
    /// the orientations to try when `corner` or `mirror` is `auto`.
    pub(super) fn template_args(
        &mut self,
        call: &Call,
        divisions: Option<Vec<u32>>,
        sides: usize,
    ) -> R<(Refinement, Option<Vec<Orientation>>)> {
        let def = find_template(call, sides)?;
        let given = self.template_call(call)?;
        let internal = internal_numbers(def, call, &given, divisions.is_some())?;
        let orients = orientations(&given, sides);
        let auto = (orients.len() > 1).then(|| orients.clone());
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

    /// Reads every named argument, collecting every error.
    fn template_call(&mut self, call: &Call) -> R<TemplateCall> {
        let name = call.func.name.as_str();
        let mut given = TemplateCall {
            n: None,
            choose: None,
            corner: None,
            mirror: None,
            min: 1,
        };
        let mut diags = vec![];
        for a in &call.args {
            let Some(an) = &a.name else {
                diags.push(
                    Diagnostic::error(
                        codes::ARGUMENT,
                        format!("`{name}` takes named arguments only"),
                    )
                    .label(a.value.span, "unnamed argument")
                    .help(format!(
                        "write `{name}(n = [...])` or `{name}(choose = max_min_angle)`"
                    )),
                );
                continue;
            };
            let sp = a.value.span;
            let r: R<()> = match an.name.as_str() {
                "n" => self
                    .division_list(&a.value, "internal division number", None)
                    .map(|(v, _)| given.n = Some((v, sp))),
                "choose" => objective_arg(&a.value).map(|o| given.choose = Some((o, sp))),
                "corner" => self.corner_arg(&a.value).map(|c| given.corner = Some(c)),
                "mirror" => self.mirror_arg(&a.value).map(|m| given.mirror = Some(m)),
                "zeros" => zeros_arg(&a.value).map(|z| given.min = z),
                other => Err(unknown_template_arg(name, other, an.span)),
            };
            match r {
                Ok(()) => {}
                Err(Fail::Diags(d)) => diags.extend(d),
                Err(p) => return Err(p),
            }
        }
        if !diags.is_empty() {
            return Err(Fail::Diags(diags));
        }
        Ok(given)
    }

    /// `corner = 0..3` or `corner = auto` (`None`).
    fn corner_arg(&mut self, e: &Expr) -> R<Option<u8>> {
        if matches!(&e.kind, ExprKind::Name(w) if w == "auto") {
            return Ok(None);
        }
        let x = self.expr(e).and_then(|v| self.number(&v, e.span))?;
        if (0.0..4.0).contains(&x) && x.fract() == 0.0 {
            return Ok(Some(x as u8));
        }
        Err(Diagnostic::error(
            codes::ARGUMENT,
            format!("corner must be 0, 1, 2, 3 or auto, found {}", fmt_num(x)),
        )
        .label(e.span, "not a corner")
        .help("corner = k puts the template's corner 0 at block corner k")
        .into())
    }

    /// `mirror = true | yes | 1`, `false | no | 0` or `auto` (`None`).
    fn mirror_arg(&mut self, e: &Expr) -> R<Option<bool>> {
        match &e.kind {
            ExprKind::Name(w) if w == "auto" => return Ok(None),
            ExprKind::Name(w) if w == "true" || w == "yes" => return Ok(Some(true)),
            ExprKind::Name(w) if w == "false" || w == "no" => return Ok(Some(false)),
            _ => {}
        }
        match self.expr(e).and_then(|v| self.number(&v, e.span)) {
            Ok(x) if x == 0.0 || x == 1.0 => Ok(Some(x == 1.0)),
            _ => Err(
                Diagnostic::error(codes::ARGUMENT, "mirror must be true, false or auto")
                    .label(e.span, "not a mirror flag")
                    .help("mirror = true reverses the template's winding")
                    .into(),
            ),
        }
    }
}

/// The template a call names, for a block with `sides` sides.
fn find_template(call: &Call, sides: usize) -> R<&'static TemplateDef> {
    let name = call.func.name.as_str();
    let found = if name == "midpoint" {
        Some(template::midpoint(sides))
    } else {
        template::find(name)
    };
    let Some(def) = found else {
        let names: Vec<&str> = crate::names::templates_2d().collect();
        let mut d = Diagnostic::error(
            codes::UNKNOWN_TEMPLATE,
            format!("unknown template `{name}`"),
        )
        .label(call.func.span, "no such template");
        d = match did_you_mean(name, names.iter().copied()) {
            Some(s) => d
                .help(format!(
                    "did you mean `{s}`? templates: {}",
                    names.join(", ")
                ))
                .fix_word(call.func.span, s),
            None => d.help(format!("templates: {}", names.join(", "))),
        };
        return Err(d.into());
    };
    if def.sides != sides {
        return Err(Diagnostic::error(
            codes::TEMPLATE_SIDES,
            format!("template `{}` needs a {}-sided block, but this block has {sides} sides", def.name, def.sides),
        )
        .label(call.func.span, "wrong template for this block")
        .help(if sides == 4 {
            let names: Vec<&str> = crate::names::quad_templates().collect();
            format!(
                "quad blocks take {} or {}",
                names[..names.len() - 1].join(", "),
                names[names.len() - 1]
            )
        } else {
            format!("a {sides}-sided polygon block takes `midpoint(n = [...])` ({sides} radial numbers)")
        })
        .into());
    }
    Ok(def)
}

fn objective_arg(e: &Expr) -> R<Objective> {
    let word = match &e.kind {
        ExprKind::Name(w) => w.as_str(),
        _ => "",
    };
    Objective::parse(word).ok_or_else(|| {
        Diagnostic::error(codes::ARGUMENT, "unknown objective for `choose`")
            .label(e.span, "not an objective")
            .help(format!(
                "objectives: {}",
                crate::names::objectives_2d().collect::<Vec<_>>().join(", ")
            ))
            .into()
    })
}

fn zeros_arg(e: &Expr) -> R<u32> {
    match &e.kind {
        ExprKind::Name(w) if w == "true" => Ok(0),
        ExprKind::Name(w) if w == "false" => Ok(1),
        _ => Err(
            Diagnostic::error(codes::ARGUMENT, "zeros must be true or false")
                .label(e.span, "not a flag")
                .help("zeros = true also considers internal numbers equal to 0")
                .into(),
        ),
    }
}

fn unknown_template_arg(name: &str, arg: &str, span: Span) -> Fail {
    let mut d = Diagnostic::error(
        codes::ARGUMENT,
        format!("template `{name}` has no argument `{arg}`"),
    )
    .label(span, "unknown argument");
    d = match did_you_mean(arg, TEMPLATE_ARGS.iter().copied()) {
        Some(s) => d.help(format!("did you mean `{s}`?")).fix_word(span, s),
        None => d.help(format!("arguments: {}", TEMPLATE_ARGS.join(", "))),
    };
    d.into()
}

/// The internal numbers: given (`n`, free numbers or the full vector), or
/// to be chosen (`choose`, or by default when the block has divisions).
fn internal_numbers(
    def: &'static TemplateDef,
    call: &Call,
    given: &TemplateCall,
    has_divisions: bool,
) -> R<Internal> {
    let name = call.func.name.as_str();
    let min = given.min;
    match (&given.n, given.choose) {
        (Some(_), Some((_, sp))) => Err(Diagnostic::error(
            codes::ARGUMENT,
            "give either `n` or `choose`, not both",
        )
        .label(sp, "remove this or `n`")
        .help("`n` fixes the internal numbers; `choose` picks them for the block's divisions")
        .into()),
        (Some((v, sp)), None) => Ok(Internal::Given(given_numbers(def, name, v, *sp)?)),
        (None, Some((o, _))) => Ok(Internal::Choose { objective: o, min }),
        (None, None) => {
            if !has_divisions {
                return Err(Diagnostic::error(
                    codes::ARGUMENT,
                    format!("`{name}` needs internal numbers `n = [...]`, or block divisions to choose them from"),
                )
                .label(call.span, "no internal numbers")
                .help(format!("write {name}(n = [...]) or give the block `divisions [N0, N1, N2, N3]`"))
                .into());
            }
            Ok(Internal::Choose {
                objective: Objective::MaxMinAngle,
                min,
            })
        }
    }
}

/// `n = [...]`: the free numbers, or the full vector with the template's
/// fixed entries as they are.
fn given_numbers(def: &TemplateDef, name: &str, v: &[u32], sp: Span) -> R<Vec<u32>> {
    let free = def.free_params();
    let free_names = || -> Vec<&str> { free.iter().map(|&i| def.params[i]).collect() };
    if v.len() == free.len() {
        return Ok(def.expand(v));
    }
    if v.len() == def.params.len() && !def.fixed.is_empty() {
        for &(i, fv) in def.fixed {
            if v[i] != fv {
                return Err(Diagnostic::error(
                    codes::TEMPLATE_FIXED,
                    format!(
                        "`{name}` fixes {} = {fv}, but n gives {}",
                        def.params[i], v[i]
                    ),
                )
                .label(sp, "conflicting internal numbers")
                .help(format!(
                    "give the {} free numbers [{}]",
                    free.len(),
                    free_names().join(", ")
                ))
                .into());
            }
        }
        return Ok(v.to_vec());
    }
    let names = free_names();
    Err(Diagnostic::error(
        codes::ARITY,
        format!(
            "`{name}` has {} internal numbers, found {}",
            free.len(),
            v.len()
        ),
    )
    .label(sp, format!("expected [{}]", names.join(", ")))
    .help(format!("write {name}(n = [{}])", names.join(", ")))
    .into())
}

/// The orientations a call allows: one, or every corner and/or mirror
/// image under `auto` (unmirrored first, corners in order).
fn orientations(given: &TemplateCall, sides: usize) -> Vec<Orientation> {
    let corners: Vec<u8> = match given.corner {
        Some(Some(k)) => vec![k],
        Some(None) => vec![0, 1, 2, 3],
        None => vec![0],
    };
    let mirrors: Vec<bool> = match given.mirror {
        Some(Some(m)) => vec![m],
        Some(None) => vec![false, true],
        None => vec![false],
    };
    mirrors
        .iter()
        .flat_map(|&m| corners.iter().map(move |&c| Orientation::new(c, m, sides)))
        .collect()
}
