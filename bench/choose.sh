#!/usr/bin/env bash
# `choose` in a network: a 20 × 20 grid of unit blocks whose rows 5 and 15
# are pair_apart transitions (64 -> 32 and 32 -> 64 divisions, internal
# numbers chosen by max_min_angle), written to binary .msh. Each template
# block is built when refined, inside the network and when written; the
# choice is made once (bench/README.md, "choose.sh").
#
#   bash bench/choose.sh                         # this build
#   BLK=/other/build/blk bash bench/choose.sh    # another build, same script
set -euo pipefail
REPS=${REPS:-5}
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
if [ -z "${BLK:-}" ]; then
  cargo build --release --quiet --manifest-path "$ROOT/Cargo.toml"
  BLK="$ROOT/target/release/blk"
fi
SCRATCH=$(mktemp -d /tmp/blk-choose.XXXXXX)
trap 'rm -rf "$SCRATCH"' EXIT
cd "$SCRATCH"
python3 - <<'PY'
n, lines, names = 20, [], []
for j in range(n):
    for i in range(n):
        b = f"B{j}_{i}"
        names.append(b)
        q = f"quad(({i}, {j}), ({i + 1}, {j}), ({i + 1}, {j + 1}), ({i}, {j + 1}))"
        if j == 5:
            lines += [f"block {b} = {q} divisions [64, 32, 32, 32]",
                      f"refine {b} with pair_apart(choose = max_min_angle)"]
        elif j == 15:
            lines += [f"block {b} = {q} divisions [32, 32, 64, 32]",
                      f"refine {b} with pair_apart(choose = max_min_angle, corner = 2)"]
        else:
            nx = 64 if j < 5 or j > 15 else 32
            lines.append(f"block {b} = {q} divisions [{nx}, 32, {nx}, 32]")
lines += [f"let W = network({', '.join(names)})", 'write W "w.msh" binary']
open("net.blk", "w").write("\n".join(lines) + "\n")
PY
median() { sort -g | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }
ts=()
for ((i = 0; i < REPS; i++)); do
  t0=$EPOCHREALTIME
  "$BLK" run net.blk --out out >/dev/null
  ts+=("$(awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.4f", b - a }')")
done
echo "20x20 network, 40 pair_apart(choose), 605 440 quads to binary .msh: $(printf '%s\n' "${ts[@]}" | median) s (median of $REPS: ${ts[*]})"
