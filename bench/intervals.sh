#!/usr/bin/env bash
# Interval assignment on size-driven grids with automatic transitions:
# whole-process time of `blk run` (release) on generated networks.
#   sized NXxNY : rows 0.5, 1, 1.5 high (as scripts/sized.blk), field 0.04 + 0.12 y
#   saw 100x100 : unit blocks, a sawtooth field 0.08 + 0.1 (y mod 5) (a transition
#                 row every few rows: the hardest case, one component of 12,140 variables)
# Usage: bash bench/intervals.sh [RUNS]   (median of RUNS, default 3)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-3}
cargo build --release --quiet
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 - "$work" <<'PY'
import sys
out = sys.argv[1]
def grid(nx, ny, path, field, heights):
    lines = [f'let h = field({field})']
    names = []
    y = [0.0]
    for j in range(ny):
        y.append(y[-1] + heights[j % len(heights)])
    for j in range(ny):
        for i in range(nx):
            n = f'B{i}_{j}'
            names.append(n)
            lines.append(f'block {n} = quad(({i}, {y[j]}), ({i+1}, {y[j]}), ({i+1}, {y[j+1]}), ({i}, {y[j+1]}))')
    lines.append(f'let W = network({", ".join(names)}, size = h, transitions = 1.6)')
    lines.append('print W.elements')
    open(f'{out}/{path}.blk', 'w').write('\n'.join(lines) + '\n')
for nx, ny in [(8, 3), (20, 20), (100, 100)]:
    grid(nx, ny, f'sized_{nx}x{ny}', '0.04 + 0.12 * y', [0.5, 1.0, 1.5])
grid(100, 100, 'saw_100x100', '0.08 + 0.1 * (y - 5 * floor(y / 5))', [1.0])
PY
for f in sized_8x3 sized_20x20 sized_100x100 saw_100x100; do
  times=()
  for _ in $(seq "$runs"); do
    s=$(date +%s%N)
    target/release/blk run "$work/$f.blk" > "$work/out.txt" 2>&1 || { echo "$f failed:"; head -3 "$work/out.txt"; break; }
    e=$(date +%s%N)
    times+=("$(( (e - s) / 1000000 ))")
  done
  med=$(printf '%s\n' "${times[@]}" | sort -n | sed -n "$(( (${#times[@]} + 1) / 2 ))p")
  echo "$f: ${med} ms ($(head -1 "$work/out.txt") elements)"
done
