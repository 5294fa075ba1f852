#!/usr/bin/env bash
# The REPL against `blk run` on the same statements, side by side in one run
# (bench/README.md, "repl.sh"): N `let`s, and N/4 blocks each read once.
# The REPL keeps the session to restore it after a failed input, so a
# session that copied its state per input would be quadratic here.
#
#   bash bench/repl.sh              # N = 4000
#   N=20000 REPS=7 bash bench/repl.sh
#   BLK=/path/to/other/blk bash bench/repl.sh   # another build, same inputs
set -euo pipefail
N=${N:-4000}
REPS=${REPS:-5}
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
if [ -z "${BLK:-}" ]; then
  cargo build --release --quiet --manifest-path "$ROOT/Cargo.toml"
  BLK="$ROOT/target/release/blk"
fi
SCRATCH=$(mktemp -d /tmp/blk-repl.XXXXXX)
trap 'rm -rf "$SCRATCH"' EXIT
cd "$SCRATCH"
python3 - "$N" <<'PY'
import sys
n = int(sys.argv[1])
with open("lets.blk", "w") as f:
    f.write("".join(f"let a{i} = {i} + 1\n" for i in range(n)))
with open("blocks.blk", "w") as f:
    for i in range(n // 4):
        f.write(f"block B{i} = quad(({i}, 0), ({i + 1}, 0), ({i + 1}, 1), ({i}, 1)) divisions [2, 2, 2, 2]\n")
        f.write(f"let e{i} = B{i}.elements\n")
PY
median() { sort -g | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }
secs() { local t0=$EPOCHREALTIME; "$@" >/dev/null 2>&1; awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.4f\n", b - a }'; }
for script in lets blocks; do
  run=() repl=()
  for ((i = 0; i < REPS; i++)); do   # alternating, so both see the same load
    run+=("$(secs "$BLK" run "$script.blk" --out out)")
    repl+=("$(secs sh -c "\"$BLK\" repl --out out < $script.blk")")
  done
  r=$(printf '%s\n' "${run[@]}" | median)
  p=$(printf '%s\n' "${repl[@]}" | median)
  awk -v s="$script" -v n="$N" -v r="$r" -v p="$p" \
    'BEGIN { printf "%-7s N=%-6d blk run %.3f s   blk repl %.3f s   repl/run %.2f\n", s, n, r, p, p / r }'
done
