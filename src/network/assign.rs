//! The division number of every chord: the given one, else an interval
//! assignment (`crate::intervals`) of one variable per chord, with the
//! user's counts and the size field as goals, the user's bounds, the given
//! numbers, and the templates whose internal numbers are to be chosen.

use super::chords::Chords;
use super::{EdgeLimit, EdgeRef, NetworkError};
use crate::build::{BlockSpec, Internal};
use crate::intervals::{self, Constraint, Relation, Var};
use crate::template::TemplateDef;
use std::collections::BTreeMap;

/// Constraint tags: a template's rows carry its block index; given numbers,
/// lower and upper bounds carry their slot plus one of these bases, so a
/// conflict set names what it is made of (2D and 3D alike).
pub(crate) const FIXED: usize = 1 << 40;
pub(crate) const LOWER: usize = 1 << 42;
pub(crate) const UPPER: usize = 1 << 43;

/// A conflict set by kind: template blocks (each once), the slots of given
/// numbers, and the bounds (slot, lower or upper), in the set's order.
#[derive(Debug, Default)]
pub(crate) struct ConflictTags {
    pub templates: Vec<usize>,
    pub fixed: Vec<usize>,
    pub bounds: Vec<(usize, bool)>,
}

pub(crate) fn conflict_tags(conflict: Vec<intervals::Conflict>) -> ConflictTags {
    let mut out = ConflictTags::default();
    for c in conflict {
        let intervals::Conflict::Constraint(tag) = c else {
            continue;
        };
        if tag >= UPPER {
            out.bounds.push((tag - UPPER, false));
        } else if tag >= LOWER {
            out.bounds.push((tag - LOWER, true));
        } else if tag >= FIXED {
            out.fixed.push(tag - FIXED);
        } else if !out.templates.contains(&tag) {
            out.templates.push(tag);
        }
    }
    out
}

/// The search of a network's interval assignment: generous node limit (the
/// problems are small but the template parities make the relaxations
/// weak), and within 1% of the optimum — proving the last fraction of a
/// percent costs most of the search (20 × 20 blocks with transitions:
/// 13,456 LP solves exact, 76 within 1%).
pub(crate) fn search_options() -> intervals::Options {
    intervals::Options {
        node_limit: 400_000,
        tie_break: false,
        gap: super::ASSIGNMENT_GAP,
    }
}

/// One linear relation: terms, relation, right-hand side.
pub(crate) type Row = (Vec<(usize, i64)>, Relation, i64);

/// What the user and the size field want of each block edge.
struct Wants<'a> {
    targets: Option<&'a [Vec<f64>]>,
    limits: Option<&'a [Vec<EdgeLimit>]>,
}

impl Wants<'_> {
    fn limit(&self, e: EdgeRef) -> EdgeLimit {
        self.limits
            .and_then(|l| l.get(e.block))
            .and_then(|l| l.get(e.edge))
            .copied()
            .unwrap_or_default()
    }

    /// The wanted count of an edge: its own `count`, else the size field's
    /// (a bound alone asks for as few — or as many — elements as it allows).
    fn goal(&self, e: EdgeRef) -> Option<f64> {
        let l = self.limit(e);
        l.count
            .or_else(|| {
                self.targets
                    .and_then(|t| t.get(e.block))
                    .and_then(|t| t.get(e.edge))
                    .copied()
            })
            .or(l.min.map(f64::from))
            .or(l.max.map(f64::from))
    }
}

