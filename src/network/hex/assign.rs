//! The interval assignment of a 3D network: one integer variable per sheet,
//! as in 2D one per chord (src/network/assign.rs). Goals: each edge's
//! `count`, else its length over the element size (a number or a field of
//! x, y, z), else its bound; hard rows: the given numbers, the edges'
//! bounds, and the templates whose internal numbers are to be chosen — a
//! swept 2D template's four cap sheets take the 2D template's rows, a
//! `pair3d` block's the rows of its external numbers (the three edges of a
//! direction away from corner 0 carry t + s ≥ 2, the one through it c ≥ 2
//! more, one c for all three directions).

use super::{HexEdgeRef, HexNetworkError};
use crate::build::solid::{HexBlock, HexRefinement};
use crate::intervals::{self, Constraint, Relation, Var};
use crate::network::assign::{
    conflict_tags, goal_var, search_options, template_rows, FIXED, LOWER, UPPER,
};
use crate::network::EdgeLimit;
use crate::template::hex::{OTHER_EDGES, O_EDGE};
use std::collections::BTreeMap;

/// What the user and the size ask of each block edge.
#[derive(Debug, Clone, Copy, Default)]
pub struct SheetWants<'a> {
    /// Wanted counts per block edge (length over the element size).
    pub targets: Option<&'a [[f64; 12]]>,
    /// `edge H[k] count n / >= n / <= n`.
    pub limits: Option<&'a [[EdgeLimit; 12]]>,
}

impl SheetWants<'_> {
    fn limit(&self, s: usize) -> EdgeLimit {
        self.limits
            .and_then(|l| l.get(s / 12))
            .map(|l| l[s % 12])
            .unwrap_or_default()
    }

    /// The wanted count of slot `s`: its `count`, else the size's, else a
    /// bound alone (as few — or as many — as it allows).
    pub fn goal(&self, s: usize) -> Option<f64> {
        let l = self.limit(s);
        l.count
            .or_else(|| self.targets.and_then(|t| t.get(s / 12)).map(|t| t[s % 12]))
            .or(l.min.map(f64::from))
            .or(l.max.map(f64::from))
    }

    fn bounded(&self, slots: usize) -> bool {
        (0..slots).any(|s| {
            let l = self.limit(s);
            l.min.is_some() || l.max.is_some()
        })
    }
}

/// Blocks whose template chooses its internal numbers and that have no
/// divisions of their own: their rows tie their sheets together.
fn choosing(blocks: &[(&str, &HexBlock)]) -> Vec<usize> {
    blocks
        .iter()
        .enumerate()
        .filter(|(_, (_, b))| {
            b.divisions.is_none()
                && match &b.refinement {
                    Some(HexRefinement::Swept(t)) => t.n.is_none(),
                    Some(HexRefinement::Choose(_)) => b.pattern == 1,
                    _ => false,
                }
        })
        .map(|(b, _)| b)
        .collect()
}

/// The number of every sheet (by its root) that has none given: rounded
/// goals when nothing ties the sheets together, else the interval
/// assignment. `number` holds the given ones (root → (slot, number)).
pub(super) fn assign(
    blocks: &[(&str, &HexBlock)],
    sheet: &[usize],
    members: &BTreeMap<usize, Vec<usize>>,
    number: &mut BTreeMap<usize, (usize, u32)>,
    wants: &SheetWants,
) -> Result<(), HexNetworkError> {
    let slots = sheet.len();
    let choosing = choosing(blocks);
    // the edges a choosing template's rows tie: a swept template's caps
    // (its edges across are in no row), every edge of pair3d
    let tied = |s: usize| {
        let b = s / 12;
        choosing.contains(&b)
            && match &blocks[b].1.refinement {
                Some(HexRefinement::Swept(t)) => !t.sheets()[4].contains(&(s % 12)),
                _ => true,
            }
    };
    let touches_choosing = |edges: &[usize]| edges.iter().any(|&s| tied(s));
    for (root, of) in members {
        if number.contains_key(root) {
            continue;
        }
        if !touches_choosing(of) && of.iter().all(|&s| wants.goal(s).is_none()) {
            return Err(HexNetworkError::Unresolved {
                edges: of.iter().map(|&s| slot_ref(s)).collect(),
            });
        }
    }
    if choosing.is_empty() && !wants.bounded(slots) {
        // nothing ties two sheets: each takes its mean goal, rounded
        for (root, of) in members {
            if number.contains_key(root) {
                continue;
            }
            let goals: Vec<f64> = of.iter().filter_map(|&s| wants.goal(s)).collect();
            let mean = goals.iter().sum::<f64>() / goals.len().max(1) as f64;
            let n = mean.round().clamp(1.0, f64::from(u32::MAX));
            number.insert(*root, (of[0], n as u32));
        }
        return Ok(());
    }
    let mut problem = Problem::new(blocks, sheet, members, wants);
    for (root, &(s, n)) in number.iter() {
        let v = problem.var_of[root];
        problem.push(FIXED + s, (vec![(v, 1)], Relation::Eq, i64::from(n)));
    }
    for (s, root) in sheet.iter().enumerate() {
        let l = wants.limit(s);
        let v = problem.var_of[root];
        if let Some(m) = l.min {
            problem.push(LOWER + s, (vec![(v, 1)], Relation::Ge, i64::from(m)));
        }
        if let Some(m) = l.max {
            problem.push(UPPER + s, (vec![(v, 1)], Relation::Le, i64::from(m)));
        }
    }
    for &b in &choosing {
        problem.template(b);
    }
    let values = problem.solve(number, wants)?;
    for (root, of) in members {
        if !number.contains_key(root) {
            let n = values[problem.var_of[root]].max(1);
            number.insert(*root, (of[0], n.min(i64::from(u32::MAX)) as u32));
        }
    }
    Ok(())
}

