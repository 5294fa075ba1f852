//! Interval assignment: integer division numbers for structured multiblock
//! meshes.
//!
//! The caller describes one integer variable per chord (and per internal
//! template number), hard linear constraints tagged with caller ids, and
//! soft goals. [`solve`] returns integer values that minimise the total
//! relative deviation `Σ |x − goal| / goal`, or, when no integer vector
//! satisfies the constraints, an irreducible conflicting subset of the
//! constraints and bounds (by tag / variable index). This module knows
//! nothing about spans or the language: the caller maps tags back.
//!
//! Method: presolve (canonical rows, singleton rows become bounds, fixed
//! variables are substituted, rows split into independent components), then
//! per component a depth-first branch and bound over LP relaxations solved
//! by `microlp` (the maintained fork of `minilp`: sparse revised simplex
//! with warm-started dual simplex for the branching constraints). The
//! relaxation of `|x − g| / g` is its convex hull at the integers, written
//! as pieces of `x` itself (`x = ⌊g⌋ − d + t + u`, see `HullPieces`) so
//! that a goal adds no row; where `x`'s bounds cut into `[⌊g⌋, ⌈g⌉]` it is
//! a variable above three lines instead (`add_deviation`).
//!
//! Tie rule (deterministic): by default the first optimum (within `1e-9`)
//! met by the fixed depth-first search order wins: branch on the most
//! fractional variable (lowest index on equal fractionality), nearer side
//! first, down first at exactly one half, so a goal of 10.5 gives 10. With
//! [`Options::tie_break`] a second branch and bound picks, among vectors
//! within `1e-7` of the optimal deviation, one with the smallest `Σ x`
//! (about 2.5× the time on large components, since the LP is rebuilt).
//! Constraints are sorted into a canonical order before solving, so the
//! answer does not depend on the order in which constraints are given
//! (only on the variable order).
//!
//! Infeasibility: a deletion filter over the members (constraint tags,
//! lower bounds, upper bounds), dropping chunks first and single members
//! last; bounds are tried before constraints, so conflicts prefer to name
//! the caller's constraints. Each feasibility test is the same branch and
//! bound (zero objective) with a node limit; if a test hits the limit the
//! member is kept and the result is flagged `minimal: false`.

use microlp::{ComparisonOp, OptimizationDirection, Variable};
use std::collections::BTreeMap;

/// One integer unknown.
#[derive(Debug, Clone, PartialEq)]
pub struct Var {
    pub name: String,
    /// Hard lower bound (e.g. 1 for a division number, 0 for a template
    /// number that may vanish).
    pub min: i64,
    /// Hard upper bound, if any.
    pub max: Option<i64>,
    /// Soft target count (must be > 0); its deviation weighs `1/goal`.
    pub goal: Option<f64>,
}

