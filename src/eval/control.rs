//! The language's structure: `for` loops, user functions (`fn`), block
//! arrays (`block W[i] = …`), `param`, `use` and `scale`.
//!
//! Scopes: a loop body and a function body see every name bound outside;
//! the `let`s and loop variables they bind are theirs alone and vanish at
//! the end of each iteration or call. What a script *defines* — blocks,
//! block arrays, functions — is global, wherever it is written, so a loop
//! or function can make blocks that the rest of the script uses.

use super::*;
use crate::syntax::{BlockTarget, FnBody, FnDef, ForSource};

/// The most iterations one `for` loop may run.
pub const MAX_ITERATIONS: usize = 10_000;
/// The most loop iterations and function calls of a whole run (nested
/// loops and functions that call themselves twice multiply).
pub const MAX_STEPS: usize = 1_000_000;
/// The deepest nesting of user function calls.
pub const MAX_CALL_DEPTH: usize = 64;
/// The largest index of a block array.
pub const MAX_ARRAY_INDEX: usize = 1_000_000;

/// The elements a block array has (index tuples of one depth).
#[derive(Debug, Clone)]
pub struct BlockArray {
    pub depth: usize,
    pub members: imbl::OrdSet<Vec<usize>>,
}

/// A `param` of the script, as `blk check --params` lists it.
#[derive(Debug, Clone)]
pub struct ParamInfo {
    pub name: String,
    /// The value in effect, as `print` shows it.
    pub value: String,
    /// The default as written in the script.
    pub default: String,
    /// Given by `--set` (or `--sweep`).
    pub overridden: bool,
    pub span: Span,
}

/// The name of an element of a block array: `W[2]`, `W[1][3]`.
pub fn element_name(base: &str, index: &[usize]) -> String {
    let mut s = base.to_string();
    for i in index {
        s.push_str(&format!("[{i}]"));
    }
    s
}

impl Session {
    /// Runs `f` in a scope of its own: bindings it makes vanish afterwards,
    /// except global names (blocks, block arrays, functions).
    pub(super) fn scoped<T>(&mut self, f: impl FnOnce(&mut Session) -> T) -> T {
        let saved = self.bindings.clone();
        let r = f(self);
        let inner = std::mem::replace(&mut self.bindings, saved);
        let mut keep = vec![];
        for d in self.bindings.diff(&inner) {
            match d {
                imbl::ordmap::DiffItem::Add(k, v)
                | imbl::ordmap::DiffItem::Update { new: (k, v), .. } => {
                    if self.global_names.contains(k) {
                        keep.push((k.clone(), v.clone()));
                    }
                }
                imbl::ordmap::DiffItem::Remove(..) => {}
            }
        }
        for (k, v) in keep {
            self.bindings.insert(k, v);
        }
        r
    }

    /// One more step (loop iteration or call) of the run's budget.
    fn step(&mut self, span: Span) -> R<()> {
        self.steps += 1;
        if self.steps > MAX_STEPS {
            return Err(Diagnostic::error(
                codes::LOOP,
                format!(
                    "the script runs more than {} loop iterations and function calls",
                    crate::fmt::thousands(MAX_STEPS as u64)
                ),
            )
            .label(span, "the budget ran out here")
            .help("nested loops multiply: make the ranges smaller")
            .into());
        }
        Ok(())
    }