fn slot_ref(s: usize) -> HexEdgeRef {
    HexEdgeRef {
        block: s / 12,
        edge: s % 12,
    }
}

struct Problem<'a> {
    blocks: &'a [(&'a str, &'a HexBlock)],
    sheet: &'a [usize],
    vars: Vec<Var>,
    constraints: Vec<Constraint>,
    /// Sheet root → its variable.
    var_of: BTreeMap<usize, usize>,
}

impl<'a> Problem<'a> {
    /// One variable per sheet, named after its first edge, with the mean
    /// of its edges' goals.
    fn new(
        blocks: &'a [(&'a str, &'a HexBlock)],
        sheet: &'a [usize],
        members: &BTreeMap<usize, Vec<usize>>,
        wants: &SheetWants,
    ) -> Self {
        let mut vars = Vec::with_capacity(members.len());
        let mut var_of = BTreeMap::new();
        for (&root, of) in members {
            var_of.insert(root, vars.len());
            let first = of[0];
            vars.push(goal_var(
                format!("{}[{}]", blocks[first / 12].0, first % 12),
                of.iter().filter_map(|&s| wants.goal(s)),
            ));
        }
        Problem {
            blocks,
            sheet,
            vars,
            constraints: Vec::new(),
            var_of,
        }
    }

    fn push(&mut self, tag: usize, (terms, relation, rhs): crate::network::assign::Row) {
        self.constraints.push(Constraint {
            tag,
            terms,
            relation,
            rhs,
        });
    }

    /// The variable of edge `e` of block `b`.
    fn var(&self, b: usize, e: usize) -> usize {
        self.var_of[&self.sheet[12 * b + e]]
    }

    /// The rows of block `b`, a template that chooses its numbers.
    fn template(&mut self, b: usize) {
        let (name, blk) = self.blocks[b];
        let rows = match &blk.refinement {
            Some(HexRefinement::Swept(t)) => {
                // the cap sheets in the 2D block's edge order, then in the
                // template's own (its orientation on the caps)
                let fe = t.frame_edges();
                let cap: Vec<usize> = (0..4).map(|e| self.var(b, fe[e].0)).collect();
                let chords: Vec<usize> = (0..4)
                    .map(|e| cap[t.orientation.block_edge(e as u8).0 as usize])
                    .collect();
                template_rows(t.def(), t.min, &chords, &mut self.vars, name)
            }
            Some(HexRefinement::Choose(_)) => {
                let c = self.vars.len();
                self.vars.push(Var::new(format!("{name}.c"), 2));
                let mut rows = Vec::new();
                for d in 0..3 {
                    let away = self.var(b, OTHER_EDGES[d][0]);
                    let through = self.var(b, O_EDGE[d]);
                    rows.push((vec![(away, 1)], Relation::Ge, 2));
                    rows.push((vec![(through, 1), (away, -1), (c, -1)], Relation::Eq, 0));
                }
                rows
            }
            _ => Vec::new(),
        };
        for row in rows {
            self.push(b, row);
        }
    }

    fn solve(
        &mut self,
        number: &BTreeMap<usize, (usize, u32)>,
        wants: &SheetWants,
    ) -> Result<Vec<i64>, HexNetworkError> {
        let problem = intervals::Problem {
            vars: std::mem::take(&mut self.vars),
            constraints: std::mem::take(&mut self.constraints),
        };
        match intervals::solve_with(&problem, &search_options()) {
            Ok(sol) => Ok(sol.values),
            Err(intervals::SolveError::Infeasible { conflict, minimal }) => {
                let tags = conflict_tags(conflict);
                let bounds = tags
                    .bounds
                    .iter()
                    .map(|&(s, lower)| {
                        let l = wants.limit(s);
                        (
                            slot_ref(s),
                            lower,
                            if lower { l.min } else { l.max }.unwrap_or(0),
                        )
                    })
                    .collect();
                let fixed = tags
                    .fixed
                    .iter()
                    .map(|&s| (slot_ref(s), number.get(&self.sheet[s]).map_or(0, |x| x.1)))
                    .collect();
                Err(HexNetworkError::Infeasible {
                    templates: tags.templates,
                    fixed,
                    bounds,
                    minimal,
                })
            }
            Err(_) => Err(HexNetworkError::AssignmentTooLarge),
        }
    }
}
