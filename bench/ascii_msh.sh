#!/usr/bin/env bash
# 1M quads to ASCII Gmsh .msh against the write bandwidth: whole-process
# medians of blk generating only, writing ASCII .msh, writing binary .msh,
# and `dd conv=fdatasync` of as many bytes as the ASCII file (issue 12's
# goal: ASCII ≤ 3× dd, binary ≤ 2×).
#   bash bench/ascii_msh.sh            (REPS=5 by default)
#   BLK=/path/to/other/blk bash bench/ascii_msh.sh   (another build)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
REPS=${REPS:-5}
. "$root/bench/lib.sh"
if [ -z "${BLK:-}" ]; then
  (cd "$root" && cargo build --release --quiet)
  BLK=$root/target/release/blk
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
# one corner off the square: coordinates with many digits, no ties
quad='block B = quad((0, 0), (1, 0), (1, 1), (0, 1.001)) divisions [1000, 1000, 1000, 1000]'
printf '%s\nlet e = B.min_scaled_jacobian\n' "$quad" > gen.blk
printf '%s\nwrite B "b.msh"\n' "$quad" > ascii.blk
printf '%s\nwrite B "b.msh" binary\n' "$quad" > binary.blk
run_timed generate "$BLK" run gen.blk --out out
run_timed ascii "$BLK" run ascii.blk --out out
size=$(stat -c %s out/b.msh)
run_timed binary "$BLK" run binary.blk --out out
count=$(( (size + 1048575) / 1048576 ))
run_timed dd dd if=/dev/zero of=dd.bin bs=1M count="$count" conv=fdatasync
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }
echo "date $(date -u +%Y-%m-%dT%H:%MZ), $(nproc) cores, median of $REPS; ASCII file $size bytes"
echo "generate only      $T_generate s"
echo "ASCII .msh         $T_ascii s, $M_ascii MB   $(ratio "$T_ascii" "$T_dd")x dd"
echo "binary .msh        $T_binary s, $M_binary MB   $(ratio "$T_binary" "$T_dd")x dd (of the ASCII size)"
echo "dd conv=fdatasync  $T_dd s"
