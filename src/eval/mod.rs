//! The evaluator: AST → values, blocks and effects (print, write). It
//! collects every diagnostic it can: a failing statement poisons the names
//! it binds, so later statements that use them stay quiet instead of
//! cascading.

use crate::codes;
mod args;
mod builtins;
mod control;
mod describe;
mod diagnose;
mod expr;
mod members;
mod networks;
mod output;
mod patches;
mod preview;
mod refine;
mod relations;
mod solid;
mod stmt;
mod template_args;
mod value;

pub use crate::fmt::{fmt_num, fmt_point};
pub use builtins::{Builtin, Family as BuiltinFamily, BUILTINS};
pub use control::{element_name, ParamInfo, MAX_CALL_DEPTH, MAX_ITERATIONS};
pub use describe::family_table;
pub use members::BLOCK_MEMBERS;
pub use output::{fmt_bytes, WriteRecord};
pub use preview::{Boundary3d, Preview};
pub use refine::{MAX_COORDINATE, MIN_BLOCK_SIZE};
pub use relations::relation_failures;
pub use value::Value;

use args::Args;
#[allow(unused_imports)]
use describe::*;
use diagnose::*;
use expr::*;
use networks::*;
use patches::*;
use refine::*;
use solid::{check_hex_range, lang_diag};
use value::*;

use crate::build::{self, BlockSpec, BuildError, Built, Family, Internal, Objective, Refinement};
use crate::diag::{did_you_mean, Diagnostic, Span};
use crate::divisions::{self, Bounds};
use crate::edge_mesh::{Distribution, EdgeMesh, Shape};
use crate::network;
use crate::syntax::{self, BinOp, Call, CmpOp, Expr, ExprKind, Stmt, StmtKind};
use crate::template::{self, Orientation, TemplateDef};
use crate::user_blocking::{self, UserBlocking, UserBlockingError};
use crate::write;
use glam::DVec2;
use imbl::OrdMap;
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::rc::Rc;

/// A block in the session: its description, where it was defined, and the
/// last build (cleared whenever the description changes).
#[derive(Debug, Clone)]
pub struct BlockState {
    pub spec: BlockSpec,
    pub def_span: Span,
    pub divisions_span: Option<Span>,
    pub refine_span: Option<Span>,
    pub built: Option<Rc<Built>>,
    /// The last `variants` family of this block.
    pub variants: Option<Rc<Family>>,
    /// `edge B[k] count n / >= n / <= n`, with their spans.
    pub edge_limits: Vec<EdgeLimits>,
    /// Where each edge was named (`edge B[k] named "…"`).
    pub name_spans: Vec<Option<Span>>,
}

/// What an edge statement asked of one edge's division number.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct EdgeLimits {
    pub count: Option<(u32, Span)>,
    pub min: Option<(u32, Span)>,
    pub max: Option<(u32, Span)>,
}

impl EdgeLimits {
    /// Records `count n`, `>= n` or `<= n` (the last of each kind wins).
    pub(super) fn set(&mut self, kind: syntax::LimitKind, n: u32, sp: Span) {
        match kind {
            syntax::LimitKind::Count => self.count = Some((n, sp)),
            syntax::LimitKind::AtLeast => self.min = Some((n, sp)),
            syntax::LimitKind::AtMost => self.max = Some((n, sp)),
        }
    }

