//! `blk`: the command-line interface.

use blkmesh::codes;
use blkmesh::diag;
use blkmesh::eval::{Options, Session};
use blkmesh::recipe_test;
use clap::{Parser, Subcommand};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;

/// Structured multiblock quad meshes with local refinement by singularity pairs.
#[derive(Parser)]
#[command(name = "blk", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// The largest mesh to make, in elements (default 200000000); a bigger
    /// one is a diagnostic before any memory is taken.
    #[arg(long, global = true, value_name = "N")]
    max_elements: Option<u64>,
    /// The largest script to read, in MiB (default 16); `:load` in the REPL
    /// too.
    #[arg(long, global = true, value_name = "N")]
    max_source_mib: Option<u64>,
}

#[derive(Subcommand)]
enum Command {
    /// Run a .blk script: build its blocks and write its files.
    Run {
        file: PathBuf,
        /// Output directory for `write` statements (default: current directory).
        #[arg(long, default_value = ".")]
        out: PathBuf,
        /// Allow absolute paths and `..` in write statements.
        #[arg(long)]
        allow_outside_out: bool,
        #[command(flatten)]
        script: ScriptArgs,
        /// Run once per value of a param, each into its own folder under
        /// --out, and write `sweep.csv` with one row per run:
        /// `--sweep h=0.1,0.05,0.025` (several --sweep: every combination).
        #[arg(long, value_name = "NAME=V1,V2,…")]
        sweep: Vec<String>,
    },
    /// Parse a script and check its constraints and templates, without meshing or writing.
    Check {
        file: PathBuf,
        /// `json`: machine-readable diagnostics on stdout (file, code, message, help, spans).
        #[arg(long, value_enum, default_value = "text")]
        format: OutputFormat,
        /// List the script's params (`param name = value`) with their values.
        #[arg(long)]
        params: bool,
        #[command(flatten)]
        script: ScriptArgs,
    },
    /// Snapshot-test recipes: run each `.blk` into a scratch folder and compare
    /// what it produced with `NAME.blk.snap` beside it.
    Test {
        /// Recipe files or folders (walked recursively; default: the current folder).
        paths: Vec<PathBuf>,
        /// Write new snapshots and accept changed ones.
        #[arg(long)]
        update: bool,
        /// `json`: machine-readable results on stdout.
        #[arg(long, value_enum, default_value = "text")]
        format: OutputFormat,
    },
    /// Translate an OpenFOAM blockMeshDict into a .blk script (docs/import.md).
    Import {
        /// The dict, e.g. system/blockMeshDict.
        file: PathBuf,
        /// Write the script here (atomically) instead of to standard output.
        #[arg(short = 'o', long = "output", value_name = "OUT")]
        output: Option<PathBuf>,
    },
    /// A local page that redraws the mesh as the script is edited, in the
    /// page or by another editor (docs/serve.md).
    Serve {
        file: PathBuf,
        /// The port (0: any free one; the address is printed).
        #[arg(long, default_value_t = 8470)]
        port: u16,
        /// The address to listen on: loopback only (127.0.0.1 or ::1).
        #[arg(long, default_value = "127.0.0.1")]
        bind: std::net::IpAddr,
    },
    /// The local page for a finished mesh file (.vtu, .vtk, .msh; written
    /// by blk or any other tool), redrawn whenever the file changes: a 2D
    /// mesh with its blocks found, a hex mesh in 3D (docs/serve.md).
    View {
        file: PathBuf,
        /// The port (0: any free one; the address is printed).
        #[arg(long, default_value_t = 8470)]
        port: u16,
        /// The address to listen on: loopback only (127.0.0.1 or ::1).
        #[arg(long, default_value = "127.0.0.1")]
        bind: std::net::IpAddr,
    },
    /// A language server on standard input and output, for editors with an
    /// LSP client: diagnostics, hover, definitions, completion, quick
    /// fixes, formatting (docs/editors.md).
    Lsp,
    /// Lay scripts out regularly (blanks only: indentation by `{ }`, one
    /// space after commas and around `=`; comments kept), in place.
    Fmt {
        /// Scripts to format.
        files: Vec<PathBuf>,
        /// Change nothing; exit 1 and name the files that are not formatted.
        #[arg(long)]
        check: bool,
    },
    /// Interactive session.
    Repl {
        /// Output directory for `write` statements.
        #[arg(long, default_value = ".")]
        out: PathBuf,
    },
    /// Run the embedded demo recipe (paper Fig. 8 and a graded, distorted block).
    Demo {
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
}

/// What `run` and `check` share: param values and where modules may be.
#[derive(clap::Args, Clone, Default)]
struct ScriptArgs {
    /// Give a param another value: `--set h=0.05` (the value is a blk
    /// expression of the param's kind; repeat for several params).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// Allow `use` of modules outside the script's folder.
    #[arg(long)]
    allow_outside_project: bool,
}

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum OutputFormat {
    Text,
    Json,
}

pub const DEMO: &str = include_str!("../scripts/demo.blk");

/// Stack of the thread that parses and evaluates: deep but finite inputs
/// (20,000 `+` terms, 100,000-long `.x` chains) recurse that far; the pages
/// are only taken when used. Nesting deeper than `syntax::MAX_DEPTH` is a
/// diagnostic before parsing.
const STACK: usize = 1 << 30;

fn main() -> ExitCode {
    match std::thread::Builder::new()
        .name("blk".into())
        .stack_size(STACK)
        .spawn(real_main)
        .map(|t| t.join())
    {
        Ok(Ok(code)) => code,
        Ok(Err(_)) => ExitCode::from(101),
        Err(e) => {
            eprintln!("blk: cannot start: {e}");
            ExitCode::from(2)
        }
    }
}

fn real_main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    if let Some(n) = cli.max_elements {
        blkmesh::blocking::set_max_elements(n);
    }
    if let Some(n) = cli.max_source_mib {
        blkmesh::syntax::set_max_source_bytes(n.saturating_mul(1 << 20));
    }
    match cli.command {
        Command::Run {
            file,
            out,
            allow_outside_out,
            script,
            sweep,
        } => {
            let overrides = match overrides(&script.set) {
                Ok(o) => o,
                Err(code) => return code,
            };
            let run = RunConfig {
                out,
                allow_outside_out,
                allow_outside_project: script.allow_outside_project,
                check: false,
                overrides,
            };
            if sweep.is_empty() {
                run_file(&file, &run).0
            } else {
                sweep_file(&file, &run, &sweep)
            }
        }
        Command::Check {
            file,
            format,
            params,
            script,
        } => {
            let overrides = match overrides(&script.set) {
                Ok(o) => o,
                Err(code) => return code,
            };
            let run = RunConfig {
                out: PathBuf::from("."),
                allow_outside_out: false,
                allow_outside_project: script.allow_outside_project,
                check: true,
                overrides,
            };
            match (format, params) {
                (OutputFormat::Json, _) => check_json(&file, &run),
                (OutputFormat::Text, false) => run_file(&file, &run).0,
                (OutputFormat::Text, true) => list_params(&file, &run),
            }
        }
        Command::Test {
            paths,
            update,
            format,
        } => test(paths, update, format),
        Command::Import { file, output } => import(&file, output.as_deref()),
        Command::Demo { out } => {
            if let Err(e) = std::fs::create_dir_all(&out) {
                eprintln!("blk: cannot create {}: {e}", out.display());
                return ExitCode::from(1);
            }
            let run = RunConfig {
                out,
                ..RunConfig::default()
            };
            run_source("demo.blk", DEMO, &run, PathBuf::from("."), None).0
        }
        Command::Fmt { files, check } => fmt(&files, check),
        Command::Lsp => match blkmesh::lsp::run() {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("blk lsp: {e}");
                ExitCode::from(2)
            }
        },
        Command::Serve { file, port, bind } => serve(file, port, bind, false),
        Command::View { file, port, bind } => serve(file, port, bind, true),
        Command::Repl { out } => match blkmesh::repl::run(Options {
            out_dir: out,
            ..Options::default()
        }) {
            Ok(true) => ExitCode::SUCCESS,
            Ok(false) => ExitCode::from(1),
            Err(e) => {
                eprintln!("blk: {e}");
                ExitCode::from(1)
            }
        },
    }
}

