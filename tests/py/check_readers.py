#!/usr/bin/env python3
"""Reads every file blk wrote for one case with third-party readers and
compares it with the reference (NAME.csv node table, NAME.json summary).

Usage: check_readers.py DIR NAME [--foam CASE_DIR] [--foam-exact]

Files expected in DIR: NAME.csv NAME.json NAME.vtk NAME.bin.vtk NAME.vtu
NAME.ascii.vtu NAME.msh NAME.bin.msh NAME.inp NAME.xyz NAME.bin.xyz
(+ .xyz.json) NAME.svg. Prints one JSON line with the results, or exits 1
with a message naming the first failed check.
"""
import json
import re
import sys
import xml.etree.ElementTree as ET

import numpy as np

TOL = 1e-12
results = {}


def fail(msg):
    print(f"check_readers: FAIL: {msg}", file=sys.stderr)
    sys.exit(1)


def check(cond, msg):
    if not cond:
        fail(msg)


def read_with(mod, path):
    try:
        return mod.read(path)
    except SystemExit:
        fail(f"meshio could not read {path}")
    except Exception as e:  # noqa: BLE001 - any reader error is a failure
        fail(f"meshio could not read {path}: {type(e).__name__}: {e}")


def quads(mesh, path):
    blocks = [c.data for c in mesh.cells if c.type == "quad"]
    check(blocks, f"{path}: no quad cells")
    return np.concatenate(blocks)


