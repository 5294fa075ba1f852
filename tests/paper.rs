//! The paper's facts (docs/design.md §3.3).

mod common;

fn run(script: &str) -> serde_json::Value {
    let (mut s, dir) = common::session("paper");
    let diags = s.run_source(&format!(
        "{script}\nwrite B \"b.json\"\nwrite B \"b.vtk\"\n"
    ));
    assert!(diags.is_empty(), "{diags:?}");
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("b.json")).unwrap()).unwrap();
    let vtk = std::fs::read_to_string(dir.path().join("b.vtk")).unwrap();
    serde_json::json!({"summary": v, "vtk": vtk})
}

fn n_transition(n: [u64; 6]) -> u64 {
    let [n0, n1, n2, n3, n4, n5] = n;
    n0 * n1 + n0 * n2 + n1 * n2 + n0 * n3 + n1 * n3 + n1 * n4 + n4 * n5 + n0 * n5
}

const SQUARE: &str = "block B = quad((0, 0), (1, 0), (1, 1), (0, 1))";

#[test]
fn fig8_numbers() {
    let r = run(&format!(
        "{SQUARE}\nrefine B with pair(n = [4, 3, 1, 4, 3, 3])"
    ));
    let s = &r["summary"];
    assert_eq!(s["external"], serde_json::json!([12, 6, 7, 11]));
    assert_eq!(s["elements"], 77);
    assert_eq!(n_transition([4, 3, 1, 4, 3, 3]), 77);
    assert_eq!(s["n_regular"], 12 * 11);
    let sing = s["singular"].as_array().unwrap();
    let valences: Vec<u64> = sing
        .iter()
        .map(|x| x["valence"].as_u64().unwrap())
        .collect();
    assert_eq!(valences, vec![3, 5]);
}

#[test]
fn element_count_formula_holds_for_many_n() {
    for n in [
        [1, 1, 1, 1, 1, 1],
        [2, 3, 1, 4, 5, 6],
        [7, 2, 3, 1, 2, 9],
        [3, 4, 3, 4, 4, 4],
    ] {
        let list = format!("{n:?}");
        let r = run(&format!("{SQUARE}\nrefine B with pair(n = {list})"));
        assert_eq!(
            r["summary"]["elements"].as_u64().unwrap(),
            n_transition(n.map(|x| x as u64)),
            "{list}"
        );
    }
}

/// Quads as sorted lists of rounded corner coordinates.
fn cell_set(vtk: &str) -> Vec<Vec<(i64, i64)>> {
    let lines: Vec<&str> = vtk.lines().collect();
    let pi = lines.iter().position(|l| l.starts_with("POINTS")).unwrap();
    let np: usize = lines[pi]
        .split_whitespace()
        .nth(1)
        .unwrap()
        .parse()
        .unwrap();
    let pts: Vec<(i64, i64)> = lines[pi + 1..pi + 1 + np]
        .iter()
        .map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
            ((v[0] * 1e9).round() as i64, (v[1] * 1e9).round() as i64)
        })
        .collect();
    let ci = lines.iter().position(|l| l.starts_with("CELLS")).unwrap();
    let nc: usize = lines[ci]
        .split_whitespace()
        .nth(1)
        .unwrap()
        .parse()
        .unwrap();
    let mut cells: Vec<Vec<(i64, i64)>> = lines[ci + 1..ci + 1 + nc]
        .iter()
        .map(|l| {
            let mut c: Vec<(i64, i64)> = l
                .split_whitespace()
                .skip(1)
                .map(|x| pts[x.parse::<usize>().unwrap()])
                .collect();
            c.sort();
            c
        })
        .collect();
    cells.sort();
    cells
}

#[test]
fn fig9_same_singular_points_and_mesh_as_fig8() {
    let a = run(&format!(
        "{SQUARE}\nrefine B with pair(n = [4, 3, 1, 4, 3, 3])"
    ));
    let b = run(&format!(
        "{SQUARE}\nrefine B with pair(n = [4, 3, 4, 1, 3, 3])"
    ));
    assert_eq!(a["summary"]["external"], b["summary"]["external"]);
    let pa = &a["summary"]["singular"];
    let pb = &b["summary"]["singular"];
    for k in 0..2 {
        for c in 0..2 {
            let x = pa[k]["pos"][c].as_f64().unwrap();
            let y = pb[k]["pos"][c].as_f64().unwrap();
            assert!(
                (x - y).abs() < 1e-12,
                "singular point {k} differs: {x} vs {y}"
            );
        }
    }
    // m moves, the mesh does not
    let ma = &a["summary"]["block_vertices"]
        .as_array()
        .unwrap()
        .iter()
        .find(|v| v["name"] == "m")
        .unwrap()["pos"];
    let mb = &b["summary"]["block_vertices"]
        .as_array()
        .unwrap()
        .iter()
        .find(|v| v["name"] == "m")
        .unwrap()["pos"];
    assert_ne!(ma, mb);
    assert_eq!(
        cell_set(a["vtk"].as_str().unwrap()),
        cell_set(b["vtk"].as_str().unwrap())
    );
}
