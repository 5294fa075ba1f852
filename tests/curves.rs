//! Curved edges (polyline, spline, bspline, arcs about a centre, point
//! files) and gradings by end sizes, expansion, sections and bumps
//! (docs/curves.md): the nodes the mesh gets, checked against the request.

mod common;

use blkmesh::build::solid::Solid;
use blkmesh::eval::Session;
use glam::DVec3;
use std::rc::Rc;

fn run(tag: &str, src: &str) -> (Session, tempfile::TempDir) {
    let (mut s, dir) = common::session(&format!("curves-{tag}"));
    let d = s.run_source(src);
    assert!(d.is_empty(), "{tag}: {d:?}");
    (s, dir)
}

fn solid(s: &Session, name: &str) -> Rc<Solid> {
    s.hex_blocks[name].built.clone().expect("built")
}

/// The nodes along edge 0 (i = 0..n, j = k = 0) of a structured 3D block.
fn edge0(h: &Solid) -> Vec<DVec3> {
    let m = h.mesh.as_ref().expect("mesh");
    let g = &m.grids[0];
    (0..=g.dims[0])
        .map(|i| m.nodes[g.node(i, 0, 0) as usize])
        .collect()
}

fn cells(nodes: &[DVec3]) -> Vec<f64> {
    nodes.windows(2).map(|w| (w[1] - w[0]).length()).collect()
}

fn graded_box(dist: &str, n: u32) -> Vec<f64> {
    let (s, _dir) = run(
        "graded",
        &format!("block H = box((0, 0, 0), (2, 1, 1)) divisions [{n}, 2, 2]\nedge H[0] = {dist}\nwrite H \"h.vtu\"\n"),
    );
    cells(&edge0(&solid(&s, "H")))
}

#[test]
fn end_sizes_expansion_sections_and_bumps_are_met() {
    // first = h: the first cell h, every cell the same factor times the last
    let h = graded_box("graded(first = 0.01)", 20);
    assert!((h[0] - 0.01).abs() < 1e-12, "{}", h[0]);
    let q = h[1] / h[0];
    assert!(
        h.windows(2).all(|w| (w[1] / w[0] - q).abs() < 1e-9),
        "{h:?}"
    );
    assert!((h.iter().sum::<f64>() - 2.0).abs() < 1e-12);
    println!("first = 0.01 on 2 with 20 cells: growth {q}");

    // last = h, from the other end
    let h = graded_box("graded(last = 0.02)", 16);
    assert!((h[15] - 0.02).abs() < 1e-12, "{}", h[15]);
    assert!(h[0] > h[15]);

    // both ends
    let h = graded_box("graded(first = 0.005, last = 0.05)", 30);
    assert!((h[0] - 0.005).abs() < 1e-10, "{}", h[0]);
    assert!((h[29] - 0.05).abs() < 1e-10, "{}", h[29]);
    let growth = h
        .windows(2)
        .map(|w| (w[1] / w[0]).max(w[0] / w[1]))
        .fold(1.0, f64::max);
    println!("first 0.005, last 0.05 on 2 with 30 cells: max growth {growth}");
    assert!(growth < 1.3, "{growth}");

    // fine at both ends, coarse in the middle (a channel's two walls)
    let h = graded_box("graded(first = 0.004, last = 0.004)", 40);
    assert!((h[0] - 0.004).abs() < 1e-10 && (h[39] - 0.004).abs() < 1e-10);
    assert!(h[20] > 10.0 * h[0]);

    // cell-to-cell expansion
    let h = graded_box("graded(expansion = 1.1)", 12);
    assert!(h.windows(2).all(|w| (w[1] / w[0] - 1.1).abs() < 1e-12));

    // blockMesh's sections: 3 + 4 + 3 cells over 20 %, 60 %, 20 %
    let h = graded_box(
        "sections([(0.2, 0.3, 4), (0.6, 0.4, 1), (0.2, 0.3, 0.25)])",
        10,
    );
    let x: Vec<f64> = h
        .iter()
        .scan(0.0, |a, c| {
            *a += c;
            Some(*a / 2.0)
        })
        .collect();
    assert!(
        (x[2] - 0.2).abs() < 1e-14 && (x[6] - 0.8).abs() < 1e-14,
        "{x:?}"
    );
    assert!((h[2] / h[0] - 4.0).abs() < 1e-12);
    assert!((h[3] - h[6]).abs() < 1e-14);

    // a bump: symmetric, the middle cells `ratio` times the end cells
    let h = graded_box("bump(4)", 12);
    for i in 0..6 {
        assert!((h[i] - h[11 - i]).abs() < 1e-14, "{h:?}");
    }
    assert!((h[5] / h[0] - 4.0).abs() < 1e-12);
}