def main():
    import meshio

    args = sys.argv[1:]
    foam = None
    foam_exact = "--foam-exact" in args
    args = [a for a in args if a != "--foam-exact"]
    if "--foam" in args:
        i = args.index("--foam")
        foam = args[i + 1]
        del args[i : i + 2]
    d, name = args
    base = f"{d}/{name}"
    summary = json.load(open(base + ".json"))
    ref = np.loadtxt(base + ".csv", delimiter=",", skiprows=1)
    check(ref.ndim == 2 and ref.shape[1] == 4, "csv: expected 4 columns id,x,y,block_vertex")
    check(np.array_equal(ref[:, 0], np.arange(len(ref))), "csv: ids not 0..n-1")
    xy = ref[:, 1:3]
    n_nodes, n_cells = summary["nodes"], summary["elements"]
    check(len(xy) == n_nodes, f"csv has {len(xy)} nodes, summary says {n_nodes}")
    bnames = {b["name"]: b for b in summary["boundary"]}
    check(len(bnames) == len(summary["boundary"]), "summary: a boundary name is listed twice")
    sub_names = [s["name"] for s in summary["sub_blocks"]]
    sub_dims = [s["dims"] for s in summary["sub_blocks"]]
    results["nodes"], results["cells"] = n_nodes, n_cells

    def coords(path, pts):
        check(pts.shape[0] == n_nodes, f"{path}: {pts.shape[0]} nodes, expected {n_nodes}")
        dev = float(np.max(np.abs(pts[:, :2].astype(float) - xy))) if n_nodes else 0.0
        check(dev <= TOL, f"{path}: coordinates deviate by {dev:g} (> {TOL:g})")
        if pts.shape[1] > 2:
            check(np.all(pts[:, 2] == 0), f"{path}: z not 0")
        return dev

    # legacy VTK is the connectivity reference
    ref_cells = None
    ref_sub = None
    for suffix, mod in [(".vtk", meshio.vtk), (".bin.vtk", meshio.vtk), (".vtu", meshio.vtu), (".ascii.vtu", meshio.vtu)]:
        path = base + suffix
        try:
            open(path).close()
        except FileNotFoundError:
            fail(f"{path} missing")
        m = read_with(mod, path)
        dev = coords(path, m.points)
        c = quads(m, path)
        check(len(c) == n_cells, f"{path}: {len(c)} quads, expected {n_cells}")
        sub = np.asarray(m.cell_data["sub_block"][0]).reshape(-1).astype(int)
        bv = np.asarray(m.point_data["block_vertex"]).reshape(-1).astype(int)
        check(np.array_equal(bv, ref[:, 3].astype(int)), f"{path}: block_vertex differs from csv")
        if ref_cells is None:
            ref_cells, ref_sub = c.astype(int), sub
            p = xy[ref_cells]
            area = 0.5 * np.sum(p[:, :, 0] * np.roll(p[:, :, 1], -1, 1) - np.roll(p[:, :, 0], -1, 1) * p[:, :, 1], axis=1)
            check(np.all(area > 0), f"{path}: cells not counter-clockwise / degenerate")
            check(sorted(set(sub.tolist())) == list(range(len(sub_names))), f"{path}: sub_block ids")
        else:
            check(np.array_equal(c.astype(int), ref_cells), f"{path}: connectivity differs from .vtk")
            check(np.array_equal(sub, ref_sub), f"{path}: sub_block differs from .vtk")
        results[suffix.lstrip(".")] = {"max_dev": dev}

    # the boundary table: one row per boundary edge, each a boundary line of
    # its name in every other format (checked against the .msh groups below)
    brows = [l.strip().split(",") for l in open(base + ".boundary.csv")][1:]
    for nm, b in bnames.items():
        rows = [r for r in brows if r[0] == nm]
        check(len(rows) == b["edges"], f"boundary.csv: {nm} has {len(rows)} rows")
        check(all(r[1] == b["type"] for r in rows), f"boundary.csv: {nm} type")

    # VTK boundary side files: names (FieldData, or the legacy title line),
    # one cell per boundary edge, node_id pointing at the same coordinates
    for suffix in [".boundary.vtk", ".bin.boundary.vtk", ".boundary.vtu", ".ascii.boundary.vtu"]:
        path = base + suffix
        m = read_with(meshio, path)
        if suffix.endswith(".vtk"):
            title = open(path).readlines()[1].split(":", 1)[1].split()
            names = {nm: k for k, nm in enumerate(title)}
        else:
            names = {nm: int(v[0]) for nm, v in m.field_data.items()}
        check(set(names) == set(bnames), f"{path}: names {sorted(names)} != {sorted(bnames)}")
        lines = np.concatenate([c.data for c in m.cells if c.type == "line"])
        ids = np.asarray(m.cell_data["boundary"][0]).reshape(-1).astype(int)
        for nm, k in names.items():
            check(int((ids == k).sum()) == bnames[nm]["edges"], f"{path}: {nm} has {(ids == k).sum()} lines")
        nid = np.asarray(m.point_data["node_id"]).reshape(-1).astype(int)
        dev = float(np.abs(m.points[:, :2] - xy[nid]).max())
        check(dev <= TOL, f"{path}: node_id points off by {dev:g}")
        check(len(lines) == sum(b["edges"] for b in bnames.values()), f"{path}: line count")

    # Gmsh, with meshio and with the gmsh API
    boundary_nodes = set()
    for suffix in [".msh", ".bin.msh"]:
        path = base + suffix
        m = read_with(meshio.gmsh, path)
        dev = coords(path, m.points)
        qs = [c.data for c in m.cells if c.type == "quad"]
        check(np.array_equal(np.concatenate(qs).astype(int), ref_cells), f"{path}: connectivity differs")
        for nm in sub_names:
            check(nm in m.field_data and int(m.field_data[nm][1]) == 2, f"{path}: no 2D physical group {nm!r}")
        # one group per boundary name, holding every line element of it
        tag_of = {}
        for nm, b in bnames.items():
            check(nm in m.field_data and int(m.field_data[nm][1]) == 1, f"{path}: no 1D physical group {nm!r}")
            tag_of[int(m.field_data[nm][0])] = nm
        lines_of = {nm: [] for nm in bnames}
        for c, phys in zip(m.cells, m.cell_data["gmsh:physical"]):
            if c.type == "line":
                check(len(set(phys.tolist())) == 1, f"{path}: one line entity in several groups")
                nm = tag_of.get(int(phys[0]))
                check(nm is not None, f"{path}: lines in an unnamed group {int(phys[0])}")
                lines_of[nm].append(c.data)
                boundary_nodes.update(c.data.reshape(-1).tolist())
        for nm, b in bnames.items():
            ls = np.concatenate(lines_of[nm]) if lines_of[nm] else np.zeros((0, 2), int)
            check(len(ls) == b["edges"], f"{path}: group {nm!r} has {len(ls)} lines, summary says {b['edges']}")
            check(len(set(ls.reshape(-1).tolist())) == b["nodes"], f"{path}: group {nm!r} nodes")
            # meshio's cell_sets keep one tag per name: with one group per
            # name they hold all of its lines
            if nm in m.cell_sets:
                n_set = sum(len(x) for x, c in zip(m.cell_sets[nm], m.cells) if c.type == "line")
                check(n_set == b["edges"], f"{path}: meshio cell_set {nm!r} has {n_set} lines, expected {b['edges']}")
        results[suffix.lstrip(".")] = {"max_dev": dev}
    check(boundary_nodes, "msh: no boundary line elements")
    import gmsh

    for suffix in [".msh", ".bin.msh"]:
        path = base + suffix
        gmsh.initialize(readConfigFiles=False)
        try:
            gmsh.option.setNumber("General.Terminal", 0)
            try:
                gmsh.open(path)
            except Exception as e:  # noqa: BLE001
                fail(f"gmsh could not open {path}: {e}")
            groups = {}
            for dim, tag in gmsh.model.getPhysicalGroups():
                groups[gmsh.model.getPhysicalName(dim, tag)] = dim
            want = {nm: 1 for nm in bnames} | {nm: 2 for nm in sub_names}
            check(groups == want, f"gmsh {path}: physical groups {groups} != {want}")
            tags, xyz, _ = gmsh.model.mesh.getNodes()
            check(len(tags) == n_nodes, f"gmsh {path}: {len(tags)} nodes")
            order = np.argsort(tags)
            pts = np.asarray(xyz).reshape(-1, 3)[order]
            dev = float(np.max(np.abs(pts[:, :2] - xy)))
            check(dev <= TOL, f"gmsh {path}: coordinates deviate by {dev:g}")
            etypes, etags, _ = gmsh.model.mesh.getElements(2)
            nq = sum(len(t) for ty, t in zip(etypes, etags) if ty == 3)
            check(nq == n_cells, f"gmsh {path}: {nq} quads, expected {n_cells}")
            for dim, tag in gmsh.model.getPhysicalGroups():
                ents = gmsh.model.getEntitiesForPhysicalGroup(dim, tag)
                nm = gmsh.model.getPhysicalName(dim, tag)
                if dim == 2:
                    check(len(ents) == 1, f"gmsh {path}: group {tag} has {len(ents)} entities")
                else:
                    nl = 0
                    for e in ents:
                        ty, tg, _ = gmsh.model.mesh.getElements(1, e)
                        nl += sum(len(t) for t in tg)
                    check(nl == bnames[nm]["edges"], f"gmsh {path}: group {nm!r} has {nl} lines")
            results["gmsh" + suffix] = {"groups": len(groups)}
        finally:
            gmsh.finalize()

    # Abaqus
    path = base + ".inp"
    m = read_with(meshio.abaqus, path)
    dev = coords(path, m.points)
    check(np.array_equal(quads(m, path).astype(int), ref_cells), f"{path}: connectivity differs")
    for nm in sub_names:
        check(nm in m.cell_sets, f"{path}: no ELSET {nm}")
        check(nm in m.point_sets, f"{path}: no NSET {nm}")
        offs = np.cumsum([0] + [len(c.data) for c in m.cells])
        cells = np.concatenate([np.asarray(s, dtype=int) + offs[b] for b, s in enumerate(m.cell_sets[nm])])
        check(np.array_equal(np.sort(cells), np.flatnonzero(ref_sub == sub_names.index(nm))), f"{path}: ELSET {nm} wrong")
    for nm, b in bnames.items():
        check(nm in m.point_sets, f"{path}: no NSET {nm}")
        check(nm in m.cell_sets, f"{path}: no ELSET {nm}")
        check(len(m.point_sets[nm]) == b["nodes"], f"{path}: NSET {nm} has {len(m.point_sets[nm])} nodes")
    nset_edges = set()
    for nm in bnames:
        nset_edges.update(np.asarray(m.point_sets[nm]).astype(int).tolist())
    check(nset_edges == boundary_nodes, f"{path}: boundary NSETs differ from msh boundary lines")
    # *SURFACE, TYPE=ELEMENT: each (element, Sk) side must be a boundary
    # edge of that name: both nodes in its NSET, side k = corner k -> k+1
    surfaces, cur = {}, None
    for line in open(path):
        t = line.strip()
        if t.upper().startswith("*SURFACE"):
            cur = re.search(r"NAME=([^,\s]+)", t, re.I).group(1)
            surfaces[cur] = []
        elif t.startswith("*"):
            cur = None
        elif cur is not None and t:
            e, sk = [x.strip() for x in t.split(",")]
            surfaces[cur].append((int(e) - 1, int(sk[1:]) - 1))
    check(set(surfaces) == set(bnames), f"{path}: surfaces {sorted(surfaces)} != names {sorted(bnames)}")
    for nm, sides in surfaces.items():
        check(len(sides) == bnames[nm]["edges"], f"{path}: SURFACE {nm} has {len(sides)} faces")
        nodes = set(np.asarray(m.point_sets[nm]).astype(int).tolist())
        for e, k in sides:
            q = ref_cells[e]
            a, b = int(q[k]), int(q[(k + 1) % 4])
            check(a in nodes and b in nodes, f"{path}: SURFACE {nm} side S{k + 1} of element {e + 1} is not on {nm}")
    results["surfaces"] = {nm: len(v) for nm, v in surfaces.items()}
    results["inp"] = {"max_dev": dev}

    # Plot3D, own reader
    def read_xyz(path, binary):
        if binary:
            raw = open(path, "rb").read()
            nb = int(np.frombuffer(raw, "<i4", 1)[0])
            dims = np.frombuffer(raw, "<i4", 2 * nb, 4).reshape(nb, 2)
            vals = np.frombuffer(raw, "<f8", offset=4 + 8 * nb)
        else:
            tok = open(path).read().split()
            nb = int(tok[0])
            dims = np.array(tok[1 : 1 + 2 * nb], dtype=int).reshape(nb, 2)
            vals = np.array(tok[1 + 2 * nb :], dtype=float)
        zones, k = [], 0
        for i, j in dims:
            n = i * j
            x = vals[k : k + n].reshape(j, i)
            y = vals[k + n : k + 2 * n].reshape(j, i)
            zones.append(np.stack([x, y], axis=-1))
            k += 2 * n
        check(k == len(vals), f"{path}: {len(vals) - k} trailing values")
        return zones

    za = read_xyz(base + ".xyz", False)
    zb = read_xyz(base + ".bin.xyz", True)
    check(len(za) == len(sub_names), f"xyz: {len(za)} zones, expected {len(sub_names)}")
    maxdev = 0.0
    seen = set()
    for z, (a, b) in enumerate(zip(za, zb)):
        check(np.array_equal(a, b), f"xyz: zone {z} differs between ascii and binary")
        check([a.shape[1] - 1, a.shape[0] - 1] == sub_dims[z], f"xyz: zone {z} dims {a.shape}")
        pts = a.reshape(-1, 2)
        dist = np.abs(pts[:, None, :] - xy[None, :, :]).max(axis=2)
        near = dist.argmin(axis=1)
        dev = float(dist[np.arange(len(pts)), near].max())
        maxdev = max(maxdev, dev)
        check(dev <= TOL, f"xyz: zone {z} point off our nodes by {dev:g}")
        seen.update(near.tolist())
    check(len(seen) == n_nodes, f"xyz: zones cover {len(seen)} of {n_nodes} nodes")
    conn = json.load(open(base + ".xyz.json"))
    nint = 0

    def side_pts(s):
        zone = za[s["zone"]]
        (i0, j0), (i1, j1) = s["from"], s["to"]
        n = max(abs(i1 - i0), abs(j1 - j0))
        return np.array([zone[j0 + (j1 - j0) * t // n, i0 + (i1 - i0) * t // n] for t in range(n + 1)])

    for itf in conn["interfaces"]:
        pa, pb = side_pts(itf["a"]), side_pts(itf["b"])
        check(pa.shape == pb.shape and np.max(np.abs(pa - pb)) <= TOL, f"xyz.json: interface {itf} does not match")
        nint += 1
    # every zone side point is on an interface or on the named boundary,
    # and the boundary runs add up to each name's edges
    bd_edges = {}
    for bd in conn["boundary"]:
        check(bd["name"] in bnames, f"xyz.json: boundary side with unknown name {bd['name']}")
        (i0, j0), (i1, j1) = bd["side"]["from"], bd["side"]["to"]
        bd_edges[bd["name"]] = bd_edges.get(bd["name"], 0) + max(abs(i1 - i0), abs(j1 - j0))
    check(bd_edges == {nm: b["edges"] for nm, b in bnames.items()}, f"xyz.json: boundary edges {bd_edges}")
    side_edges = sum(2 * (d[0] + d[1]) for d in sub_dims)
    if_edges = sum(max(abs(t["a"]["to"][0] - t["a"]["from"][0]), abs(t["a"]["to"][1] - t["a"]["from"][1])) for t in conn["interfaces"])
    check(side_edges == 2 * if_edges + sum(bd_edges.values()), f"xyz.json: {side_edges} zone side edges, {if_edges} on interfaces, {sum(bd_edges.values())} on the boundary")
    results["xyz"] = {"max_dev": maxdev, "interfaces": nint}

    # SVG: well-formed, one outline per sub-block, one label per block vertex
    root = ET.parse(base + ".svg").getroot()
    ns = "{http://www.w3.org/2000/svg}"
    groups = {g.get("id"): g for g in root.iter(ns + "g")}
    check(len(groups["blocking"].findall(ns + "polygon")) == len(sub_names), "svg: outlines")
    labels = [t.text for t in groups["vertices"].findall(ns + "text")]
    check(labels == [v["name"] for v in summary["block_vertices"]], "svg: vertex labels")
    nlines = len(groups["mesh"].findall(ns + "line"))
    results["svg"] = {"mesh_lines": nlines}

    if foam:
        results["foam"] = check_foam(foam, xy, n_cells, boundary_nodes, foam_exact)
    print(json.dumps(results, sort_keys=True))


def read_foam_points(path):
    data = open(path, "rb").read()
    hdr_end = data.index(b"}", data.index(b"FoamFile")) + 1
    fmt = re.search(r"format\s+(\w+);", data[:hdr_end].decode()).group(1)
    body = data[hdr_end:]
    if fmt == "ascii":
        body = re.sub(rb"//[^\n]*|/\*.*?\*/", b"", body, flags=re.S)
    else:
        body = re.sub(rb"//[^\n]*", b"", body, count=1)
    m = re.search(rb"(\d+)\s*\(", body)
    n = int(m.group(1))
    if fmt == "ascii":
        inner = body[m.end() : body.rindex(b")")]
        return np.array(re.findall(rb"[-+0-9.eE]+", inner), dtype=float).reshape(n, 3)
    return np.frombuffer(body, dtype="<f8", count=3 * n, offset=m.end()).reshape(n, 3)


def check_foam(case, xy, n_cells, boundary_nodes, exact):
    owner = open(f"{case}/constant/polyMesh/owner").read()
    m = re.search(r"nCells:\s*(\d+)", owner)
    check(m is not None, "foam: no nCells note in owner")
    check(int(m.group(1)) == n_cells, f"foam: {m.group(1)} cells, expected {n_cells}")
    pts = read_foam_points(f"{case}/constant/polyMesh/points")
    front = pts[pts[:, 2] == 0][:, :2]
    check(len(front) == len(xy), f"foam: {len(front)} points at z=0, expected {len(xy)}")
    dist = np.abs(xy[:, None, :] - front[None, :, :]).max(axis=2).min(axis=1)
    bidx = np.array(sorted(boundary_nodes), dtype=int)
    dev_all, dev_b = float(dist.max()), float(dist[bidx].max())
    check(dev_b <= 1e-12, f"foam: boundary node off by {dev_b:g}")
    if exact:
        check(dev_all <= 1e-12, f"foam: node off by {dev_all:g}")
    return {"cells": n_cells, "max_dev_boundary": dev_b, "max_dev_all": dev_all}


if __name__ == "__main__":
    main()