/// How a script is run.
#[derive(Clone, Default)]
struct RunConfig {
    out: PathBuf,
    allow_outside_out: bool,
    allow_outside_project: bool,
    /// `blk check`: no mesh, no files, no printing.
    check: bool,
    /// `--set name=value`.
    overrides: std::collections::BTreeMap<String, String>,
}

impl RunConfig {
    fn options(&self, source_dir: PathBuf, script: Option<&std::path::Path>) -> Options {
        Options {
            script_file: script.map(PathBuf::from),
            module_names_with_project_dir: true,
            preview: false,
            out_dir: self.out.clone(),
            allow_outside_out: self.allow_outside_out,
            check_only: self.check,
            project_dir: source_dir.clone(),
            source_dir,
            allow_outside_project: self.allow_outside_project,
            overrides: self.overrides.clone(),
        }
    }
}

/// `--set name=value` flags by name (a bad flag is a usage error, exit 2).
fn overrides(set: &[String]) -> Result<std::collections::BTreeMap<String, String>, ExitCode> {
    let mut out = std::collections::BTreeMap::new();
    for s in set {
        let Some((name, value)) = s.split_once('=') else {
            eprintln!("blk: --set {s}: write --set NAME=VALUE, e.g. --set h=0.05");
            return Err(ExitCode::from(2));
        };
        let name = name.trim();
        let is_name = name.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_')
            && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
        if !is_name {
            eprintln!("blk: --set {s}: `{name}` is not a param name");
            return Err(ExitCode::from(2));
        }
        if value.trim().is_empty() {
            eprintln!("blk: --set {s}: no value after `=`");
            return Err(ExitCode::from(2));
        }
        if out
            .insert(name.to_string(), value.trim().to_string())
            .is_some()
        {
            eprintln!("blk: --set {name} is given twice");
            return Err(ExitCode::from(2));
        }
    }
    Ok(out)
}

