//! What `print` and the REPL show: blocks, networks, blockings, variant tables.

use super::*;

/// The variant family as a text table (at most `max_rows` rows).
pub fn family_table(f: &Family, max_rows: usize) -> String {
    let mut s = format!(
        "variants of {} with {} ({}), N = {}: {}, n_regular = {}\n",
        f.block,
        f.template,
        f.orientation,
        fmt_list(&f.external),
        crate::fmt::count(f.variants.len(), "variant", "variants"),
        f.n_regular
    );
    s.push_str("     #");
    for p in &f.params {
        s.push_str(&format!(" {p:>4}"));
    }
    s.push_str("  block angle  element angles      elements   size\n");
    let opt = |x: Option<f64>| {
        x.map(|v| format!("{v:.3}"))
            .unwrap_or_else(|| "invalid".into())
    };
    for (i, v) in f.variants.iter().enumerate().take(max_rows) {
        s.push_str(&format!("  {:>4}", i + 1));
        for n in &v.internal {
            s.push_str(&format!(" {n:>4}"));
        }
        let range = match (v.min_element_angle_deg, v.max_element_angle_deg) {
            (Some(a), Some(b)) => format!("{a:.3}..{b:.3}"),
            _ => "invalid".into(),
        };
        s.push_str(&format!(
            "  {:>11}  {:<18} {:>8}  {:>5.3}\n",
            opt(v.min_block_angle_deg),
            range,
            v.elements,
            v.size_ratio
        ));
    }
    if f.variants.len() > max_rows {
        s.push_str(&format!(
            "  … {} more (write {}.variants \"family.csv\" for all)\n",
            f.variants.len() - max_rows,
            f.block
        ));
    }
    let show = |label: &str, i: Option<usize>| -> String {
        match i {
            Some(i) => format!(
                "{label}: #{} n = {}, min block angle {}°\n",
                i + 1,
                fmt_list(&f.variants[i].internal),
                opt(f.variants[i].min_block_angle_deg)
            ),
            None => format!("{label}: none valid\n"),
        }
    };
    s.push_str(&show("best", f.best));
    s.push_str(&show("worst", f.worst));
    s.trim_end().to_string()
}

/// Counts, singular vertices and quality of a merged blocking.
pub(super) fn merged_summary(
    blocking: &crate::blocking::Blocking,
    positions: &[DVec2],
    mesh: Option<&crate::mesh::Mesh>,
    quality: Option<crate::quality::Quality>,
) -> String {
    let mut s = format!(
        "  elements {}, nodes {}\n",
        blocking.elements(),
        mesh.map(|m| m.nodes.len()).unwrap_or(0)
    );
    let sing: Vec<String> = blocking
        .singular_valences()
        .iter()
        .map(|&(v, valence)| {
            format!(
                "{} ({}-valent) at {}",
                blocking.vertex(v).name,
                valence,
                fmt_point(positions[v.0 as usize])
            )
        })
        .collect();
    s.push_str(&format!(
        "  singular: {}\n",
        if sing.is_empty() {
            "none".to_string()
        } else {
            sing.join(", ")
        }
    ));
    if let Some(q) = quality {
        s.push_str(&quality_line(&q));
    }
    s
}

/// The quality line of `print`.
pub(super) fn quality_line(q: &crate::quality::Quality) -> String {
    format!(
        "  quality: min block angle {}°, element angles {}°..{}°, min scaled Jacobian {}\n",
        fmt_fixed(q.min_block_angle_deg, 3),
        fmt_fixed(q.min_element_angle_deg, 3),
        fmt_fixed(q.max_element_angle_deg, 3),
        fmt_fixed(q.min_scaled_jacobian, 4)
    )
}

pub(super) fn describe_kind(k: &crate::boundary::PatchKind) -> String {
    match k {
        crate::boundary::PatchKind::Cyclic { partner } => format!("cyclic({partner:?})"),
        k @ crate::boundary::PatchKind::Mapped { entries, .. } => {
            format!("{}({entries:?})", k.word())
        }
        k => k.word().to_string(),
    }
}