impl Var {
    pub fn new(name: impl Into<String>, min: i64) -> Self {
        Var {
            name: name.into(),
            min,
            max: None,
            goal: None,
        }
    }
    pub fn goal(mut self, goal: f64) -> Self {
        self.goal = Some(goal);
        self
    }
    pub fn max(mut self, max: i64) -> Self {
        self.max = Some(max);
        self
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Relation {
    Eq,
    Le,
    Ge,
}

/// `Σ c_i x_i (relation) rhs`. Several constraints may share a tag; a
/// conflict names the tag and stands for all of them.
#[derive(Debug, Clone, PartialEq)]
pub struct Constraint {
    pub tag: usize,
    pub terms: Vec<(usize, i64)>,
    pub relation: Relation,
    pub rhs: i64,
}

#[derive(Debug, Clone, PartialEq, Default)]
pub struct Problem {
    pub vars: Vec<Var>,
    pub constraints: Vec<Constraint>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    pub values: Vec<i64>,
    /// `Σ |x − goal| / goal`, computed from the integer values.
    pub objective: f64,
    /// LP relaxations solved (all components, both phases).
    pub nodes_explored: usize,
    /// The proven relative gap: the optimum is at least
    /// `objective × (1 − gap)` (0 when proven optimal).
    pub gap: f64,
}

/// A member of a conflict set.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Conflict {
    /// All constraints with this tag.
    Constraint(usize),
    /// `x_var ≥ vars[var].min`.
    Min(usize),
    /// `x_var ≤ vars[var].max`.
    Max(usize),
}

#[derive(Debug, Clone, PartialEq)]
pub enum SolveError {
    /// No integer vector satisfies the constraints. `conflict` is itself
    /// infeasible; if `minimal`, removing any one member makes the rest
    /// feasible (otherwise a feasibility test hit the node limit).
    Infeasible {
        conflict: Vec<Conflict>,
        minimal: bool,
    },
    /// The branch and bound hit its node limit before proving optimality
    /// (or infeasibility).
    TooLarge { nodes_explored: usize, limit: usize },
}

impl std::fmt::Display for SolveError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SolveError::Infeasible { conflict, .. } => {
                write!(
                    f,
                    "no integer division numbers satisfy {} constraints",
                    conflict.len()
                )
            }
            SolveError::TooLarge { limit, .. } => {
                write!(f, "interval assignment needs more than {limit} LP solves")
            }
        }
    }
}

impl std::error::Error for SolveError {}

#[derive(Debug, Clone, Copy)]
pub struct Options {
    /// LP solves per branch and bound (per component and phase).
    pub node_limit: usize,
    /// Do the second phase (smallest `Σ x` among optimal vectors).
    /// Off by default.
    pub tie_break: bool,
    /// Relative optimality gap: the search stops proving once no open
    /// branch can beat the best vector found by more than `gap` of its
    /// deviation, so the result is within `gap` of the optimum (the gap
    /// actually proven is [`Solution::gap`]). 0 (the default) proves
    /// optimality.
    pub gap: f64,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            node_limit: 20_000,
            tie_break: false,
            gap: 0.0,
        }
    }
}

/// Solve with [`Options::default`].
pub fn solve(p: &Problem) -> Result<Solution, SolveError> {
    solve_with(p, &Options::default())
}

pub fn solve_with(p: &Problem, opts: &Options) -> Result<Solution, SolveError> {
    let bounds: Vec<(Option<i64>, Option<i64>)> =
        p.vars.iter().map(|v| (Some(v.min), v.max)).collect();
    let rows: Vec<&Constraint> = p.constraints.iter().collect();
    match run(p, &bounds, &rows, Mode::Optimize(*opts), opts.node_limit) {
        Outcome::Solved(values, nodes, lower) => {
            let objective = objective(p, &values);
            let gap = if objective > 1e-12 {
                ((objective - lower) / objective).max(0.0)
            } else {
                0.0
            };
            Ok(Solution {
                objective,
                values,
                nodes_explored: nodes,
                gap: if gap < 1e-9 { 0.0 } else { gap },
            })
        }
        Outcome::Limit(nodes) => Err(SolveError::TooLarge {
            nodes_explored: nodes,
            limit: opts.node_limit,
        }),
        Outcome::Infeasible => {
            let (conflict, minimal) = conflict_set(p, opts.node_limit);
            Err(SolveError::Infeasible { conflict, minimal })
        }
    }
}

/// `Σ |x − goal| / goal` of a full vector.
pub fn objective(p: &Problem, values: &[i64]) -> f64 {
    p.vars
        .iter()
        .zip(values)
        .filter_map(|(v, &x)| v.goal.map(|g| (x as f64 - g).abs() / g))
        .sum()
}