    /// The block a statement names: `B`, or the element `W[i]…` of a block
    /// array. `defining`: a `block` statement, which creates the element.
    pub(super) fn block_target(&mut self, t: &BlockTarget, defining: bool) -> R<syntax::Ident> {
        let base = t.name.name.as_str();
        if t.indices.is_empty() {
            if defining && self.block_arrays.contains_key(base) {
                return Err(Diagnostic::error(
                    codes::BLOCK_ARRAY,
                    format!("`{base}` is a block array; a block of it needs an index"),
                )
                .label(t.name.span, "a block array")
                .help(format!(
                    "write `block {base}[i] = …`, or choose another name for a single block"
                ))
                .into());
            }
            return Ok(t.name.clone());
        }
        let mut index = Vec::with_capacity(t.indices.len());
        let mut diags = vec![];
        for e in &t.indices {
            match self.expr(e).and_then(|v| self.index_number(&v, e.span)) {
                Ok(i) if i > MAX_ARRAY_INDEX => diags.push(
                    Diagnostic::error(
                        codes::BLOCK_ARRAY,
                        format!(
                            "block array index {i} is above {}",
                            crate::fmt::thousands(MAX_ARRAY_INDEX as u64)
                        ),
                    )
                    .label(e.span, "too large")
                    .help("index block arrays from 0"),
                ),
                Ok(i) => index.push(i),
                Err(Fail::Diags(d)) => diags.extend(d),
                Err(Fail::Poisoned) => return Err(Fail::Poisoned),
            }
        }
        if !diags.is_empty() {
            return Err(Fail::Diags(diags));
        }
        let name = element_name(base, &index);
        if defining {
            match self.bindings.get(base) {
                None | Some(Binding::Poisoned) => {}
                Some(Binding::Value(Value::Blocks(b, p))) if &**b == base && p.is_empty() => {}
                Some(Binding::Value(other)) => {
                    return Err(Diagnostic::error(
                        codes::BLOCK_ARRAY,
                        format!(
                            "`{base}` is {}, so `{name}` cannot be a block of a block array",
                            other.type_name()
                        ),
                    )
                    .label(t.name.span, format!("already {}", other.type_name()))
                    .help(format!(
                        "a name is either one block or a block array: rename the array or `{base}`"
                    ))
                    .into())
                }
            }
            let mut arr = self.block_arrays.get(base).cloned().unwrap_or(BlockArray {
                depth: index.len(),
                members: imbl::OrdSet::new(),
            });
            if arr.depth != index.len() {
                return Err(Diagnostic::error(
                    codes::BLOCK_ARRAY,
                    format!(
                        "block array `{base}` has {} ind{} per block, `{name}` {}",
                        arr.depth,
                        if arr.depth == 1 { "ex" } else { "ices" },
                        index.len()
                    ),
                )
                .label(
                    t.span,
                    format!(
                        "{} ind{}",
                        index.len(),
                        if index.len() == 1 { "ex" } else { "ices" }
                    ),
                )
                .help(
                    "give every block of an array the same number of indices, like W[i] or W[i][j]",
                )
                .into());
            }
            arr.members.insert(index);
            self.block_arrays.insert(base.into(), arr);
            let all: Name = base.into();
            self.bindings.insert(
                all.clone(),
                Binding::Value(Value::Blocks(all.clone(), vec![])),
            );
            self.global_names.insert(all);
        } else {
            // the element must exist (a clear message if it does not)
            match self.lookup(base, t.name.span)? {
                Value::Blocks(b, prefix) if prefix.is_empty() => {
                    let mut v = Value::Blocks(b, prefix);
                    for (k, i) in index.iter().enumerate() {
                        let Value::Blocks(b, p) = v else { break };
                        v = self.block_array_index(&b, &p, *i, t.indices[k].span)?;
                    }
                }
                other => {
                    return Err(type_error("a block array", &other, t.name.span, ""));
                }
            }
        }
        Ok(syntax::Ident { name, span: t.span })
    }

    /// `W[i]` of a block array (or of a part of one, `W[i][j]`).
    pub(super) fn block_array_index(
        &self,
        base: &str,
        prefix: &[usize],
        i: usize,
        span: Span,
    ) -> R<Value> {
        let Some(arr) = self.block_arrays.get(base) else {
            return Err(Fail::Poisoned);
        };
        let mut index = prefix.to_vec();
        index.push(i);
        if index.len() == arr.depth {
            match self.bindings.get(element_name(base, &index).as_str()) {
                Some(Binding::Value(v)) => return Ok(v.clone()),
                Some(Binding::Poisoned) => return Err(Fail::Poisoned),
                None => {}
            }
        } else if arr.members.iter().any(|m| m.starts_with(&index)) {
            return Ok(Value::Blocks(base.into(), index));
        }
        // the indices that exist at this level
        let mut have: Vec<usize> = arr
            .members
            .iter()
            .filter(|m| m.starts_with(prefix))
            .map(|m| m[prefix.len()])
            .collect();
        have.dedup();
        let parent = element_name(base, prefix);
        let listed = match (have.first(), have.last()) {
            (Some(a), Some(b)) if have.len() == b - a + 1 => {
                format!("{parent}[{a}] to {parent}[{b}]")
            }
            _ => have
                .iter()
                .take(8)
                .map(|k| format!("{parent}[{k}]"))
                .collect::<Vec<_>>()
                .join(", "),
        };
        Err(Diagnostic::error(
            codes::BLOCK_ARRAY,
            format!(
                "block array `{parent}` has no block {}",
                element_name(&parent, &[i])
            ),
        )
        .label(span, "no such block")
        .help(format!("it has {listed}"))
        .into())
    }

