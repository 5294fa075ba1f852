//! The language's structure (docs/language.md): loops, block arrays,
//! functions, params (`--set`, `--sweep`, `check --params`), modules,
//! `scale`, the piped REPL and the line each `write` prints — checked by
//! their values: a loop must make exactly the mesh the same blocks written
//! out by hand make, a scale exactly the scaled nodes.

mod common;

use std::path::Path;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn blk_in(dir: &Path, args: &[&str]) -> std::process::Output {
    common::blk()
        .current_dir(dir)
        .args(args)
        .output()
        .expect("blk")
}

/// The 30 blocks of `scripts/channel_loop.blk`, written out one by one as a
/// script without loops, functions, params or modules would.
fn channel_by_hand(n: u32, h: f64) -> String {
    let mut s = String::new();
    let rows = [("W", 0.0, h), ("T", h, 1.4), ("F", 1.4, 3.0)];
    for i in 0..10 {
        let (x0, x1) = (2 * i, 2 * (i + 1));
        for (r, y0, y1) in rows {
            let d = match r {
                "W" => format!("[{n}, 4, {n}, 4]"),
                "T" => format!("[{n}, {m}, {m}, {m}]", m = n / 2),
                _ => format!("[{m}, 5, {m}, 5]", m = n / 2),
            };
            s.push_str(&format!(
                "block {r}{i} = quad(({x0}, {y0}), ({x1}, {y0}), ({x1}, {y1}), ({x0}, {y1})) divisions {d}\n"
            ));
        }
        s.push_str(&format!(
            "refine T{i} with pair_apart(choose = max_min_angle)\n"
        ));
        s.push_str(&format!("edge W{i}[0] named \"wall\" type wall\n"));
        s.push_str(&format!("edge F{i}[2] named \"top\"\n"));
    }
    for r in ["W", "T", "F"] {
        s.push_str(&format!(
            "edge {r}0[3] named \"inlet\"\nedge {r}9[1] named \"outlet\"\n"
        ));
    }
    let names: Vec<String> = ["W", "T", "F"]
        .iter()
        .flat_map(|r| (0..10).map(move |i| format!("{r}{i}")))
        .collect();
    s.push_str(&format!("let channel = network({})\n", names.join(", ")));
    s.push_str("write channel \"channel.vtk\"\nwrite channel \"case/constant/polyMesh\"\n");
    s
}

#[test]
fn the_loop_channel_is_the_channel_written_by_hand() {
    let dir = common::scratch("lang-channel");
    let lines =
        std::fs::read_to_string(format!("{ROOT}/scripts/channel_loop.blk")).expect("script");
    // the issue's measure: 30 blocks in under 15 lines (comments aside)
    let upto = lines.find("let channel").expect("network line");
    let code_lines = lines[..upto]
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.trim_start().starts_with('#'))
        .count()
        + 1;
    assert!(code_lines < 15, "{code_lines} lines");
    for (n, h) in [(16, 0.3), (24, 0.2)] {
        // the loop script, with its params changed on the command line,
        // and the hand-written one
        let looped = dir.path().join(format!("loop{n}"));
        let by_hand = dir.path().join(format!("hand{n}"));
        let script = format!("{ROOT}/scripts/channel_loop.blk");
        let o = common::blk()
            .args(["run", &script, "--out"])
            .arg(&looped)
            .args(["--set", &format!("n={n}"), "--set", &format!("h={h}")])
            .output()
            .expect("blk");
        assert!(o.status.success(), "{}", common::stderr(&o));
        std::fs::create_dir_all(&by_hand).expect("dir");
        let hand = by_hand.join("hand.blk");
        std::fs::write(&hand, channel_by_hand(n, h)).expect("script");
        common::run_file(&hand, &by_hand);
        let a = common::read_vtk(&by_hand.join("channel.vtk"));
        let (nodes, cells) = blkmesh_vtu_nodes(&looped.join("channel_loop.vtu"));
        assert_eq!(a.0.len(), nodes, "n = {n}: nodes");
        assert_eq!(a.1.len(), cells, "n = {n}: cells");
        // the polyMesh folders are the same text, file by file, but for
        // the header's note (the block names: `W[0]` against `W0`)
        let body = |path: &Path| -> String {
            std::fs::read_to_string(path)
                .expect("polyMesh file")
                .lines()
                .filter(|l| !l.trim_start().starts_with("note"))
                .collect::<Vec<_>>()
                .join("\n")
        };
        for f in ["points", "faces", "owner", "neighbour", "boundary"] {
            let p = format!("case/constant/polyMesh/{f}");
            assert!(
                body(&looped.join(&p)) == body(&by_hand.join(&p)),
                "n = {n}: {f} differs"
            );
        }
    }
}