/// Does `values` satisfy every constraint and bound of `p`?
pub fn is_feasible(p: &Problem, values: &[i64]) -> bool {
    values.len() == p.vars.len()
        && p.vars
            .iter()
            .zip(values)
            .all(|(v, &x)| x >= v.min && v.max.is_none_or(|m| x <= m))
        && p.constraints.iter().all(|c| {
            let lhs: i64 = c.terms.iter().map(|&(i, a)| a * values[i]).sum();
            match c.relation {
                Relation::Eq => lhs == c.rhs,
                Relation::Le => lhs <= c.rhs,
                Relation::Ge => lhs >= c.rhs,
            }
        })
}

// ---------------------------------------------------------------------------

#[derive(Clone, Copy)]
enum Mode {
    Optimize(Options),
    Feasible,
}

enum Outcome {
    /// Values, nodes, a proven lower bound of the deviation.
    Solved(Vec<i64>, usize, f64),
    Infeasible,
    Limit(usize),
}

/// A canonical row: merged, sorted terms without zeros.
#[derive(Clone, PartialEq, Eq, PartialOrd, Ord)]
struct Row {
    terms: Vec<(usize, i64)>,
    rel: Relation,
    rhs: i64,
}

fn canonical(c: &Constraint) -> Row {
    let mut m: BTreeMap<usize, i64> = BTreeMap::new();
    for &(i, a) in &c.terms {
        *m.entry(i).or_insert(0) += a;
    }
    Row {
        terms: m.into_iter().filter(|&(_, a)| a != 0).collect(),
        rel: c.relation,
        rhs: c.rhs,
    }
}

fn div_floor(a: i64, b: i64) -> i64 {
    let q = a / b;
    if (a % b != 0) && ((a < 0) != (b < 0)) {
        q - 1
    } else {
        q
    }
}

fn div_ceil(a: i64, b: i64) -> i64 {
    -div_floor(-a, b)
}

/// Presolve, split into components, solve each.
fn run(
    p: &Problem,
    bounds: &[(Option<i64>, Option<i64>)],
    constraints: &[&Constraint],
    mode: Mode,
    node_limit: usize,
) -> Outcome {
    let n = p.vars.len();
    for c in constraints {
        for &(i, _) in &c.terms {
            assert!(i < n, "constraint {} names variable {i} of {n}", c.tag);
        }
    }
    let mut rows: Vec<Row> = constraints.iter().map(|c| canonical(c)).collect();
    rows.sort();
    rows.dedup();
    let mut lo: Vec<Option<i64>> = bounds.iter().map(|b| b.0).collect();
    let mut hi: Vec<Option<i64>> = bounds.iter().map(|b| b.1).collect();
    let Some(live) = presolve(&rows, &mut lo, &mut hi) else {
        return Outcome::Infeasible;
    };
    let is_fixed: Vec<Option<i64>> = (0..n).map(|i| fixed(&lo, &hi, i)).collect();
    let (comp_vars, comp_rows) = components(&rows, &live, &is_fixed);
    let mut values: Vec<i64> = is_fixed.iter().map(|v| v.unwrap_or(0)).collect();
    let mut nodes = 0;
    let mut lower = 0.0;
    for (root, vars) in &comp_vars {
        let sub = Sub {
            vars,
            rows: comp_rows.get(root).map_or(&[][..], |v| &v[..]),
            all_rows: &rows,
            fixed: &is_fixed,
            lo: &lo,
            hi: &hi,
            goals: &p.vars,
        };
        match sub.solve(mode, node_limit) {
            Outcome::Solved(v, k, l) => {
                nodes += k;
                lower += l;
                for (&i, x) in vars.iter().zip(v) {
                    values[i] = x;
                }
            }
            Outcome::Infeasible => return Outcome::Infeasible,
            Outcome::Limit(k) => return Outcome::Limit(nodes + k),
        }
    }
    Outcome::Solved(values, nodes, lower)
}

/// The value of variable `i` if its bounds pin it.
fn fixed(lo: &[Option<i64>], hi: &[Option<i64>], i: usize) -> Option<i64> {
    match (lo[i], hi[i]) {
        (Some(a), Some(b)) if a == b => Some(a),
        _ => None,
    }
}