    /// The blocks of a block array (or of a part of one), in index order.
    pub(super) fn array_blocks(&self, base: &str, prefix: &[usize]) -> R<Vec<Value>> {
        let Some(arr) = self.block_arrays.get(base) else {
            return Err(Fail::Poisoned);
        };
        let mut out = vec![];
        for m in arr.members.iter().filter(|m| m.starts_with(prefix)) {
            match self.bindings.get(element_name(base, m).as_str()) {
                Some(Binding::Value(v)) => out.push(v.clone()),
                Some(Binding::Poisoned) => return Err(Fail::Poisoned),
                None => {}
            }
        }
        Ok(out)
    }

    /// The items a `for` over a block array runs through: its blocks, or
    /// for an array of rows (`W[i][j]`) the rows.
    fn array_items(&self, base: &str, prefix: &[usize]) -> R<Vec<Value>> {
        let Some(arr) = self.block_arrays.get(base) else {
            return Err(Fail::Poisoned);
        };
        if prefix.len() + 1 == arr.depth {
            return self.array_blocks(base, prefix);
        }
        let mut rows: Vec<usize> = arr
            .members
            .iter()
            .filter(|m| m.starts_with(prefix))
            .map(|m| m[prefix.len()])
            .collect();
        rows.dedup();
        Ok(rows
            .into_iter()
            .map(|r| {
                let mut p = prefix.to_vec();
                p.push(r);
                Value::Blocks(base.into(), p)
            })
            .collect())
    }

    /// A block array given where a list is wanted (a call's argument): the
    /// list of its blocks, all levels flattened.
    pub(super) fn as_list(&self, v: Value) -> R<Value> {
        match v {
            Value::Blocks(b, p) => Ok(Value::List(self.array_blocks(&b, &p)?)),
            other => Ok(other),
        }
    }

    /// `for i in a..b { … }` / `for x in list { … }`: the body runs once per
    /// item, in a scope of its own; the loop stops after the first
    /// iteration that fails (its diagnostics say which iteration).
    pub(super) fn for_stmt(
        &mut self,
        var: &syntax::Ident,
        source: &ForSource,
        body: &[Stmt],
    ) -> R<()> {
        let items: Vec<Value> = match source {
            ForSource::Range {
                from,
                to,
                inclusive,
            } => {
                let whole = |s: &mut Session, e: &Expr| -> R<i64> {
                    let v = s.expr(e)?;
                    match v {
                        Value::Number(x) if x.fract() == 0.0 && x.abs() <= 1e15 => Ok(x as i64),
                        Value::Number(x) => Err(Diagnostic::error(
                            codes::LOOP,
                            format!("a loop range runs over whole numbers, not {}", fmt_num(x)),
                        )
                        .label(e.span, "not a whole number")
                        .help(format!("use {} or {}", x.floor(), x.ceil()))
                        .into()),
                        other => Err(type_error("a whole number", &other, e.span, "")),
                    }
                };
                let a = whole(self, from);
                let b = whole(self, to);
                let (a, b) = match (a, b) {
                    (Ok(a), Ok(b)) => (a, b),
                    (Err(Fail::Diags(mut d1)), Err(Fail::Diags(d2))) => {
                        d1.extend(d2);
                        return Err(Fail::Diags(d1));
                    }
                    (Err(e), _) | (_, Err(e)) => return Err(e),
                };
                let end = if *inclusive { b.saturating_add(1) } else { b };
                let span = from.span.join(to.span);
                let n = end.saturating_sub(a).max(0) as u64;
                if n > MAX_ITERATIONS as u64 {
                    return Err(too_many_iterations(n, span));
                }
                (a..end).map(|i| Value::Number(i as f64)).collect()
            }
            ForSource::Each(e) => {
                let items = match self.expr(e)? {
                    Value::List(items) => items,
                    Value::Blocks(b, p) => self.array_items(&b, &p)?,
                    other => {
                        return Err(Diagnostic::error(
                            codes::LOOP,
                            format!(
                                "a `for` loop runs over a range or a list, not {}",
                                other.type_name()
                            ),
                        )
                        .label(e.span, other.type_name())
                        .help("write `for i in 0..n { … }` or `for p in [(0, 0), (1, 0)] { … }`")
                        .into())
                    }
                };
                if items.len() > MAX_ITERATIONS {
                    return Err(too_many_iterations(items.len() as u64, e.span));
                }
                items
            }
        };
        for item in items {
            self.step(var.span)?;
            let shown = self.show(&item).unwrap_or_default();
            let diags = self.scoped(|s| {
                s.loop_depth += 1;
                s.bindings
                    .insert(var.name.clone().into(), Binding::Value(item));
                let mut diags = vec![];
                for st in body {
                    diags.extend(s.run_stmt(st, false));
                }
                s.loop_depth -= 1;
                diags
            });
            if !diags.is_empty() {
                let at = format!("in the iteration {} = {}", var.name, clip(&shown));
                return Err(Fail::Diags(
                    diags.into_iter().map(|d| d.label(var.span, &at)).collect(),
                ));
            }
        }
        Ok(())
    }