#[test]
fn print_reports_what_the_edge_achieved() {
    let (mut s, _dir) = common::session("curves-print");
    let d = s.run_source(
        "block A = quad((0, 0), (3, 0), (3, 1), (0, 1)) divisions [24, 8, 24, 8]\n\
         edge A[0] = graded(first = 0.01, last = 0.2)\n\
         print A[0]\n\
         write A \"a.json\"\n",
    );
    assert!(d.is_empty(), "{d:?}");
    let out = s.take_output();
    assert!(
        out.contains("24 divisions, length 3, cells 0.01 … 0.2, max expansion"),
        "{out}"
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(_dir.path().join("a.json")).expect("json"))
            .expect("json");
    let g = &json["grading"][0];
    assert_eq!(g["divisions"], 24);
    assert!((g["first"].as_f64().unwrap() - 0.01).abs() < 1e-12, "{g}");
    assert!((g["last"].as_f64().unwrap() - 0.2).abs() < 1e-12, "{g}");
    assert!((g["length"].as_f64().unwrap() - 3.0).abs() < 1e-12);
    let x = g["max_expansion"].as_f64().unwrap();
    assert!(x > 1.0 && x < 1.3, "{g}");
}

#[test]
fn curve_nodes_go_by_arc_length_and_lie_on_the_curve() {
    // a spline through unevenly spaced points on a straight line is that
    // line, its parameter far from proportional to length: nodes by arc
    // length are evenly spaced on the line, nodes by parameter would not be
    let (s, _dir) = run(
        "line-spline",
        "block H = box((0, 0, 0), (1, 1, 1)) divisions [10, 2, 2]\n\
         edge H[0] = spline([(0.05, 0, 0), (0.1, 0, 0), (0.7, 0, 0), (0.75, 0, 0)])\n\
         write H \"h.vtu\"\n",
    );
    let e = edge0(&solid(&s, "H"));
    for (i, p) in e.iter().enumerate() {
        assert!((p.x - i as f64 / 10.0).abs() < 1e-12, "node {i}: {p}");
        assert!(p.y.abs() < 1e-15 && p.z.abs() < 1e-15);
    }

    // a polyline: every node on its segments, equal lengths along it
    let (s, _dir) = run(
        "polyline",
        "block H = box((0, 0, 0), (2, 1, 1)) divisions [12, 2, 2]\n\
         edge H[0] = polyline([(0.5, -0.5, 0), (1.5, -0.5, 0)])\n\
         write H \"h.vtu\"\n",
    );
    let e = edge0(&solid(&s, "H"));
    let poly = [
        DVec3::ZERO,
        DVec3::new(0.5, -0.5, 0.0),
        DVec3::new(1.5, -0.5, 0.0),
        DVec3::new(2.0, 0.0, 0.0),
    ];
    let dist = |p: DVec3| {
        poly.windows(2)
            .map(|w| {
                let d = w[1] - w[0];
                let t = ((p - w[0]).dot(d) / d.length_squared()).clamp(0.0, 1.0);
                (w[0] + t * d - p).length()
            })
            .fold(f64::INFINITY, f64::min)
    };
    assert!(e.iter().all(|p| dist(*p) < 1e-14));
    let total = 2.0 * 0.5f64.hypot(0.5) + 1.0;
    // along the polyline (not the chords across the kinks): every 1/12
    let along = |p: DVec3| {
        let mut acc = 0.0;
        for w in poly.windows(2) {
            let d = w[1] - w[0];
            let t = (p - w[0]).dot(d) / d.length_squared();
            if (0.0..=1.0 + 1e-12).contains(&t) && (w[0] + t * d - p).length() < 1e-12 {
                return acc + t * d.length();
            }
            acc += d.length();
        }
        f64::NAN
    };
    for (i, p) in e.iter().enumerate() {
        assert!(
            (along(*p) - total * i as f64 / 12.0).abs() < 1e-12,
            "node {i}"
        );
    }

    // an arc about its centre: every node on the circle, equal angles
    let (s, _dir) = run(
        "centre",
        "block H = box((0, 0, 0), (1, 1, 1)) divisions [9, 2, 2]\n\
         edge H[0] = arc(centre = (0.5, 0.5, 0))\n\
         write H \"h.vtu\"\n",
    );
    let e = edge0(&solid(&s, "H"));
    let c = DVec3::new(0.5, 0.5, 0.0);
    let r = 0.5f64.hypot(0.5);
    for (i, p) in e.iter().enumerate() {
        assert!(((*p - c).length() - r).abs() < 1e-12, "node {i}");
        let ang = (p.y - c.y).atan2(p.x - c.x);
        let want = -0.75 * std::f64::consts::PI + 0.5 * std::f64::consts::PI * i as f64 / 9.0;
        assert!((ang - want).abs() < 1e-12, "node {i}: {ang} {want}");
    }
}