/// Reads a script; exit 2 when it cannot be read.
fn read_script(file: &std::path::Path) -> Result<(String, PathBuf), ExitCode> {
    match blkmesh::syntax::read_source(file) {
        Ok(s) => Ok((
            s,
            file.parent()
                .filter(|p| !p.as_os_str().is_empty())
                .map_or_else(|| PathBuf::from("."), PathBuf::from),
        )),
        Err(e) => {
            eprintln!("blk: cannot read {}: {e}", file.display());
            Err(ExitCode::from(2))
        }
    }
}

fn run_file(file: &std::path::Path, run: &RunConfig) -> (ExitCode, Option<Session>) {
    // an output "directory" that is a file is an I/O failure of the run
    // itself, not an error of the script
    if !run.check && run.out.exists() && !run.out.is_dir() {
        eprintln!("blk: --out {} is not a directory", run.out.display());
        return (ExitCode::from(2), None);
    }
    let (source, dir) = match read_script(file) {
        Ok(s) => s,
        Err(code) => return (code, None),
    };
    run_source(&file.display().to_string(), &source, run, dir, Some(file))
}

/// Runs a script; the exit code and the session it left (None when
/// nothing ran).
fn run_source(
    name: &str,
    source: &str,
    run: &RunConfig,
    source_dir: PathBuf,
    script: Option<&std::path::Path>,
) -> (ExitCode, Option<Session>) {
    let mut session = Session::new(run.options(source_dir, script));
    let diags = session.run_named(name, source);
    if let Err(code) = stdout(&session.take_output()) {
        return (code, Some(session));
    }
    let code = report(name, &session, &diags);
    (code, Some(session))
}

/// Prints the diagnostics of a run (and `--set` names no param took);
/// the exit code: 0, 1 for errors of the script, 2 for I/O failures.
fn report(name: &str, session: &Session, diags: &[diag::Diagnostic]) -> ExitCode {
    let unused = session.unused_overrides();
    for k in &unused {
        let params: Vec<&str> = session.params.iter().map(|p| p.name.as_str()).collect();
        let hint = match diag::did_you_mean(k, params.iter().copied()) {
            Some(s) => format!("; did you mean `{s}`?"),
            None if params.is_empty() => "; it has none".to_string(),
            None => format!(" (it has {})", params.join(", ")),
        };
        eprintln!("blk: --set {k}: {name} has no `param {k}`{hint}");
    }
    if diags.is_empty() {
        if !unused.is_empty() {
            return ExitCode::from(2);
        }
        if session.options.check_only {
            if let Err(code) = stdout(&format!("{name}: ok\n")) {
                return code;
            }
        }
        return ExitCode::SUCCESS;
    }
    let color = std::io::stderr().is_terminal() && std::env::var_os("NO_COLOR").is_none();
    eprint!("{}", diag::render_sources(diags, &session.sources, color));
    let errors = diags
        .iter()
        .filter(|d| d.severity == diag::Severity::Error)
        .count();
    if errors > 0 {
        eprintln!(
            "{name}: {errors} error{}",
            if errors == 1 { "" } else { "s" }
        );
        // a file that could not be written (full disk, no permission) is an
        // I/O failure of the run, whatever else the script got wrong
        let io_failed = diags.iter().any(|d| d.code == codes::WRITE);
        ExitCode::from(if io_failed || !unused.is_empty() {
            2
        } else {
            1
        })
    } else if !unused.is_empty() {
        ExitCode::from(2)
    } else {
        ExitCode::SUCCESS
    }
}

