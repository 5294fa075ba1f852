//! Every diagnostic code the program can emit has a bad-input fixture:
//! each `"blk::…"` string literal in `src/` must appear in a snapshot under
//! `scripts/errors/` (`*.blk.snap`) or, for `blk import`'s codes, in a
//! snapshot under `tests/data/import/errors/` (`*.blockMeshDict.snap`,
//! checked by tests/import.rs), unless it is listed in `UNREACHABLE` with
//! the reason no script can produce it.

mod common;

use std::collections::BTreeSet;
use std::path::PathBuf;

/// Codes that no script can trigger, with the reason (and the test under
/// `tests/` that exercises the underlying error, where there is one).
const UNREACHABLE: &[(&str, &str)] = &[
    (
        "blk::mesh-file",
        "the page's diagnostic of a mesh file `blk view` cannot read (src/serve/mod.rs): no \
         script gives it; tests/serve.rs rewrites a viewed file with a bad version and checks \
         the code, and tests/view.rs the reader's messages",
    ),
    (
        "blk::exact",
        "the exact fine-level solve (SSOR-PCG on the topological smoothing matrix, SPD with \
         diagonal >= 1) converges far within its 100,000 iterations for any mesh under the \
         element cap, coordinates are finite and every node lies in a cell; the underlying \
         ExactError (UnusedNode) is exercised on a hand-made mesh in tests/exact_mode.rs",
    ),
    (
        "blk::extrusion",
        "an extrusion whose 2D source built under `blk check` (blocking only) but fails when \
         its mesh is needed (a member like `E.nodes`); fixtures run with `blk run`, which \
         builds the mesh at once and reports the 2D block's own code",
    ),
    (
        "blk::interval-too-large",
        "reached only when the interval assignment's branch and bound runs out of its 400,000 \
         LP solves; with the deviation's convex hull as the relaxation and the 1% gap \
         (src/intervals.rs, network::ASSIGNMENT_GAP) no network we know of gets there: a \
         size-driven 20 x 20 grid with transitions needs 76 (tests/network.rs)",
    ),
    (
        "blk::template",
        "template::instantiate's CurveDivisions cannot happen (the curves are made from the \
         same external numbers) and Empty (every sub-block vanished) is preceded by \
         blk::zero-divisions; not reached by a sweep of every template with n in 0..3; \
         no test exercises it",
    ),
    (
        "blk::topology",
        "internal consistency of template data and of user blockings (repeated corners, an \
         edge with two division numbers and curve spans are refused earlier with their own \
         codes); not reached by a sweep of every template with n in 0..3; no test exercises it",
    ),
];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn is_code_char(c: char) -> bool {
    c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-'
}

/// The codes `blk::NAME` in `text`; with `quoted`, only those written as a
/// whole string literal `"blk::NAME"`.
fn codes_in(text: &str, quoted: bool, out: &mut BTreeSet<String>) {
    let pat = if quoted { "\"blk::" } else { "blk::" };
    let mut rest = text;
    while let Some(i) = rest.find(pat) {
        let after = &rest[i + pat.len()..];
        let len = after
            .find(|c: char| !is_code_char(c))
            .unwrap_or(after.len());
        let name = &after[..len];
        let closed = !quoted || after[len..].starts_with('"');
        if !name.is_empty() && closed {
            out.insert(format!("blk::{name}"));
        }
        rest = &after[len..];
    }
}

fn source_codes() -> BTreeSet<String> {
    let paths = common::files_under(&root().join("src"));
    let mut codes = BTreeSet::new();
    for p in paths
        .iter()
        .filter(|p| p.extension().is_some_and(|e| e == "rs"))
    {
        let text = std::fs::read_to_string(p)
            .unwrap_or_else(|e| panic!("cannot read {}: {e}", p.display()));
        codes_in(&text, true, &mut codes);
    }
    codes
}

fn fixture_codes() -> BTreeSet<String> {
    let mut paths = common::files_under(&root().join("scripts/errors"));
    paths.extend(common::files_under(
        &root().join("tests/data/import/errors"),
    ));
    let mut codes = BTreeSet::new();
    for p in paths
        .iter()
        .filter(|p| p.extension().is_some_and(|e| e == "snap"))
    {
        let text = std::fs::read_to_string(p)
            .unwrap_or_else(|e| panic!("cannot read {}: {e}", p.display()));
        codes_in(&text, false, &mut codes);
    }
    codes
}

#[test]
fn every_diagnostic_code_has_an_error_fixture() {
    let source = source_codes();
    let covered = fixture_codes();
    assert!(
        source.len() > 50,
        "found only {} codes in src/: is the scan broken?",
        source.len()
    );
    let unreachable: BTreeSet<&str> = UNREACHABLE.iter().map(|(c, _)| *c).collect();
    assert_eq!(
        unreachable.len(),
        UNREACHABLE.len(),
        "a code is listed twice in UNREACHABLE"
    );

    let missing: Vec<&String> = source
        .iter()
        .filter(|c| !covered.contains(*c) && !unreachable.contains(c.as_str()))
        .collect();
    assert!(
        missing.is_empty(),
        "diagnostic codes in src/ without a fixture under scripts/errors/ \
         (add a failing .blk there and run `blk test --update scripts/errors/`, or list the \
         code in UNREACHABLE \
         with the reason): {missing:?}"
    );

    // the exceptions stay honest: each is a code of the program that no
    // fixture reaches
    for (code, reason) in UNREACHABLE {
        assert!(!reason.trim().is_empty(), "{code}: give a reason");
        assert!(
            source.contains(*code),
            "{code} is listed in UNREACHABLE but no longer appears in src/: remove it"
        );
        assert!(
            !covered.contains(*code),
            "{code} is listed in UNREACHABLE but a fixture under scripts/errors/ produces it: \
             remove it from the list"
        );
    }
}
