//! Projection onto surfaces (docs/curves.md, "Projection"): edges and 3D
//! block faces projected onto circles, spheres, cylinders and STL files.
//! Every check measures the written mesh against the surface itself — the
//! analytic one, or the triangles of the STL file by a brute-force
//! point-to-triangle distance (not the BVH the projection uses).

mod common;

use glam::DVec3;
use std::collections::HashMap;
use std::path::Path;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// The nodes on faces used by one hex only.
fn boundary_nodes(cells: &[[u32; 8]]) -> Vec<u32> {
    let mut uses: HashMap<[u32; 4], u32> = HashMap::new();
    for c in cells {
        for f in blkmesh::mesh::hex::OUTWARD_FACES {
            let mut k = f.map(|i| c[i]);
            k.sort_unstable();
            *uses.entry(k).or_default() += 1;
        }
    }
    let mut out: Vec<u32> = uses
        .iter()
        .filter(|(_, &u)| u == 1)
        .flat_map(|(k, _)| k.iter().copied())
        .collect();
    out.sort_unstable();
    out.dedup();
    out
}

/// Runs `source` (with a VTK write of `what` appended) in `dir`.
fn mesh_of(dir: &Path, source: &str, what: &str) -> (Vec<DVec3>, Vec<[u32; 8]>) {
    let src = format!("{source}\nwrite {what} \"check.vtk\"\n");
    common::run_in(dir, "case", &src);
    common::read_vtk_hexes(&dir.join("check.vtk"))
}

fn script(name: &str) -> String {
    std::fs::read_to_string(Path::new(ROOT).join("scripts").join(name)).expect("script")
}