/// `blk check --params`: each param with its value (and default, when
/// `--set` changed it) and where it is defined.
fn list_params(file: &std::path::Path, run: &RunConfig) -> ExitCode {
    let (source, dir) = match read_script(file) {
        Ok(s) => s,
        Err(code) => return code,
    };
    let name = file.display().to_string();
    let mut session = Session::new(run.options(dir, Some(file)));
    let diags = session.run_named(&name, &source);
    let mut text = String::new();
    if session.params.is_empty() {
        text.push_str(&format!("{name}: no params\n"));
    }
    for p in &session.params {
        let (file, line, _) = session.sources.locate(p.span.start);
        let default = if p.overridden {
            format!(" (default {}, from --set)", p.default)
        } else {
            String::new()
        };
        text.push_str(&format!(
            "{} = {}{default}    # {file}:{line}\n",
            p.name, p.value
        ));
    }
    if let Err(code) = stdout(&text) {
        return code;
    }
    let code = report(&name, &session, &diags);
    // `ok` is not repeated after the list
    code
}

/// `blk run --sweep h=0.1,0.05`: one run per value (every combination of
/// several sweeps) into `OUT/h=0.1/…` (`OUT/n=8_h=0.1/…`), and
/// `OUT/sweep.csv` with a row per run: the largest mesh written (nodes,
/// cells), all bytes written, and the 2D quality extremes over the writes. Exit 0 when every run succeeded, else the worst code.
fn sweep_file(file: &std::path::Path, run: &RunConfig, sweep: &[String]) -> ExitCode {
    let mut axes: Vec<(String, Vec<String>)> = vec![];
    for s in sweep {
        let Some((name, values)) = s.split_once('=') else {
            eprintln!("blk: --sweep {s}: write --sweep NAME=V1,V2,…, e.g. --sweep h=0.1,0.05");
            return ExitCode::from(2);
        };
        let values = split_top_level(values);
        if values.iter().any(|v| v.is_empty()) {
            eprintln!("blk: --sweep {s}: an empty value");
            return ExitCode::from(2);
        }
        let name = name.trim().to_string();
        if run.overrides.contains_key(&name) || axes.iter().any(|a| a.0 == name) {
            eprintln!("blk: --sweep {name}: the param is given twice (in --set or --sweep)");
            return ExitCode::from(2);
        }
        axes.push((name, values));
    }
    if run.out.exists() && !run.out.is_dir() {
        eprintln!("blk: --out {} is not a directory", run.out.display());
        return ExitCode::from(2);
    }
    let (source, dir) = match read_script(file) {
        Ok(s) => s,
        Err(code) => return code,
    };
    // every combination, the first axis slowest
    let mut combos: Vec<Vec<(String, String)>> = vec![vec![]];
    for (name, values) in &axes {
        combos = combos
            .into_iter()
            .flat_map(|c| {
                values.iter().map(move |v| {
                    let mut c = c.clone();
                    c.push((name.clone(), v.clone()));
                    c
                })
            })
            .collect();
    }
    let name = file.display().to_string();
    let mut csv = String::new();
    for (a, _) in &axes {
        csv.push_str(&format!("{a},"));
    }
    csv.push_str("folder,status,files,nodes,cells,bytes,min_angle,max_angle,min_scaled_jacobian\n");
    let mut worst = 0u8;
    for combo in combos {
        let folder: String = combo
            .iter()
            .map(|(k, v)| format!("{k}={}", folder_safe(v)))
            .collect::<Vec<_>>()
            .join("_");
        let out = run.out.join(&folder);
        if let Err(e) = std::fs::create_dir_all(&out) {
            eprintln!("blk: cannot create {}: {e}", out.display());
            return ExitCode::from(2);
        }
        let mut one = run.clone();
        one.out = out;
        for (k, v) in &combo {
            one.overrides.insert(k.clone(), v.clone());
        }
        println!("== {folder}");
        let (code, session) = run_source(&name, &source, &one, dir.clone(), Some(file));
        let status = if code == ExitCode::SUCCESS {
            "ok"
        } else {
            "failed"
        };
        if code != ExitCode::SUCCESS {
            worst = worst.max(if code == ExitCode::from(2) { 2 } else { 1 });
        }
        for (_, v) in &combo {
            csv.push_str(&csv_field(v));
            csv.push(',');
        }
        let writes: Vec<blkmesh::eval::WriteRecord> = session
            .map(|s| s.writes.iter().cloned().collect())
            .unwrap_or_default();
        // the mesh: the largest one written (a script writes one mesh in
        // several formats), and every byte written
        let largest = |f: fn(&blkmesh::eval::WriteRecord) -> u64| -> u64 {
            writes.iter().map(f).max().unwrap_or(0)
        };
        let bytes: u64 = writes.iter().map(|w| w.bytes).sum();
        let extreme = |f: fn(&blkmesh::eval::WriteRecord) -> Option<f64>, min: bool| -> String {
            let vals = writes.iter().filter_map(f);
            let x = if min {
                vals.fold(f64::INFINITY, f64::min)
            } else {
                vals.fold(f64::NEG_INFINITY, f64::max)
            };
            if x.is_finite() {
                blkmesh::eval::fmt_num(x)
            } else {
                String::new()
            }
        };
        csv.push_str(&format!(
            "{},{status},{},{},{},{},{},{},{}\n",
            csv_field(&folder),
            writes.len(),
            largest(|w| w.nodes as u64),
            largest(|w| w.cells as u64),
            bytes,
            extreme(|w| w.min_angle, true),
            extreme(|w| w.max_angle, false),
            extreme(|w| w.min_scaled_jacobian, true),
        ));
    }
    let table = run.out.join("sweep.csv");
    if let Err(e) = blkmesh::write::atomic_write(&table, |w| w.write_all(csv.as_bytes())) {
        eprintln!("blk: cannot write {}: {e}", table.display());
        return ExitCode::from(2);
    }
    println!(
        "wrote {} ({} runs)",
        table.display(),
        csv.lines().count() - 1
    );
    ExitCode::from(worst)
}