/// The external numbers of every block, and the relative gap to the
/// optimum the interval assignment proved (0: optimal, or no assignment).
pub(super) fn external_numbers(
    specs: &[BlockSpec],
    chords: &Chords,
    targets: Option<&[Vec<f64>]>,
    limits: Option<&[Vec<EdgeLimit>]>,
) -> Result<(Vec<Vec<u32>>, f64), NetworkError> {
    let wants = Wants { targets, limits };
    let members = chords.members();
    let mut external: Vec<Vec<u32>> = specs.iter().map(|s| vec![0; s.corners.len()]).collect();
    for (c, edges) in &members {
        if let Some(&(_, v)) = chords.given().get(c) {
            for e in edges {
                external[e.block][e.edge] = v;
            }
        }
    }
    // template blocks whose internal numbers are to be chosen and that have
    // no divisions of their own tie their chords together: that, and size
    // goals, make an interval assignment
    let choosing: Vec<usize> = specs
        .iter()
        .enumerate()
        .filter(|(_, s)| {
            s.divisions.is_none()
                && matches!(
                    s.refinement.as_ref().map(|r| &r.internal),
                    Some(Internal::Choose { .. })
                )
        })
        .map(|(b, _)| b)
        .collect();
    let bounded = (0..chords.slots()).any(|s| {
        let l = wants.limit(chords.edge(s));
        l.min.is_some() || l.max.is_some()
    });
    let unresolved: Vec<&Vec<EdgeRef>> = members
        .iter()
        .filter(|(c, _)| !chords.given().contains_key(c))
        .map(|(_, edges)| edges)
        .collect();
    if unresolved.is_empty() && choosing.is_empty() && !bounded {
        return Ok((external, 0.0));
    }
    // every chord needs a number: from a source, a goal, or a choosing
    // template it ends at
    let touches_choosing = |edges: &[EdgeRef]| edges.iter().any(|e| choosing.contains(&e.block));
    if let Some(edges) = unresolved
        .iter()
        .find(|edges| !touches_choosing(edges) && edges.iter().all(|&e| wants.goal(e).is_none()))
    {
        return Err(NetworkError::Unresolved {
            edges: edges.to_vec(),
        });
    }
    let mut assignment = Assignment::new(specs, chords, &members, &wants);
    assignment.given_numbers();
    assignment.bounds();
    for &b in &choosing {
        assignment.template(b);
    }
    let (solution, gap) = assignment.solve()?;
    for s in 0..chords.slots() {
        let e = chords.edge(s);
        external[e.block][e.edge] = solution[assignment.var_of[&chords.chord(s)]].max(1) as u32;
    }
    Ok((external, gap))
}

/// The interval-assignment problem being built.
struct Assignment<'a> {
    specs: &'a [BlockSpec],
    chords: &'a Chords,
    wants: &'a Wants<'a>,
    vars: Vec<Var>,
    constraints: Vec<Constraint>,
    /// Chord → its variable.
    var_of: BTreeMap<usize, usize>,
}

impl<'a> Assignment<'a> {
    /// One variable per chord, named after its first edge, with the mean of
    /// its edges' goals.
    fn new(
        specs: &'a [BlockSpec],
        chords: &'a Chords,
        members: &BTreeMap<usize, Vec<EdgeRef>>,
        wants: &'a Wants<'a>,
    ) -> Self {
        let mut vars = Vec::with_capacity(members.len());
        let mut var_of = BTreeMap::new();
        for (&c, edges) in members {
            var_of.insert(c, vars.len());
            let first = edges[0];
            vars.push(goal_var(
                format!("{}[{}]", specs[first.block].name, first.edge),
                edges.iter().filter_map(|&e| wants.goal(e)),
            ));
        }
        Assignment {
            specs,
            chords,
            wants,
            vars,
            constraints: Vec::new(),
            var_of,
        }
    }

    fn push(&mut self, tag: usize, (terms, relation, rhs): Row) {
        self.constraints.push(Constraint {
            tag,
            terms,
            relation,
            rhs,
        });
    }

    /// The given numbers, one per chord.
    fn given_numbers(&mut self) {
        let chords = self.chords;
        for (c, &(s, v)) in chords.given() {
            let row = (vec![(self.var_of[c], 1)], Relation::Eq, v as i64);
            self.push(FIXED + s, row);
        }
    }

    /// The user's hard bounds `>= n`, `<= n` on every edge.
    fn bounds(&mut self) {
        for s in 0..self.chords.slots() {
            let l = self.wants.limit(self.chords.edge(s));
            let var = self.var_of[&self.chords.chord(s)];
            if let Some(m) = l.min {
                self.push(LOWER + s, (vec![(var, 1)], Relation::Ge, m as i64));
            }
            if let Some(m) = l.max {
                self.push(UPPER + s, (vec![(var, 1)], Relation::Le, m as i64));
            }
        }
    }

    /// The rows of block `b`, a template whose internal numbers are chosen.
    fn template(&mut self, b: usize) {
        let Some(r) = &self.specs[b].refinement else {
            return;
        };
        let Internal::Choose { min, .. } = r.internal else {
            return;
        };
        let chords: Vec<usize> = (0..r.template.sides)
            .map(|e| {
                let (k, _) = r.orientation.block_edge(e as u8);
                self.var_of[&self.chords.chord_of(b, k as usize)]
            })
            .collect();
        let rows = template_rows(
            r.template,
            min,
            &chords,
            &mut self.vars,
            &self.specs[b].name,
        );
        for row in rows {
            self.push(b, row);
        }
    }

    /// The value of every variable and the proven gap, or what makes the
    /// problem infeasible.
    fn solve(&mut self) -> Result<(Vec<i64>, f64), NetworkError> {
        let problem = intervals::Problem {
            vars: std::mem::take(&mut self.vars),
            constraints: std::mem::take(&mut self.constraints),
        };
        match intervals::solve_with(&problem, &search_options()) {
            Ok(sol) => Ok((sol.values, sol.gap)),
            Err(intervals::SolveError::Infeasible { conflict, minimal }) => {
                Err(self.infeasible(conflict, minimal))
            }
            Err(_) => Err(NetworkError::TooLarge),
        }
    }

