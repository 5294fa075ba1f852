#!/usr/bin/env python3
"""FEM convergence check on a sequence of Gmsh 4.1 quad meshes of one 2D domain.

Usage: fem_convergence.py --dirichlet NAME[,NAME...] MSH [MSH...]
       (meshes coarse to fine)

For each mesh: reads it with meshio, builds a scikit-fem MeshQuad1 from all
4-node quads, and solves -lap(u) = f with bilinear elements (ElementQuad1)
for the manufactured solution u = sin(pi x) sin(pi y) + x y (works on any
domain), u = exact on the boundary. Prints one JSON line
  {"meshes": [{"file","cells","nodes","h","l2_error","h1_error"}, ...],
   "rates": [...], "h1_rates": [...]}
h is the longest element edge; rates[i] = log(e_i/e_i+1) / log(h_i/h_i+1)
between successive meshes (expect ~2 in L2 and ~1 in the H1 seminorm).

Boundary conditions (the simpler of the two choices): Dirichlet everywhere.
The 1D physical groups named by --dirichlet must cover the whole boundary of
the quad mesh exactly: the script FAILS if any boundary edge of the quads is
in none of them (an unnamed edge, or nodes that are not merged between
blocks), or if one of their line elements is not a boundary edge of the quads.
There is no Neumann part.

Group names are read from the file's $PhysicalNames section, not from
meshio's field_data: field_data maps each name to ONE tag, so several
physical groups sharing a name (blk writes one per block edge) would lose
all but one of them. Element tags come from meshio's "gmsh:physical".

Exit 1 with a message (no traceback) when a file, group or element kind is
missing or the solve fails.
"""
import argparse
import contextlib
import json
import math
import re
import sys

import numpy as np


def fail(msg):
    print(f"fem_convergence: FAIL: {msg}", file=sys.stderr)
    sys.exit(1)


try:
    import meshio
    from skfem import (Basis, BilinearForm, ElementQuad1, Functional, LinearForm,
                       MeshQuad1, asm, condense, solve)
    from skfem.helpers import dot, grad
except ImportError as e:
    fail(f"missing Python package ({e.name}): run scripts/ci/install-deps.sh "
         "(pip install meshio scikit-fem)")

PI = math.pi


def exact(x):
    return np.sin(PI * x[0]) * np.sin(PI * x[1]) + x[0] * x[1]


def exact_grad(x):
    return np.array([PI * np.cos(PI * x[0]) * np.sin(PI * x[1]) + x[1],
                     PI * np.sin(PI * x[0]) * np.cos(PI * x[1]) + x[0]])


def source(x):  # f = -lap(u); the x*y part is harmonic
    return 2 * PI**2 * np.sin(PI * x[0]) * np.sin(PI * x[1])


@BilinearForm
def stiffness(u, v, _):
    return dot(grad(u), grad(v))


@LinearForm
def load(v, w):
    return source(w.x) * v


@Functional
def l2_sq(w):
    return (w["uh"] - exact(w.x)) ** 2


@Functional
def h1_sq(w):
    d = grad(w["uh"]) - exact_grad(w.x)
    return dot(d, d)


def physical_names(path):
    """{(dim, tag): name} from the $PhysicalNames section (ascii in both the
    ascii and the binary MSH 4.1 format)."""
    with open(path, "rb") as f:
        data = f.read()
    m = re.search(rb"\$PhysicalNames\s*\n(.*?)\$EndPhysicalNames", data, re.S)
    if not m:
        fail(f"{path}: no $PhysicalNames section")
    names = {}
    for line in m.group(1).decode("utf-8", "replace").splitlines()[1:]:
        p = re.match(r'\s*(\d+)\s+(\d+)\s+"(.*)"\s*$', line)
        if p:
            names[(int(p.group(1)), int(p.group(2)))] = p.group(3)
    return names