    /// `fn f(a, b) = …` / `fn f(a, b) { … }`.
    pub(super) fn fn_stmt(&mut self, def: &Rc<FnDef>) -> R<()> {
        let name = def.name.name.as_str();
        let clash = if builtins::find(name).is_some() {
            Some("a builtin function")
        } else if template::find(name).is_some() {
            Some("a refinement template")
        } else {
            None
        };
        if let Some(what) = clash {
            return Err(Diagnostic::error(
                codes::FUNCTION,
                format!("`{name}` is {what}; a function of the script needs another name"),
            )
            .label(def.name.span, what)
            .help(format!("call it e.g. `my_{name}`"))
            .into());
        }
        for (k, p) in def.params.iter().enumerate() {
            if let Some(first) = def.params[..k].iter().find(|q| q.name == p.name) {
                return Err(Diagnostic::error(
                    codes::FUNCTION,
                    format!("parameter `{}` of `{name}` is named twice", p.name),
                )
                .label(p.span, "again")
                .label(first.span, "first")
                .help("give every parameter its own name")
                .into());
            }
        }
        self.functions.insert(name.into(), def.clone());
        Ok(())
    }

    /// A call of a user function: its arguments bound to its parameters
    /// (by position, or by name), its body run in a scope of its own.
    pub(super) fn call_user(&mut self, def: &Rc<FnDef>, call: &Call) -> R<Value> {
        let args = self.call_args(call)?;
        let fname = def.name.name.as_str();
        let form = format!(
            "{fname}({})",
            def.params
                .iter()
                .map(|p| p.name.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        );
        if args.pos.len() > def.params.len() {
            return Err(Diagnostic::error(
                codes::FUNCTION,
                format!(
                    "`{fname}` takes {} argument{}, found {}",
                    def.params.len(),
                    if def.params.len() == 1 { "" } else { "s" },
                    args.pos.len() + args.named.len()
                ),
            )
            .label(call.span, format!("expected {form}"))
            .label(def.name.span, "defined here")
            .help(format!("write {form}"))
            .into());
        }
        let mut bound: Vec<Option<Value>> = vec![None; def.params.len()];
        for (k, (v, _)) in args.pos.iter().enumerate() {
            bound[k] = Some(v.clone());
        }
        for (k, (v, _, name_span)) in &args.named {
            let Some(i) = def.params.iter().position(|p| &p.name == k) else {
                let mut d =
                    Diagnostic::error(codes::FUNCTION, format!("`{fname}` has no parameter `{k}`"))
                        .label(*name_span, "unknown parameter");
                d = match did_you_mean(k, def.params.iter().map(|p| p.name.as_str())) {
                    Some(s) => d
                        .help(format!("did you mean `{s}`? ({form})"))
                        .fix_word(*name_span, s),
                    None => d.help(format!("write {form}")),
                };
                return Err(d.into());
            };
            if bound[i].is_some() {
                return Err(Diagnostic::error(
                    codes::FUNCTION,
                    format!("parameter `{k}` of `{fname}` is given twice"),
                )
                .label(*name_span, "again")
                .help(format!("write {form}"))
                .into());
            }
            bound[i] = Some(v.clone());
        }
        if bound.iter().any(Option::is_none) {
            let missing: Vec<&str> = def
                .params
                .iter()
                .zip(&bound)
                .filter(|(_, b)| b.is_none())
                .map(|(p, _)| p.name.as_str())
                .collect();
            return Err(Diagnostic::error(
                codes::FUNCTION,
                format!(
                    "`{fname}` takes {} argument{}, found {}: `{}` {} missing",
                    def.params.len(),
                    if def.params.len() == 1 { "" } else { "s" },
                    args.pos.len() + args.named.len(),
                    missing.join("`, `"),
                    if missing.len() == 1 { "is" } else { "are" }
                ),
            )
            .label(call.span, format!("expected {form}"))
            .label(def.name.span, "defined here")
            .help(format!("write {form}"))
            .into());
        }
        if self.call_depth >= MAX_CALL_DEPTH {
            return Err(Diagnostic::error(
                codes::RECURSION,
                format!("function calls nest deeper than {MAX_CALL_DEPTH} (in `{fname}`)"),
            )
            .label(call.span, "one call too deep")
            .help("a function that calls itself never ends (the language has no conditions): build the repetition with a `for` loop")
            .into());
        }
        self.step(call.span)?;
        let at = format!("in this call of `{fname}`");
        let r = self.scoped(|s| {
            s.call_depth += 1;
            s.defined.push(vec![]);
            for (p, v) in def.params.iter().zip(bound) {
                if let Some(v) = v {
                    s.bindings.insert(p.name.clone().into(), Binding::Value(v));
                }
            }
            let r = s.run_body(&def.body);
            let made = s.defined.pop().unwrap_or_default();
            s.call_depth -= 1;
            r.map(|v| v.unwrap_or(Value::List(made)))
        });
        // each call on the way names itself once (a function that calls
        // itself 64 times deep shows the innermost and the first call)
        r.map_err(|e| match e {
            Fail::Diags(d) => Fail::Diags(
                d.into_iter()
                    .map(|d| {
                        if d.labels.iter().any(|l| l.span == call.span) {
                            d
                        } else {
                            d.label(call.span, &at)
                        }
                    })
                    .collect(),
            ),
            p => p,
        })
    }

    /// A function's body: its value, or `None` for a body that ends
    /// without an expression (the call's value is then the blocks made).
    fn run_body(&mut self, body: &FnBody) -> R<Option<Value>> {
        match body {
            FnBody::Expr(e) => self.expr(e).map(Some),
            FnBody::Stmts(stmts) => {
                let (last, init) = match stmts.split_last() {
                    Some((last, init)) if matches!(last.kind, StmtKind::Expr(_)) => {
                        (Some(last), init)
                    }
                    _ => (None, stmts.as_slice()),
                };
                let mut diags = vec![];
                for st in init {
                    diags.extend(self.run_stmt(st, false));
                }
                let value = match last {
                    Some(Stmt {
                        kind: StmtKind::Expr(e),
                        ..
                    }) => match self.expr(e) {
                        Ok(v) => Some(v),
                        Err(Fail::Diags(d)) => {
                            diags.extend(d);
                            None
                        }
                        Err(Fail::Poisoned) if diags.is_empty() => return Err(Fail::Poisoned),
                        Err(Fail::Poisoned) => None,
                    },
                    _ => None,
                };
                if !diags.is_empty() {
                    return Err(Fail::Diags(diags));
                }
                Ok(value)
            }
        }
    }

    /// The main script's folder (`.` for a script named without one).
    fn project_dir(&self) -> PathBuf {
        if self.options.project_dir.as_os_str().is_empty() {
            PathBuf::from(".")
        } else {
            self.options.project_dir.clone()
        }
    }

    /// Statements that belong at the top level of a script or module.
    fn top_level_only(&self, what: &str, span: Span) -> R<()> {
        if self.call_depth > 0 || self.loop_depth > 0 {
            let code = match what {
                "use" => codes::MODULE,
                "scale" => codes::SCALE,
                _ => codes::PARAM,
            };
            return Err(Diagnostic::error(
                code,
                format!("`{what}` belongs at the top level of a script, not in a loop or function"),
            )
            .label(span, "inside a loop or function")
            .help(format!(
                "move the `{what}` statement before the loop or function"
            ))
            .into());
        }
        Ok(())
    }

    /// `param h = 0.1`: a binding that `--set h=…` (or `--sweep`) changes.
    pub(super) fn param_stmt(
        &mut self,
        name: &syntax::Ident,
        value: &Expr,
        stmt_span: Span,
    ) -> R<()> {
        self.top_level_only("param", stmt_span)?;
        if let Some(first) = self.params.iter().find(|p| p.name == name.name) {
            return Err(Diagnostic::error(
                codes::PARAM,
                format!("param `{}` is given twice", name.name),
            )
            .label(name.span, "again")
            .label(first.span, "first")
            .help("give each param once; change its value with --set")
            .into());
        }
        // the param exists even when its value fails: `--set` found it
        self.param_names.insert(name.name.clone());
        let default = self.expr(value);
        let default_text = self
            .sources
            .text(value.span)
            .unwrap_or("…")
            .trim()
            .to_string();
        let over = self.options.overrides.get(&name.name).cloned();
        let (v, overridden) = match over {
            None => (default?, false),
            Some(text) => {
                let default = default?;
                let label = format!("--set {}={text}", name.name);
                let base = self.sources.push(&label, &text);
                let e = syntax::parse_expr_at(&text, base).map_err(Fail::from)?;
                let v = self.expr(&e)?;
                if std::mem::discriminant(&v) != std::mem::discriminant(&default) {
                    return Err(Diagnostic::error(
                        codes::PARAM,
                        format!(
                            "--set {}: the param is {} (default {default_text}), the value given is {}",
                            name.name,
                            default.type_name(),
                            v.type_name()
                        ),
                    )
                    .label(e.span, v.type_name())
                    .label(name.span, format!("{} by default", default.type_name()))
                    .help(format!("give {} like the default", default.type_name()))
                    .into());
                }
                (v, true)
            }
        };
        let shown = self.show(&v)?;
        self.params.push_back(ParamInfo {
            name: name.name.clone(),
            value: shown,
            default: default_text,
            overridden,
            span: name.span,
        });
        self.bindings
            .insert(name.name.clone().into(), Binding::Value(v));
        Ok(())
    }

    /// `scale 0.001`: every written coordinate is multiplied by it.
    pub(super) fn scale_stmt(&mut self, value: &Expr, stmt_span: Span) -> R<()> {
        self.top_level_only("scale", stmt_span)?;
        let v = self.expr(value)?;
        let x = self.number(&v, value.span)?;
        if !(x > 0.0 && x.is_finite()) {
            return Err(Diagnostic::error(
                codes::SCALE,
                format!("scale must be a positive number, found {}", fmt_num(x)),
            )
            .label(value.span, "not positive")
            .help("write e.g. `scale 0.001` for coordinates given in millimetres")
            .into());
        }
        if let Some((_, first)) = self.scale {
            return Err(Diagnostic::error(codes::SCALE, "the scale is given twice")
                .label(value.span, "again")
                .label(first, "first")
                .help("give one `scale` for the whole script")
                .into());
        }
        self.scale = Some((x, value.span));
        Ok(())
    }

    /// `use "lib/duct.blk"`: runs another script here, once; its
    /// definitions join this session. Paths inside it are relative to its
    /// own folder.
    pub(super) fn use_stmt(&mut self, path: &syntax::StrLit, stmt_span: Span) -> R<()> {
        self.top_level_only("use", stmt_span)?;
        let refuse = |msg: String, label: &str, help: &str| -> Fail {
            Diagnostic::error(codes::MODULE, msg)
                .label(path.span, label)
                .help(help.to_string())
                .into()
        };
        let file = self.options.source_dir.join(&path.value);
        // what a module that cannot be run would define is unknown: the
        // uses of unknown names after it stay quiet (one cause, one error)
        self.missing_module = true;
        let canon = std::fs::canonicalize(&file).map_err(|e| {
            refuse(
                format!("cannot read the module {:?}: {e}", path.value),
                "no such module",
                "the path is relative to the folder of the script that uses it",
            )
        })?;
        if !self.options.allow_outside_project {
            let root = std::fs::canonicalize(self.project_dir()).map_err(|e| {
                refuse(
                    format!(
                        "cannot find the project folder {}: {e}",
                        self.project_dir().display()
                    ),
                    "not checked",
                    "run the script from a folder that exists",
                )
            })?;
            if !canon.starts_with(&root) {
                return Err(refuse(
                    format!(
                        "the module {:?} is outside the project folder {}",
                        path.value,
                        root.display()
                    ),
                    "outside the project",
                    "keep modules in the script's folder or below it, or run with --allow-outside-project",
                ));
            }
        }
        if self.module_stack.is_empty() {
            if let Some(main) = self
                .options
                .script_file
                .as_ref()
                .and_then(|f| std::fs::canonicalize(f).ok())
            {
                self.module_stack.push(main);
            }
        }
        if let Some(k) = self.module_stack.iter().position(|m| *m == canon) {
            let chain: Vec<String> = self.module_stack[k..]
                .iter()
                .chain(std::iter::once(&canon))
                .map(|m| {
                    m.file_name()
                        .map_or_else(|| m.display().to_string(), |f| f.to_string_lossy().into())
                })
                .collect();
            return Err(refuse(
                format!("modules use each other in a cycle: {}", chain.join(" → ")),
                "uses a module that is still being run",
                "move what both need into a third module that uses neither",
            ));
        }
        if self.modules.contains(&canon) {
            self.missing_module = false;
            return Ok(());
        }
        let text = syntax::read_source(&canon).map_err(|e| {
            refuse(
                format!("cannot read the module {:?}: {e}", path.value),
                "cannot be read",
                "check that the module is a readable text file",
            )
        })?;
        self.missing_module = false;
        // the module's name as the script's own is given: relative to
        // the project folder as the command line named it
        let shown = std::fs::canonicalize(self.project_dir())
            .ok()
            .and_then(|root| canon.strip_prefix(root).ok().map(PathBuf::from))
            .map_or_else(
                || canon.display().to_string(),
                |rel| {
                    if self.options.module_names_with_project_dir {
                        shown_path(&self.options.project_dir, &rel)
                    } else {
                        rel.display().to_string()
                    }
                },
            );
        let base = self.sources.push(&shown, &text);
        let (program, parse_diags) = syntax::parse_program_at(&text, base);
        let outer_dir = std::mem::replace(
            &mut self.options.source_dir,
            canon
                .parent()
                .map_or_else(|| PathBuf::from("."), PathBuf::from),
        );
        self.module_stack.push(canon.clone());
        let mut diags = parse_diags;
        diags.extend(self.run_program(&program));
        self.module_stack.pop();
        self.options.source_dir = outer_dir;
        self.modules.push_back(canon);
        if diags.is_empty() {
            return Ok(());
        }
        Err(Fail::Diags(
            diags
                .into_iter()
                .map(|d| d.label(path.span, "in the module used here"))
                .collect(),
        ))
    }
}

fn too_many_iterations(n: u64, span: Span) -> Fail {
    Diagnostic::error(
        codes::LOOP,
        format!(
            "this loop would run {} times, more than the {} a loop may",
            crate::fmt::thousands(n),
            crate::fmt::thousands(MAX_ITERATIONS as u64)
        ),
    )
    .label(span, "too many iterations")
    .help("a loop makes blocks one by one: split the range, or let divisions make the elements")
    .into()
}

/// `dir/rel` as text, without a leading `./`.
fn shown_path(dir: &std::path::Path, rel: &std::path::Path) -> String {
    if dir.as_os_str().is_empty() || dir == std::path::Path::new(".") {
        rel.display().to_string()
    } else {
        dir.join(rel).display().to_string()
    }
}

/// A value's text, short enough for a label.
fn clip(s: &str) -> String {
    if s.chars().count() <= 60 {
        s.to_string()
    } else {
        let head: String = s.chars().take(57).collect();
        format!("{head}…")
    }
}
