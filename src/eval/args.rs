//! One reader for the arguments of a builtin call: positional values in
//! order, named values by name, and the checks every builtin shares (how
//! many positional arguments, which names are allowed).

use super::*;

/// The evaluated arguments of a call `name(a, b, k = v)`.
pub(super) struct Args<'a> {
    /// The function's name, as written.
    pub name: &'a str,
    /// The whole call, for messages about the call as a whole.
    pub span: Span,
    /// Positional arguments with their spans.
    pub pos: Vec<(Value, Span)>,
    /// Named arguments: value, value span, name span.
    pub named: BTreeMap<String, (Value, Span, Span)>,
}

impl Args<'_> {
    /// Exactly `n` positional arguments; `form` shows the call as it should
    /// be written.
    pub fn arity(&self, n: usize, form: &str) -> R<()> {
        self.count(n, form, "argument")
    }

    /// As [`Args::arity`], for builtins that also take named arguments.
    pub fn arity_positional(&self, n: usize, form: &str) -> R<()> {
        self.count(n, form, "positional argument")
    }

    fn count(&self, n: usize, form: &str, what: &str) -> R<()> {
        if self.pos.len() == n {
            return Ok(());
        }
        Err(Diagnostic::error(
            codes::ARITY,
            format!(
                "`{}` takes {n} {what}{}, found {}",
                self.name,
                if n == 1 { "" } else { "s" },
                self.pos.len()
            ),
        )
        .label(self.span, format!("expected {form}"))
        .help(format!("write {form}"))
        .into())
    }

    /// Every named argument is one of `allowed` (a did-you-mean otherwise).
    pub fn allow(&self, allowed: &[&str]) -> R<()> {
        let name = self.name;
        for (k, (_, _, ns)) in &self.named {
            if allowed.contains(&k.as_str()) {
                continue;
            }
            let mut d =
                Diagnostic::error(codes::ARGUMENT, format!("`{name}` has no argument `{k}`"))
                    .label(*ns, "unknown argument");
            d = match did_you_mean(k, allowed.iter().copied()) {
                Some(s) => d.help(format!("did you mean `{s}`?")).fix_word(*ns, s),
                None if allowed.is_empty() => d.help(format!("`{name}` takes no named arguments")),
                None => d.help(format!("`{name}` takes {}", allowed.join(", "))),
            };
            return Err(d.into());
        }
        Ok(())
    }

    /// A named argument's value and the value's span.
    pub fn get(&self, k: &str) -> Option<(Value, Span)> {
        self.named.get(k).map(|(v, s, _)| (v.clone(), *s))
    }
}

impl Session {
    /// Evaluates a call's arguments (all of them, collecting every error).
    pub(super) fn call_args<'a>(&mut self, call: &'a Call) -> R<Args<'a>> {
        let mut pos = Vec::new();
        let mut named = BTreeMap::new();
        let mut diags = Vec::new();
        for a in &call.args {
            // a block array given to a function is the list of its blocks
            match self.expr(&a.value).and_then(|v| self.as_list(v)) {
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
        Ok(Args {
            name: call.func.name.as_str(),
            span: call.span,
            pos,
            named,
        })
    }
}