#[test]
fn a_spline_through_circle_points_follows_the_circle() {
    // 17 points of a quarter circle (radius 1) between the corners of a
    // 2D block edge: the spline's nodes stay on the circle to 1e-5
    let pts: Vec<String> = (1..16)
        .map(|i| {
            let t = std::f64::consts::FRAC_PI_2 * i as f64 / 16.0;
            format!("({}, {})", 1.0 - t.cos(), 1.0 - t.sin())
        })
        .collect();
    let src = format!(
        "block A = quad((1, 0), (2, 0), (2, 2), (0, 1)) divisions [6, 10, 6, 10]\n\
         edge A[3] = spline([{}])\n\
         write A \"a.vtk\"\n",
        pts.join(", ")
    );
    let (_s, dir) = run("circle", &src);
    let (nodes, _) = common::read_vtk(&dir.path().join("a.vtk"));
    // the nodes of edge 3 are the ones on the arc about (1, 1)
    let on: Vec<_> = nodes
        .iter()
        .filter(|p| {
            p.x < 1.0 - 1e-9
                && p.y < 1.0 - 1e-9
                && ((**p - glam::DVec2::ONE).length() - 1.0).abs() < 1e-3
        })
        .collect();
    assert_eq!(on.len(), 9, "{on:?}");
    let dev = on
        .iter()
        .map(|p| ((**p - glam::DVec2::ONE).length() - 1.0).abs())
        .fold(0.0, f64::max);
    println!("spline through 17 quarter-circle points: nodes within {dev:e} of the circle");
    assert!(dev < 1e-5, "{dev}");
}

#[test]
fn point_files_give_curves_and_corners() {
    let dir = common::scratch("curves-file");
    std::fs::write(
        dir.path().join("wall.csv"),
        "x, y\n# a bump on the bottom wall\n0, 0\n0.25, 0.05\n0.5, 0.08\n0.75, 0.05\n1, 0\n",
    )
    .expect("csv");
    let out = common::run_in(
        dir.path(),
        "file",
        "let w = points(\"wall.csv\")\n\
         print len(w)\n\
         print w[2]\n\
         block A = quad(w[0], w[4], (1, 1), (0, 1)) divisions [8, 4, 8, 4]\n\
         edge A[0] = spline(w)\n\
         block B = quad(w[4], (2, 0), (2, 1), (1, 1)) divisions [8, 4, 8, 4]\n\
         # the same file backwards, on an edge running the other way\n\
         block C = quad((0, -1), (1, -1), w[4], w[0]) divisions [8, 4, 8, 4]\n\
         edge C[2] = spline(points(\"wall.csv\", from = 3, to = 1))\n\
         print C[2]\n\
         write A \"a.vtk\"\n\
         write C \"c.vtk\"\n",
    );
    assert!(out.contains("5\n(0.5, 0.08)\n"), "{out}");
    assert!(
        out.contains("edge C[2] = spline([(0.75, 0.05), (0.5, 0.08), (0.25, 0.05)]): 8 divisions"),
        "{out}"
    );
    // A's bottom and C's top are the same curve
    let (a, _) = common::read_vtk(&dir.path().join("a.vtk"));
    let (c, _) = common::read_vtk(&dir.path().join("c.vtk"));
    let bottom: Vec<_> = a
        .iter()
        .filter(|p| p.y > 0.0 && p.y < 0.0801 && p.x > 0.0 && p.x < 1.0)
        .collect();
    let hit = bottom
        .iter()
        .filter(|p| c.iter().any(|q| (*q - ***p).length() < 1e-12))
        .count();
    assert!(hit >= 7, "{hit} of {} nodes shared", bottom.len());
}

