//! The summary (`echo`) and the members of a 3D result.

use super::{fmt3, Solid};
use glam::DVec3;

pub fn describe(s: &Solid) -> String {
    if !s.parts.is_empty() {
        return describe_network(s);
    }
    let count = crate::fmt::count;
    let mut out = format!(
        "block {} ({}): {}, {}, {}\n",
        s.name,
        s.template,
        count(s.blocking.hexes.len(), "sub-block", "sub-blocks"),
        count(s.elements() as usize, "hex", "hexes"),
        s.nodes().map_or("? nodes".to_string(), |n| count(
            n as usize, "node", "nodes"
        ))
    );
    // an extruded network has no 12 host edges: only its layer count
    if s.template == "extrude(network)" && s.external.len() == 1 {
        out += &format!("  layers {}\n", s.external[0]);
    } else {
        out += &format!("  external N = {:?}\n", s.external);
    }
    if s.template.starts_with("pair3d") && s.internal.len() == 9 {
        if s.template != "pair3d" {
            out += "  (divisions and numbers of one part)\n";
        }
        out += &format!(
            "  radial n = {:?} [t_x, t_y, t_z, s_x, s_y, s_z, c], cut split c_t = {}, c_c = {}\n",
            &s.internal[..7],
            s.internal[7],
            s.internal[8]
        );
    } else if !s.internal.is_empty() {
        out += &format!("  internal n = {:?}\n", s.internal);
    }
    if let Some(v) = s.variants {
        out += &format!("  chosen among {v} feasible variants\n");
    }
    let boundary = s.blocking.boundary_vertices();
    let interior: Vec<String> = s
        .blocking
        .vertices
        .iter()
        .enumerate()
        .filter(|(i, _)| !boundary[*i])
        .map(|(i, v)| format!("{} {}", v.name, fmt3(s.positions[i])))
        .collect();
    if interior.len() > 8 {
        out += &format!(
            "  interior block vertices ({}): {}, …\n",
            interior.len(),
            interior[..6].join(", ")
        );
    } else if !interior.is_empty() {
        out += &format!("  interior block vertices: {}\n", interior.join(", "));
    }
    if let Some(q) = &s.quality() {
        out += &format!(
            "  quality: min scaled Jacobian {:.4}, max non-orthogonality {:.2}°, max skewness {:.3}",
            q.min_scaled_jacobian, q.max_non_orthogonality, q.max_skewness
        );
    }
    out.trim_end().to_string()
}

/// A 3D network: its blocks with their numbers, counts and quality.
fn describe_network(s: &Solid) -> String {
    let plural = crate::fmt::count;
    let mut out = format!(
        "3D network of {}: {}, {} hexes, {} nodes\n",
        plural(s.parts.len(), "block", "blocks"),
        plural(s.blocking.hexes.len(), "sub-block", "sub-blocks"),
        s.elements(),
        s.nodes().map_or("?".to_string(), |n| n.to_string())
    );
    for (name, n) in &s.parts {
        let per_axis = [[0, 2, 4, 6], [1, 3, 5, 7], [8, 9, 10, 11]]
            .iter()
            .all(|edges| edges.iter().all(|&e| n.get(e) == n.get(edges[0])));
        if per_axis && n.len() == 12 {
            out += &format!("  {name}: divisions [{}, {}, {}]\n", n[0], n[1], n[8]);
        } else {
            out += &format!("  {name}: divisions {n:?}\n");
        }
    }
    if let Some(q) = &s.quality() {
        out += &format!(
            "  quality: min scaled Jacobian {:.4}, max non-orthogonality {:.2}°, max skewness {:.3}",
            q.min_scaled_jacobian, q.max_non_orthogonality, q.max_skewness
        );
    }
    out.trim_end().to_string()
}

/// A member value: a number, a list of numbers, or a 3D point.
pub enum Member {
    Num(f64),
    List(Vec<f64>),
    Point(DVec3),
}

pub const MEMBERS: &[&str] = &[
    "elements",
    "nodes",
    "sub_blocks",
    "N",
    "n",
    "min_scaled_jacobian",
    "max_non_orthogonality",
    "max_skewness",
];

/// Members only the fine mesh can answer.
pub fn needs_mesh(field: &str) -> bool {
    matches!(
        field,
        "nodes" | "min_scaled_jacobian" | "max_non_orthogonality" | "max_skewness"
    )
}

/// A member of `s`; `None` for an unknown name, or for a quality member of a
/// solid built without its mesh (see [`needs_mesh`]).
pub fn member(s: &Solid, field: &str) -> Option<Member> {
    let q = || s.quality();
    Some(match field {
        "elements" => Member::Num(s.elements() as f64),
        "nodes" => Member::Num(s.nodes()? as f64),
        "sub_blocks" => Member::Num(s.blocking.hexes.len() as f64),
        "N" => Member::List(s.external.iter().map(|&x| x as f64).collect()),
        "n" => Member::List(s.internal.iter().map(|&x| x as f64).collect()),
        "min_scaled_jacobian" => Member::Num(s.jacobian?.0),
        "max_non_orthogonality" => Member::Num(q()?.max_non_orthogonality),
        "max_skewness" => Member::Num(q()?.max_skewness),
        f if f.starts_with('N') && f[1..].parse::<usize>().is_ok() => {
            let k: usize = f[1..].parse().ok()?;
            Member::Num(*s.external.get(k)? as f64)
        }
        f => {
            let v = s.blocking.vertex_id(f)?;
            Member::Point(*s.positions.get(v.0 as usize)?)
        }
    })
}
