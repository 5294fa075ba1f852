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
    },
    /// Parse a script and check its constraints and templates, without meshing or writing.
    Check {
        file: PathBuf,
        /// `json`: machine-readable diagnostics on stdout (file, code, message, help, spans).
        #[arg(long, value_enum, default_value = "text")]
        format: OutputFormat,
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
        } => run_file(&file, out, allow_outside_out, false),
        Command::Check {
            file,
            format: OutputFormat::Text,
        } => run_file(&file, PathBuf::from("."), false, true),
        Command::Check {
            file,
            format: OutputFormat::Json,
        } => check_json(&file),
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
            run_source("demo.blk", DEMO, out, false, false, PathBuf::from("."))
        }
        Command::Repl { out } => match blkmesh::repl::run(Options {
            out_dir: out,
            ..Options::default()
        }) {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("blk: {e}");
                ExitCode::from(1)
            }
        },
    }
}

fn run_file(file: &std::path::Path, out: PathBuf, allow: bool, check: bool) -> ExitCode {
    // an output "directory" that is a file is an I/O failure of the run
    // itself, not an error of the script
    if !check && out.exists() && !out.is_dir() {
        eprintln!("blk: --out {} is not a directory", out.display());
        return ExitCode::from(2);
    }
    let source = match blkmesh::syntax::read_source(file) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("blk: cannot read {}: {e}", file.display());
            return ExitCode::from(2);
        }
    };
    let dir = file
        .parent()
        .map_or_else(|| PathBuf::from("."), PathBuf::from);
    run_source(&file.display().to_string(), &source, out, allow, check, dir)
}

fn run_source(
    name: &str,
    source: &str,
    out: PathBuf,
    allow: bool,
    check: bool,
    source_dir: PathBuf,
) -> ExitCode {
    let mut session = Session::new(Options {
        out_dir: out,
        allow_outside_out: allow,
        check_only: check,
        source_dir,
    });
    let diags = session.run_source(source);
    if let Err(code) = stdout(&session.take_output()) {
        return code;
    }
    if diags.is_empty() {
        if check {
            if let Err(code) = stdout(&format!("{name}: ok\n")) {
                return code;
            }
        }
        return ExitCode::SUCCESS;
    }
    let color = std::io::stderr().is_terminal() && std::env::var_os("NO_COLOR").is_none();
    eprint!("{}", diag::render(&diags, name, source, color));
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
        ExitCode::from(if io_failed { 2 } else { 1 })
    } else {
        ExitCode::SUCCESS
    }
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

fn check_json(file: &std::path::Path) -> ExitCode {
    let name = file.display().to_string();
    let source = match blkmesh::syntax::read_source(file) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("blk: cannot read {name}: {e}");
            return ExitCode::from(2);
        }
    };
    let mut session = Session::new(Options {
        out_dir: PathBuf::from("."),
        allow_outside_out: false,
        check_only: true,
        source_dir: file
            .parent()
            .map_or_else(|| PathBuf::from("."), PathBuf::from),
    });
    let diags = session.run_source(&source);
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
