#!/usr/bin/env python3
"""Reads the hex files blk wrote for one case with meshio (and our own
Plot3D 3D reader) and compares them with NAME.csv (node table) and
NAME.json (counts). Usage: check_hex_readers.py DIR NAME
Files: NAME.{csv,json,vtk,bin.vtk,vtu,ascii.vtu,msh,bin.msh,inp,xyz,bin.xyz}.
Prints one JSON line, or exits 1 naming the first failed check."""
import json
import sys

import meshio
import numpy as np

TOL = 1e-12


def fail(msg):
    print(f"check_hex_readers: FAIL: {msg}", file=sys.stderr)
    sys.exit(1)


# outward faces of a VTK hex: z-, z+, then the sides over edges 0-1 .. 3-0
# (also Abaqus C3D8 faces S1..S6)
FACES = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]]


def boundary_faces(cells):
    """Sorted-node keys of faces used by one hex only."""
    count = {}
    for c in cells:
        for f in FACES:
            k = tuple(sorted(int(c[i]) for i in f))
            count[k] = count.get(k, 0) + 1
    return {k for k, n in count.items() if n == 1}


def check_msh_names(path, m, cells):
    """One 2D group per boundary name, holding exactly its faces; together
    the groups cover every boundary face once."""
    bnd = boundary_faces(cells)
    tag_of = {int(v[0]): k for k, v in m.field_data.items() if int(v[1]) == 2}
    seen = {}
    for c, phys in zip(m.cells, m.cell_data["gmsh:physical"]):
        if c.type != "quad":
            continue
        nm = tag_of.get(int(phys[0]))
        if nm is None:
            fail(f"{path}: boundary quads in an unnamed group")
        for q in c.data:
            k = tuple(sorted(int(x) for x in q))
            if k not in bnd:
                fail(f"{path}: quad {k} of {nm!r} is not a boundary face")
            if k in seen:
                fail(f"{path}: boundary face {k} in {seen[k]!r} and {nm!r}")
            seen[k] = nm
    if len(seen) != len(bnd):
        fail(f"{path}: {len(bnd) - len(seen)} boundary faces in no group")
    want = {b["name"]: b["faces"] for b in summary["boundary"]}
    got = {}
    for nm in seen.values():
        got[nm] = got.get(nm, 0) + 1
    if got != want:
        fail(f"{path}: faces per name {got} != summary {want}")


def check_inp_names(path, m, cells):
    """Per boundary name an NSET, an ELSET and a *SURFACE whose (element,
    Sk) faces are boundary faces with all nodes in the NSET."""
    bnd = boundary_faces(cells)
    surfaces, cur = {}, None
    for line in open(path):
        t = line.strip()
        if t.upper().startswith("*SURFACE"):
            cur = t.split("NAME=")[1].split(",")[0].strip()
            surfaces[cur] = []
        elif t.startswith("*"):
            cur = None
        elif cur is not None and t:
            e, sk = [x.strip() for x in t.split(",")]
            surfaces[cur].append((int(e) - 1, int(sk[1:]) - 1))
    want = {b["name"]: b["faces"] for b in summary["boundary"]}
    got = {k: len(v) for k, v in surfaces.items()}
    if got != want:
        fail(f"{path}: surfaces {got} != summary {want}")
    for nm, faces in surfaces.items():
        if nm not in m.point_sets or nm not in m.cell_sets:
            fail(f"{path}: no NSET/ELSET {nm}")
        nodes = set(np.asarray(m.point_sets[nm]).astype(int).tolist())
        for e, f in faces:
            k = tuple(sorted(int(cells[e][i]) for i in FACES[f]))
            if k not in bnd or not set(k) <= nodes:
                fail(f"{path}: SURFACE {nm} face S{f + 1} of element {e + 1} is not a boundary face of {nm}")


