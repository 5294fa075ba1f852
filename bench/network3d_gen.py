#!/usr/bin/env python3
"""A 3D network benchmark script: N × N × N unit boxes, D divisions each way,
R interior blocks (seeded random choice) refined by pair3d's 8-part pattern
(outer numbers 2 (t + s) = D, so the neighbours keep theirs).

Usage: bench/network3d_gen.py N D R > net.blk   (D even; see bench/network3d.sh)
"""
import sys
n=int(sys.argv[1]); d=int(sys.argv[2]); refined=int(sys.argv[3])
lines=[]
names=[]
import random
random.seed(1)
interior=[(i,j,k) for i in range(1,n-1) for j in range(1,n-1) for k in range(1,n-1)]
pick=set(random.sample(interior, min(refined,len(interior))))
h=d//2
for i in range(n):
  for j in range(n):
    for k in range(n):
      nm=f"B{i}_{j}_{k}"; names.append(nm)
      if (i,j,k) in pick:
        lines.append(f"block {nm} = box(({i}, {j}, {k}), ({i+1}, {j+1}, {k+1}))")
        # pattern 8: outer 2(t+s) = d
        t=h//2; s=h-t
        lines.append(f"refine {nm} with pair3d(n = [{t}, {t}, {t}, {s}, {s}, {s}, 2], pattern = 8)")
      else:
        lines.append(f"block {nm} = box(({i}, {j}, {k}), ({i+1}, {j+1}, {k+1})) divisions [{d}, {d}, {d}]")
lines.append(f"let W = network({', '.join(names)})")
lines.append("print W.elements")
lines.append('write W "w/constant/polyMesh" binary')
print("\n".join(lines))