/// Singleton rows become bounds, until nothing changes; rows left with no
/// free variable are checked. The rows still live, or `None` if a row or a
/// bound pair cannot hold.
fn presolve(rows: &[Row], lo: &mut [Option<i64>], hi: &mut [Option<i64>]) -> Option<Vec<bool>> {
    let mut live = vec![true; rows.len()];
    loop {
        let mut changed = false;
        for (r, row) in rows.iter().enumerate() {
            if !live[r] {
                continue;
            }
            let mut rhs = row.rhs;
            let mut free = Vec::new();
            for &(i, a) in &row.terms {
                match fixed(lo, hi, i) {
                    Some(v) => rhs -= a * v,
                    None => free.push((i, a)),
                }
            }
            match free.len() {
                0 => {
                    let ok = match row.rel {
                        Relation::Eq => rhs == 0,
                        Relation::Le => 0 <= rhs,
                        Relation::Ge => 0 >= rhs,
                    };
                    if !ok {
                        return None;
                    }
                    live[r] = false;
                }
                1 => {
                    let (i, a) = free[0];
                    tighten(i, a, row.rel, rhs, lo, hi)?;
                    live[r] = false;
                    changed = true;
                }
                _ => {}
            }
        }
        if !changed {
            return Some(live);
        }
    }
}

/// `a x (rel) rhs` as bounds on x; `None` if they cross.
fn tighten(
    i: usize,
    a: i64,
    rel: Relation,
    rhs: i64,
    lo: &mut [Option<i64>],
    hi: &mut [Option<i64>],
) -> Option<()> {
    let (up, down) = match (rel, a > 0) {
        (Relation::Eq, _) => {
            if rhs % a != 0 {
                return None;
            }
            (Some(rhs / a), Some(rhs / a))
        }
        (Relation::Le, true) | (Relation::Ge, false) => (Some(div_floor(rhs, a)), None),
        (Relation::Le, false) | (Relation::Ge, true) => (None, Some(div_ceil(rhs, a))),
    };
    if let Some(u) = up {
        hi[i] = Some(hi[i].map_or(u, |h| h.min(u)));
    }
    if let Some(d) = down {
        lo[i] = Some(lo[i].map_or(d, |l| l.max(d)));
    }
    match (lo[i], hi[i]) {
        (Some(l), Some(h)) if l > h => None,
        _ => Some(()),
    }
}

/// Variables and rows keyed by component: the free variables linked by
/// live rows (roots are the smallest member, so the order is fixed).
type Components = (BTreeMap<usize, Vec<usize>>, BTreeMap<usize, Vec<usize>>);

fn components(rows: &[Row], live: &[bool], is_fixed: &[Option<i64>]) -> Components {
    let mut parent = crate::union_find::UnionFind::new(is_fixed.len());
    for (r, row) in rows.iter().enumerate() {
        if !live[r] {
            continue;
        }
        let mut first = None;
        for &(i, _) in &row.terms {
            if is_fixed[i].is_some() {
                continue;
            }
            match first {
                None => first = Some(i),
                Some(f) => parent.union(f, i),
            }
        }
    }
    let mut comp_vars: BTreeMap<usize, Vec<usize>> = BTreeMap::new();
    for (i, f) in is_fixed.iter().enumerate() {
        if f.is_none() {
            let root = parent.find(i);
            comp_vars.entry(root).or_default().push(i);
        }
    }
    let mut comp_rows: BTreeMap<usize, Vec<usize>> = BTreeMap::new();
    for (r, row) in rows.iter().enumerate() {
        if live[r] {
            let i = row
                .terms
                .iter()
                .find(|t| is_fixed[t.0].is_none())
                .expect("live rows have two free variables")
                .0;
            let root = parent.find(i);
            comp_rows.entry(root).or_default().push(r);
        }
    }
    (comp_vars, comp_rows)
}