#[test]
fn bad_curves_and_sizes_are_diagnostics() {
    let dir = common::scratch("curves-bad");
    std::fs::write(dir.path().join("bad.dat"), "1 2\n3 4\n5 x\n").expect("file");
    let cases: &[(&str, &[&str])] = &[
        (
            "block A = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [4, 4, 4, 4]\nedge A[0] = spline([])\n",
            &["blk::edge-mesh", "needs at least one point"],
        ),
        (
            "block A = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [4, 4, 4, 4]\nedge A[0] = polyline([(2, 1), (2, -1), (-1, 0.5)])\nprint A\n",
            &["crosses itself"],
        ),
        (
            "block A = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [4, 4, 4, 4]\nedge A[0] = graded(first = 2)\nprint A\n",
            &["do not fit on an edge of length 1"],
        ),
        (
            "block A = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [4, 4, 4, 4]\nedge A[0] = graded(ratio = 2, first = 0.1)\n",
            &["blk::edge-mesh", "both give the edge's distribution"],
        ),
        (
            "block A = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [4, 4, 4, 4]\nedge A[0] = spline([(0.5, 0.1, 0)])\n",
            &["blk::edge", "2D points"],
        ),
        (
            "block A = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [4, 4, 4, 4]\nedge A[0] = arc(centre = (0.3, 0))\nprint A\n",
            &["equally far"],
        ),
        ("let p = points(\"missing.dat\")\n", &["blk::points-file", "cannot read"]),
        ("let p = points(\"bad.dat\")\n", &["blk::points-file", "line 3", "`5 x` is not a row of numbers"]),
        ("let p = points(\"bad.dat\", to = 7)\n", &["blk::points-file"]),
        ("let g = graded(2, 0.5)\n", &["blk::arity", "sections("]),
    ];
    for (i, (src, want)) in cases.iter().enumerate() {
        let path = dir.path().join(format!("case{i}.blk"));
        std::fs::write(&path, src).expect("script");
        let out = common::blk()
            .arg("run")
            .arg(&path)
            .arg("--out")
            .arg(dir.path())
            .output()
            .expect("blk");
        let err = common::flowed(&common::stderr(&out));
        assert!(!out.status.success(), "case {i} passed:\n{src}");
        for w in *want {
            assert!(err.contains(w), "case {i}: no `{w}` in\n{err}");
        }
        assert!(!err.contains("panicked"), "{err}");
    }
}

#[test]
fn counts_come_from_a_first_size_and_a_growth_bound() {
    // a wall row without counts across it, a pair_apart row above: the
    // interval assignment gives the wall row the fewest cells that meet a
    // first cell of 0.001 with neighbours within 1.2 of each other
    let (mut s, _dir) = common::session("curves-max-ratio");
    let d = s.run_source(
        "block W0 = quad((0, 0), (1, 0), (1, 0.5), (0, 0.5))\n\
         block W1 = quad((1, 0), (2, 0), (2, 0.5), (1, 0.5))\n\
         edge W0[3] = graded(last = 0.001, max_ratio = 1.2)\n\
         edge W0[1] = graded(first = 0.001, max_ratio = 1.2)\n\
         edge W1[1] = graded(first = 0.001, max_ratio = 1.2)\n\
         block T0 = quad((0, 0.5), (1, 0.5), (1, 2), (0, 2)) divisions [16, 8, 8, 8]\n\
         block T1 = quad((1, 0.5), (2, 0.5), (2, 2), (1, 2)) divisions [16, 8, 8, 8]\n\
         refine T0 with pair_apart(choose = max_min_angle)\n\
         refine T1 with pair_apart(choose = max_min_angle)\n\
         let W = network(W0, W1, T0, T1)\n\
         print W.N\n\
         print W1[1]\n",
    );
    assert!(d.is_empty(), "{d:?}");
    let out = s.take_output();
    // ceil(log(1 + 0.5 (1.2 − 1) / 0.001) / log 1.2) = ceil(25.31) = 26
    let n = ((1.0f64 + 0.5 * 0.2 / 0.001).ln() / 1.2f64.ln()).ceil();
    assert_eq!(n, 26.0);
    assert!(
        out.contains("[[16, 26, 16, 26], [16, 26, 16, 26], [16, 8, 8, 8], [16, 8, 8, 8]]"),
        "{out}"
    );
    assert!(out.contains("edge W1[1] = line(first = 0.001, max_ratio = 1.2): 26 divisions, length 0.5, cells 0.001 …"), "{out}");
    let growth: f64 = out
        .lines()
        .find_map(|l| l.split("max expansion ").nth(1))
        .and_then(|x| x.trim().parse().ok())
        .expect("max expansion");
    assert!(growth <= 1.2 && growth > 1.19, "{growth}");
    // one cell fewer would grow faster than 1.2
    let t = blkmesh::edge_mesh::sizing::sized(25, 0.5, Some(0.001), None, None).expect("25 cells");
    assert!(blkmesh::edge_mesh::sizing::growth(&t) > 1.2);

    // a count given and too small: the error says how many it takes
    let (ok, err) = common::run_script(
        "curves-max-ratio-bad",
        "block C = quad((0, 0), (1, 0), (1, 0.5), (0, 0.5)) divisions [4, 10, 4, 10]\n\
         edge C[1] = graded(first = 0.001, max_ratio = 1.2)\nprint C\n",
    );
    assert!(!ok);
    assert!(
        err.contains("more than max_ratio") && err.contains("it takes at least 26 cells"),
        "{err}"
    );
}

