//! The arithmetic of `#calc "…"` and `#eval{ … }`: numbers, `$var`,
//! `+ - * /`, parentheses, `pi` / `pi()` and a few functions. Anything else
//! (vectors, strings, C++) is an error message, never a guess.

/// Evaluates `text`; `var` gives the value of `$name`.
pub fn eval(text: &str, var: &dyn Fn(&str) -> Result<f64, String>) -> Result<f64, String> {
    let toks = lex(text)?;
    let mut p = P {
        toks,
        pos: 0,
        var,
        depth: 0,
    };
    let x = p.sum()?;
    if p.pos != p.toks.len() {
        return Err(format!("unexpected `{}`", p.toks[p.pos].show()));
    }
    if !x.is_finite() {
        return Err("the result is not a finite number".into());
    }
    Ok(x)
}

#[derive(Debug, Clone, PartialEq)]
enum T {
    Num(f64),
    Var(String),
    Ident(String),
    Op(char),
}

impl T {
    fn show(&self) -> String {
        match self {
            T::Num(x) => x.to_string(),
            T::Var(v) => format!("${v}"),
            T::Ident(i) => i.clone(),
            T::Op(c) => c.to_string(),
        }
    }
}

fn lex(text: &str) -> Result<Vec<T>, String> {
    let chars: Vec<char> = text.chars().collect();
    let mut out = vec![];
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c.is_whitespace() {
            i += 1;
        } else if c.is_ascii_digit() || c == '.' {
            let start = i;
            while i < chars.len() && (chars[i].is_ascii_digit() || chars[i] == '.') {
                i += 1;
            }
            if i < chars.len() && (chars[i] == 'e' || chars[i] == 'E') {
                let mut j = i + 1;
                if j < chars.len() && (chars[j] == '+' || chars[j] == '-') {
                    j += 1;
                }
                if j < chars.len() && chars[j].is_ascii_digit() {
                    i = j;
                    while i < chars.len() && chars[i].is_ascii_digit() {
                        i += 1;
                    }
                }
            }
            let s: String = chars[start..i].iter().collect();
            out.push(T::Num(
                s.parse().map_err(|_| format!("`{s}` is not a number"))?,
            ));
        } else if c == '$' {
            i += 1;
            let braced = i < chars.len() && chars[i] == '{';
            if braced {
                i += 1;
            }
            let start = i;
            while i < chars.len()
                && (chars[i].is_alphanumeric() || matches!(chars[i], '_' | '.' | ':'))
            {
                i += 1;
            }
            let name: String = chars[start..i].iter().collect();
            if braced {
                if i < chars.len() && chars[i] == '}' {
                    i += 1;
                } else {
                    return Err("unterminated `${`".into());
                }
            }
            if name.is_empty() {
                return Err("`$` without a name".into());
            }
            out.push(T::Var(name));
        } else if c.is_alphabetic() || c == '_' {
            let start = i;
            while i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            out.push(T::Ident(chars[start..i].iter().collect()));
        } else if matches!(c, '+' | '-' | '*' | '/' | '(' | ')' | ',') {
            out.push(T::Op(c));
            i += 1;
        } else {
            return Err(format!("`{c}` is not arithmetic"));
        }
    }
    Ok(out)
}

struct P<'a> {
    toks: Vec<T>,
    pos: usize,
    var: &'a dyn Fn(&str) -> Result<f64, String>,
    depth: usize,
}

