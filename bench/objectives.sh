#!/usr/bin/env bash
# Every `choose` objective on the 7.4M-variant family of `pair` with
# N = [400, 200, 250, 350], and a `variants` table of 461,439 vectors
# (N = [160, 80, 100, 140]), whole `blk` processes, median of REPS (3).
# With BEFORE=/other/build/blk both builds run alternately in one run and
# the table gives their ratio (bench/README.md, "choose objectives").
#
#   bash bench/objectives.sh
#   BEFORE=/tmp/blk_old bash bench/objectives.sh
set -euo pipefail
REPS=${REPS:-3}
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cargo build --release --quiet --manifest-path "$ROOT/Cargo.toml"
BLK="$ROOT/target/release/blk"
# shellcheck source=bench/lib.sh
source "$ROOT/bench/lib.sh"
W=$(mktemp -d /tmp/blk-objectives.XXXXXX)
trap 'rm -rf "$W"' EXIT
cd "$W"
QUAD='quad((0, 0), (1, 0), (1, 1), (0, 1))'
cases=(max_min_angle max_min_element_angle min_elements variants)
for o in max_min_angle max_min_element_angle min_elements; do
  printf 'block B = %s divisions [400, 200, 250, 350]\nrefine B with pair(choose = %s)\nprint B.n\n' "$QUAD" "$o" >"$o.blk"
done
printf 'block B = %s divisions [160, 80, 100, 140]\nvariants B with pair()\nprint B.variants.count\n' "$QUAD" >variants.blk
if [ -n "${BEFORE:-}" ]; then
  printf '| run (result) | before s | after s | before / after |\n|---|---|---|---|\n'
else
  printf '| run (result) | s |\n|---|---|\n'
fi
for c in "${cases[@]}"; do
  if [ -n "${BEFORE:-}" ]; then
    run_timed "b_$c" "$BEFORE" run "$c.blk"
  fi
  run_timed "a_$c" "$BLK" run "$c.blk"
  # the same choice (or count) from both builds
  if [ -n "${BEFORE:-}" ] && ! cmp -s "log.b_$c" "log.a_$c"; then
    echo "$c: the builds print different results" >&2
    diff "log.b_$c" "log.a_$c" >&2 || true
    exit 1
  fi
  a=T_a_$c
  if [ -n "${BEFORE:-}" ]; then
    b=T_b_$c
    echo "| $c ($(tail -n 1 "log.a_$c")) | ${!b} | ${!a} | $(awk -v x="${!b}" -v y="${!a}" 'BEGIN { printf "%.1f", x / y }') |"
  else
    echo "| $c ($(tail -n 1 "log.a_$c")) | ${!a} |"
  fi
done