#[test]
fn y_plus_gives_the_flat_plate_first_cell() {
    let (mut s, _dir) = common::session("curves-yplus");
    let d = s.run_source("print y_plus(1, 1e6, 1)\nprint y_plus(30, 5e5, 0.2)\n");
    assert!(d.is_empty(), "{d:?}");
    let out = s.take_output();
    let vals: Vec<f64> = out
        .lines()
        .map(|l| l.trim().parse().expect("number"))
        .collect();
    // Cf = 0.026 Re^(-1/7), y = y+ L / (Re sqrt(Cf / 2))
    for (v, (yp, re, l)) in vals.iter().zip([(1.0, 1e6, 1.0), (30.0, 5e5, 0.2)]) {
        let cf: f64 = 0.026 * f64::powf(re, -1.0 / 7.0);
        let want = yp * l / (re * (cf / 2.0).sqrt());
        assert!((v - want).abs() < 1e-9 * want, "{v} {want}");
    }
    assert!((vals[0] - 2.35e-5).abs() < 0.01e-5, "{}", vals[0]);
}

#[test]
fn template_vertices_on_a_curved_edge_sit_on_the_curve() {
    let (_s, dir) = run(
        "template",
        "block A = quad((0, 0), (2, 0), (2, 1), (0, 1)) divisions [12, 6, 8, 6]\n\
         edge A[0] = polyline([(0.5, -0.3), (1.5, -0.3)])\n\
         refine A with pair_apart(choose = max_min_angle)\n\
         write A \"a.json\"\n\
         write A \"a.vtk\"\n",
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("a.json")).expect("json"))
            .expect("json");
    let poly = [(0.0, 0.0), (0.5, -0.3), (1.5, -0.3), (2.0, 0.0)];
    let dist = |x: f64, y: f64| {
        poly.windows(2)
            .map(|w| {
                let (dx, dy) = (w[1].0 - w[0].0, w[1].1 - w[0].1);
                let t =
                    (((x - w[0].0) * dx + (y - w[0].1) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
                (w[0].0 + t * dx - x).hypot(w[0].1 + t * dy - y)
            })
            .fold(f64::INFINITY, f64::min)
    };
    let on_edge: Vec<(f64, f64)> = json["block_vertices"]
        .as_array()
        .expect("vertices")
        .iter()
        .map(|v| (v["pos"][0].as_f64().unwrap(), v["pos"][1].as_f64().unwrap()))
        .filter(|&(x, y)| y < 0.0 && x > 0.0 && x < 2.0)
        .collect();
    assert!(
        !on_edge.is_empty(),
        "no template vertex inside the curved edge"
    );
    for &(x, y) in &on_edge {
        assert!(
            dist(x, y) < 1e-12,
            "({x}, {y}) is {} off the polyline",
            dist(x, y)
        );
    }
    // and every mesh node below the chord is on the polyline
    let (nodes, _) = common::read_vtk(&dir.path().join("a.vtk"));
    let below: Vec<_> = nodes.iter().filter(|p| p.y < -1e-9).collect();
    assert!(below.len() >= 11, "{}", below.len());
    for p in below.iter().filter(|p| dist(p.x, p.y) < 1e-6) {
        assert!(dist(p.x, p.y) < 1e-12);
    }
    let on_curve = below.iter().filter(|p| dist(p.x, p.y) < 1e-12).count();
    assert_eq!(on_curve, 11, "the 11 interior nodes of edge 0");
}

#[test]
fn the_cylinder_scripts_wall_nodes_are_on_the_cylinder() {
    let src = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scripts/cylinder.blk"))
        .expect("script")
        + "write mesh \"c.vtk\"\n";
    let (_s, dir) = run("cylinder", &src);
    let (nodes, _) = common::read_vtk(&dir.path().join("c.vtk"));
    let wall: Vec<f64> = nodes
        .iter()
        .map(|p| p.length())
        .filter(|r| *r < 0.5 + 1e-3)
        .collect();
    assert_eq!(wall.len(), 64, "the cylinder's 4 × 16 wall nodes");
    let dev = wall.iter().map(|r| (r - 0.5).abs()).fold(0.0, f64::max);
    println!("cylinder: wall nodes within {dev:e} of radius 0.5");
    assert!(dev < 1e-12, "{dev}");
}