/// Node and cell counts of a `.vtu` (from its `Piece` header).
fn blkmesh_vtu_nodes(path: &Path) -> (usize, usize) {
    let text = std::fs::read(path).expect("vtu");
    let head = String::from_utf8_lossy(&text[..text.len().min(4096)]).into_owned();
    let field = |k: &str| -> usize {
        let at = head.find(&format!("{k}=\"")).expect(k) + k.len() + 2;
        head[at..at + head[at..].find('"').expect("quote")]
            .parse()
            .expect("count")
    };
    (field("NumberOfPoints"), field("NumberOfCells"))
}

#[test]
fn loops_and_functions_scope_their_names_and_keep_their_blocks() {
    let dir = common::scratch("lang-scope");
    let out = common::run_in(
        dir.path(),
        "scope",
        r#"
let x = 1
for i in 0..3 { let x = 10 * i }
print x
let total = 0
fn f(a, b) = a * 10 + b
print f(1, 2)
print f(b = 3, a = 4)
fn cell(i) = quad((i, 0), (i + 1, 0), (i + 1, 1), (i, 1))
fn row(k) {
  for i in 0..k { block R[i] = cell(i) divisions [2, 2, 2, 2] }
}
let made = row(4)
print len(made)
print made[3].elements
fn area(i) {
  let s = 2 * i
  s * s
}
print area(3)
for p in [(0, 0), (1, 1)] { print p.x + p.y }
for i in 2..=3 { print i }
block G[0][0] = cell(0) divisions [1, 1, 1, 1]
block G[1][0] = cell(1) divisions [1, 1, 1, 1]
block G[1][1] = cell(2) divisions [1, 1, 1, 1]
for row in G { print len(row) }
print network(R).elements
"#,
    );
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(
        lines,
        ["1", "12", "43", "4", "4", "36", "0", "2", "2", "3", "1", "2", "16"],
        "{out}"
    );
    // the loop variable and a body's `let` are gone after the loop
    let (ok, err) = common::run_script(
        "lang-scope2",
        "for i in 0..2 { let y = i }\nprint i\nprint y\n",
    );
    assert!(!ok);
    assert_eq!(err.matches("blk::unknown-name").count(), 2, "{err}");
}

#[test]
fn a_failing_loop_body_is_one_diagnostic_naming_the_iteration() {
    let (ok, err) = common::run_script(
        "lang-iter",
        "for i in 0..5 {\n  block B[i] = quad((i, 0), (i + 1, 0), (i + 1, 1), (i, 1)) divisions [4, 2, 4 - i, 2]\n}\nprint B\n",
    );
    assert!(!ok);
    assert_eq!(err.matches("blk::").count(), 1, "{err}");
    assert!(err.contains("in the iteration i = 4"), "{err}");
    // a body that does not parse: one diagnostic, the body's lines are not
    // run as statements of the script
    let (ok, err) = common::run_script(
        "lang-iter2",
        "for i in 0..3 {\n  print (1 2)\n  print i\n}\nprint 7\n",
    );
    assert!(!ok);
    assert_eq!(err.matches("blk::").count(), 1, "{err}");
}

#[test]
fn params_change_from_the_command_line_and_are_listed() {
    let dir = common::scratch("lang-params");
    let script = dir.path().join("p.blk");
    std::fs::write(
        &script,
        "param n = 4\nparam name = \"a.vtk\"\nblock B = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [n, n, n, n]\nprint B.elements\n",
    )
    .expect("script");
    let run = |args: &[&str]| {
        let mut c = common::blk();
        c.arg("run").arg(&script).arg("--out").arg(dir.path());
        c.args(args).output().expect("blk")
    };
    assert_eq!(common::stdout(&run(&[])).trim(), "16");
    assert_eq!(common::stdout(&run(&["--set", "n=7"])).trim(), "49");
    assert_eq!(common::stdout(&run(&["--set", "n = 3 * 2"])).trim(), "36");
    // a value of another kind than the default, a name that is no param,
    // a malformed flag
    let o = run(&["--set", "n=\"x\""]);
    assert_eq!(common::code(&o), 1);
    assert!(
        common::stderr(&o).contains("blk::param"),
        "{}",
        common::stderr(&o)
    );
    let o = run(&["--set", "m=3"]);
    assert_eq!(common::code(&o), 2);
    assert!(
        common::stderr(&o).contains("did you mean `n`?"),
        "{}",
        common::stderr(&o)
    );
    let o = run(&["--set", "n"]);
    assert_eq!(common::code(&o), 2);
    let o = common::blk()
        .args(["check", "--params"])
        .arg(&script)
        .args(["--set", "n=5"])
        .output()
        .expect("blk");
    let text = common::stdout(&o);
    assert!(text.contains("n = 5 (default 4, from --set)"), "{text}");
    assert!(text.contains("name = \"a.vtk\""), "{text}");
    assert!(text.contains("p.blk:1"), "{text}");
}