pub(super) fn describe_edge_mesh(m: &EdgeMesh) -> String {
    let dist = match &m.distribution {
        Distribution::Uniform => String::new(),
        Distribution::Geometric { ratio } => format!("ratio = {}", fmt_num(*ratio)),
        Distribution::Explicit(ts) => {
            let parts: Vec<String> = ts.iter().map(|&t| fmt_num(t)).collect();
            format!("nodes = [{}]", parts.join(", "))
        }
        Distribution::Expansion { factor } => format!("expansion = {}", fmt_num(*factor)),
        Distribution::Sized {
            first,
            last,
            max_ratio,
        } => {
            let mut parts = vec![];
            if let Some(h) = first {
                parts.push(format!("first = {}", fmt_num(*h)));
            }
            if let Some(h) = last {
                parts.push(format!("last = {}", fmt_num(*h)));
            }
            if let Some(q) = max_ratio {
                parts.push(format!("max_ratio = {}", fmt_num(*q)));
            }
            parts.join(", ")
        }
        Distribution::Sections(ss) => {
            let parts: Vec<String> = ss
                .iter()
                .map(|s| {
                    format!(
                        "({}, {}, {})",
                        fmt_num(s.length),
                        fmt_num(s.cells),
                        fmt_num(s.ratio)
                    )
                })
                .collect();
            format!("sections = [{}]", parts.join(", "))
        }
    };
    let p3 = |p: glam::DVec3| format!("({}, {}, {})", fmt_num(p.x), fmt_num(p.y), fmt_num(p.z));
    let (head, first) = match &m.shape {
        Shape::Line if dist.is_empty() => return "uniform()".into(),
        Shape::Line => return format!("line({dist})"),
        Shape::Arc { through } => ("arc", fmt_point(*through)),
        Shape::Arc3 { through } => ("arc", p3(*through)),
        Shape::ArcCentre {
            centre,
            angle,
            planar,
        } => {
            let c = if *planar {
                fmt_point(centre.truncate())
            } else {
                p3(*centre)
            };
            let a = angle.map_or(String::new(), |d| format!(", angle = {}", fmt_num(d)));
            ("arc", format!("centre = {c}{a}"))
        }
        Shape::Projected(surface) => ("project", describe_surface(surface)),
        Shape::Path {
            kind,
            points,
            planar,
        } => {
            let show = |p: &glam::DVec3| {
                if *planar {
                    fmt_point(p.truncate())
                } else {
                    p3(*p)
                }
            };
            let list = if points.len() > 6 {
                // the ends and the count: an airfoil surface is 40 points
                format!(
                    "[{}, {}, …, {}] ({} points)",
                    show(&points[0]),
                    show(&points[1]),
                    show(&points[points.len() - 1]),
                    points.len()
                )
            } else {
                let pts: Vec<String> = points.iter().map(show).collect();
                format!("[{}]", pts.join(", "))
            };
            (kind.word(), list)
        }
    };
    if dist.is_empty() {
        format!("{head}({first})")
    } else {
        format!("{head}({first}, {dist})")
    }
}

/// A surface as the language writes it.
pub(super) fn describe_surface(s: &crate::surface::Surface) -> String {
    use crate::surface::Surface;
    let p3 = |p: glam::DVec3| format!("({}, {}, {})", fmt_num(p.x), fmt_num(p.y), fmt_num(p.z));
    let pt = |p: glam::DVec3, planar: bool| {
        if planar {
            fmt_point(p.truncate())
        } else {
            p3(p)
        }
    };
    match s {
        Surface::Plane {
            point,
            normal,
            planar,
        } => format!("plane({}, {})", pt(*point, *planar), pt(*normal, *planar)),
        Surface::Sphere { centre, radius } => {
            format!("sphere({}, {})", p3(*centre), fmt_num(*radius))
        }
        Surface::Cylinder {
            point,
            radius,
            planar: true,
            ..
        } => format!("circle({}, {})", pt(*point, true), fmt_num(*radius)),
        Surface::Cylinder {
            point,
            axis,
            radius,
            ..
        } => format!(
            "cylinder({}, {}, {})",
            p3(*point),
            p3(*axis),
            fmt_num(*radius)
        ),
        Surface::Triangles(t) => format!(
            "surface({:?}) ({} triangle{})",
            t.name,
            t.triangles,
            if t.triangles == 1 { "" } else { "s" }
        ),
    }
}