impl P<'_> {
    fn op(&mut self, c: char) -> bool {
        if self.toks.get(self.pos) == Some(&T::Op(c)) {
            self.pos += 1;
            true
        } else {
            false
        }
    }
    fn sum(&mut self) -> Result<f64, String> {
        self.depth += 1;
        if self.depth > 200 {
            return Err("nested too deeply".into());
        }
        let mut x = self.product()?;
        loop {
            if self.op('+') {
                x += self.product()?;
            } else if self.op('-') {
                x -= self.product()?;
            } else {
                break;
            }
        }
        self.depth -= 1;
        Ok(x)
    }
    fn product(&mut self) -> Result<f64, String> {
        let mut x = self.unary()?;
        loop {
            if self.op('*') {
                x *= self.unary()?;
            } else if self.op('/') {
                let d = self.unary()?;
                if d == 0.0 {
                    return Err("division by zero".into());
                }
                x /= d;
            } else {
                break;
            }
        }
        Ok(x)
    }
    fn unary(&mut self) -> Result<f64, String> {
        if self.op('-') {
            self.depth += 1;
            if self.depth > 200 {
                return Err("nested too deeply".into());
            }
            let x = -self.unary()?;
            self.depth -= 1;
            return Ok(x);
        }
        if self.op('+') {
            return self.unary();
        }
        self.atom()
    }
    fn atom(&mut self) -> Result<f64, String> {
        let Some(t) = self.toks.get(self.pos).cloned() else {
            return Err("the expression ends too early".into());
        };
        self.pos += 1;
        match t {
            T::Num(x) => Ok(x),
            T::Var(v) => (self.var)(&v),
            T::Op('(') => {
                let x = self.sum()?;
                if !self.op(')') {
                    return Err("missing `)`".into());
                }
                Ok(x)
            }
            T::Ident(name) => {
                let mut args = vec![];
                if self.op('(') {
                    if !self.op(')') {
                        loop {
                            args.push(self.sum()?);
                            if self.op(')') {
                                break;
                            }
                            if !self.op(',') {
                                return Err(format!("missing `)` after the arguments of `{name}`"));
                            }
                        }
                    }
                } else if name != "pi" {
                    return Err(format!("`{name}` is not a number or a function call"));
                }
                call(&name, &args)
            }
            T::Op(c) => Err(format!("unexpected `{c}`")),
        }
    }
}

fn call(name: &str, a: &[f64]) -> Result<f64, String> {
    let one = |f: fn(f64) -> f64| match a {
        [x] => Ok(f(*x)),
        _ => Err(format!("`{name}` takes one argument")),
    };
    let two = |f: fn(f64, f64) -> f64| match a {
        [x, y] => Ok(f(*x, *y)),
        _ => Err(format!("`{name}` takes two arguments")),
    };
    match name {
        "pi" if a.is_empty() => Ok(std::f64::consts::PI),
        "sqrt" => one(f64::sqrt),
        "sin" => one(f64::sin),
        "cos" => one(f64::cos),
        "tan" => one(f64::tan),
        "asin" => one(f64::asin),
        "acos" => one(f64::acos),
        "atan" => one(f64::atan),
        "exp" => one(f64::exp),
        "log" => one(f64::ln),
        "log10" => one(f64::log10),
        "abs" | "mag" => one(f64::abs),
        "degToRad" => one(f64::to_radians),
        "radToDeg" => one(f64::to_degrees),
        "pow" => two(f64::powf),
        "atan2" => two(f64::atan2),
        "min" => two(f64::min),
        "max" => two(f64::max),
        _ => Err(format!("unknown function `{name}`")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ev(s: &str) -> Result<f64, String> {
        eval(s, &|v| {
            if v == "a" {
                Ok(3.0)
            } else {
                Err(format!("no {v}"))
            }
        })
    }

    #[test]
    fn arithmetic() {
        assert_eq!(ev("1 + 2*3"), Ok(7.0));
        assert_eq!(ev("(1 + 2)*3"), Ok(9.0));
        assert_eq!(ev("-$a/2"), Ok(-1.5));
        assert_eq!(ev("${a} - 1 - 1"), Ok(1.0));
        assert_eq!(ev("pow(2, 10)"), Ok(1024.0));
        assert_eq!(ev("sqrt(16) + 1e1"), Ok(14.0));
        assert!((ev("cos(pi())").unwrap_or(0.0) + 1.0).abs() < 1e-15);
        assert!((ev("sin(degToRad(90))").unwrap_or(0.0) - 1.0).abs() < 1e-15);
    }

    #[test]
    fn errors() {
        for bad in [
            "", "1 +", "1/0", "(1", "foo(1)", "$b", "1 2", "\"x\"", "sqrt(-1)",
        ] {
            assert!(ev(bad).is_err(), "{bad:?}");
        }
    }
}