/// One independent component after presolve.
struct Sub<'a> {
    vars: &'a [usize],
    rows: &'a [usize],
    all_rows: &'a [Row],
    fixed: &'a [Option<i64>],
    lo: &'a [Option<i64>],
    hi: &'a [Option<i64>],
    goals: &'a [Var],
}

impl Sub<'_> {
    fn solve(&self, mode: Mode, node_limit: usize) -> Outcome {
        let with_goals = matches!(mode, Mode::Optimize(_));
        let (lp, xs, devs) = self.build(with_goals, None);
        let gap = match mode {
            Mode::Optimize(o) => o.gap,
            _ => 0.0,
        };
        let (best, nodes, lower) = match branch_and_bound(&lp, &xs, node_limit, !with_goals, gap) {
            Bb::Found(v, k, lower) => (v, k, lower),
            Bb::Infeasible(_) => return Outcome::Infeasible,
            Bb::Limit(k) => return Outcome::Limit(k),
        };
        let Mode::Optimize(opts) = mode else {
            return Outcome::Solved(best, nodes, lower);
        };
        if !opts.tie_break || !devs {
            return Outcome::Solved(best, nodes, lower);
        }
        // Phase 2: smallest Σ x among (near-)optimal vectors.
        let dev: f64 = self.deviation(&best);
        let (lp2, xs2, _) = self.build(true, Some(dev + 1e-7));
        match branch_and_bound(&lp2, &xs2, node_limit, false, 0.0) {
            Bb::Found(v, k, _) => {
                // Guard against LP tolerances: keep phase 1 unless phase 2 is
                // really as good.
                if self.deviation(&v) <= dev + 1e-7 {
                    Outcome::Solved(v, nodes + k, lower)
                } else {
                    Outcome::Solved(best, nodes + k, lower)
                }
            }
            Bb::Infeasible(k) | Bb::Limit(k) => Outcome::Solved(best, nodes + k, lower),
        }
    }

    fn deviation(&self, x: &[i64]) -> f64 {
        self.vars
            .iter()
            .zip(x)
            .filter_map(|(&i, &v)| self.goals[i].goal.map(|g| (v as f64 - g).abs() / g))
            .sum()
    }

    /// The LP relaxation. Phase 1 (`cap == None`): minimise the deviation.
    /// Phase 2: deviation ≤ cap, minimise Σ x. Returns the LP, each
    /// variable's form in it and whether any goal is costed.
    fn build(&self, with_goals: bool, cap: Option<f64>) -> (Lp, Vec<XForm>, bool) {
        let mut lp = microlp::Problem::new(OptimizationDirection::Minimize);
        let mut local = BTreeMap::new();
        let x_cost = if cap.is_some() { 1.0 } else { 0.0 };
        // phase 1: the deviation's constants; phase 2: Σ x's constants
        let mut offset = 0.0;
        // the deviation as terms (phase 2 caps it) and its constant part
        let mut deviation: Vec<(Variable, f64)> = Vec::new();
        let mut deviation_base = 0.0;
        // Each goal's slacks right after its variable (this order made
        // minilp's root solve about 3× faster than all slacks last).
        let mut xs = Vec::with_capacity(self.vars.len());
        let mut any_goal = false;
        for (k, &i) in self.vars.iter().enumerate() {
            local.insert(i, k);
            let goal = self.goals[i].goal.filter(|_| with_goals);
            if let Some(g) = goal {
                assert!(g > 0.0, "goal of {} must be positive", self.goals[i].name);
                any_goal = true;
                if let Some(h) = hull_pieces(g, self.lo[i], self.hi[i]) {
                    // x = ⌊g⌋ − d + t + u: no row of its own
                    let costed = cap.is_none();
                    let mut terms = Vec::with_capacity(3);
                    for (sign, dev_cost, max) in h.pieces {
                        let obj = if costed { dev_cost } else { sign * x_cost };
                        terms.push((lp.add_var(obj, (0.0, max)), sign));
                        deviation.push((terms[terms.len() - 1].0, dev_cost));
                    }
                    offset += if costed {
                        h.base_deviation
                    } else {
                        x_cost * h.base
                    };
                    deviation_base += h.base_deviation;
                    xs.push(XForm {
                        base: h.base,
                        terms,
                    });
                    continue;
                }
            }
            let l = self.lo[i].map_or(f64::NEG_INFINITY, |v| v as f64);
            let h = self.hi[i].map_or(f64::INFINITY, |v| v as f64);
            let x = lp.add_var(x_cost, (l, h));
            if let Some(g) = goal {
                let z = add_deviation(&mut lp, x, g, cap.is_none());
                deviation.push((z, 1.0));
            }
            xs.push(XForm {
                base: 0.0,
                terms: vec![(x, 1.0)],
            });
        }
        if let Some(cap) = cap {
            lp.add_constraint(&deviation[..], ComparisonOp::Le, cap - deviation_base);
        }
        for &r in self.rows {
            let row = &self.all_rows[r];
            let mut rhs = row.rhs as f64;
            let mut expr = Vec::new();
            for &(i, a) in &row.terms {
                match self.fixed[i] {
                    Some(v) => rhs -= (a * v) as f64,
                    None => {
                        let x = &xs[local[&i]];
                        rhs -= a as f64 * x.base;
                        expr.extend(x.terms.iter().map(|&(v, c)| (v, c * a as f64)));
                    }
                }
            }
            let op = match row.rel {
                Relation::Eq => ComparisonOp::Eq,
                Relation::Le => ComparisonOp::Le,
                Relation::Ge => ComparisonOp::Ge,
            };
            lp.add_constraint(&expr[..], op, rhs);
        }
        (Lp { lp, offset }, xs, any_goal)
    }
}

