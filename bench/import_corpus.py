#!/usr/bin/env python3
"""blk import over every blockMeshDict of the OpenFOAM tutorials, against blockMesh.

Usage:
  bench/import_corpus.py [--blk target/release/blk] [--examples DIR]
                         [--jobs 2] [--out DIR] [--only SUBSTRING]

For every file named blockMeshDict (or blockMeshDict.gz: Debian compresses
large docs) under the examples folder of Debian's `openfoam-examples`:

1. the case (the dict's folder's parent, small files only, .gz unpacked) is
   copied to a scratch folder with the dict as system/blockMeshDict;
2. blockMesh meshes it (timed). A dict blockMesh refuses is "not accepted"
   and leaves the corpus (m4 templates, dicts that need other tools first);
3. `blk import` translates it and `blk run` meshes the script into a
   polyMesh (both timed). A refusal is recorded with its diagnostic code
   and first message line;
4. the two polyMeshes are compared: cells, points (every blk point within
   1e-9 of the extent of a blockMesh point, and the same count), and the
   non-empty patches with their types and face counts.

Prints one line per case and a summary; writes DIR/corpus.json (every case)
and DIR/corpus.md (the table docs/import.md quotes). Status per case:
  equal       same cells, points and patches
  different   meshed by both, but something differs (the field says what)
  refused     blk import or blk run stopped with a diagnostic (the code)
  not-accepted blockMesh itself fails on the dict as it stands
"""
import argparse
import gzip
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests/py"))
import foam_case  # noqa: E402  (the project's OpenFOAM helpers)

EXAMPLES = Path("/usr/share/doc/openfoam-examples/examples")
SMALL = 4 << 20  # files copied into the scratch case


def unpack(src: Path, dest: Path):
    if src.suffix == ".gz":
        dest = dest.with_suffix("")
        with gzip.open(src, "rb") as f:
            dest.write_bytes(f.read())
    else:
        shutil.copyfile(src, dest)


def copy_case(dict_path: Path, scratch: Path) -> Path:
    """The case around a dict: its folder's parent (system/ or constant/polyMesh/)."""
    folder = dict_path.parent
    case = folder.parent
    if folder.name == "polyMesh":
        case = folder.parent.parent
    out = scratch / "case"
    for f in case.rglob("*"):
        if not f.is_file() or f.stat().st_size > SMALL:
            continue
        rel = f.relative_to(case)
        # no old mesh, and the dict goes to system/ below
        if "polyMesh" in rel.parts or f == dict_path:
            continue
        d = out / rel
        d.parent.mkdir(parents=True, exist_ok=True)
        unpack(f, d)
    system = out / "system"
    system.mkdir(parents=True, exist_ok=True)
    unpack(dict_path, system / dict_path.name)
    return out


def timed(cmd, **kw):
    t = time.perf_counter()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, **kw)
    return p, time.perf_counter() - t


def first_diagnostic(text: str):
    code = re.search(r"blk::[a-z0-9-]+", text)
    msg = re.search(r"×\s*(.+)", text)
    return (code.group(0) if code else "?", msg.group(1).strip() if msg else text.strip()[:160])


def nonempty(patches):
    return sorted((k, p["type"], p["faces"]) for k, p in patches.items() if p["faces"] > 0)


def one(dict_path: Path, blk: Path, env, keep: Path | None):
    try:
        return one_case(dict_path, blk, env, keep)
    except (SystemExit, Exception) as e:  # foam_case.fail exits; keep going
        return {"case": str(dict_path.relative_to(EXAMPLES)), "status": "not-accepted",
                "reason": f"OpenFOAM tool failed: {e}"}