#[test]
fn a_sweep_writes_one_folder_per_value_and_a_table() {
    let dir = common::scratch("lang-sweep");
    let script = dir.path().join("s.blk");
    std::fs::write(
        &script,
        "param n = 4\nparam k = 1\nblock B = quad((0, 0), (k, 0), (k, 1), (0, 1)) divisions [n, 2, n, 2]\nwrite B \"b.vtk\"\n",
    )
    .expect("script");
    let out = dir.path().join("out");
    let o = common::blk()
        .arg("run")
        .arg(&script)
        .arg("--out")
        .arg(&out)
        .args(["--sweep", "n=2,6", "--sweep", "k=1,2"])
        .output()
        .expect("blk");
    assert!(o.status.success(), "{}", common::stderr(&o));
    let csv = std::fs::read_to_string(out.join("sweep.csv")).expect("csv");
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), 4, "{csv}");
    for r in &rows {
        let (n, k): (u32, f64) = (r[0].parse().expect("n"), r[1].parse().expect("k"));
        assert_eq!(r[2], format!("n={n}_k={k}"));
        assert_eq!(r[3], "ok");
        // the cells and nodes of the run's own mesh, read back
        let (nodes, cells) = common::read_vtk(&out.join(r[2]).join("b.vtk"));
        assert_eq!(r[6].parse::<usize>().expect("cells"), cells.len());
        assert_eq!(cells.len() as u32, 2 * n);
        assert_eq!(r[5].parse::<usize>().expect("nodes"), nodes.len());
        let right = nodes.iter().map(|p| p.x).fold(f64::MIN, f64::max);
        assert_eq!(right, k);
    }
}

#[test]
fn modules_run_once_relative_to_themselves_and_stay_inside_the_project() {
    let dir = common::scratch("lang-modules");
    let root = dir.path().join("project");
    std::fs::create_dir_all(root.join("lib/data")).expect("dirs");
    std::fs::write(root.join("lib/data/pts.dat"), "0 0\n1 0\n").expect("data");
    std::fs::write(
        root.join("lib/parts.blk"),
        "print \"parts loaded\"\nlet pts = points(\"data/pts.dat\")\nfn unit(x) = quad((x, 0), (x + 1, 0), (x + 1, 1), (x, 1))\n",
    )
    .expect("module");
    std::fs::write(
        root.join("case.blk"),
        "use \"lib/parts.blk\"\nuse \"lib/parts.blk\"\nprint len(pts)\nblock A = unit(2) divisions [1, 1, 1, 1]\nprint A.corners\n",
    )
    .expect("script");
    let o = blk_in(&root, &["run", "case.blk", "--out", "."]);
    assert!(o.status.success(), "{}", common::stderr(&o));
    assert_eq!(
        common::stdout(&o).lines().collect::<Vec<_>>(),
        ["\"parts loaded\"", "2", "[(2, 0), (3, 0), (3, 1), (2, 1)]"]
    );
    // outside the script's folder: refused, unless allowed
    std::fs::write(dir.path().join("outside.blk"), "let z = 1\n").expect("outside");
    std::fs::write(root.join("far.blk"), "use \"../outside.blk\"\nprint z\n").expect("far");
    let o = blk_in(&root, &["run", "far.blk", "--out", "."]);
    assert_eq!(common::code(&o), 1);
    assert!(
        common::stderr(&o).contains("outside the project folder"),
        "{}",
        common::stderr(&o)
    );
    let o = blk_in(
        &root,
        &["run", "far.blk", "--out", ".", "--allow-outside-project"],
    );
    assert!(o.status.success(), "{}", common::stderr(&o));
    assert_eq!(common::stdout(&o).trim(), "1");
    // a module cannot write outside --out either
    std::fs::write(root.join("lib/writer.blk"), "block Q = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [1, 1, 1, 1]\nwrite Q \"../escape.vtk\"\n").expect("writer");
    std::fs::write(root.join("w.blk"), "use \"lib/writer.blk\"\n").expect("w");
    let o = blk_in(&root, &["run", "w.blk", "--out", "out"]);
    assert_eq!(common::code(&o), 1);
    assert!(
        common::stderr(&o).contains("blk::path"),
        "{}",
        common::stderr(&o)
    );
    assert!(!root.join("escape.vtk").exists());
}