/// An LP and the constant its objective leaves out.
struct Lp {
    lp: microlp::Problem,
    offset: f64,
}

/// A variable of the problem in the LP: `base + Σ c·v`.
struct XForm {
    base: f64,
    terms: Vec<(Variable, f64)>,
}

impl XForm {
    fn value(&self, s: &microlp::Solution) -> f64 {
        self.base
            + self
                .terms
                .iter()
                .map(|&(v, c)| c * s.var_value(v))
                .sum::<f64>()
    }
}

/// The deviation `|x − g| / g` as pieces of `x` itself: `x = b − d + t + u`
/// with `b = ⌊g⌋`, `d ≥ 0` costing `1/g` a unit (below `b`), `0 ≤ t ≤ 1` the
/// chord to `⌈g⌉` (its slope), `u ≥ 0` costing `1/g` above `⌈g⌉`; the costs
/// rise piece by piece, so an LP fills them in order and its value at every
/// `x` is the convex hull of the deviation at the integers (the same
/// relaxation as [`add_deviation`], without a row or an extra variable:
/// about four times fewer rows). `None` when `x`'s bounds cut into
/// `[⌊g⌋, ⌈g⌉]` (the rows of [`add_deviation`] are used then).
struct HullPieces {
    base: f64,
    base_deviation: f64,
    /// (sign in x, deviation per unit, upper bound) of d, t, u.
    pieces: Vec<(f64, f64, f64)>,
}

fn hull_pieces(g: f64, lo: Option<i64>, hi: Option<i64>) -> Option<HullPieces> {
    let b = g.floor();
    let integer = b == g;
    let top = if integer { b } else { b + 1.0 };
    if lo.is_some_and(|l| l as f64 > b) || hi.is_some_and(|h| (h as f64) < top) {
        return None;
    }
    let below = lo.map_or(f64::INFINITY, |l| b - l as f64);
    let above = hi.map_or(f64::INFINITY, |h| h as f64 - top);
    let base_deviation = (g - b) / g;
    let mut pieces = vec![(-1.0, 1.0 / g, below)];
    if !integer {
        pieces.push((1.0, (top - g) / g - base_deviation, 1.0));
    }
    pieces.push((1.0, 1.0 / g, above));
    Some(HullPieces {
        base: b,
        base_deviation,
        pieces,
    })
}