impl Session {
    /// `print B[k]`: the edge's mesh and what its nodes achieve (divisions,
    /// length, first and last cell, largest neighbour ratio).
    fn describe_edge(&mut self, block: &str, k: usize) -> String {
        let head = format!("edge {block}[{k}]");
        let (mesh, nodes) = if let Some(b) = self.hex_blocks.get(name_key(block)).cloned() {
            let n = b
                .built
                .as_ref()
                .and_then(|s| s.external.get(k).copied())
                .or_else(|| b.divisions.map(|d| d[k]));
            let m = b.edges[k].clone().unwrap_or_default();
            let (i, j) = crate::blocking::hex::HEX_EDGES[k];
            let nodes = n.and_then(|n| m.nodes3(b.corners[i], b.corners[j], n).ok());
            (m, nodes)
        } else {
            // a block in a network has the network's numbers
            let in_network = self.network_cache.values().find_map(|(specs, net)| {
                let i = specs.iter().position(|sp| sp.name == block)?;
                Some((specs[i].clone(), net.external[i].get(k).copied()))
            });
            let (spec, n) = match in_network {
                Some(found) => found,
                None => {
                    let n = self
                        .built(block)
                        .ok()
                        .and_then(|b| b.external.get(k).copied());
                    let Some(st) = self.blocks.get(name_key(block)) else {
                        return head;
                    };
                    (st.spec.clone(), n)
                }
            };
            let m = spec.edges[k].clone();
            let c = spec.corners.len();
            let nodes = n.and_then(|n| {
                m.nodes(spec.corners[k], spec.corners[(k + 1) % c], n)
                    .ok()
                    .map(|v| v.iter().map(|p| p.extend(0.0)).collect())
            });
            (m, nodes)
        };
        let Some(nodes) = nodes else {
            return format!("{head} = {}", describe_edge_mesh(&mesh));
        };
        let c = crate::edge_mesh::CellSizes::of(&nodes);
        format!(
            "{head} = {}: {} division{}, length {}, cells {} … {}, max expansion {}",
            describe_edge_mesh(&mesh),
            c.divisions,
            if c.divisions == 1 { "" } else { "s" },
            fmt_num(c.length),
            fmt_num(c.first),
            fmt_num(c.last),
            fmt_num(c.max_expansion)
        )
    }