    /// A conflict set in the network's terms: blocks, given numbers, bounds.
    fn infeasible(&self, conflict: Vec<intervals::Conflict>, minimal: bool) -> NetworkError {
        let tags = conflict_tags(conflict);
        let chords = self.chords;
        let bounds = tags
            .bounds
            .iter()
            .map(|&(s, lower)| {
                let e = chords.edge(s);
                let l = self.wants.limit(e);
                (e, lower, if lower { l.min } else { l.max }.unwrap_or(0))
            })
            .collect();
        let fixed = tags
            .fixed
            .iter()
            .map(|&s| (chords.edge(s), chords.source(s).unwrap_or(0)))
            .collect();
        let templates = tags.templates;
        NetworkError::Infeasible {
            templates,
            fixed,
            bounds,
            minimal,
        }
    }
}

/// A division-number variable (≥ 1) whose soft goal is the mean of
/// `goals` (none when there are none): one chord's in 2D, one sheet's in 3D.
pub(crate) fn goal_var(name: String, goals: impl Iterator<Item = f64>) -> Var {
    let (sum, n) = goals.fold((0.0, 0usize), |(s, n), g| (s + g, n + 1));
    let v = Var::new(name, 1);
    let mean = sum / n.max(1) as f64;
    if n > 0 && mean > 0.0 && mean.is_finite() {
        v.goal(mean)
    } else {
        v
    }
}

/// The rows that make the variables `chords` (one per template edge, in
/// the template's own edge order) external numbers of template `def` with
/// every internal number at least `min`; new variables (named after
/// `block`) go to `vars`. The paper's templates with all numbers ≥ 1 have
/// exact closed-form feasibility conditions on their external numbers
/// (docs/design.md §3.3, §3.4): a much tighter problem than the internal
/// numbers. Shared by 2D networks and the swept templates of 3D ones.
pub(crate) fn template_rows(
    def: &TemplateDef,
    min: u32,
    chords: &[usize],
    vars: &mut Vec<Var>,
    block: &str,
) -> Vec<Row> {
    let n = chords;
    match def.name {
        "pair" if min == 1 => vec![
            // N0 − N2 = N3 − N1 = n2 + n3 >= 2, N1 = n1 + n5 >= 2, N2 = n0 + n4 >= 2
            (
                vec![(n[0], 1), (n[2], -1), (n[3], -1), (n[1], 1)],
                Relation::Eq,
                0,
            ),
            (vec![(n[0], 1), (n[2], -1)], Relation::Ge, 2),
            (vec![(n[1], 1)], Relation::Ge, 2),
            (vec![(n[2], 1)], Relation::Ge, 2),
        ],
        "pair_apart" if min == 1 => {
            let k = vars.len();
            vars.push(Var::new(format!("{block}.half_sum"), 2));
            vec![
                // the sum is even; n2, n1 >= 1; n4 + n5 >= 2; n0 + n3 = N2 >= 2
                (
                    vec![(n[0], 1), (n[1], 1), (n[2], 1), (n[3], 1), (k, -2)],
                    Relation::Eq,
                    0,
                ),
                (
                    vec![(n[0], 1), (n[1], -1), (n[2], -1), (n[3], 1)],
                    Relation::Ge,
                    2,
                ),
                (
                    vec![(n[0], 1), (n[1], 1), (n[2], -1), (n[3], -1)],
                    Relation::Ge,
                    2,
                ),
                (
                    vec![(n[0], -1), (n[1], 1), (n[2], 1), (n[3], 1)],
                    Relation::Ge,
                    4,
                ),
                (vec![(n[2], 1)], Relation::Ge, 2),
            ]
        }
        // any other template: one variable per internal number (at least
        // `min`, or its fixed value), each external number their sum
        _ => {
            let base = vars.len();
            for (i, p) in def.params.iter().enumerate() {
                let fixed = def
                    .fixed
                    .iter()
                    .find(|(j, _)| *j == i)
                    .map(|(_, v)| *v as i64);
                let mut v = Var::new(format!("{block}.{p}"), fixed.unwrap_or(min as i64));
                if let Some(f) = fixed {
                    v = v.max(f);
                }
                vars.push(v);
            }
            (0..def.sides)
                .map(|e| {
                    let mut terms = vec![(n[e], 1)];
                    for &i in def.external[e] {
                        terms.push((base + i, -1));
                    }
                    (terms, Relation::Eq, 0)
                })
                .collect()
        }
    }
}
