#!/usr/bin/env python3
"""Run OpenFOAM in parallel on a decomposed case blk wrote, print one JSON line.

Usage:
  foam_parallel.py CASE_DIR --np N --hot PATCH --cold PATCH --axis x|y|z
                   --lo LO --hi HI

CASE_DIR holds blk's serial constant/polyMesh, processor0..N-1 and
system/decomposeParDict. Three checks, each by OpenFOAM's own tools:
  1. `mpirun -np N checkMesh -parallel`: "check_ok" (Mesh OK.) and the
     "check_cells" it counts.
  2. reconstructParMesh -constant in CASE_DIR.recon, a copy with only system/
     and the processor directories: "recon" = {"cells","faces","points",
     "internal_faces"} of checkMesh on the result, "serial" the same of the
     serial mesh, and "max_dev": the largest distance of a reconstructed point
     to the nearest serial point, relative to the mesh's extent.
  3. The Laplace problem of foam_case.py (T = 1 on --hot, 0 on --cold),
     solved serially in CASE_DIR.serial (a copy of constant/ and system/) and
     in parallel in CASE_DIR: decomposePar -fields (the processor meshes and
     addressing blk wrote), `mpirun -np N laplacianFoam -parallel`,
     reconstructPar -latestTime (through blk's addressing). "t_max_diff":
     the largest cell difference of T between the two; "serial_error",
     "parallel_error": each one's max error against the exact solution.
Logs go to log.<tool> in each case directory.
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import foam_case as fc  # noqa: E402


def mpirun(n, tool, case, *args, env):
    """An OpenFOAM tool on n processes (as root too), logged like fc.run."""
    log = case / f"log.{tool}"
    cmd = ["mpirun", "--oversubscribe", "-np", str(n)]
    if os.geteuid() == 0:
        cmd.append("--allow-run-as-root")
    cmd += [tool, "-parallel", "-case", str(case), *args]
    try:
        p = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    except FileNotFoundError:
        fc.fail("mpirun not on PATH (Debian: openmpi-bin, pulled in by openfoam)")
    text = p.stdout.decode(errors="replace")
    log.write_text(text)
    if p.returncode != 0 or "FOAM FATAL" in text:
        tail = "\n".join(text.rstrip().splitlines()[-25:])
        fc.fail(f"mpirun {tool} failed (exit {p.returncode}) in {case}, see {log}:\n{tail}")
    return text


def counts(case, env):
    r = fc.check(case, env)
    return {k: r[k] for k in ("cells", "faces", "points", "internal_faces")}


def fresh(path):
    if path.exists():
        shutil.rmtree(path)
    path.mkdir(parents=True)
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("case")
    ap.add_argument("--np", type=int, required=True)
    ap.add_argument("--hot", required=True)
    ap.add_argument("--cold", required=True)
    ap.add_argument("--axis", choices=("x", "y", "z"), required=True)
    ap.add_argument("--lo", type=float, required=True)
    ap.add_argument("--hi", type=float, required=True)
    ap.add_argument("--max-steps", type=int, default=500)
    a = ap.parse_args()
    case = Path(a.case).resolve()
    for need in ["constant/polyMesh", "system/decomposeParDict"] + [
            f"processor{k}/constant/polyMesh" for k in range(a.np)]:
        if not (case / need).exists():
            fc.fail(f"no {case / need}")
    env = fc.foam_env()
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    out = {}

    # 1. the decomposed mesh as the parallel checkMesh sees it
    fc.ensure_system(case)
    log = mpirun(a.np, "checkMesh", case, "-constant", env=env)
    out["check_ok"] = "\nMesh OK." in log
    cells = [int(x) for x in fc.re.findall(r"^\s*cells:\s+(\d+)\s*$", log, fc.re.M)]
    out["check_cells"] = cells[0] if cells else None

    # 2. reconstructParMesh from the processor directories alone
    recon = fresh(Path(f"{case}.recon"))
    shutil.copytree(case / "system", recon / "system")
    for k in range(a.np):
        shutil.copytree(case / f"processor{k}", recon / f"processor{k}")
    # the merge tolerance needs the full precision of ascii output
    fc.write(recon / "system/controlDict", fc.header("controlDict")
             + "startTime 0;\nendTime 1;\ndeltaT 1;\nwriteInterval 1;\n"
             + "writeFormat ascii;\nwritePrecision 17;\n")
    fc.run("reconstructParMesh", recon, "-constant", env=env)
    out["recon"] = counts(recon, env)
    out["serial"] = counts(case, env)
    out["max_dev"] = fc.compare(case, recon)["max_dev"]

    # 3. the same problem serially and in parallel
    serial = fresh(Path(f"{case}.serial"))
    shutil.copytree(case / "constant", serial / "constant")
    shutil.copytree(case / "system", serial / "system")
    rs = fc.laplace(serial, a, env)
    fc.laplace_setup(case, a)
    fc.run("decomposePar", case, "-fields", env=env)
    log = mpirun(a.np, "laplacianFoam", case, env=env)
    fc.run("reconstructPar", case, "-latestTime", env=env)
    rp = fc.laplace_result(case, a, log, env)
    ts = fc.read_internal_field(serial / rs["time"] / "T", 1)[:, 0]
    tp = fc.read_internal_field(case / rp["time"] / "T", 1)[:, 0]
    if len(ts) != len(tp):
        fc.fail(f"serial T has {len(ts)} cells, parallel {len(tp)}")
    out["t_max_diff"] = float(fc.np.abs(ts - tp).max())
    out["serial_error"] = rs["max_error"]
    out["parallel_error"] = rp["max_error"]
    out["parallel_converged"] = rp["converged"]
    print(json.dumps(out))


if __name__ == "__main__":
    main()