#[test]
fn scale_multiplies_the_written_coordinates_only() {
    let dir = common::scratch("lang-scale");
    let body = "block B = quad((0, 0), (20, 0), (25, 10), (0, 10)) divisions [5, 3, 5, 3]\nedge B[0] = graded(2)\nprint B.C2\nwrite B \"b.vtk\"\nwrite B \"case/constant/polyMesh\"\n";
    let plain = dir.path().join("plain");
    let scaled = dir.path().join("scaled");
    std::fs::create_dir_all(&plain).expect("dir");
    std::fs::create_dir_all(&scaled).expect("dir");
    let a = common::run_in(&plain, "a", body);
    let b = common::run_in(&scaled, "b", &format!("scale 0.001\n{body}"));
    // the script's own numbers are in its units
    assert_eq!(a.lines().next(), b.lines().next());
    let (pa, ca) = common::read_vtk(&plain.join("b.vtk"));
    let (pb, cb) = common::read_vtk(&scaled.join("b.vtk"));
    assert_eq!(ca, cb);
    let worst = pa
        .iter()
        .zip(&pb)
        .map(|(p, q)| (*p * 0.001 - *q).length())
        .fold(0.0, f64::max);
    assert!(worst <= 1e-18, "{worst}");
    assert!(b.contains("wrote b.vtk ("), "{b}");
}

#[test]
fn each_write_says_what_it_wrote() {
    let dir = common::scratch("lang-wrote");
    let out = common::run_in(
        dir.path(),
        "w",
        "block B = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [1000, 1000, 1000, 1000]\nwrite B \"m.msh\" binary\nblock C = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [1, 1, 1, 1]\nwrite C \"c.vtk\"\nblock H = box((0, 0, 0), (1, 1, 1)) divisions [2, 2, 2]\nwrite H \"h.vtu\"\n",
    );
    let bytes = std::fs::metadata(dir.path().join("m.msh"))
        .expect("msh")
        .len();
    let mb = format!("{:.1} MB", bytes as f64 / 1e6);
    assert!(
        out.contains(&format!(
            "wrote m.msh (1,002,001 nodes, 1,000,000 quads, {mb})"
        )),
        "{out}"
    );
    let small = std::fs::metadata(dir.path().join("c.vtk"))
        .expect("vtk")
        .len();
    assert!(
        out.contains(&format!("wrote c.vtk (4 nodes, 1 quad, {small} B)")),
        "{out}"
    );
    assert!(out.contains("wrote h.vtu (27 nodes, 8 hexes, "), "{out}");
}

#[test]
fn the_piped_repl_reports_on_stderr_and_fails_with_its_input() {
    use std::io::Write;
    let run = |input: &str| {
        let mut child = common::blk()
            .arg("repl")
            .stdin(std::process::Stdio::piped())
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("repl");
        child
            .stdin
            .take()
            .expect("stdin")
            .write_all(input.as_bytes())
            .expect("write");
        child.wait_with_output().expect("output")
    };
    let o = run("let a = 2\nfor i in 0..2 {\n  print a + i\n}\nprint nope\n");
    assert_eq!(common::code(&o), 1);
    let out = common::stdout(&o);
    assert!(out.contains("a = 2") && out.contains('3'), "{out}");
    assert!(!out.contains("blk::"), "{out}");
    assert!(common::stderr(&o).contains("blk::unknown-name"));
    let o = run("let a = 2\nprint a\n");
    assert_eq!(common::code(&o), 0, "{}", common::stderr(&o));
}

