//! Helpers shared by the integration tests.

use blkmesh::DVec2;
use std::path::Path;

/// Nodes and quads read back from an ASCII legacy VTK file we wrote (an
/// independent reader: it knows only the file format).
pub fn read_vtk(path: &Path) -> (Vec<DVec2>, Vec<[u32; 4]>) {
    let text = std::fs::read_to_string(path).expect("vtk file");
    let mut lines = text.lines();
    let mut nodes = vec![];
    let mut cells = vec![];
    let numbers = |l: Option<&str>| -> Vec<f64> {
        l.expect("truncated VTK file")
            .split_whitespace()
            .map(|x| x.parse().expect("a number"))
            .collect()
    };
    while let Some(l) = lines.next() {
        if let Some(n) = l.strip_prefix("POINTS ") {
            let n: usize = n.split_whitespace().next().unwrap().parse().unwrap();
            for _ in 0..n {
                let v = numbers(lines.next());
                nodes.push(DVec2::new(v[0], v[1]));
            }
        } else if let Some(n) = l.strip_prefix("CELLS ") {
            let n: usize = n.split_whitespace().next().unwrap().parse().unwrap();
            for _ in 0..n {
                let v = numbers(lines.next());
                assert_eq!(v[0], 4.0, "not a quad");
                cells.push([v[1] as u32, v[2] as u32, v[3] as u32, v[4] as u32]);
            }
        }
    }
    (nodes, cells)
}
