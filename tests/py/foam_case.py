#!/usr/bin/env python3
"""Run OpenFOAM (Debian's v1912) on a case blk wrote, and print one JSON line.

Usage:
  foam_case.py check CASE_DIR
      checkMesh on CASE_DIR/constant/polyMesh. Prints
      {"points","cells","faces","internal_faces","regions","mesh_ok",
       "failed_checks","errors","patches":{name:{"type","faces"}},
       "coincident_points"} (pairs of points within 1e-9 of the extent:
      a crack checkMesh does not report when the cells meet elsewhere)
      (patches from constant/polyMesh/boundary; errors = checkMesh's "***"
      lines). Exit 0 even when the mesh is not OK: the caller asserts.
      Note checkMesh says "Mesh OK." for a mesh of several regions too.
  foam_case.py blockmesh CASE_DIR
      blockMesh on CASE_DIR/system/blockMeshDict, then the same as `check`,
      plus "points_file": the entry count of constant/polyMesh/points.
  foam_case.py laplace CASE_DIR --hot PATCH --cold PATCH --axis x|y|z
                       --lo LO --hi HI [--max-steps N]
      Solves the steady Laplace equation with laplacianFoam: T = 1 on --hot,
      T = 0 on --cold, zeroGradient elsewhere (constraint patches such as
      empty/symmetryPlane/wedge/cyclic keep their own type, as OpenFOAM
      requires). Compares the cell-centre values with the exact solution
      T = (HI - c)/(HI - LO), c the --axis coordinate of the cell centre.
      Prints {"max_error","l2_error","cells","residual","converged","steps"}.
      l2_error is the RMS over cells (not volume-weighted); residual is the
      initial residual of the last laplacianFoam step.
      Overwrites 0/T, constant/transportProperties and system/{controlDict,
      fvSchemes,fvSolution} in CASE_DIR.
  foam_case.py potential CASE_DIR --inlet PATCH --outlets A,B,…
      Potential flow with potentialFoam: unit speed along the inward normal
      of --inlet (surfaceNormalFixedValue), p = 0 on every outlet, slip
      walls elsewhere.
      Prints {"converged","cells","inflow","outflow":{patch: flux},
      "imbalance"} (fluxes from the written phi; imbalance = |in - out|/in).
      Overwrites 0/U, 0/p, 0/phi and system/{controlDict,fvSchemes,fvSolution}.
  foam_case.py simple CASE_DIR --tutorial DIR [--steps N]
      simpleFoam for N iterations (default 50) on CASE_DIR's mesh with the
      tutorial's 0/, constant/ (all but polyMesh) and system/ (Debian's .gz
      files decompressed; endTime N, one write at the end; function objects
      removed). The patch names must be the tutorial's. Prints
      {"completed","steps","residuals":{field: initial residual of the last
      step},"continuity":{"local","global"} of the last step,
      "bounded_last":whether the last step bounded k or epsilon,"cells"}.
  foam_case.py compare CASE_A CASE_B [--skip AXIS LO HI]…
      Distance of every point of CASE_B's polyMesh to the nearest point of
      CASE_A's (e.g. blk's own polyMesh against blockMesh's), relative to
      CASE_A's extent: {"points_a","points_b","max_dev","matched_1e-9"}.
      --skip AXIS LO HI: leave out CASE_B's points with LO < coordinate < HI
      (a refined part; what remains must be unchanged). Given several
      times, the points inside all the slabs at once (a box) are left out.

Every OpenFOAM call logs to CASE_DIR/log.<tool>. Exit 1 (message on stderr,
no traceback) when a tool cannot run or its output cannot be read.
If WM_PROJECT_DIR is not set, scripts/ci/openfoam-env.sh is sourced for it.
"""
import argparse
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np

ENV_SCRIPT = Path(__file__).resolve().parents[2] / "scripts/ci/openfoam-env.sh"
# Patch types whose field patch type must equal the mesh patch type.
CONSTRAINT_TYPES = {"empty", "symmetryPlane", "symmetry", "wedge", "cyclic",
                    "cyclicAMI", "cyclicSlip", "processor", "processorCyclic"}
FLOAT = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|[-+]?(?:nan|inf)"


def fail(msg):
    print(f"foam_case: FAIL: {msg}", file=sys.stderr)
    sys.exit(1)