/// The project's docs cite only files it has: every `docs/…`, `scripts/…`,
/// `src/…`, `tests/…`, `bench/…` or `grammar/…` path named in README.md,
/// ARCHITECTURE.md and docs/*.md exists.
#[test]
fn the_docs_cite_files_the_repository_has() {
    let mut docs = vec![
        Path::new(ROOT).join("README.md"),
        Path::new(ROOT).join("ARCHITECTURE.md"),
    ];
    for e in std::fs::read_dir(Path::new(ROOT).join("docs")).expect("docs") {
        let p = e.expect("entry").path();
        if p.extension().is_some_and(|x| x == "md") {
            docs.push(p);
        }
    }
    let mut cited = 0;
    let mut missing = vec![];
    for doc in &docs {
        let text = std::fs::read_to_string(doc).expect("doc");
        for root in [
            "docs/", "scripts/", "src/", "tests/", "bench/", "grammar/", "fuzz/",
        ] {
            let mut rest = text.as_str();
            while let Some(at) = rest.find(root) {
                let before = rest[..at].chars().last();
                let tail = &rest[at..];
                rest = &rest[at + root.len()..];
                // `../shared/` or `out/scripts/` are not repository paths
                if before
                    .is_some_and(|c| c.is_ascii_alphanumeric() || c == '/' || c == '.' || c == '_')
                {
                    continue;
                }
                let path: String = tail
                    .chars()
                    .take_while(|c| c.is_ascii_alphanumeric() || "/._-".contains(*c))
                    .collect();
                let path = path.trim_end_matches(['.', '/']);
                // a file, not a pattern (`scripts/figNN.blk`) or a folder
                // prefix in prose
                let is_file = [
                    ".md", ".blk", ".rs", ".pest", ".sh", ".py", ".dat", ".stl", ".toml",
                ]
                .iter()
                .any(|x| path.ends_with(x));
                if !is_file || path.contains("NN") {
                    continue;
                }
                if !Path::new(ROOT).join(path).exists() {
                    missing.push(format!("{} cites {path}", doc.display()));
                }
                cited += 1;
            }
        }
    }
    assert!(
        missing.is_empty(),
        "files the repository does not have:\n{}",
        missing.join("\n")
    );
    assert!(cited > 20, "{cited} citations found");
}

/// The issue's cascades: one cause, one diagnostic — and a size field is
/// judged where it is used, not at the origin.
#[test]
fn one_cause_one_diagnostic_and_fields_where_they_are_used() {
    let cases: &[(&str, &str)] = &[
        // a misspelt member of a block that cannot be built yet: the typo
        (
            "block B = quad((0, 0), (1, 0), (1, 1), (0, 1))\nprint B.min_angel\n",
            "did you mean `min_block_angle`?",
        ),
        // a `variants` that failed: its family is not asked for again
        (
            "block D = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [2, 1, 2, 1]\nvariants D with pair()\nprint D.variants\n",
            "blk::infeasible",
        ),
        // an infeasible pair: its relation, not also "opposite edges must match"
        (
            "block B = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [4, 2, 4, 2]\nrefine B with pair(corner = 0)\nprint B\nwrite B \"b.vtk\"\n",
            "blk::infeasible",
        ),
        // five numbers for six on a block without divisions: the count only
        (
            "block B = quad((0, 0), (1, 0), (1, 1), (0, 1))\nrefine B with pair(n = [4, 3, 1, 4, 3])\nprint B\n",
            "blk::arity",
        ),
        // a pair3d whose numbers do not give the box's divisions: once,
        // not again at every later print and write
        (
            "block H = box((0, 0, 0), (1, 1, 1)) divisions [4, 4, 4]\nrefine H with pair3d(n = [1, 1, 1, 1, 1, 1, 9])\nprint H\nwrite H \"h.vtu\"\nprint H.elements\n",
            "blk::divisions-mismatch",
        ),
        // a module that is not there: what it would define stays quiet
        (
            "use \"nowhere.blk\"\nblock A = unit(0) divisions [1, 1, 1, 1]\nprint A\n",
            "blk::module",
        ),
    ];
    for (src, want) in cases {
        let (ok, err) = common::run_script("lang-one", src);
        assert!(!ok, "{src}");
        assert_eq!(
            err.matches("\n  × ").count() + usize::from(err.starts_with("  × ")),
            1,
            "{src}\n{err}"
        );
        assert!(err.contains(want), "{src}\n{err}");
    }
    // the field is negative at the origin, positive on the blocks
    let dir = common::scratch("lang-field");
    let out = common::run_in(
        dir.path(),
        "f",
        "block B = quad((10, 0), (11, 0), (11, 1), (10, 1))\nblock C = quad((11, 0), (12, 0), (12, 1), (11, 1))\nlet n = network(B, C, size = field(0.01 * (x - 5)))\nprint n.elements\nprint network(B, size = 0.25)\n",
    );
    let first: usize = out.lines().next().expect("count").parse().expect("number");
    assert!(first > 400, "{out}");
    // plurals
    assert!(out.contains("network of 1 block: B"), "{out}");
}
