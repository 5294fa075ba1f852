//! A structured generator: valid-looking programs (grids of blocks, random
//! divisions, templates with given or chosen numbers, networks with sizes
//! and transitions, writes) that stress the evaluator. Whatever they ask,
//! blk answers with a mesh or with coded diagnostics that have a span and a
//! help line — never a panic — and the answer is deterministic. Complements
//! the byte-level fuzzers in fuzz/ (which mutate text).

mod common;

use blkmesh::diag::Diagnostic;
use blkmesh::eval::{Options, Session};
use common::scratch;
use proptest::prelude::*;
use std::path::Path;

const TEMPLATES: &[&str] = &["pair", "pair_apart", "quadtree", "refine3"];
const OBJECTIVES: &[&str] = &["max_min_angle", "min_elements", "max_min_element_angle"];
const FORMATS: &[&str] = &[
    "m.vtk",
    "m.vtu",
    "m.msh",
    "m.inp",
    "m.xyz",
    "m.svg",
    "m.json",
    "m.csv",
    "case/constant/polyMesh",
    "system/blockMeshDict",
];

#[derive(Debug, Clone)]
struct BlockPlan {
    /// Give the grid's division numbers (only to blocks without a template).
    divisions: bool,
    /// (template, Some(n) given numbers or None for choose, objective, corner)
    refine: Option<(usize, Option<Vec<u32>>, usize, u32)>,
    /// Name edge k (only boundary edges are named).
    named: Option<u32>,
}

#[derive(Debug, Clone)]
struct Plan {
    rows: usize,
    cols: usize,
    jitter: Vec<(f64, f64)>,
    /// Division numbers of each column and row of the grid.
    nx: Vec<u32>,
    ny: Vec<u32>,
    blocks: Vec<BlockPlan>,
    size: Option<f64>,
    transitions: bool,
    write: Vec<usize>,
    extrude: Option<u32>,
}

fn block_plan() -> impl Strategy<Value = BlockPlan> {
    (
        proptest::bool::weighted(0.6),
        proptest::option::weighted(
            0.35,
            (
                0..TEMPLATES.len(),
                proptest::option::weighted(0.15, proptest::collection::vec(0u32..5, 6)),
                0..OBJECTIVES.len(),
                0u32..4,
            ),
        ),
        proptest::option::weighted(0.3, 0u32..4),
    )
        .prop_map(|(divisions, refine, named)| BlockPlan {
            divisions,
            refine,
            named,
        })
}

fn plan() -> impl Strategy<Value = Plan> {
    (1usize..4, 1usize..4)
        .prop_flat_map(|(rows, cols)| {
            let points = (rows + 1) * (cols + 1);
            (
                (Just(rows), Just(cols)),
                proptest::collection::vec((-0.15f64..0.15, -0.15f64..0.15), points),
                proptest::collection::vec(1u32..7, cols),
                proptest::collection::vec(1u32..7, rows),
                proptest::collection::vec(block_plan(), rows * cols),
                proptest::option::weighted(0.5, 0.04f64..0.4),
                proptest::bool::ANY,
                proptest::collection::vec(0..FORMATS.len(), 0..3),
                proptest::option::weighted(0.2, 1u32..4),
            )
        })
        .prop_map(
            |((rows, cols), jitter, nx, ny, blocks, size, transitions, write, extrude)| Plan {
                rows,
                cols,
                jitter,
                nx,
                ny,
                blocks,
                size,
                transitions,
                write,
                extrude,
            },
        )
}

/// The program text of a plan.
fn program(p: &Plan) -> String {
    let pt = |i: usize, j: usize| {
        let (dx, dy) = p.jitter[i * (p.cols + 1) + j];
        (j as f64 + dx, i as f64 + dy)
    };
    let mut s = String::new();
    let mut names = Vec::new();
    for i in 0..p.rows {
        for j in 0..p.cols {
            let b = &p.blocks[i * p.cols + j];
            let name = format!("B{i}{j}");
            let c = [pt(i, j), pt(i, j + 1), pt(i + 1, j + 1), pt(i + 1, j)];
            s += &format!(
                "block {name} = quad(({:.4}, {:.4}), ({:.4}, {:.4}), ({:.4}, {:.4}), ({:.4}, {:.4}))",
                c[0].0, c[0].1, c[1].0, c[1].1, c[2].0, c[2].1, c[3].0, c[3].1
            );
            if b.divisions && b.refine.is_none() && p.size.is_none() {
                let (x, y) = (p.nx[j], p.ny[i]);
                s += &format!(" divisions [{x}, {y}, {x}, {y}]");
            }
            s += "\n";
            if let Some((t, n, o, corner)) = &b.refine {
                let t = TEMPLATES[*t];
                match n {
                    Some(n) => {
                        let k = if t == "quadtree" || t == "refine3" {
                            4
                        } else {
                            6
                        };
                        let n: Vec<String> = n[..k].iter().map(u32::to_string).collect();
                        s += &format!(
                            "refine {name} with {t}(n = [{}], corner = {corner})\n",
                            n.join(", ")
                        );
                    }
                    None => {
                        s += &format!(
                            "refine {name} with {t}(choose = {}, corner = {corner})\n",
                            OBJECTIVES[*o]
                        );
                    }
                }
            }
            // edge 0 at the bottom, 1 right, 2 top, 3 left: boundary ones only
            if let Some(k) = b.named {
                let outside = match k {
                    0 => i == 0,
                    1 => j + 1 == p.cols,
                    2 => i + 1 == p.rows,
                    _ => j == 0,
                };
                if outside {
                    s += &format!("edge {name}[{k}] named \"wall\"\n");
                }
            }
            names.push(name);
        }
    }
    let mut args = names.join(", ");
    if let Some(h) = p.size {
        args += &format!(", size = {h:.3}");
        if p.transitions {
            args += ", transitions = 1.6";
        }
    }
    s += &format!("let W = network({args})\nprint W\nlet e = W.elements\n");
    for &f in &p.write {
        s += &format!("write W \"{}\"\n", FORMATS[f]);
    }
    if let Some(layers) = p.extrude {
        s += &format!(
            "let E = extrude(W, layers = {layers})\nprint E.elements\nwrite E \"e.vtu\"\n"
        );
    }
    s
}

