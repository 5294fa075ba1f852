//! `blk view FILE`: mesh files read back (blk's own in every encoding,
//! meshio's and Gmsh's), the blocks of a 2D mesh found again (the same
//! singular vertices as the script's blocking), a hex mesh's boundary and
//! singular edges, bad files as messages (never a panic), and the server:
//! the page's JSON, redrawn when the file is rewritten, no saving.

mod common;

use blkmesh::read::{read_mesh, structure, FileMesh};
use serde_json::Value;
use std::collections::BTreeSet;
use std::path::Path;

fn run(tag: &str, source: &str) -> tempfile::TempDir {
    let dir = common::scratch(tag);
    common::run_in(dir.path(), tag, source);
    dir
}

/// The same points (to the digits of the format) and cells.
fn same_mesh(a: &FileMesh, b: &FileMesh, what: &str) {
    assert_eq!(a.points.len(), b.points.len(), "{what}: points");
    for (p, q) in a.points.iter().zip(&b.points) {
        assert!(
            (*p - *q).length() <= 1e-6 * (1.0 + p.length()),
            "{what}: {p} vs {q}"
        );
    }
    assert_eq!(a.quads, b.quads, "{what}: quads");
    assert_eq!(a.hexes, b.hexes, "{what}: hexes");
}

#[test]
fn every_encoding_blk_writes_reads_back_the_same_mesh() {
    let dir = run(
        "encodings",
        r#"
block pair = quad((0, 0), (1, 0), (1, 1), (0, 1))
refine pair with pair(n = [4, 3, 1, 4, 3, 3])
write pair "p.vtk"
write pair "p.bin.vtk" binary
write pair "p.vtu"
write pair "p.ascii.vtu" ascii
write pair "p.msh"
write pair "p.bin.msh" binary
block H = box((0, 0, 0), (1, 2, 3))
refine H with pair3d(n = [4, 3, 3, 3, 4, 3, 4])
write H "h.vtk"
write H "h.bin.vtk" binary
write H "h.vtu"
write H "h.ascii.vtu" ascii
write H "h.msh"
write H "h.bin.msh" binary
"#,
    );
    for (stem, dim) in [("p", 2), ("h", 3)] {
        let reference = read_mesh(&dir.path().join(format!("{stem}.vtk"))).expect("ascii vtk");
        let (pts, _) = if dim == 2 {
            let (p, c) = common::read_vtk(&dir.path().join(format!("{stem}.vtk")));
            (p.len(), c.len())
        } else {
            let (p, c) = common::read_vtk_hexes(&dir.path().join(format!("{stem}.vtk")));
            (p.len(), c.len())
        };
        assert_eq!(reference.points.len(), pts);
        assert_eq!(reference.dimension(), dim);
        for ext in ["bin.vtk", "vtu", "ascii.vtu", "msh", "bin.msh"] {
            let path = dir.path().join(format!("{stem}.{ext}"));
            let m = read_mesh(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            if dim == 3 && ext.ends_with("msh") {
                // the .msh also has the boundary quads, named
                assert!(!m.quads.is_empty() && m.quad_names.iter().all(Option::is_some));
                let cells = FileMesh {
                    quads: vec![],
                    ..m.clone()
                };
                let reference = FileMesh {
                    quads: vec![],
                    ..reference.clone()
                };
                same_mesh(&reference, &cells, &path.display().to_string());
            } else {
                same_mesh(&reference, &m, &path.display().to_string());
            }
        }
    }
}

/// (x, y, valence) of a JSON report's singular vertices, rounded.
fn singular_of_report(json: &Value) -> BTreeSet<(i64, i64, u64)> {
    json["singular"]
        .as_array()
        .expect("singular")
        .iter()
        .map(|s| {
            let p = &s["pos"];
            (
                (p[0].as_f64().unwrap() * 1e6).round() as i64,
                (p[1].as_f64().unwrap() * 1e6).round() as i64,
                s["valence"].as_u64().unwrap(),
            )
        })
        .collect()
}

/// (x, y, quads) of the interior nodes with other than 4 quads.
fn singular_of_quads(m: &FileMesh) -> BTreeSet<(i64, i64, u64)> {
    let mut around = vec![0u64; m.points.len()];
    let mut sides: std::collections::HashMap<(u32, u32), u32> = Default::default();
    for q in &m.quads {
        for k in 0..4 {
            around[q[k] as usize] += 1;
            let (a, b) = (q[k], q[(k + 1) % 4]);
            *sides.entry((a.min(b), a.max(b))).or_default() += 1;
        }
    }
    let mut boundary = vec![false; m.points.len()];
    for ((a, b), n) in sides {
        if n == 1 {
            boundary[a as usize] = true;
            boundary[b as usize] = true;
        }
    }
    (0..m.points.len())
        .filter(|&n| around[n] > 0 && !boundary[n] && around[n] != 4)
        .map(|n| {
            let p = m.points[n];
            (
                (p.x * 1e6).round() as i64,
                (p.y * 1e6).round() as i64,
                around[n],
            )
        })
        .collect()
}

fn singular_found(b: &structure::Blocks2d) -> BTreeSet<(i64, i64, u64)> {
    let val = b.blocking.valences();
    b.blocking
        .singular_vertices()
        .iter()
        .map(|v| {
            let p = b.positions[v.0 as usize];
            (
                (p.x * 1e6).round() as i64,
                (p.y * 1e6).round() as i64,
                val[v.0 as usize] as u64,
            )
        })
        .collect()
}

#[test]
fn the_blocks_of_a_2d_mesh_are_found_with_the_scripts_singular_vertices() {
    // a refined block, an O-grid around a cylinder in a Cartesian network
    // (its four 5-valent corners), a network with two transitions
    let cases = [
        (
            "pair",
            "block B = quad((0, 0), (2, 0), (2, 1.5), (0, 1)) divisions [12, 7, 9, 10]\nrefine B with pair(choose = max_min_angle)\nwrite B \"m.msh\"\nwrite B \"m.json\"\n",
        ),
        (
            "cylinder",
            &std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("scripts/cylinder.blk")).unwrap()[..],
        ),
        (
            "channel",
            &std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("scripts/channel.blk")).unwrap()[..],
        ),
    ];
    for (tag, source) in cases {
        let dir = common::scratch(tag);
        let mut src = source.to_string();
        if !src.contains("m.msh") {
            // the script's last 2D write, as a .msh and a .json report
            let last = src
                .lines()
                .rfind(|l| l.trim_start().starts_with("write ") && l.contains(".vtu"))
                .map(str::to_string);
            if let Some(l) = last {
                let name = l.split_whitespace().nth(1).unwrap().to_string();
                src.push_str(&format!(
                    "\nwrite {name} \"m.msh\"\nwrite {name} \"m.json\"\n"
                ));
            }
        }
        common::run_in(dir.path(), tag, &src);
        let file = read_mesh(&dir.path().join("m.msh")).expect("read");
        let found = structure::blocks_2d(&file).expect("blocks");
        let report: Value =
            serde_json::from_str(&std::fs::read_to_string(dir.path().join("m.json")).unwrap())
                .unwrap();
        // the truth from the file: interior nodes with other than 4 quads
        let want = singular_of_quads(&file);
        assert!(!want.is_empty(), "{tag}: a case with singular vertices");
        assert_eq!(singular_found(&found), want, "{tag}");
        // and the script's own report agrees (the cylinder's 5-valent O-grid
        // corners lie on shared block edges, the channel's template
        // vertices on shared edges are regular)
        assert_eq!(singular_of_report(&report), want, "{tag}: report");
        // every quad once, in grids whose cells are the file's quads
        assert_eq!(found.mesh.cells.len(), file.quads.len());
        let cells: BTreeSet<[u32; 4]> = found
            .mesh
            .cells
            .iter()
            .map(|c| {
                let mut k = c.map(|n| {
                    let p = found.mesh.nodes[n as usize];
                    file.points
                        .iter()
                        .position(|q| (q.x - p.x).abs() < 1e-12 && (q.y - p.y).abs() < 1e-12)
                        .unwrap() as u32
                });
                k.sort_unstable();
                k
            })
            .collect();
        let want_cells: BTreeSet<[u32; 4]> = file
            .quads
            .iter()
            .map(|c| {
                let mut k = *c;
                k.sort_unstable();
                k
            })
            .collect();
        assert_eq!(cells, want_cells, "{tag}: the same quads");
        for g in &found.mesh.grids {
            assert!(g.dims[0] >= 1 && g.dims[1] >= 1);
        }
    }
}