/// `a,b,(1, 2)` → `a`, `b`, `(1, 2)`: commas inside brackets or quotes
/// stay in their value.
fn split_top_level(s: &str) -> Vec<String> {
    let (mut out, mut cur, mut depth, mut in_str) = (vec![], String::new(), 0i32, false);
    for c in s.chars() {
        match c {
            '"' => in_str = !in_str,
            '(' | '[' if !in_str => depth += 1,
            ')' | ']' if !in_str => depth -= 1,
            ',' if depth == 0 && !in_str => {
                out.push(cur.trim().to_string());
                cur.clear();
                continue;
            }
            _ => {}
        }
        cur.push(c);
    }
    out.push(cur.trim().to_string());
    out
}

/// A value as part of a folder name: no path separators or quotes.
fn folder_safe(v: &str) -> String {
    v.chars()
        .filter(|c| !c.is_whitespace() && *c != '"')
        .map(|c| {
            if matches!(c, '/' | '\\' | ':') {
                '_'
            } else {
                c
            }
        })
        .collect()
}

/// A CSV field, quoted when it holds a comma or a quote.
fn csv_field(v: &str) -> String {
    if v.contains([',', '"', '\n']) {
        format!("\"{}\"", v.replace('"', "\"\""))
    } else {
        v.to_string()
    }
}

/// `blk fmt`: each file formatted in place (atomically), or with `--check`
/// only named when it is not formatted. Exit 0, 1 when a file is not
/// formatted (`--check`) or cannot be (it does not parse), 2 on I/O.
fn fmt(files: &[PathBuf], check: bool) -> ExitCode {
    let mut code = 0u8;
    for f in files {
        let source = match blkmesh::syntax::read_source(f) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("blk: cannot read {}: {e}", f.display());
                code = 2;
                continue;
            }
        };
        match blkmesh::syntax::format_source(&source) {
            Ok(out) if out == source => {}
            Ok(_) if check => {
                println!("{}: not formatted", f.display());
                code = code.max(1);
            }
            Ok(out) => {
                if let Err(e) = blkmesh::write::atomic_write(f, |w| w.write_all(out.as_bytes())) {
                    eprintln!("blk: cannot write {}: {e}", f.display());
                    code = 2;
                } else {
                    println!("{}: formatted", f.display());
                }
            }
            Err(e) => {
                eprintln!("blk: {}: not formatted: {e}", f.display());
                code = code.max(1);
            }
        }
    }
    ExitCode::from(code)
}