/// The deviation `|x − g| / g` of an integer `x` as an LP variable `z`:
/// `z` above the convex hull of the deviation at the integers — the lines
/// through the deviation at ⌊g⌋ and ⌈g⌉ and the two slopes ±1/g beyond
/// them. At every integer the hull is the deviation itself, so integer
/// optima are unchanged; between ⌊g⌋ and ⌈g⌉ it is the rounding cost
/// (|x − g| alone is 0 at x = g), so the relaxation already pays for
/// rounding and the branch and bound has far less to prove.
/// `costed`: phase 1 minimises Σ z; phase 2 caps it instead.
fn add_deviation(lp: &mut microlp::Problem, x: Variable, g: f64, costed: bool) -> Variable {
    let z = lp.add_var(if costed { 1.0 } else { 0.0 }, (0.0, f64::INFINITY));
    // z ≥ (g − x)/g and z ≥ (x − g)/g
    lp.add_constraint([(z, 1.0), (x, 1.0 / g)], ComparisonOp::Ge, 1.0);
    lp.add_constraint([(z, 1.0), (x, -1.0 / g)], ComparisonOp::Ge, -1.0);
    let lo = g.floor();
    if lo < g {
        // the chord between (⌊g⌋, (g − ⌊g⌋)/g) and (⌊g⌋ + 1, (⌊g⌋ + 1 − g)/g)
        let (e0, e1) = ((g - lo) / g, (lo + 1.0 - g) / g);
        let slope = e1 - e0;
        lp.add_constraint([(z, 1.0), (x, -slope)], ComparisonOp::Ge, e0 - slope * lo);
    }
    z
}

enum Bb {
    /// Values, nodes, a proven lower bound of the objective.
    Found(Vec<i64>, usize, f64),
    Infeasible(usize),
    Limit(usize),
}

const INT_TOL: f64 = 1e-6;
/// Node limit of one feasibility test in the deletion filter.
const IIS_NODE_LIMIT: usize = 2_000;

/// Depth-first branch and bound. Branches on the most fractional variable
/// (lowest index on ties), nearer side first. `first` stops at the first
/// integer vector (feasibility test). A node whose bound is within `gap`
/// (relative) of the best vector is not explored; the least such bound
/// is the proven lower bound returned with the result.
fn branch_and_bound(lp: &Lp, xs: &[XForm], limit: usize, first: bool, gap: f64) -> Bb {
    let mut nodes = 1;
    // No time or node limit is set, so every outcome that is not an error
    // holds a solution; any error (infeasible, unbounded) ends the branch.
    let root = match lp.lp.solve().map(microlp::SolveOutcome::into_solution) {
        Ok(Ok(s)) => s,
        _ => return Bb::Infeasible(nodes),
    };
    let mut best: Option<(Vec<i64>, f64)> = None;
    let mut pruned_bound = f64::INFINITY;
    let mut stack = vec![root];
    while let Some(sol) = stack.pop() {
        let obj = sol.objective() + lp.offset;
        if let Some((_, b)) = &best {
            if obj >= b - 1e-9 {
                continue;
            }
            // could still win, but by less than the gap: not worth proving
            if obj >= b - gap * b {
                pruned_bound = pruned_bound.min(obj);
                continue;
            }
        }
        let mut pick: Option<(usize, f64, f64)> = None; // (k, value, fractionality)
        for (k, x) in xs.iter().enumerate() {
            let v = x.value(&sol);
            let f = (v - v.round()).abs();
            if f > INT_TOL && pick.is_none_or(|p| f > p.2 + 1e-12) {
                pick = Some((k, v, f));
            }
        }
        let Some((k, v, _)) = pick else {
            let vals: Vec<i64> = xs.iter().map(|x| x.value(&sol).round() as i64).collect();
            best = Some((vals, obj));
            if first {
                break;
            }
            continue;
        };
        if nodes >= limit {
            return Bb::Limit(nodes);
        }
        let (fl, ce) = (v.floor(), v.ceil());
        let down_first = v - fl <= 0.5;
        let branch = |s: microlp::Solution, down: bool| {
            let x = &xs[k];
            let child = if down {
                s.add_constraint(&x.terms[..], ComparisonOp::Le, fl - x.base)
            } else {
                s.add_constraint(&x.terms[..], ComparisonOp::Ge, ce - x.base)
            };
            child.map(microlp::SolveOutcome::into_solution)
        };
        // pushed in this order: the preferred side is popped first; the
        // second child takes the node's own solver state (no copy)
        nodes += 2;
        let later = branch(sol.clone(), !down_first);
        let sooner = branch(sol, down_first);
        for child in [later, sooner] {
            if let Ok(Ok(c)) = child {
                stack.push(c);
            }
        }
    }
    match best {
        Some((v, b)) => Bb::Found(v, nodes, b.min(pruned_bound)),
        None => Bb::Infeasible(nodes),
    }
}