d, name = sys.argv[1], sys.argv[2]
ref = np.loadtxt(f"{d}/{name}.csv", delimiter=",", skiprows=1)
xyz = ref[:, 1:4]
summary = json.load(open(f"{d}/{name}.json"))
ne, nn = summary["elements"], summary["nodes"]
if len(xyz) != nn:
    fail("csv node count")
scale = max(1.0, float(np.abs(xyz).max()))
results = {}
for suffix in ["vtk", "bin.vtk", "vtu", "ascii.vtu", "msh", "bin.msh", "inp"]:
    path = f"{d}/{name}.{suffix}"
    try:
        m = meshio.read(path)
    except Exception as e:  # noqa: BLE001
        fail(f"meshio could not read {path}: {type(e).__name__}: {e}")
    hexes = [c.data for c in m.cells if c.type == "hexahedron"]
    # .msh carries the boundary names as groups of quads
    allowed = {"hexahedron", "quad"} if suffix.endswith("msh") else {"hexahedron"}
    others = [c.type for c in m.cells if c.type not in allowed]
    if others:
        fail(f"{path}: unexpected cell types {others}")
    cells = np.concatenate(hexes) if hexes else np.zeros((0, 8), int)
    if len(cells) != ne:
        fail(f"{path}: {len(cells)} hexes, expected {ne}")
    if len(m.points) != nn:
        fail(f"{path}: {len(m.points)} points, expected {nn}")
    err = float(np.abs(m.points[:, :3] - xyz).max())
    if err > TOL * scale:
        fail(f"{path}: coordinates differ by {err}")
    # positive volumes: corner Jacobian at corner 0 of every hex
    p = m.points
    e1 = p[cells[:, 1]] - p[cells[:, 0]]
    e2 = p[cells[:, 3]] - p[cells[:, 0]]
    e3 = p[cells[:, 4]] - p[cells[:, 0]]
    det = np.einsum("ij,ij->i", np.cross(e1, e2), e3)
    if (det <= 0).any():
        fail(f"{path}: {(det <= 0).sum()} hexes with non-positive corner Jacobian")
    results[suffix] = {"hexes": int(len(cells)), "points": int(len(m.points)), "max_coord_err": err}
    if suffix.endswith("msh"):
        check_msh_names(path, m, cells)
    if suffix == "inp":
        check_inp_names(path, m, cells)


def read_p3d(path, binary):
    if binary:
        raw = open(path, "rb").read()
        nb = int(np.frombuffer(raw, "<i4", 1)[0])
        dims = np.frombuffer(raw, "<i4", 3 * nb, 4).reshape(nb, 3)
        vals = np.frombuffer(raw, "<f8", offset=4 + 12 * nb)
    else:
        toks = open(path).read().split()
        nb = int(toks[0])
        dims = np.array([int(t) for t in toks[1 : 1 + 3 * nb]]).reshape(nb, 3)
        vals = np.array([float(t) for t in toks[1 + 3 * nb :]])
    pts, off = [], 0
    for dd in dims:
        n = int(np.prod(dd))
        pts.append(vals[off : off + 3 * n].reshape(3, n).T)
        off += 3 * n
    if off != len(vals):
        fail(f"{path}: {len(vals) - off} trailing values")
    return dims, pts


for suffix, binary in [("xyz", False), ("bin.xyz", True)]:
    path = f"{d}/{name}.{suffix}"
    dims, pts = read_p3d(path, binary)
    cells = int(sum(np.prod(dd - 1) for dd in dims))
    if cells != ne:
        fail(f"{path}: {cells} cells, expected {ne}")
    allp = np.concatenate(pts)
    # every zone point is a mesh node
    key = {tuple(np.round(q / scale * 1e9).astype(np.int64)) for q in xyz}
    miss = sum(tuple(np.round(q / scale * 1e9).astype(np.int64)) not in key for q in allp)
    if miss:
        fail(f"{path}: {miss} zone points are not mesh nodes")
    results[suffix] = {"zones": int(len(dims)), "cells": cells}