/// `blk import`: exit 0 with the script, 1 when the dict cannot be
/// translated (diagnostics on stderr), 2 when a file cannot be read or
/// written.
fn import(file: &std::path::Path, output: Option<&std::path::Path>) -> ExitCode {
    let name = file.display().to_string();
    let source = match blkmesh::syntax::read_source(file) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("blk: cannot read {name}: {e}");
            return ExitCode::from(2);
        }
    };
    let color = std::io::stderr().is_terminal() && std::env::var_os("NO_COLOR").is_none();
    match blkmesh::import::import(&source, file) {
        Ok(imported) => {
            if !imported.warnings.is_empty() {
                eprint!(
                    "{}",
                    diag::render(&imported.warnings, &name, &source, color)
                );
            }
            match output {
                None => match stdout(&imported.script) {
                    Ok(()) => ExitCode::SUCCESS,
                    Err(code) => code,
                },
                Some(out) => {
                    let written = blkmesh::write::atomic_write(out, |w| {
                        w.write_all(imported.script.as_bytes())
                    });
                    match written {
                        Ok(()) => ExitCode::SUCCESS,
                        Err(e) => {
                            eprintln!("blk: cannot write {}: {e}", out.display());
                            ExitCode::from(2)
                        }
                    }
                }
            }
        }
        Err(diags) => {
            eprint!("{}", diag::render(&diags, &name, &source, color));
            let n = diags.len();
            eprintln!("{name}: {n} error{}", if n == 1 { "" } else { "s" });
            ExitCode::from(1)
        }
    }
}

fn check_json(file: &std::path::Path, run: &RunConfig) -> ExitCode {
    let name = file.display().to_string();
    let (source, dir) = match read_script(file) {
        Ok(s) => s,
        Err(code) => return code,
    };
    let mut session = Session::new(run.options(dir, Some(file)));
    let diags = session.run_named(&name, &source);
    let report = recipe_test::check_json(&name, &source, &diags);
    if let Err(code) = stdout(&format!("{report:#}\n")) {
        return code;
    }
    if report["ok"] == serde_json::Value::Bool(true) {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

fn test(paths: Vec<PathBuf>, update: bool, format: OutputFormat) -> ExitCode {
    let paths = if paths.is_empty() {
        vec![PathBuf::from(".")]
    } else {
        paths
    };
    let recipes = match recipe_test::collect_recipes(&paths) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("blk: {e}");
            return ExitCode::from(2);
        }
    };
    let results: Vec<_> = recipes
        .iter()
        .map(|r| recipe_test::test_recipe(r, update))
        .collect();
    let text = match format {
        OutputFormat::Json => format!("{:#}\n", recipe_test::results_json(&results)),
        OutputFormat::Text => {
            let color = std::io::stdout().is_terminal() && std::env::var_os("NO_COLOR").is_none();
            recipe_test::results_text(&results, color)
        }
    };
    if let Err(code) = stdout(&text) {
        return code;
    }
    if recipe_test::Counts::of(&results).ok() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

/// Writes to standard output. A closed pipe (`blk check f | head -c1`)
/// ends the run quietly; any other failure (a full disk behind `>`) is
/// reported. Both exit 2, the code of I/O failures.
fn stdout(text: &str) -> Result<(), ExitCode> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Err(ExitCode::from(2)),
        Err(e) => {
            eprintln!("blk: cannot write to standard output: {e}");
            Err(ExitCode::from(2))
        }
    }
}

/// `blk serve` (a script) and `blk view` (a mesh file).
fn serve(file: PathBuf, port: u16, bind: std::net::IpAddr, view: bool) -> ExitCode {
    let opts = blkmesh::serve::ServeOptions {
        file,
        bind,
        port,
        view,
    };
    let what = if view { "view" } else { "serve" };
    let served = blkmesh::serve::run(opts, |addr| {
        println!("blk {what}: http://{addr}/ (Ctrl-C stops)");
        use std::io::Write;
        let _ = std::io::stdout().flush();
    });
    match served {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("blk: {e}");
            ExitCode::from(2)
        }
    }
}