/// What a run gave: diagnostics, printed output, written files (path, bytes).
type Outcome = (Vec<Diagnostic>, String, Vec<(String, Vec<u8>)>);

fn run(src: &str, out: &Path, check_only: bool) -> Outcome {
    let mut s = Session::new(Options {
        out_dir: out.to_path_buf(),
        check_only,
        ..Options::default()
    });
    let d = s.run_source(src);
    let printed = s.take_output();
    let mut files: Vec<(String, Vec<u8>)> = common::files_under(out)
        .into_iter()
        .map(|p| {
            let rel = p.strip_prefix(out).expect("inside").display().to_string();
            (rel, std::fs::read(&p).expect("read"))
        })
        .collect();
    files.sort();
    (d, printed, files)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, .. ProptestConfig::default() })]
    #[test]
    fn generated_programs_get_a_mesh_or_coded_diagnostics(p in plan()) {
        let src = program(&p);
        let (d1, out1, files1) = run(&src, scratch("generated-a").path(), false);
        for d in &d1 {
            prop_assert!(d.code.starts_with("blk::"), "{src}\n{d:?}");
            prop_assert!(d.primary_span().is_some(), "{src}\nno span: {d:?}");
            prop_assert!(d.help.is_some(), "{src}\nno help: {d:?}");
        }
        // rendering never fails
        let _ = blkmesh::diag::render(&d1, "gen.blk", &src, false);
        // deterministic: the same diagnostics, output and bytes again
        let (d2, out2, files2) = run(&src, scratch("generated-b").path(), false);
        prop_assert_eq!(&d1, &d2);
        prop_assert_eq!(&out1, &out2);
        prop_assert!(files1 == files2, "{src}\nwritten files differ between runs");
        // a run without errors wrote every file it was asked for
        let asked: std::collections::BTreeSet<usize> = p.write.iter().copied().collect();
        if d1.is_empty() {
            prop_assert!(files1.len() >= asked.len(), "{src}\n{:?}", files1.iter().map(|f| &f.0).collect::<Vec<_>>());
        }
        // blk check finds no error that blk run does not also report
        let (dc, _, files_c) = run(&src, scratch("generated-c").path(), true);
        prop_assert!(files_c.is_empty(), "blk check wrote files");
        for d in &dc {
            prop_assert!(d1.contains(d), "{src}\ncheck only: {d:?}");
        }
    }
}

/// The generator is worth its cases only if many programs get through to
/// a mesh: at least a quarter of a fixed sample does, and both paths
/// (given and chosen numbers, with and without sizes) occur among them.
#[test]
fn the_generator_reaches_meshes() {
    use proptest::strategy::ValueTree;
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let strategy = plan();
    let (mut ok, mut total, mut sized_ok, mut refined_ok) = (0, 0, 0, 0);
    let mut codes = std::collections::BTreeMap::new();
    for _ in 0..120 {
        let p = strategy.new_tree(&mut runner).expect("a plan").current();
        let src = program(&p);
        let (d, _, _) = run(&src, scratch("generated-sample").path(), false);
        total += 1;
        if d.is_empty() {
            ok += 1;
            sized_ok += usize::from(p.size.is_some());
            refined_ok += usize::from(p.blocks.iter().any(|b| b.refine.is_some()));
        }
        for x in &d {
            *codes.entry(x.code).or_insert(0) += 1;
        }
    }
    eprintln!("{ok}/{total} programs made a mesh ({sized_ok} sized, {refined_ok} refined); diagnostics: {codes:?}");
    assert!(ok * 4 >= total, "{ok}/{total}");
    assert!(sized_ok > 0 && refined_ok > 0);
}