/// Cells as sets of rounded point coordinates (other writers may number
/// the points differently).
fn geometric_cells(m: &FileMesh) -> BTreeSet<Vec<[i64; 3]>> {
    let key = |n: u32| {
        let p = m.points[n as usize];
        [p.x, p.y, p.z].map(|x| (x * 1e6).round() as i64)
    };
    let cells: Vec<Vec<u32>> = if m.hexes.is_empty() {
        m.quads.iter().map(|c| c.to_vec()).collect()
    } else {
        m.hexes.iter().map(|c| c.to_vec()).collect()
    };
    cells
        .iter()
        .map(|c| {
            let mut k: Vec<[i64; 3]> = c.iter().map(|&n| key(n)).collect();
            k.sort_unstable();
            k
        })
        .collect()
}

#[test]
fn files_written_by_meshio_and_gmsh_read_as_the_same_mesh() {
    if !common::third_party_readers() {
        return;
    }
    let dir = run(
        "others",
        r#"
block pair = quad((0, 0), (1, 0), (1, 1), (0, 1))
refine pair with pair(n = [4, 3, 1, 4, 3, 3])
write pair "q.msh"
block H = box((0, 0, 0), (1, 2, 3))
refine H with pair3d(n = [4, 3, 3, 3, 4, 3, 4])
write H "h.msh"
"#,
    );
    for stem in ["q", "h"] {
        let sub = dir.path().join(stem);
        std::fs::create_dir_all(&sub).unwrap();
        let src = dir.path().join(format!("{stem}.msh"));
        let listed = common::py(
            "write_others.py",
            &[src.to_str().unwrap(), sub.to_str().unwrap()],
        );
        let ours = read_mesh(&src).unwrap();
        let want = geometric_cells(&ours);
        let files = listed["files"].as_array().unwrap();
        assert_eq!(files.len(), 10);
        for f in files {
            let path = sub.join(f.as_str().unwrap());
            let m = read_mesh(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            let got = geometric_cells(&m);
            assert!(
                got == want,
                "{}: {} cells differ",
                path.display(),
                got.symmetric_difference(&want).count()
            );
            if stem == "q" {
                let found = structure::blocks_2d(&m).unwrap();
                assert_eq!(
                    found.blocking.singular_vertices().len(),
                    2,
                    "{}",
                    path.display()
                );
            } else {
                let b = structure::boundary_3d(&m).unwrap();
                let faces: usize = b.patches.iter().map(|p| p.2.len() / 4).sum();
                let ours = structure::boundary_3d(&ours).unwrap();
                let our_faces: usize = ours.patches.iter().map(|p| p.2.len() / 4).sum();
                assert_eq!(faces, our_faces, "{}", path.display());
                assert_eq!(b.singular.len(), ours.singular.len(), "{}", path.display());
            }
        }
    }
}

#[test]
fn a_ring_with_no_irregular_node_is_cut_into_grids() {
    // a ring of quads with no irregular node at all: cut where it closes
    let (n, m) = (24u32, 3u32);
    let mut ring = FileMesh::default();
    for j in 0..=m {
        for i in 0..n {
            let t = std::f64::consts::TAU * i as f64 / n as f64;
            let r = 1.0 + j as f64 * 0.2;
            ring.points
                .push(glam::DVec3::new(r * t.cos(), r * t.sin(), 0.0));
        }
    }
    for j in 0..m {
        for i in 0..n {
            let id = |i: u32, j: u32| j * n + i % n;
            ring.quads
                .push([id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
            ring.quad_names.push(None);
        }
    }
    let found = structure::blocks_2d(&ring).unwrap();
    assert_eq!(found.mesh.cells.len(), (n * m) as usize);
    assert!(
        found.mesh.grids.len() >= 2,
        "{} grids",
        found.mesh.grids.len()
    );
    assert!(found.blocking.singular_vertices().is_empty());
    let total: u32 = found.mesh.grids.iter().map(|g| g.dims[0] * g.dims[1]).sum();
    assert_eq!(total, n * m);
}

#[test]
fn bad_files_are_messages_not_panics() {
    let dir = run(
        "bad",
        "block B = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [4, 4, 4, 4]\nwrite B \"b.vtu\"\nwrite B \"b.msh\" binary\nwrite B \"b.vtk\" binary\n",
    );
    let p = |n: &str| dir.path().join(n);
    // every truncation of three binary files
    for name in ["b.vtu", "b.msh", "b.vtk"] {
        let bytes = std::fs::read(p(name)).unwrap();
        for cut in (0..bytes.len()).step_by(37) {
            let path = p(&format!("cut.{}", name.rsplit('.').next().unwrap()));
            std::fs::write(&path, &bytes[..cut]).unwrap();
            let _ = read_mesh(&path).map(|m| structure::blocks_2d(&m).map(|_| ()));
        }
        // and bytes flipped
        for at in (0..bytes.len()).step_by(53) {
            let mut b = bytes.clone();
            b[at] ^= 0x5a;
            let path = p(&format!("flip.{}", name.rsplit('.').next().unwrap()));
            std::fs::write(&path, &b).unwrap();
            let _ = read_mesh(&path).map(|m| structure::blocks_2d(&m).map(|_| ()));
        }
    }
    // triangles are named
    let mesh = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n$Elements\n1\n1 2 2 0 1 1 2 3\n$EndElements\n";
    std::fs::write(p("tri.msh"), mesh).unwrap();
    let e = read_mesh(&p("tri.msh")).unwrap_err().to_string();
    assert!(
        e.contains("1 triangle") && e.contains("quad and hex"),
        "{e}"
    );
    std::fs::write(p("x.stl"), "solid").unwrap();
    let e = read_mesh(&p("x.stl")).unwrap_err().to_string();
    assert!(e.contains(".vtu, .vtk and .msh"), "{e}");
    let e = read_mesh(&p("none.vtu")).unwrap_err().to_string();
    assert!(e.contains("cannot read"), "{e}");
    // a node that is not listed
    let mesh = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n$Elements\n1\n1 3 2 0 1 1 2 3 9\n$EndElements\n";
    std::fs::write(p("gap.msh"), mesh).unwrap();
    let e = read_mesh(&p("gap.msh")).unwrap_err().to_string();
    assert!(e.contains("node 9"), "{e}");
    // quads that are not in a plane
    let mesh = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n6\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n5 1 0 1\n6 1 1 1\n$EndNodes\n$Elements\n2\n1 3 2 0 1 1 2 3 4\n2 3 2 0 1 2 5 6 3\n$EndElements\n";
    std::fs::write(p("bent.msh"), mesh).unwrap();
    let m = read_mesh(&p("bent.msh")).unwrap();
    let e = structure::blocks_2d(&m).unwrap_err().to_string();
    assert!(e.contains("plane"), "{e}");
}