def header(obj, cls="dictionary"):
    return (f"FoamFile {{ version 2.0; format ascii; class {cls}; "
            f"object {obj}; }}\n")


def write(path, text, overwrite=True):
    path.parent.mkdir(parents=True, exist_ok=True)
    if overwrite or not path.exists():
        path.write_text(text)


# ---- running OpenFOAM ------------------------------------------------------

def foam_env():
    env = dict(os.environ)
    wm = env.get("WM_PROJECT_DIR", "")
    if wm and Path(wm, "etc/controlDict").is_file():
        return env
    # Without WM_PROJECT_DIR every OpenFOAM binary aborts; take it (and PATH)
    # from the project's env script.
    if not ENV_SCRIPT.is_file():
        fail(f"WM_PROJECT_DIR not set and {ENV_SCRIPT} missing")
    out = subprocess.run(["bash", "-c", f'. "{ENV_SCRIPT}" >/dev/null 2>&1; env -0'],
                         capture_output=True, env=env).stdout.decode()
    new = dict(kv.split("=", 1) for kv in out.split("\0") if "=" in kv)
    if new.get("OPENFOAM_ENV_OK") != "1":
        fail(f"OpenFOAM not found: sourcing {ENV_SCRIPT} did not set it up "
             "(run scripts/ci/install-deps.sh)")
    return new