/// Deletion filter: an irreducible infeasible subset of the members.
fn conflict_set(p: &Problem, limit: usize) -> (Vec<Conflict>, bool) {
    // Constraints are tried first: dropping bounds early would leave
    // unbounded variables, where branch and bound cannot prove integer
    // infeasibility.
    let mut tags: Vec<usize> = p.constraints.iter().map(|c| c.tag).collect();
    tags.sort_unstable();
    tags.dedup();
    let mut members: Vec<Conflict> = tags.into_iter().map(Conflict::Constraint).collect();
    for (i, v) in p.vars.iter().enumerate() {
        if v.max.is_some() {
            members.push(Conflict::Max(i));
        }
    }
    members.extend((0..p.vars.len()).map(Conflict::Min));

    let mut minimal = true;
    // Is the problem restricted to `keep` feasible? None: node limit.
    let feasible = |keep: &[Conflict]| -> Option<bool> {
        let mut bounds = vec![(None, None); p.vars.len()];
        let mut tags = Vec::new();
        for m in keep {
            // (`keep` lists tags in ascending order)
            match *m {
                Conflict::Min(i) => bounds[i].0 = Some(p.vars[i].min),
                Conflict::Max(i) => bounds[i].1 = p.vars[i].max,
                Conflict::Constraint(t) => tags.push(t),
            }
        }
        let rows: Vec<&Constraint> = p
            .constraints
            .iter()
            .filter(|c| tags.binary_search(&c.tag).is_ok())
            .collect();
        match run(p, &bounds, &rows, Mode::Feasible, limit.min(IIS_NODE_LIMIT)) {
            Outcome::Solved(..) => Some(true),
            Outcome::Infeasible => Some(false),
            Outcome::Limit(_) => None,
        }
    };

    let mut keep = members;
    let mut idx = 0;
    let mut chunk = (keep.len() / 2).max(1);
    while idx < keep.len() {
        let end = (idx + chunk).min(keep.len());
        let trial: Vec<Conflict> = keep[..idx].iter().chain(&keep[end..]).copied().collect();
        match feasible(&trial) {
            Some(false) => keep = trial,
            r => {
                if chunk > 1 {
                    chunk = (chunk / 2).max(1);
                } else {
                    if r.is_none() {
                        minimal = false;
                    }
                    idx += 1;
                    chunk = ((keep.len() - idx) / 4).max(1);
                }
            }
        }
    }
    keep.sort();
    (keep, minimal)
}