def load_mesh(path, dirichlet):
    """Returns (MeshQuad1, sorted node pairs of the Dirichlet line elements)."""
    try:
        # file_format: for *.msh meshio would try the ANSYS reader first and
        # print its error to stdout; stdout is kept for the JSON line anyway.
        with contextlib.redirect_stdout(sys.stderr):
            mio = meshio.read(path, file_format="gmsh")
    except SystemExit:  # meshio exits on some unreadable files
        fail(f"meshio could not read {path} as Gmsh")
    except Exception as e:  # noqa: BLE001 - any reader error is a failure
        fail(f"meshio could not read {path}: {type(e).__name__}: {e}")
    if "gmsh:physical" not in mio.cell_data:
        fail(f"{path}: no gmsh:physical element tags (not a Gmsh file with physical groups?)")
    names = physical_names(path)
    line_names = {n for (d, _), n in names.items() if d == 1}
    for n in dirichlet:
        if n not in line_names:
            fail(f"{path}: no 1D physical group named '{n}' "
                 f"(1D groups: {', '.join(sorted(line_names)) or 'none'})")
    tags = {t for (d, t), n in names.items() if d == 1 and n in dirichlet}

    quads, lines = [], []
    for block, phys in zip(mio.cells, mio.cell_data["gmsh:physical"]):
        if block.type == "quad":
            quads.append(block.data)
        elif block.type == "line":
            lines.append(block.data[np.isin(phys, list(tags))])
        elif block.type != "vertex":
            fail(f"{path}: unsupported element type '{block.type}' "
                 "(only 4-node quads and 2-node lines)")
    if not quads:
        fail(f"{path}: no quad elements")
    quads = np.concatenate(quads)
    lines = np.concatenate(lines) if lines else np.zeros((0, 2), int)

    pts = mio.points
    if pts.shape[1] == 3 and np.ptp(pts[:, 2]) > 1e-12 * max(np.ptp(pts[:, :2]), 1.0):
        fail(f"{path}: nodes are not in one plane z = const")
    # Drop nodes no quad uses (they would give empty stiffness rows).
    used, inv = np.unique(quads, return_inverse=True)
    quads = inv.reshape(quads.shape)
    remap = np.full(len(pts), -1)
    remap[used] = np.arange(len(used))
    lines = remap[lines]
    if (lines < 0).any():
        fail(f"{path}: a line element of the --dirichlet groups uses a node no quad uses")
    p = pts[used, :2]
    # Counter-clockwise node order, the reference orientation of MeshQuad1.
    x, y = p[quads, 0], p[quads, 1]
    area2 = (x * np.roll(y, -1, 1) - np.roll(x, -1, 1) * y).sum(1)
    if (np.abs(area2) == 0).any():
        fail(f"{path}: a quad has zero area")
    quads[area2 < 0] = quads[area2 < 0][:, ::-1]
    return MeshQuad1(p.T.copy(), quads.T.copy()), np.sort(lines, axis=1)


def solve_on(path, dirichlet):
    mesh, dlines = load_mesh(path, dirichlet)
    edges = np.sort(mesh.facets.T, axis=1)
    edge_id = {tuple(e): i for i, e in enumerate(edges)}
    bnd = set(mesh.boundary_facets().tolist())
    named = set()
    for a, b in dlines:
        i = edge_id.get((a, b))
        if i is None or i not in bnd:
            mid = (mesh.p[:, a] + mesh.p[:, b]) / 2
            fail(f"{path}: line element at ({mid[0]:.6g}, {mid[1]:.6g}) of the "
                 "--dirichlet groups is not a boundary edge of the quad mesh")
        named.add(i)
    missing = sorted(bnd - named)
    if missing:
        mid = mesh.p[:, mesh.facets[:, missing[0]]].mean(axis=1)
        fail(f"{path}: {len(missing)} of {len(bnd)} boundary edges are in no --dirichlet "
             f"group (unnamed boundary edge or unmerged nodes), first at "
             f"({mid[0]:.6g}, {mid[1]:.6g})")

    basis = Basis(mesh, ElementQuad1(), intorder=6)  # exact enough for sin data
    D = basis.get_dofs(np.array(sorted(named))).all()
    u = np.zeros(basis.N)
    u[D] = exact(basis.doflocs[:, D])
    try:
        u = solve(*condense(asm(stiffness, basis), asm(load, basis), x=u, D=D))
    except Exception as e:  # noqa: BLE001
        fail(f"{path}: linear solve failed: {type(e).__name__}: {e}")
    uh = basis.interpolate(u)
    h = np.linalg.norm(np.diff(mesh.p[:, mesh.facets], axis=1)[:, 0], axis=0).max()
    return {"file": path, "cells": int(mesh.t.shape[1]), "nodes": int(mesh.p.shape[1]),
            "h": float(h), "l2_error": float(np.sqrt(l2_sq.assemble(basis, uh=uh))),
            "h1_error": float(np.sqrt(h1_sq.assemble(basis, uh=uh)))}


def rates(res, key):
    out = []
    for a, b in zip(res, res[1:]):
        if not b["h"] < a["h"]:
            fail(f"meshes must be given coarse to fine: h of {b['file']} ({b['h']:.4g}) "
                 f"is not below h of {a['file']} ({a['h']:.4g})")
        out.append(math.log(a[key] / b[key]) / math.log(a["h"] / b["h"]))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dirichlet", required=True,
                    help="comma-separated names of 1D physical groups")
    ap.add_argument("msh", nargs="+")
    a = ap.parse_args()
    dirichlet = [n for n in a.dirichlet.split(",") if n]
    if not dirichlet:
        fail("--dirichlet names no group")
    res = [solve_on(path, dirichlet) for path in a.msh]
    print(json.dumps({"meshes": res, "rates": rates(res, "l2_error"),
                      "h1_rates": rates(res, "h1_error")}))


if __name__ == "__main__":
    main()