    /// Text form of a value.
    pub(super) fn show(&mut self, v: &Value) -> R<String> {
        Ok(match v {
            Value::Number(x) => fmt_num(*x),
            Value::Str(s) => format!("{s:?}"),
            Value::Point(p) => fmt_point(*p),
            Value::List(items) => {
                let mut parts = vec![];
                for it in items {
                    parts.push(self.show(it)?);
                }
                format!("[{}]", parts.join(", "))
            }
            Value::EdgeMesh(m) => describe_edge_mesh(m),
            Value::Shape(c) => shape_text(c),
            Value::Block(name) => format!("block {name}"),
            Value::Blocks(b, p) => {
                let items = self.array_blocks(b, p)?;
                self.show(&Value::List(items))?
            }
            Value::Edge(b, k) => self.describe_edge(b, *k),
            Value::Variants(f) => family_table(f, usize::MAX),
            Value::Network(names) => format!("network({})", names.join(", ")),
            Value::UserBlocking(u) => format!(
                "blocking of {} and {}",
                crate::fmt::count(u.vertices.len(), "vertex", "vertices"),
                crate::fmt::count(u.quads.len(), "sub-block", "sub-blocks")
            ),
            Value::Field(_) => "field(…)".to_string(),
            Value::Point3(p) => format!("({}, {}, {})", fmt_num(p.x), fmt_num(p.y), fmt_num(p.z)),
            Value::HexShape(c) => format!(
                "hex({})",
                c.iter()
                    .map(|p| format!("({}, {}, {})", fmt_num(p.x), fmt_num(p.y), fmt_num(p.z)))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            Value::HexBlock(name) => format!("3D block {name}"),
            Value::Solid(s) => format!("3D mesh {} ({} hexes)", s.name, s.elements()),
            Value::Surface(s) => describe_surface(s),
        })
    }

    /// What the REPL shows after `block B = ...`: the full description when
    /// the block can be built as it is, else its shape (a template may follow).
    pub(super) fn echo_block(&mut self, name: &str) -> String {
        if self.hex_blocks.contains_key(name_key(name)) {
            return self.echo_hex(name);
        }
        if let Ok(text) = self.describe_block(name) {
            return text;
        }
        let st = &self.blocks[name_key(name)];
        let div = st
            .spec
            .divisions
            .as_ref()
            .map(|d| format!(" divisions {}", fmt_list(d)))
            .unwrap_or_default();
        format!(
            "block {name} = {}{div} (not meshed yet: refine it with a template)",
            shape_text(&st.spec.corners)
        )
    }

    /// The `print B` text.
    pub(super) fn describe_block(&mut self, name: &str) -> R<String> {
        let b = self.ensure_built(name, false)?;
        let st = &self.blocks[name_key(name)];
        let mut s = String::new();
        let orient = if b.template.name == "regular" {
            String::new()
        } else {
            format!(" ({})", b.orientation)
        };
        s.push_str(&format!("block {name}: {}{orient}\n", b.template.name));
        s.push_str(&format!("  external N = {}\n", fmt_list(&b.external)));
        s.push_str(&format!("  internal n = {}", fmt_list(&b.internal)));
        if let Some(c) = b.variants_considered {
            let obj = match &st.spec.refinement {
                Some(Refinement {
                    internal: Internal::Choose { objective, .. },
                    ..
                }) => objective.name(),
                _ => Objective::MaxMinAngle.name(),
            };
            s.push_str(&format!("  (chosen by {obj} from {c} variants)"));
        }
        s.push('\n');
        let nodes = b.mesh.as_ref().map(|m| m.nodes.len()).unwrap_or(0);
        s.push_str(&format!(
            "  elements {}, nodes {}, sub-blocks {}, block vertices {}\n",
            b.elements(),
            nodes,
            b.blocking.sub_blocks.len(),
            b.blocking.vertices.len()
        ));
        let sing = b.singular();
        if sing.is_empty() {
            s.push_str("  singular: none\n");
        } else {
            let parts: Vec<String> = sing
                .iter()
                .map(|(v, val, p)| {
                    format!(
                        "{} ({val}-valent) at {}",
                        b.blocking.vertex(*v).name,
                        fmt_point(*p)
                    )
                })
                .collect();
            s.push_str(&format!("  singular: {}\n", parts.join(", ")));
        }
        if let Some((dev, it)) = b.exact {
            s.push_str(&format!(
                "  exact: fine-level smoothing fixed point ({it} CG iterations), {} × mean edge length from the explicit mesh\n",
                fmt_sig(dev)
            ));
        }
        if let Some(q) = b.quality {
            s.push_str(&quality_line(&q));
        }
        Ok(s.trim_end().to_string())
    }

    pub(super) fn describe_user_blocking(&mut self, u: &UserBlocking, span: Span) -> R<String> {
        let p = user_build(u, span, self.options.check_only)?;
        let mut s = format!(
            "blocking: {} ({} solved), {}\n",
            crate::fmt::count(u.vertices.len(), "block vertex", "block vertices"),
            p.free,
            crate::fmt::count(u.quads.len(), "sub-block", "sub-blocks")
        );
        s.push_str(&merged_summary(
            &p.blocking,
            &p.positions,
            p.mesh.as_ref(),
            p.quality,
        ));
        Ok(s.trim_end().to_string())
    }

    pub(super) fn describe_network(&mut self, names: &[String], span: Span) -> R<String> {
        let net = self.network(names, span, false)?;
        let mut s = format!(
            "network of {}: {}\n",
            crate::fmt::count(names.len(), "block", "blocks"),
            names.join(", ")
        );
        for (b, name) in names.iter().enumerate() {
            let built = &net.blocks[b];
            let tmpl = if built.template.name == "regular" {
                "regular".to_string()
            } else {
                format!("{} ({})", built.template.name, built.orientation)
            };
            s.push_str(&format!(
                "  {name}: {tmpl}, N = {}, n = {}, elements {}\n",
                fmt_list(&net.external[b]),
                fmt_list(&built.internal),
                built.elements()
            ));
        }
        if let Some((size, span)) = self.network_sizes.get(&names.join(",")).cloned() {
            // target versus achieved element counts, edge by edge
            let specs: Vec<BlockSpec> = names
                .iter()
                .map(|n| self.blocks[name_key(n)].spec.clone())
                .collect();
            let targets = self.edge_targets(&specs, &size, span)?;
            let mut worst = (0.0f64, String::new(), 0.0, 0);
            let mut sum = 0.0;
            let mut count = 0;
            for (b, t) in targets.iter().enumerate() {
                for (k, &want) in t.iter().enumerate() {
                    let got = net.external[b][k];
                    let dev = (got as f64 - want).abs() / want.max(1e-300);
                    sum += dev;
                    count += 1;
                    if dev > worst.0 + 1e-12 {
                        worst = (dev, format!("{}[{k}]", names[b]), want, got);
                    }
                }
            }
            if worst.1.is_empty() {
                s.push_str("  size: every edge has exactly the element count the size asks for\n");
            } else {
                s.push_str(&format!(
                    "  size: element counts vs the size field: mean deviation {:.1}%, worst {} (wanted {}, has {})\n",
                    100.0 * sum / count.max(1) as f64,
                    worst.1,
                    fmt_fixed(worst.2, 2),
                    worst.3
                ));
            }
        }
        if net.assignment_gap > 0.0 {
            // the search stops within 1% of the optimum (network::ASSIGNMENT_GAP)
            s.push_str(&format!(
                "  interval assignment: within {}% of the best fit (the search stops at {}%)\n",
                fmt_fixed(100.0 * net.assignment_gap, 2),
                fmt_num(100.0 * network::ASSIGNMENT_GAP)
            ));
        }
        s.push_str(&format!(
            "  shared edges {}, sub-blocks {}, block vertices {}\n",
            net.shared.len(),
            net.blocking.sub_blocks.len(),
            net.blocking.vertices.len()
        ));
        s.push_str(&merged_summary(
            &net.blocking,
            &net.positions,
            net.mesh.as_ref(),
            net.quality,
        ));
        Ok(s.trim_end().to_string())
    }
}
