#!/usr/bin/env python3
"""Read a .pvtu blk wrote piece by piece with meshio, against the serial .vtu.

Usage: pvtu_pieces.py MESH.pvtu SERIAL.vtu

meshio has no .pvtu reader: the PUnstructuredGrid is parsed here (its
<Piece Source=…> entries, relative to the .pvtu) and every piece is read by
meshio. Prints {"pieces", "cells", "serial_cells", "points_matched" (every
piece point is a point of the serial mesh), "partitions_ok" (cell data
`partition` of piece k is k throughout), "sub_block_ok" (the cells of all
pieces, by centre and `sub_block`, are the serial mesh's)}.
"""

import json
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import meshio
import numpy as np


def cells_of(m):
    blocks = [c for c in m.cells]
    if len(blocks) != 1:
        raise SystemExit(f"pvtu_pieces: expected one cell block, got {len(blocks)}")
    return blocks[0].data


def centres(m):
    conn = cells_of(m)
    return m.points[conn].mean(axis=1)


def keyed(m, name="sub_block"):
    c = np.round(centres(m), 9)
    sb = np.asarray(m.cell_data[name][0]).reshape(-1, 1)
    rows = np.hstack([c, sb])
    return rows[np.lexsort(rows.T[::-1])]


def main():
    pvtu, serial = Path(sys.argv[1]), Path(sys.argv[2])
    root = ET.parse(pvtu).getroot()
    if root.get("type") != "PUnstructuredGrid":
        raise SystemExit(f"pvtu_pieces: {pvtu} is not a PUnstructuredGrid")
    sources = [p.get("Source") for p in root.iter("Piece")]
    s = meshio.read(serial)
    spts = {tuple(p) for p in np.round(s.points, 12)}
    pieces, ok_pts, ok_part, rows = [], True, True, []
    for k, src in enumerate(sources):
        m = meshio.read(pvtu.parent / src)
        pieces.append(m)
        ok_pts &= all(tuple(p) in spts for p in np.round(m.points, 12))
        ok_part &= bool(np.all(np.asarray(m.cell_data["partition"][0]) == k))
        rows.append(keyed(m))
    allrows = np.vstack(rows)
    allrows = allrows[np.lexsort(allrows.T[::-1])]
    print(json.dumps({
        "pieces": len(pieces),
        "cells": int(sum(len(cells_of(m)) for m in pieces)),
        "serial_cells": int(len(cells_of(s))),
        "points_matched": bool(ok_pts),
        "partitions_ok": bool(ok_part),
        "sub_block_ok": bool(allrows.shape == keyed(s).shape and np.array_equal(allrows, keyed(s))),
    }))


if __name__ == "__main__":
    main()
