//! `blk`: the command-line interface.

use blkmesh::diag;
use blkmesh::eval::{Options, Session};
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
    Check { file: PathBuf },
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

pub const DEMO: &str = include_str!("../scripts/demo.blk");

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    match cli.command {
        Command::Run {
            file,
            out,
            allow_outside_out,
        } => run_file(&file, out, allow_outside_out, false),
        Command::Check { file } => run_file(&file, PathBuf::from("."), false, true),
        Command::Demo { out } => {
            if let Err(e) = std::fs::create_dir_all(&out) {
                eprintln!("blk: cannot create {}: {e}", out.display());
                return ExitCode::from(1);
            }
            run_source("demo.blk", DEMO, out, false, false)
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

fn run_file(file: &PathBuf, out: PathBuf, allow: bool, check: bool) -> ExitCode {
    let source = match std::fs::read_to_string(file) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("blk: cannot read {}: {e}", file.display());
            return ExitCode::from(2);
        }
    };
    run_source(&file.display().to_string(), &source, out, allow, check)
}

fn run_source(name: &str, source: &str, out: PathBuf, allow: bool, check: bool) -> ExitCode {
    let mut session = Session::new(Options {
        out_dir: out,
        allow_outside_out: allow,
        check_only: check,
    });
    let diags = session.run_source(source);
    print!("{}", session.take_output());
    if diags.is_empty() {
        if check {
            println!("{name}: ok");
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
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    }
}