def run(tool, case, *args, env):
    """Runs an OpenFOAM tool, logs to case/log.<tool>, returns the log text."""
    log = case / f"log.{tool}"
    try:
        p = subprocess.run([tool, "-case", str(case), *args], env=env,
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    except FileNotFoundError:
        fail(f"{tool} not on PATH (install OpenFOAM: scripts/ci/install-deps.sh)")
    text = p.stdout.decode(errors="replace")
    log.write_text(text)
    if p.returncode != 0 or "FOAM FATAL" in text:
        tail = "\n".join(text.rstrip().splitlines()[-25:])
        fail(f"{tool} failed (exit {p.returncode}) in {case}, see {log}:\n{tail}")
    return text


def ensure_system(case):
    """The minimal system/ files checkMesh and blockMesh need; kept if present."""
    write(case / "system/controlDict", header("controlDict")
          + "startTime 0;\nendTime 1;\ndeltaT 1;\nwriteInterval 1;\n", False)
    write(case / "system/fvSchemes", header("fvSchemes")
          + "divSchemes {}\ngradSchemes {}\nlaplacianSchemes {}\n", False)
    write(case / "system/fvSolution", header("fvSolution"), False)


# ---- reading OpenFOAM files ------------------------------------------------

def strip_comments(text):
    return re.sub(r"//[^\n]*|/\*.*?\*/", "", text, flags=re.S)


def read_boundary(case):
    path = case / "constant/polyMesh/boundary"
    if not path.is_file():
        fail(f"no {path}")
    text = strip_comments(path.read_text(errors="replace"))
    text = re.sub(r"FoamFile\s*\{[^}]*\}", "", text)
    patches = {}
    # Each patch is `name { key value; ... }`; inGroups N(a b) has no braces.
    for name, body in re.findall(r'([^\s{}();"]+)\s*\{([^{}]*)\}', text):
        typ = re.search(r"\btype\s+([^\s;]+)\s*;", body)
        nf = re.search(r"\bnFaces\s+(\d+)\s*;", body)
        if not (typ and nf):
            fail(f"{path}: patch {name} has no type or nFaces")
        patches[name] = {"type": typ.group(1), "faces": int(nf.group(1))}
    if not patches:
        fail(f"{path}: no patches found")
    return patches


def read_count(path):
    """Entry count of a polyMesh list file (ascii or binary): the first
    integer after the FoamFile header, followed by '('."""
    if not path.is_file():
        fail(f"no {path}")
    head = path.read_bytes()[:4096].decode("latin-1")
    head = re.sub(r"FoamFile\s*\{[^}]*\}", "", strip_comments(head))
    m = re.search(r"(\d+)\s*\(", head)
    if not m:
        fail(f"{path}: no entry count")
    return int(m.group(1))


def read_internal_field(path, ncomp):
    """internalField of an ascii vol field as an (n, ncomp) array; n == 1 for
    `uniform`. Handles `N ( ... )` and the inline `N{value}` form."""
    if not path.is_file():
        fail(f"no {path}")
    text = strip_comments(path.read_text(errors="replace"))
    m = re.search(r"internalField\s+(uniform|nonuniform)\s*(.*?)\s*;\s*"
                  r"(?:boundaryField|$)", text, re.S)
    if not m:
        fail(f"{path}: no internalField (is it ascii?)")
    body = m.group(2)
    if m.group(1) == "nonuniform":
        lm = re.match(r"List<\w+>\s*(\d+)\s*([({])(.*)[)}]\s*$", body, re.S)
        if not lm:
            fail(f"{path}: cannot read the nonuniform list")
        n, body = int(lm.group(1)), lm.group(3)
    vals = np.array([float(v) for v in re.findall(FLOAT, body)])
    if m.group(1) == "nonuniform" and lm.group(2) == "{":
        vals = np.tile(vals, n)
    if vals.size % ncomp or (m.group(1) == "nonuniform" and vals.size != n * ncomp):
        fail(f"{path}: expected {ncomp} values per cell, got {vals.size} values")
    return vals.reshape(-1, ncomp)


# ---- commands --------------------------------------------------------------

def check(case, env):
    ensure_system(case)
    log = run("checkMesh", case, "-constant", env=env)

    def stat(key):
        m = re.search(rf"^\s*{key}:\s+(\d+)\s*$", log, re.M)
        if not m:
            fail(f"checkMesh output has no '{key}:' line, see {case}/log.checkMesh")
        return int(m.group(1))

    # "Number of regions: 1 (OK)." or " *Number of regions: 2" (not connected).
    reg = re.search(r"Number of regions:\s+(\d+)", log)
    failed = re.search(r"Failed\s+(\d+)\s+mesh checks", log)
    return {
        "points": stat("points"), "cells": stat("cells"), "faces": stat("faces"),
        "internal_faces": stat("internal faces"),
        "regions": int(reg.group(1)) if reg else None,
        "mesh_ok": re.search(r"^Mesh OK\.\s*$", log, re.M) is not None,
        "failed_checks": int(failed.group(1)) if failed else 0,
        # "***" lines are errors; some (empty patches of a 3D mesh) do not
        # count as failed checks and still end in "Mesh OK.".
        "errors": [l.strip(" *") for l in log.splitlines() if l.lstrip().startswith("***")],
        "patches": read_boundary(case),
        # checkMesh does not see two points at one place whose cells meet
        # through other faces (a crack); count them
        "coincident_points": coincident_points(case),
    }


def coincident_points(case):
    """Pairs of points closer than 1e-9 of the mesh's extent."""
    from scipy.spatial import cKDTree
    p = read_points(case)
    extent = float(np.ptp(p, axis=0).max()) or 1.0
    return len(cKDTree(p).query_pairs(1e-9 * extent))


def blockmesh(case, env):
    if not (case / "system/blockMeshDict").is_file():
        fail(f"no {case}/system/blockMeshDict")
    ensure_system(case)
    run("blockMesh", case, env=env)
    out = check(case, env)
    out["points_file"] = read_count(case / "constant/polyMesh/points")
    return out


def laplace(case, a, env):
    laplace_setup(case, a)
    log = run("laplacianFoam", case, env=env)
    return laplace_result(case, a, log, env)


def laplace_setup(case, a):
    """The files of the Laplace problem (0/T, transportProperties,
    controlDict, fvSchemes, fvSolution), as `laplace` uses them."""
    patches = read_boundary(case)
    for role, name in (("--hot", a.hot), ("--cold", a.cold)):
        if name not in patches:
            fail(f"{role} patch '{name}' not in {case}/constant/polyMesh/boundary "
                 f"(patches: {', '.join(patches)})")
        if patches[name]["type"] in CONSTRAINT_TYPES:
            fail(f"{role} patch '{name}' has constraint type {patches[name]['type']}")
    if a.hot == a.cold:
        fail("--hot and --cold are the same patch")
    if a.hi == a.lo:
        fail("--hi equals --lo")

    bc = []
    for name, p in patches.items():
        if name in (a.hot, a.cold):
            t = f"type fixedValue; value uniform {1 if name == a.hot else 0};"
        elif p["type"] in CONSTRAINT_TYPES:
            t = f"type {p['type']};"
        else:
            t = "type zeroGradient;"
        bc.append(f"    {name} {{ {t} }}")
    write(case / "0/T", header("T", "volScalarField")
          + "dimensions [0 0 0 1 0 0 0];\ninternalField uniform 0.5;\n"
          + "boundaryField\n{\n" + "\n".join(bc) + "\n}\n")
    write(case / "constant/transportProperties", header("transportProperties")
          + "DT DT [0 2 -1 0 0 0 0] 1;\n")
    # Steady state: ddt is steadyState, so each "time step" is one outer
    # iteration; the explicit non-orthogonal correction converges over these
    # steps and SIMPLE residualControl stops (and writes) once the initial
    # residual is below 1e-10. endTime is only the cap.
    write(case / "system/controlDict", header("controlDict")
          + "application laplacianFoam;\nstartFrom startTime;\nstartTime 0;\n"
          + f"stopAt endTime;\nendTime {a.max_steps};\ndeltaT 1;\n"
          + f"writeControl timeStep;\nwriteInterval {a.max_steps};\n"
          + "writeFormat ascii;\nwritePrecision 17;\nwriteCompression off;\n"
          + "timeFormat general;\ntimePrecision 8;\nrunTimeModifiable false;\n")
    write(case / "system/fvSchemes", header("fvSchemes")
          + "ddtSchemes { default steadyState; }\n"
          + "gradSchemes { default Gauss linear; }\n"
          + "divSchemes { default none; }\n"
          + "laplacianSchemes { default Gauss linear corrected; }\n"
          + "interpolationSchemes { default linear; }\n"
          + "snGradSchemes { default corrected; }\n")
    write(case / "system/fvSolution", header("fvSolution")
          + "solvers\n{\n    T { solver PCG; preconditioner DIC; tolerance 1e-12;"
          + " relTol 0; maxIter 10000; }\n}\n"
          + "SIMPLE { nNonOrthogonalCorrectors 0; residualControl { T 1e-10; } }\n")


def laplace_result(case, a, log, env):
    """The error of the last T laplacianFoam wrote (log: its output)."""
    res = re.findall(rf"Solving for T, Initial residual = ({FLOAT}),", log)
    times = re.findall(r"^Time = (\S+)\s*$", log, re.M)
    if not res or not times:
        fail(f"laplacianFoam solved nothing, see {case}/log.laplacianFoam")
    t = times[-1]  # the last step is always written (converged or endTime)
    # Explicit -time: stale later time directories must not be picked up.
    run("postProcess", case, "-func", "writeCellCentres", "-time", t, env=env)
    T = read_internal_field(case / t / "T", 1)[:, 0]
    C = read_internal_field(case / t / "C", 3)
    if len(T) != len(C):
        fail(f"{case}/{t}: T has {len(T)} cells, C has {len(C)}")
    coord = C[:, "xyz".index(a.axis)]
    err = np.abs(T - (a.hi - coord) / (a.hi - a.lo))
    return {"max_error": float(err.max()), "l2_error": float(np.sqrt(np.mean(err**2))),
            "cells": int(len(T)), "residual": float(res[-1]),
            "converged": "solution converged" in log, "steps": len(times),
            "time": t}


def read_patch_sums(path, names):
    """The sum of a surfaceScalarField's face values on each named patch."""
    text = strip_comments(path.read_text())
    body = text[text.index("boundaryField"):]
    out = {}
    for name in names:
        m = re.search(rf"\b{re.escape(name)}\s*\{{(.*?)\}}", body, re.S)
        if not m:
            fail(f"{path}: no boundary entry {name}")
        v = re.search(r"value\s+nonuniform\s+List<scalar>\s*(\d+)\s*\((.*?)\)", m.group(1), re.S)
        if not v:
            fail(f"{path}: no nonuniform value for {name}")
        out[name] = float(np.array(re.findall(FLOAT, v.group(2)), dtype=float).sum())
    return out


def potential(case, a, env):
    patches = read_boundary(case)
    outlets = [o for o in a.outlets.split(",") if o]
    for name in [a.inlet, *outlets]:
        if name not in patches:
            fail(f"patch '{name}' not in {case}/constant/polyMesh/boundary")
    ubc, pbc = [], []
    for name, p in patches.items():
        if name == a.inlet:
            # U = refValue × outward normal: -1 flows in at unit speed
            ubc.append(f"    {name} {{ type surfaceNormalFixedValue; refValue uniform -1; }}")
            pbc.append(f"    {name} {{ type zeroGradient; }}")
        elif name in outlets:
            ubc.append(f"    {name} {{ type zeroGradient; }}")
            pbc.append(f"    {name} {{ type fixedValue; value uniform 0; }}")
        elif p["type"] in CONSTRAINT_TYPES:
            ubc.append(f"    {name} {{ type {p['type']}; }}")
            pbc.append(f"    {name} {{ type {p['type']}; }}")
        else:
            ubc.append(f"    {name} {{ type slip; }}")
            pbc.append(f"    {name} {{ type zeroGradient; }}")
    nl = "\n"
    write(case / "0/U", header("U", "volVectorField") + "dimensions [0 1 -1 0 0 0 0];" + nl
          + "internalField uniform (0 0 0);" + nl + "boundaryField" + nl + "{" + nl
          + nl.join(ubc) + nl + "}" + nl)
    write(case / "0/p", header("p", "volScalarField") + "dimensions [0 2 -2 0 0 0 0];" + nl
          + "internalField uniform 0;" + nl + "boundaryField" + nl + "{" + nl
          + nl.join(pbc) + nl + "}" + nl)
    write(case / "system/controlDict", header("controlDict")
          + "application potentialFoam; startFrom startTime; startTime 0; stopAt endTime;"
          + " endTime 1; deltaT 1; writeControl timeStep; writeInterval 1;"
          + " writeFormat ascii; writePrecision 17; writeCompression off;"
          + " timeFormat general; timePrecision 8; runTimeModifiable false;" + nl)
    write(case / "system/fvSchemes", header("fvSchemes")
          + "ddtSchemes { default steadyState; } gradSchemes { default Gauss linear; }" + nl
          + "divSchemes { default none; div(phi,U) bounded Gauss linear;"
          + " div(div(phi,U)) Gauss linear; }" + nl
          + "laplacianSchemes { default Gauss linear corrected; }" + nl
          + "interpolationSchemes { default linear; } snGradSchemes { default corrected; }" + nl)
    write(case / "system/fvSolution", header("fvSolution")
          + "solvers { Phi { solver PCG; preconditioner DIC; tolerance 1e-12; relTol 0;"
          + " maxIter 10000; } p { solver PCG; preconditioner DIC; tolerance 1e-12;"
          + " relTol 0; maxIter 10000; } }" + nl
          + "potentialFlow { nNonOrthogonalCorrectors 5; }" + nl)
    log = run("potentialFoam", case, "-writephi", "-writep", env=env)
    sums = read_patch_sums(case / "0/phi", [a.inlet, *outlets])
    inflow = -sums[a.inlet]
    out = {o: sums[o] for o in outlets}
    total = sum(out.values())
    return {"converged": re.search(r"^End\s*$", log, re.M) is not None,
            "cells": check(case, env)["cells"], "inflow": inflow,
            "outflow": out, "imbalance": abs(inflow - total) / abs(inflow)}


def copy_tutorial(src, case):
    """The tutorial's 0/, constant/ (not polyMesh) and system/ into case,
    decompressing .gz files."""
    import gzip
    import shutil
    for sub in ("0", "0.orig", "constant", "system"):
        d = src / sub
        if not d.is_dir():
            continue
        dest = case / ("0" if sub == "0.orig" else sub)
        dest.mkdir(parents=True, exist_ok=True)
        for f in d.iterdir():
            if f.is_dir():
                continue
            if f.suffix == ".gz":
                (dest / f.stem).write_bytes(gzip.decompress(f.read_bytes()))
            else:
                shutil.copyfile(f, dest / f.name)


def simple(case, a, env):
    src = Path(a.tutorial)
    if not (src / "system/controlDict").exists() and not (src / "system/controlDict.gz").exists():
        fail(f"{src} is not an OpenFOAM case (no system/controlDict)")
    copy_tutorial(src, case)
    cd = case / "system/controlDict"
    text = cd.read_text()
    # the run length, one write, and no function objects (streamlines etc.)
    text = re.sub(r"^\s*endTime\s+[^;]*;", f"endTime {a.steps};", text, flags=re.M)
    text = re.sub(r"^\s*writeInterval\s+[^;]*;", f"writeInterval {a.steps};", text, flags=re.M)
    cut = text.find("functions")
    if cut >= 0:
        text = text[:cut]
    cd.write_text(text + "\n")
    log = run("simpleFoam", case, env=env)
    steps = re.split(r"^Time = ", log, flags=re.M)[1:]
    if not steps:
        fail(f"simpleFoam wrote no iterations, see {case}/log.simpleFoam")
    last = steps[-1]
    res = {m.group(1): float(m.group(2)) for m in
           re.finditer(r"Solving for (\w+), Initial residual = ([-+0-9.eE]+)", last)}
    cont = re.search(r"sum local = ([-+0-9.eE]+), global = ([-+0-9.eE]+)", last)
    return {"completed": re.search(r"^End\s*$", log, re.M) is not None,
            "steps": len(steps), "residuals": res,
            "continuity": {"local": float(cont.group(1)) if cont else None,
                           "global": float(cont.group(2)) if cont else None},
            "bounded_last": "bounding" in last, "cells": check(case, env)["cells"]}


def read_points(case):
    """constant/polyMesh/points (ascii or binary) as an (n, 3) array."""
    path = case / "constant/polyMesh/points"
    if not path.is_file():
        fail(f"no {path}")
    data = path.read_bytes()
    hdr_end = data.index(b"}", data.index(b"FoamFile")) + 1
    fmt = re.search(rb"format\s+(\w+);", data[:hdr_end]).group(1)
    body = data[hdr_end:]
    if fmt == b"ascii":
        body = re.sub(rb"//[^\n]*|/\*.*?\*/", b"", body, flags=re.S)
    m = re.search(rb"(\d+)\s*\(", body)
    n = int(m.group(1))
    if fmt == b"ascii":
        inner = body[m.end(): body.rindex(b")")]
        return np.array(re.findall(rb"[-+0-9.eE]+", inner), dtype=float).reshape(n, 3)
    return np.frombuffer(body, dtype="<f8", count=3 * n, offset=m.end()).reshape(n, 3)


def compare(a, b, skip=None):
    """How far each point of case b is from the nearest point of case a
    (blk's own polyMesh against blockMesh's), relative to a's extent;
    skip = [(axis, lo, hi), …] leaves out b's points strictly inside every
    slab (one slab, or a box)."""
    from scipy.spatial import cKDTree
    pa, pb = read_points(a), read_points(b)
    if skip:
        inside = np.ones(len(pb), dtype=bool)
        for axis, lo, hi in skip:
            c = pb[:, "xyz".index(axis)]
            inside &= (c > float(lo)) & (c < float(hi))
        pb = pb[~inside]
    dist, _ = cKDTree(pa).query(pb)
    extent = float(np.ptp(pa, axis=0).max()) or 1.0
    return {"points_a": len(pa), "points_b": len(pb), "max_dev": float(dist.max()) / extent,
            "matched_1e-9": int((dist <= 1e-9 * extent).sum())}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    for cmd in ("check", "blockmesh", "laplace", "potential", "simple"):
        p = sub.add_parser(cmd)
        p.add_argument("case")
    lp = sub.choices["laplace"]
    lp.add_argument("--hot", required=True)
    lp.add_argument("--cold", required=True)
    lp.add_argument("--axis", choices=("x", "y", "z"), required=True)
    lp.add_argument("--lo", type=float, required=True)
    lp.add_argument("--hi", type=float, required=True)
    lp.add_argument("--max-steps", type=int, default=500)
    pp = sub.choices["potential"]
    pp.add_argument("--inlet", required=True)
    pp.add_argument("--outlets", required=True)
    sp = sub.choices["simple"]
    sp.add_argument("--tutorial", required=True)
    sp.add_argument("--steps", type=int, default=50)
    cp = sub.add_parser("compare")
    cp.add_argument("case")
    cp.add_argument("other")
    cp.add_argument("--skip", nargs=3, action="append", default=None,
                    metavar=("AXIS", "LO", "HI"))
    a = ap.parse_args()

    case = Path(a.case).resolve()
    if not case.is_dir():
        fail(f"case directory {a.case} does not exist")
    if a.cmd != "blockmesh" and not (case / "constant/polyMesh").is_dir():
        fail(f"no {case}/constant/polyMesh")
    if a.cmd == "compare":
        print(json.dumps(compare(case, Path(a.other).resolve(), a.skip)))
        return
    env = foam_env()
    out = {"check": lambda: check(case, env), "blockmesh": lambda: blockmesh(case, env),
           "laplace": lambda: laplace(case, a, env),
           "potential": lambda: potential(case, a, env), "simple": lambda: simple(case, a, env)}[a.cmd]()
    print(json.dumps(out))


if __name__ == "__main__":
    main()