def one_case(dict_path: Path, blk: Path, env, keep: Path | None):
    rel = str(dict_path.relative_to(EXAMPLES))
    rec = {"case": rel}
    with tempfile.TemporaryDirectory(prefix="blk-corpus-") as tmp:
        scratch = Path(tmp)
        try:
            case = copy_case(dict_path, scratch)
        except OSError as e:
            rec.update(status="not-accepted", reason=f"copy: {e}")
            return rec
        foam_case.ensure_system(case)
        p, t_bm = timed(["blockMesh", "-case", str(case)], env=env)
        log = p.stdout.decode(errors="replace")
        if p.returncode != 0 or "FOAM FATAL" in log:
            after = log[log.find("FOAM FATAL"):].splitlines()[1:]
            why = next((l.strip() for l in after if l.strip() and not l.lstrip().startswith(("From", "in file"))), "")
            rec.update(status="not-accepted", reason=(why or "blockMesh failed")[:160])
            return rec
        rec["t_blockmesh"] = t_bm
        text = open(case / "system/blockMeshDict", errors="replace").read()
        rec["blocks"] = len(re.findall(r"\bhex\s*\(", foam_case.strip_comments(text)))
        bm = foam_case.check(case, env)
        rec["cells"] = bm["cells"]
        script = scratch / "imported.blk"
        p, t_imp = timed([str(blk), "import", str(case / "system/blockMeshDict"), "-o", str(script)])
        rec["t_import"] = t_imp
        if p.returncode != 0:
            code, msg = first_diagnostic(p.stderr.decode(errors="replace"))
            rec.update(status="refused", stage="import", code=code, reason=msg)
            return rec
        ours = scratch / "blk"
        (ours / "system").mkdir(parents=True)
        for f in (case / "system").iterdir():
            if f.is_file():
                shutil.copyfile(f, ours / "system" / f.name)
        p, t_run = timed([str(blk), "run", str(script), "--out", str(ours)])
        rec["t_run"] = t_run
        if p.returncode != 0:
            code, msg = first_diagnostic(p.stderr.decode(errors="replace"))
            rec.update(status="refused", stage="run", code=code, reason=msg)
            return rec
        mine = foam_case.check(ours, env)
        cmp = foam_case.compare(case, ours)
        diffs = []
        if mine["cells"] != bm["cells"]:
            diffs.append(f"cells {mine['cells']} vs {bm['cells']}")
        # one region, or as many as blockMesh's (an overset mesh and its
        # background are two)
        if mine["regions"] != bm["regions"]:
            diffs.append(f"{mine['regions']} regions vs {bm['regions']}")
        if cmp["points_a"] != cmp["points_b"]:
            diffs.append(f"points {cmp['points_b']} vs {cmp['points_a']}")
        if cmp["max_dev"] > 1e-9:
            diffs.append(f"max point deviation {cmp['max_dev']:.1e}")
        if nonempty(mine["patches"]) != nonempty(bm["patches"]):
            diffs.append("patches differ")
        rec["max_dev"] = cmp["max_dev"]
        rec["status"] = "different" if diffs else "equal"
        if diffs:
            rec["reason"] = "; ".join(diffs)
            if keep:
                dest = keep / rel.replace("/", "__")
                shutil.copytree(scratch, dest, dirs_exist_ok=True)
        return rec


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--blk", default=str(ROOT / "target/release/blk"))
    ap.add_argument("--examples", default=None)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default=str(ROOT / "target/import-corpus"))
    ap.add_argument("--only", default="")
    ap.add_argument("--keep", action="store_true", help="keep the cases that differ under OUT/kept")
    a = ap.parse_args()
    global EXAMPLES
    if a.examples:
        EXAMPLES = Path(a.examples)
    if not EXAMPLES.is_dir():
        foam_case.fail(f"{EXAMPLES} missing: install openfoam-examples (scripts/ci/install-deps.sh)")
    blk = Path(a.blk).resolve()
    env = foam_case.foam_env()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    keep = out / "kept" if a.keep else None
    dicts = sorted(p for p in EXAMPLES.rglob("blockMeshDict*")
                   if p.name in ("blockMeshDict", "blockMeshDict.gz") and a.only in str(p))
    with ThreadPoolExecutor(a.jobs) as pool:
        recs = []
        for rec in pool.map(lambda d: one(d, blk, env, keep), dicts):
            recs.append(rec)
            print(f"{rec['status']:13} {rec['case']}  {rec.get('code', '')} {rec.get('reason', '')}", flush=True)
    (out / "corpus.json").write_text(json.dumps(recs, indent=1))
    accepted = [r for r in recs if r["status"] != "not-accepted"]
    by = {s: [r for r in accepted if r["status"] == s] for s in ("equal", "different", "refused")}
    lines = [f"| dicts | accepted by blockMesh | equal | different | refused |",
             "|---|---|---|---|---|",
             f"| {len(recs)} | {len(accepted)} | {len(by['equal'])} | {len(by['different'])} | {len(by['refused'])} |",
             ""]
    reasons = {}
    for r in by["refused"]:
        reasons.setdefault(r.get("code", "?"), []).append(r)
    lines += ["| refused by | cases | example |", "|---|---|---|"]
    for code, rs in sorted(reasons.items(), key=lambda kv: -len(kv[1])):
        lines.append(f"| `{code}` | {len(rs)} | {rs[0]['case']}: {rs[0]['reason'][:90]} |")
    if by["different"]:
        lines += ["", "| different | reason |", "|---|---|"]
        lines += [f"| {r['case']} | {r['reason']} |" for r in by["different"]]
    eq = by["equal"]
    if eq:
        t_bm = sum(r["t_blockmesh"] for r in eq)
        t_blk = sum(r["t_import"] + r["t_run"] for r in eq)
        cells = sum(r["cells"] for r in eq)
        lines += ["", f"equal cases: {len(eq)}, {cells} cells; blockMesh {t_bm:.2f} s, "
                  f"blk import + run {t_blk:.2f} s (ratio {t_bm / t_blk:.2f}×)"]
    (out / "corpus.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
