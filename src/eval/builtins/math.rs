//! Numbers: `sqrt`, trigonometry in degrees, rounding, `min`/`max`, `len`,
//! `y_plus`.

use super::*;

/// One number in, one out.
pub(super) fn unary(s: &mut Session, a: &Args) -> R<Value> {
    let name = a.name;
    a.arity(1, &format!("{name}(x)"))?;
    a.allow(&[])?;
    let x = s.number(&a.pos[0].0, a.pos[0].1)?;
    let y = match name {
        "sqrt" => {
            if x < 0.0 {
                return Err(Diagnostic::error(
                    codes::DOMAIN,
                    format!("sqrt of a negative number ({})", fmt_num(x)),
                )
                .label(a.pos[0].1, "negative")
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

pub(super) fn atan2(s: &mut Session, a: &Args) -> R<Value> {
    a.arity(2, "atan2(y, x)")?;
    a.allow(&[])?;
    let y = s.number(&a.pos[0].0, a.pos[0].1)?;
    let x = s.number(&a.pos[1].0, a.pos[1].1)?;
    Ok(Value::Number(y.atan2(x).to_degrees()))
}

/// `min` and `max` of numbers and lists of numbers.
pub(super) fn extreme(s: &mut Session, a: &Args) -> R<Value> {
    let name = a.name;
    a.allow(&[])?;
    let mut xs = vec![];
    for (v, sp) in &a.pos {
        match v {
            Value::List(items) => {
                for it in items {
                    xs.push(s.number(it, *sp)?);
                }
            }
            _ => xs.push(s.number(v, *sp)?),
        }
    }
    if xs.is_empty() {
        return Err(
            Diagnostic::error(codes::ARITY, format!("`{name}` needs at least one number"))
                .label(a.span, "no numbers")
                .help(format!("write {name}(a, b) or {name}([a, b, c])"))
                .into(),
        );
    }
    let r = if name == "min" {
        xs.iter().cloned().fold(f64::INFINITY, f64::min)
    } else {
        xs.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
    };
    Ok(Value::Number(r))
}

pub(super) fn len(_: &mut Session, a: &Args) -> R<Value> {
    a.arity(1, "len(list)")?;
    match &a.pos[0].0 {
        Value::List(items) => Ok(Value::Number(items.len() as f64)),
        other => Err(type_error("a list", other, a.pos[0].1, "")),
    }
}

/// `y_plus(target, re, length)`: the first-cell height that gives y+ =
/// `target` on a flat plate of `length` at Reynolds number `re` (based on
/// that length), from the turbulent skin friction Cf = 0.026 Re^(−1/7):
/// u_τ = U √(Cf / 2), ν = U L / Re, so y = y+ ν / u_τ = y+ L / (Re √(Cf / 2)).
pub(super) fn y_plus(s: &mut Session, a: &Args) -> R<Value> {
    a.arity(3, "y_plus(1, 1e6, 1)")?;
    a.allow(&[])?;
    let mut x = [0.0; 3];
    for (k, (v, sp)) in a.pos.iter().enumerate() {
        x[k] = s.number(v, *sp)?;
        if !(x[k].is_finite() && x[k] > 0.0) {
            return Err(Diagnostic::error(
                codes::DOMAIN,
                format!(
                    "y_plus needs a positive {}, found {}",
                    ["target y+", "Reynolds number", "length"][k],
                    fmt_num(x[k])
                ),
            )
            .label(*sp, "not positive")
            .help(
                "y_plus(target y+, Reynolds number of the length, length), e.g. y_plus(1, 1e6, 1)",
            )
            .into());
        }
    }
    let [target, re, length] = x;
    let cf = 0.026 * re.powf(-1.0 / 7.0);
    Ok(Value::Number(target * length / (re * (0.5 * cf).sqrt())))
}
