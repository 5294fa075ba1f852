#!/usr/bin/env python3
"""Writes one mesh the way other tools write it, for `blk view`'s readers
(tests/view.rs): meshio (.vtu binary with zlib compression, .vtu ASCII,
legacy .vtk, Gmsh 2.2 ASCII and binary) and the Gmsh API
(its own 2.2 and 4.1 writers, ASCII and binary).

Usage: write_others.py MESH OUTDIR. Prints a JSON line listing the files.
"""
import json
import os
import sys

import meshio

src, out = sys.argv[1], sys.argv[2]
m = meshio.read(src)
# only the cells of the mesh's own dimension: meshio's writers drop the
# physical names anyway
kind = "hexahedron" if any(c.type == "hexahedron" for c in m.cells) else "quad"
cells = [c for c in m.cells if c.type == kind]
mesh = meshio.Mesh(m.points, cells)
files = []


def put(name, **kw):
    path = os.path.join(out, name)
    meshio.write(path, mesh, **kw)
    files.append(name)


put("meshio.vtu")  # binary, zlib-compressed (meshio's default)
put("meshio.ascii.vtu", binary=False)
put("meshio.vtk")  # legacy binary (meshio writes version 5.1)
put("meshio.ascii.vtk", binary=False)
put("meshio22.msh", file_format="gmsh22", binary=False)
put("meshio22.bin.msh", file_format="gmsh22", binary=True)

import gmsh  # noqa: E402

gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
gmsh.open(src)
for version, binary, name in [
    (2.2, 0, "gmsh22.msh"),
    (2.2, 1, "gmsh22.bin.msh"),
    (4.1, 0, "gmsh41.msh"),
    (4.1, 1, "gmsh41.bin.msh"),
]:
    gmsh.option.setNumber("Mesh.MshFileVersion", version)
    gmsh.option.setNumber("Mesh.Binary", binary)
    gmsh.option.setNumber("Mesh.SaveAll", 0)
    gmsh.write(os.path.join(out, name))
    files.append(name)
gmsh.finalize()
print(json.dumps({"files": files}))