# the boundary table: one row per boundary face, a face of exactly one hex
rows = [l.strip().split(",") for l in open(f"{d}/{name}.boundary.csv")][1:]
hex_cells = np.concatenate([c.data for c in meshio.read(f"{d}/{name}.vtu").cells if c.type == "hexahedron"])
bset = boundary_faces(hex_cells)
got = {}
for r in rows:
    if tuple(sorted(int(x) for x in r[2:6])) not in bset:
        fail(f"boundary.csv: row {r} is not a boundary face")
    got[r[0]] = got.get(r[0], 0) + 1
if got != {b["name"]: b["faces"] for b in summary["boundary"]}:
    fail(f"boundary.csv: faces per name {got}")

# VTK boundary side files: one quad per boundary face, named
for suffix in ["boundary.vtk", "bin.boundary.vtk", "boundary.vtu", "ascii.boundary.vtu"]:
    path = f"{d}/{name}.{suffix}"
    m = meshio.read(path)
    if suffix.endswith(".vtk"):
        names = {nm: k for k, nm in enumerate(open(path).readlines()[1].split(":", 1)[1].split())}
    else:
        names = {nm: int(v[0]) for nm, v in m.field_data.items()}
    ids = np.asarray(m.cell_data["boundary"][0]).reshape(-1).astype(int)
    got = {nm: int((ids == k).sum()) for nm, k in names.items()}
    want = {b["name"]: b["faces"] for b in summary["boundary"]}
    if got != want:
        fail(f"{path}: faces per name {got} != summary {want}")
    nid = np.asarray(m.point_data["node_id"]).reshape(-1).astype(int)
    if float(np.abs(m.points - xyz[nid]).max()) > TOL * scale:
        fail(f"{path}: node_id points differ")

# the interface file: matched corners coincide, face counts add up to the
# zone surfaces, boundary faces per name match the summary
conn = json.load(open(f"{d}/{name}.xyz.json"))
dims, pts = read_p3d(f"{d}/{name}.xyz", False)


def at(z, idx):
    i, j, k = idx
    di, dj, _ = dims[z]
    return pts[z][(k * dj + j) * di + i]


def area(s):
    lo, hi = np.array(s["from"]), np.array(s["to"])
    ext = [e for e in (hi - lo) if e != 0]
    return int(np.prod(ext)) if len(ext) == 2 else -1


nif = 0
for itf in conn["interfaces"]:
    a, b = itf["a"], itf["b"]
    if not (area(a) == area(b) == itf["faces"]):
        fail(f"xyz.json: interface {a['zone']}/{a['face']} - {b['zone']}/{b['face']} is not a whole rectangle")
    for c in itf["corners"]:
        if c["b"] is None or np.abs(at(a["zone"], c["a"]) - at(b["zone"], c["b"])).max() > TOL * scale:
            fail(f"xyz.json: interface corner {c} does not match")
    nif += itf["faces"]
per_name = {}
for bd in conn["boundary"]:
    if area(bd["side"]) != bd["faces"]:
        fail(f"xyz.json: boundary part {bd['side']} is not a whole rectangle")
    per_name[bd["name"]] = per_name.get(bd["name"], 0) + bd["faces"]
want = {b["name"]: b["faces"] for b in summary["boundary"]}
if per_name != want:
    fail(f"xyz.json: boundary faces {per_name} != summary {want}")
surface = int(sum(2 * ((dd[0] - 1) * (dd[1] - 1) + (dd[1] - 1) * (dd[2] - 1) + (dd[0] - 1) * (dd[2] - 1)) for dd in dims))
if surface != 2 * nif + sum(per_name.values()):
    fail(f"xyz.json: {surface} zone faces, {nif} on interfaces, {sum(per_name.values())} on the boundary")
results["xyz.json"] = {"interfaces": len(conn["interfaces"]), "boundary_parts": len(conn["boundary"])}
print(json.dumps(results))