/// The closest point to `p` on triangle abc (Ericson, Real-Time Collision
/// Detection §5.1.5), written out independently of the library used by
/// the projection.
fn closest_on_triangle(p: DVec3, a: DVec3, b: DVec3, c: DVec3) -> DVec3 {
    let (ab, ac, ap) = (b - a, c - a, p - a);
    let (d1, d2) = (ab.dot(ap), ac.dot(ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return a;
    }
    let bp = p - b;
    let (d3, d4) = (ab.dot(bp), ac.dot(bp));
    if d3 >= 0.0 && d4 <= d3 {
        return b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return a + ab * (d1 / (d1 - d3));
    }
    let cp = p - c;
    let (d5, d6) = (ab.dot(cp), ac.dot(cp));
    if d6 >= 0.0 && d5 <= d6 {
        return c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return a + ac * (d2 / (d2 - d6));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    }
    let denom = 1.0 / (va + vb + vc);
    a + ab * (vb * denom) + ac * (vc * denom)
}

fn distance_to_triangles(p: DVec3, tris: &[[DVec3; 3]]) -> f64 {
    tris.iter()
        .map(|t| (closest_on_triangle(p, t[0], t[1], t[2]) - p).length())
        .fold(f64::INFINITY, f64::min)
}

/// An ASCII STL of `tris`, with coordinates as f32 (what a binary STL
/// holds); the triangles as read back.
fn write_stl(path: &Path, tris: &[[DVec3; 3]]) -> Vec<[DVec3; 3]> {
    let mut s = String::from("solid test\n");
    let mut back = vec![];
    for t in tris {
        let n = (t[1] - t[0]).cross(t[2] - t[0]).normalize_or_zero();
        s.push_str(&format!(
            "facet normal {} {} {}\nouter loop\n",
            n.x, n.y, n.z
        ));
        let mut r = [DVec3::ZERO; 3];
        for (k, v) in t.iter().enumerate() {
            let f = [v.x as f32, v.y as f32, v.z as f32];
            s.push_str(&format!("vertex {} {} {}\n", f[0], f[1], f[2]));
            r[k] = DVec3::new(f[0] as f64, f[1] as f64, f[2] as f64);
        }
        s.push_str("endloop\nendfacet\n");
        back.push(r);
    }
    s.push_str("endsolid test\n");
    std::fs::write(path, s).expect("stl");
    back
}

/// A cylinder of `radius` about the z axis from z0 to z1, `segments`
/// facets around (vertices at angles 2πk/segments).
fn faceted_cylinder(radius: f64, z0: f64, z1: f64, segments: usize) -> Vec<[DVec3; 3]> {
    let at = |k: usize, z: f64| {
        let a = std::f64::consts::TAU * k as f64 / segments as f64;
        DVec3::new(radius * a.cos(), radius * a.sin(), z)
    };
    let mut out = vec![];
    for k in 0..segments {
        let (p, q) = (k, (k + 1) % segments);
        out.push([at(p, z0), at(q, z0), at(q, z1)]);
        out.push([at(p, z0), at(q, z1), at(p, z1)]);
    }
    out
}

/// The icosahedron subdivided `levels` times, vertices on the unit sphere.
fn icosphere(levels: usize) -> Vec<[DVec3; 3]> {
    let t = (1.0 + 5f64.sqrt()) / 2.0;
    let v: Vec<DVec3> = [
        (-1.0, t, 0.0),
        (1.0, t, 0.0),
        (-1.0, -t, 0.0),
        (1.0, -t, 0.0),
        (0.0, -1.0, t),
        (0.0, 1.0, t),
        (0.0, -1.0, -t),
        (0.0, 1.0, -t),
        (t, 0.0, -1.0),
        (t, 0.0, 1.0),
        (-t, 0.0, -1.0),
        (-t, 0.0, 1.0),
    ]
    .iter()
    .map(|&(x, y, z)| DVec3::new(x, y, z).normalize())
    .collect();
    let f = [
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    let mut tris: Vec<[DVec3; 3]> = f.iter().map(|t| t.map(|i| v[i])).collect();
    for _ in 0..levels {
        let mut next = Vec::with_capacity(tris.len() * 4);
        for [a, b, c] in tris {
            let (ab, bc, ca) = (
                (a + b).normalize(),
                (b + c).normalize(),
                (c + a).normalize(),
            );
            next.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        tris = next;
    }
    tris
}

#[test]
fn every_wall_node_of_the_sphere_script_is_on_the_sphere() {
    let dir = common::scratch("projection-sphere");
    let (nodes, cells) = mesh_of(dir.path(), &script("sphere.blk"), "mesh");
    assert_eq!(cells.len(), 10 * 10 * 10 + 6 * 8 * 10 * 10);
    let wall = boundary_nodes(&cells);
    // 6 faces of 10 × 10 cells on the sphere
    assert_eq!(wall.len(), 6 * 10 * 10 + 2);
    let worst = wall
        .iter()
        .map(|&i| (nodes[i as usize].length() - 1.0).abs())
        .fold(0.0, f64::max);
    eprintln!("sphere: {} wall nodes, max |r - 1| = {worst:e}", wall.len());
    assert!(worst < 1e-12, "{worst}");
    // nothing outside the ball
    assert!(nodes.iter().all(|p| p.length() <= 1.0 + 1e-12));
}

/// Radial distance from the z axis.
fn rho(p: DVec3) -> f64 {
    p.truncate().length()
}

/// The boundary nodes of a cylinder3d mesh on its wall (the first cell
/// off the wall is 0.01).
fn cylinder_wall(nodes: &[DVec3], cells: &[[u32; 8]]) -> Vec<DVec3> {
    boundary_nodes(cells)
        .iter()
        .map(|&i| nodes[i as usize])
        .filter(|p| rho(*p) < 0.505)
        .collect()
}

/// `src` with the points `let NAME = …` of `names` put on `surface` by
/// `project(…, surface)`.
fn projected_corners(mut src: String, names: &[&str], surface: &str) -> String {
    for name in names {
        let line = src
            .lines()
            .find(|l| l.starts_with(&format!("let {name} = ")))
            .expect("corner")
            .to_string();
        let value = line.trim_start_matches(&format!("let {name} = "));
        src = src.replace(&line, &format!("let {name} = project({value}, {surface})"));
    }
    src
}

#[test]
fn every_wall_node_of_the_3d_cylinder_is_on_the_cylinder() {
    let dir = common::scratch("projection-cylinder3d");
    let (nodes, cells) = mesh_of(dir.path(), &script("cylinder3d.blk"), "mesh");
    let wall = cylinder_wall(&nodes, &cells);
    // 4 blocks × 16 cells around, 7 node layers up
    assert_eq!(wall.len(), 4 * 16 * 7);
    let worst = wall
        .iter()
        .map(|p| (rho(*p) - 0.5).abs())
        .fold(0.0, f64::max);
    eprintln!(
        "cylinder3d: {} wall nodes, max |ρ - 0.5| = {worst:e}",
        wall.len()
    );
    assert!(worst < 1e-12, "{worst}");
    assert!(nodes.iter().all(|p| rho(*p) >= 0.5 - 1e-12));
}

#[test]
fn faces_projected_onto_an_stl_cylinder_lie_on_its_facets() {
    let dir = common::scratch("projection-stl-cylinder");
    // 250 facets around: the nodes (64 around) fall between facet edges
    let segments = 250;
    let tris = write_stl(
        &dir.path().join("wall.stl"),
        &faceted_cylinder(0.5, -0.5, 1.5, segments),
    );
    let src = script("cylinder3d.blk").replace(
        "let wall = cylinder((0, 0, 0), (0, 0, 1), 0.5)",
        "let wall = surface(\"wall.stl\")",
    );
    assert!(src.contains("surface(\"wall.stl\")"));
    // the wall corners: the nearest points of the STL
    let src = projected_corners(src, &["c0", "c1", "c2", "c3"], "wall");
    let (nodes, cells) = mesh_of(dir.path(), &src, "mesh");
    let wall = cylinder_wall(&nodes, &cells);
    assert_eq!(wall.len(), 4 * 16 * 7);
    let on_facets = wall
        .iter()
        .map(|p| distance_to_triangles(*p, &tris))
        .fold(0.0, f64::max);
    // facet accuracy: a chord of the circle is r (1 - cos(π / segments)) in
    let sagitta = 0.5 * (1.0 - (std::f64::consts::PI / segments as f64).cos());
    let off = wall
        .iter()
        .map(|p| (rho(*p) - 0.5).abs())
        .fold(0.0, f64::max);
    eprintln!(
        "STL cylinder: {} wall nodes, max distance to the facets {on_facets:e}, to the cylinder {off:e} (sagitta {sagitta:e})",
        wall.len()
    );
    // round-off of the brute-force distance to thin facets (0.0126 × 2)
    assert!(on_facets < 1e-10, "{on_facets}");
    // f32 vertices: 1e-7 beyond the sagitta
    assert!(off <= sagitta + 1e-7, "{off} > {sagitta}");
    // a blockMeshDict cannot carry an STL projection: refused, nothing made
    let script = dir.path().join("bm.blk");
    std::fs::write(
        &script,
        format!("{src}\nwrite mesh \"bm/system/blockMeshDict\"\n"),
    )
    .expect("script");
    let out = common::blk()
        .arg("run")
        .arg(&script)
        .arg("--out")
        .arg(dir.path().join("bm-out"))
        .output()
        .expect("blk");
    let err = common::stderr(&out);
    assert!(!out.status.success());
    assert!(
        err.contains("blk::write") && err.contains("STL surface"),
        "{err}"
    );
    assert!(!dir.path().join("bm-out/bm").exists());
}

#[test]
fn a_ball_projected_onto_an_stl_sphere_with_projected_corners() {
    let dir = common::scratch("projection-stl-sphere");
    let tris = write_stl(&dir.path().join("ball.stl"), &icosphere(3));
    assert_eq!(tris.len(), 1280);
    let src = script("sphere.blk").replace(
        "let ball = sphere((0, 0, 0), R)",
        "let ball = surface(\"ball.stl\")",
    );
    // the outer corners: the nearest points of the STL
    let outer = [
        "ommm", "ommp", "ompm", "ompp", "opmm", "opmp", "oppm", "oppp",
    ];
    let src = projected_corners(src, &outer, "ball");
    let (nodes, cells) = mesh_of(dir.path(), &src, "mesh");
    let wall = boundary_nodes(&cells);
    assert_eq!(wall.len(), 602);
    let on_facets = wall
        .iter()
        .map(|&i| distance_to_triangles(nodes[i as usize], &tris))
        .fold(0.0, f64::max);
    // the facets lie between the sphere and the sphere of their inradius
    let inner = tris
        .iter()
        .map(|t| {
            let n = (t[1] - t[0]).cross(t[2] - t[0]).normalize();
            n.dot(t[0]).abs()
        })
        .fold(1.0, f64::min);
    let radii = wall.iter().map(|&i| nodes[i as usize].length());
    let (lo, hi) = radii.fold((f64::INFINITY, 0.0f64), |(lo, hi), r| {
        (lo.min(r), hi.max(r))
    });
    eprintln!(
        "STL sphere: 602 wall nodes, max distance to the facets {on_facets:e}, radii {lo} … {hi} (facet inradius {inner})"
    );
    assert!(on_facets < 1e-9, "{on_facets}");
    assert!(lo >= inner - 1e-7 && hi <= 1.0 + 1e-7, "{lo} {hi}");
}

#[test]
fn a_pair3d_face_projected_onto_a_dome() {
    let dir = common::scratch("projection-dome");
    let src = "let dome = sphere((0.5, 0.5, -2), sqrt(9.5))
block H = box((0, 0, 0), (1, 1, 1))
refine H with pair3d(n = [4, 3, 3, 3, 4, 3, 4])
face H[5] = project(dome)
";
    let (nodes, cells) = mesh_of(dir.path(), src, "H");
    assert_eq!(cells.len(), 426);
    let centre = DVec3::new(0.5, 0.5, -2.0);
    let r = 9.5f64.sqrt();
    // the top face: boundary nodes above the corners' plane z = 1 (and the
    // top face's border, at z >= 1)
    let top: Vec<DVec3> = boundary_nodes(&cells)
        .iter()
        .map(|&i| nodes[i as usize])
        .filter(|p| p.z >= 1.0 - 1e-12)
        .collect();
    let worst = top
        .iter()
        .map(|p| ((*p - centre).length() - r).abs())
        .fold(0.0, f64::max);
    eprintln!("dome: {} top nodes, max distance {worst:e}", top.len());
    assert!(top.len() > 60);
    assert!(worst < 1e-12, "{worst}");
    // the dome rises above the box: its middle is higher than z = 1
    let peak = top.iter().map(|p| p.z).fold(0.0, f64::max);
    assert!((peak - (r - 2.0)).abs() < 0.01, "{peak}");
}

#[test]
fn a_2d_edge_projected_onto_a_circle_is_the_arc_about_its_centre() {
    let block = |edge: &str| {
        format!(
            "let r = 0.5 * sqrt(2) / 2
block E = quad((r, -r), (1.5, -1.5), (1.5, 1.5), (r, r)) divisions [12, 16, 12, 16]
edge E[3] = {edge}
write E \"e.vtk\"
"
        )
    };
    let nodes = |edge: &str| {
        let dir = common::scratch("projection-2d");
        common::run_in(dir.path(), "case", &block(edge));
        common::read_vtk(&dir.path().join("e.vtk")).0
    };
    let arc = nodes("arc(centre = (0, 0), first = 0.01)");
    let projected = nodes("project(circle((0, 0), 0.5), first = 0.01)");
    assert_eq!(arc.len(), projected.len());
    let worst = arc
        .iter()
        .zip(&projected)
        .map(|(a, b)| (*a - *b).length())
        .fold(0.0, f64::max);
    eprintln!("2D projection vs arc: max node difference {worst:e}");
    assert!(worst < 1e-12, "{worst}");
}

#[test]
fn bad_projections_are_coded_diagnostics_at_the_statement() {
    let cases = [
        // the chord through the circle's centre
        (
            "block B = quad((-0.5, 0), (0.5, 0), (0.5, 1), (-0.5, 1)) divisions [4, 4, 4, 4]\nedge B[0] = project(circle((0, 0), 0.5))\n",
            "blk::projection",
            "centre",
        ),
        // a corner far off the surface
        (
            "block H = box((0, 0, 0), (1, 1, 1)) divisions [4, 4, 4]\nface H[5] = project(sphere((0, 0, 0), 3))\n",
            "blk::projection",
            "from the sphere",
        ),
        // a 2D surface on a 3D face
        (
            "block H = box((0, 0, 0), (1, 1, 1)) divisions [4, 4, 4]\nface H[5] = project(circle((0, 0), 3))\n",
            "blk::projection",
            "is 2D",
        ),
        // an interior face of a network
        (
            "block A = box((0, 0, 0), (1, 1, 1)) divisions [2, 2, 2]\nblock B = box((1, 0, 0), (2, 1, 1)) divisions [2, 2, 2]\nface A[1] = project(plane((1, 0, 0), (1, 0, 0)))\nlet m = network(A, B)\nprint m\n",
            "blk::projection",
            "inside the network",
        ),
        // a missing STL file, and one that is not STL
        (
            "let s = surface(\"missing.stl\")\n",
            "blk::surface",
            "cannot read it",
        ),
        (
            "let s = surface(\"case.blk\")\n",
            "blk::surface",
            "not an STL",
        ),
        (
            "let s = sphere((0, 0, 0), -1)\n",
            "blk::surface",
            "radius must be positive",
        ),
    ];
    for (src, code, words) in cases {
        let (ok, err) = common::run_script("projection-bad", src);
        assert!(!ok, "{src}");
        assert!(err.contains(code), "{src}: {err}");
        assert!(err.contains(words), "{src}: {err}");
        assert!(err.contains("help:"), "{src}: {err}");
    }
}