    fn plain(&self) -> network::EdgeLimit {
        network::EdgeLimit {
            count: self.count.map(|c| c.0 as f64),
            min: self.min.map(|c| c.0),
            max: self.max.map(|c| c.0),
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
enum Binding {
    Value(Value),
    /// The statement that bound it failed; uses stay silent.
    Poisoned,
}

/// Error of an expression: diagnostics, or a use of a poisoned name
/// (already reported).
#[derive(Debug)]
enum Fail {
    Diags(Vec<Diagnostic>),
    Poisoned,
}

impl From<Diagnostic> for Fail {
    fn from(d: Diagnostic) -> Fail {
        Fail::Diags(vec![d])
    }
}

type R<T> = Result<T, Fail>;

/// A block's build, or the diagnostics of why it cannot be built.
pub type BlockBuild = Result<Rc<Built>, Vec<Diagnostic>>;

#[derive(Debug, Clone)]
pub struct Options {
    pub out_dir: PathBuf,
    pub allow_outside_out: bool,
    /// `blk check`: no mesh, no files, no printing.
    pub check_only: bool,
    /// The script's folder: `points("file")` reads relative to it.
    pub source_dir: PathBuf,
    /// The main script's folder: `use` reads no module outside it unless
    /// `allow_outside_project`.
    pub project_dir: PathBuf,
    pub allow_outside_project: bool,
    /// `--set name=value`: the value's text, for `param name = …`.
    pub overrides: BTreeMap<String, String>,
    /// The script being run (a module that uses it is a cycle).
    pub script_file: Option<PathBuf>,
    /// `blk serve`: build every mesh, write no file; `write`s are recorded
    /// for [`Session::preview`].
    pub preview: bool,
    /// Name modules in diagnostics by `project_dir/…` (the CLI, whose
    /// script name includes its folder) or by their path below it
    /// (snapshots, whose script name is the bare file name).
    pub module_names_with_project_dir: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            out_dir: PathBuf::from("."),
            allow_outside_out: false,
            check_only: false,
            source_dir: PathBuf::from("."),
            project_dir: PathBuf::from("."),
            allow_outside_project: false,
            overrides: BTreeMap::new(),
            script_file: None,
            preview: false,
            module_names_with_project_dir: true,
        }
    }
}

/// A bound name: shared text, so that copying a map node (a persistent
/// map copies the nodes on the path of an insert) copies no strings.
pub type Name = Rc<str>;

/// A map key from any string (`&String` coerces).
fn name_key(s: &str) -> &str {
    s
}

/// The session's state lives in persistent maps (`imbl`): cloning a session
/// — the REPL does before every input, to restore it on error — shares
/// the unchanged entries instead of copying them, so a long session stays
/// linear.
#[derive(Debug, Clone)]
pub struct Session {
    bindings: OrdMap<Name, Binding>,
    pub blocks: OrdMap<Name, BlockState>,
    /// 3D blocks (`box`, `hex`, `extrude`), see src/build/solid/.
    pub hex_blocks: OrdMap<Name, crate::build::solid::HexBlock>,
    /// Where each 3D block was defined (for diagnostics naming it).
    hex_spans: OrdMap<Name, Span>,
    /// `edge H[k] count n / >= n / <= n` of each 3D block (12 entries).
    hex_limits: OrdMap<Name, Vec<EdgeLimits>>,
    /// Block names in definition order.
    pub block_order: imbl::Vector<String>,
    pub options: Options,
    output: String,
    /// Files written so far (relative to the output directory).
    pub written: imbl::Vector<PathBuf>,
    /// What each mesh `write` wrote (nodes, cells, bytes, quality).
    pub writes: imbl::Vector<output::WriteRecord>,
    /// Element size of a network (by its block list): a number or a field.
    network_sizes: OrdMap<String, (Value, Span)>,
    /// Automatic transitions of a network: the size ratio that triggers one.
    network_transitions: OrdMap<String, f64>,
    /// Last build of each network, with the block descriptions it came from.
    network_cache: OrdMap<String, (Vec<BlockSpec>, Rc<network::Network>)>,
    /// Patch types given to boundary names, and the default patch.
    pub boundary: crate::boundary::BoundaryNames,
    /// Where each name's type was given (for conflicts).
    patch_type_spans: OrdMap<String, Span>,
    /// The text every span points into: the script, its modules, `--set`
    /// values (and the REPL's inputs).
    pub sources: crate::diag::Sources,
    /// Names that outlive the loop or function body that binds them:
    /// blocks, block arrays (see `control`).
    global_names: imbl::OrdSet<Name>,
    /// Block arrays by name (`block W[i] = …`).
    block_arrays: OrdMap<Name, control::BlockArray>,
    /// User functions (`fn f(a) = …`).
    functions: OrdMap<Name, Rc<syntax::FnDef>>,
    /// How deep user function calls nest now, and loops.
    call_depth: usize,
    loop_depth: usize,
    /// Loop iterations and calls so far (the run's budget).
    steps: usize,
    /// The blocks defined by each running function call, innermost last.
    defined: Vec<Vec<Value>>,
    /// The script's params, in order.
    pub params: imbl::Vector<ParamInfo>,
    /// Every param statement's name, also of those whose value failed.
    param_names: imbl::OrdSet<String>,
    /// `scale x`: written coordinates are multiplied by x.
    pub scale: Option<(f64, Span)>,
    /// Modules run so far, and the ones running now (for cycles).
    modules: imbl::Vector<PathBuf>,
    module_stack: Vec<PathBuf>,
    /// A `use` failed before its module ran: unknown names may be its.
    missing_module: bool,
    /// Blocks whose last `variants` statement failed (`B.variants` stays
    /// quiet).
    failed_variants: imbl::OrdSet<String>,
    /// What `write`s would have written, in preview mode.
    previewed: imbl::Vector<(Value, Span)>,
}

impl Session {
    pub fn new(options: Options) -> Session {
        let mut s = Session {
            bindings: OrdMap::new(),
            blocks: OrdMap::new(),
            hex_blocks: OrdMap::new(),
            hex_spans: OrdMap::new(),
            hex_limits: OrdMap::new(),
            block_order: imbl::Vector::new(),
            options,
            output: String::new(),
            written: imbl::Vector::new(),
            writes: imbl::Vector::new(),
            network_sizes: OrdMap::new(),
            network_transitions: OrdMap::new(),
            network_cache: OrdMap::new(),
            boundary: Default::default(),
            patch_type_spans: OrdMap::new(),
            sources: Default::default(),
            global_names: imbl::OrdSet::new(),
            block_arrays: OrdMap::new(),
            functions: OrdMap::new(),
            call_depth: 0,
            loop_depth: 0,
            steps: 0,
            defined: vec![],
            params: imbl::Vector::new(),
            param_names: imbl::OrdSet::new(),
            scale: None,
            modules: imbl::Vector::new(),
            module_stack: vec![],
            missing_module: false,
            failed_variants: imbl::OrdSet::new(),
            previewed: imbl::Vector::new(),
        };
        s.bindings.insert(
            "pi".into(),
            Binding::Value(Value::Number(std::f64::consts::PI)),
        );
        s
    }

    pub fn take_output(&mut self) -> String {
        std::mem::take(&mut self.output)
    }

    /// The built block (with its mesh), building it if needed.
    pub fn built(&mut self, name: &str) -> BlockBuild {
        match self.ensure_built(name, false) {
            Ok(b) => Ok(b),
            Err(Fail::Diags(d)) => Err(d),
            Err(Fail::Poisoned) => Err(vec![]),
        }
    }

    /// Every defined block in definition order, built with its mesh (the
    /// cached build is reused); a block that cannot be built gives its
    /// diagnostics instead. Used by `blk test` snapshots.
    pub fn built_blocks(&mut self) -> Vec<(String, BlockBuild)> {
        let names = self.block_order.clone();
        names
            .into_iter()
            .map(|n| {
                let r = self.built(&n);
                (n, r)
            })
            .collect()
    }

    /// The number bound to `name`, if it is one (for tests and embedders).
    pub fn bound_number(&self, name: &str) -> Option<f64> {
        match self.bindings.get(name_key(name)) {
            Some(Binding::Value(Value::Number(x))) => Some(*x),
            _ => None,
        }
    }

    /// Names bound in the session (for completion).
    pub fn names(&self) -> Vec<String> {
        self.bindings.keys().map(|k| k.to_string()).collect()
    }

    /// Parses and runs a whole source; returns all diagnostics.
    pub fn run_source(&mut self, source: &str) -> Vec<Diagnostic> {
        self.run_source_at(source, 0)
    }

    /// Runs a whole script under its name: the source joins
    /// [`Session::sources`], so diagnostics render against it.
    pub fn run_named(&mut self, name: &str, source: &str) -> Vec<Diagnostic> {
        let base = self.sources.push(name, source);
        self.run_source_at(source, base)
    }

    /// As [`Session::run_source`] for a source at byte `base` of the
    /// session's text (see [`syntax::parse_program_at`]).
    pub fn run_source_at(&mut self, source: &str, base: usize) -> Vec<Diagnostic> {
        let (program, mut diags) = syntax::parse_program_at(source, base);
        diags.extend(self.run_program(&program));
        diags.sort_by_key(|d| d.primary_span().map(|s| s.start).unwrap_or(0));
        // one cause, one diagnostic: a failure met again by a later use (a
        // refinement that cannot be placed, read by `print` and `write`) is
        // the same diagnostic, shown once
        let mut seen = std::collections::HashSet::new();
        diags.retain(|d| {
            let spans: Vec<(usize, usize)> = d
                .labels
                .iter()
                .map(|l| (l.span.start, l.span.end))
                .collect();
            seen.insert((d.code, d.message.clone(), spans))
        });
        diags
    }

    /// Runs the statements of a parsed program (a script or a module).
    fn run_program(&mut self, program: &syntax::Program) -> Vec<Diagnostic> {
        let mut diags = vec![];
        let mut failed = program.failed.iter().peekable();
        for stmt in &program.stmts {
            // a statement that failed to parse poisons the name it targets
            while let Some((pos, name)) = failed.peek() {
                if *pos > stmt.span.start {
                    break;
                }
                self.poison(name);
                failed.next();
            }
            diags.extend(self.run_stmt(stmt, false));
        }
        for (_, name) in failed {
            self.poison(name);
        }
        diags
    }

    /// `--set` names that no `param` of the script took.
    pub fn unused_overrides(&self) -> Vec<String> {
        self.options
            .overrides
            .keys()
            .filter(|k| !self.param_names.contains(*k))
            .cloned()
            .collect()
    }

    /// Runs one statement. `echo`: print the value of bindings and bare
    /// expressions (the REPL).
    pub fn run_stmt(&mut self, stmt: &Stmt, echo: bool) -> Vec<Diagnostic> {
        match self.stmt(stmt, echo) {
            Ok(()) => vec![],
            Err(Fail::Poisoned) => vec![],
            Err(Fail::Diags(d)) => d,
        }
    }

    fn poison(&mut self, name: &str) {
        self.bindings
            .insert(name.to_string().into(), Binding::Poisoned);
        self.blocks.remove(name_key(name));
        self.block_order.retain(|b| b != name);
    }

    fn emit(&mut self, text: &str) {
        if !self.options.check_only {
            self.output.push_str(text);
            if !text.ends_with('\n') {
                self.output.push('\n');
            }
        }
    }

    fn lookup(&self, name: &str, span: Span) -> R<Value> {
        match self.bindings.get(name_key(name)) {
            Some(Binding::Value(v)) => Ok(v.clone()),
            Some(Binding::Poisoned) => Err(Fail::Poisoned),
            // flags (`network(…, apart = true)`) are the numbers 1 and 0
            None if name == "true" => Ok(Value::Number(1.0)),
            None if name == "false" => Ok(Value::Number(0.0)),
            None if self.missing_module => Err(Fail::Poisoned),
            None => {
                let cands: Vec<&str> = self.bindings.keys().map(|s| &**s).collect();
                let mut d =
                    Diagnostic::error(codes::UNKNOWN_NAME, format!("unknown name `{name}`"))
                        .label(span, "not defined");
                d = match did_you_mean(
                    name,
                    cands
                        .iter()
                        .copied()
                        .chain(builtins::names().map(|n| n as &str)),
                ) {
                    Some(s) => d.help(format!("did you mean `{s}`?")).fix_word(span, s),
                    None => d.help("define it first, e.g. `let x = 1` or `block B = quad(...)`"),
                };
                Err(d.into())
            }
        }
    }
}
