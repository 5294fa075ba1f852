#!/usr/bin/env bash
# blk serve: a keystroke to a redrawn picture, in Debian chromium, with the
# release build. Runs tests/web/page.mjs against `blk serve` on a copy of
# scripts/channel_loop.blk and prints its timings (median of 9 edits: the
# whole time, blk's run, and the page's part: request, SVG, drawing), for
# the whole channel's picture, a small block's, and the airfoil's 3D view.
# Usage: bash bench/serve.sh        (after scripts/ci/install-deps.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
dir=$(mktemp -d)
trap 'kill $server $server3d 2>/dev/null || true; rm -rf "$dir"' EXIT
mkdir -p "$dir/lib" "$dir/shots"
cp scripts/channel_loop.blk "$dir/"
cp scripts/lib/columns.blk "$dir/lib/"
mkdir -p "$dir/data"
cp scripts/airfoil.blk "$dir/"
cp scripts/data/naca0012.dat "$dir/data/"
printf 'block H = box((0, 0, 0), (2, 1, 1))\nrefine H with pair3d(n = [3, 2, 2, 2, 3, 2, 3], pattern = 4)\n' > "$dir/solid.blk"
./target/release/blk serve "$dir/channel_loop.blk" --port 0 > "$dir/serve.log" &
server=$!
for _ in $(seq 50); do grep -q http "$dir/serve.log" 2>/dev/null && break; sleep 0.1; done
url=$(grep -o 'http://[^ ]*' "$dir/serve.log")
report() {
  python3 -c '
import json, sys
r = json.loads(sys.stdin.read().splitlines()[-1])
print("keystroke to picture (%s): median %.1f ms, max %.1f (blk run %.1f ms, page %.1f ms)" % (sys.argv[1], r["median"], r["max"], r["run"], r["page"]))
' "$1"
}
# the whole channel (2,080 elements): its wall row 0.3 → 0.4, 0.5, 0.3, …
node tests/web/keystroke.mjs "$url" "param h = 0." 3 | report "the channel, 2,080 elements"
# the browser test's own timing: a 9-element block added to the script,
# in chromium with SwiftShader (for the WebGL view)
node tests/web/page.mjs "$url" "$dir/channel_loop.blk" "$dir/shots" "$dir/solid.blk" \
  | python3 -c 'import json,sys; print(json.dumps(json.loads(sys.stdin.read().splitlines()[-1])["redraw_ms"]))' \
  | report "a block of 9 elements, SwiftShader"
# a 3D view: the airfoil's extruded mesh (17,584 boundary faces), its wall
# cell height edited (0.002 → 0.003, 0.004, …), timed until the WebGL
# frame is rastered
./target/release/blk serve "$dir/airfoil.blk" --port 0 > "$dir/serve3d.log" &
server3d=$!
for _ in $(seq 50); do grep -q http "$dir/serve3d.log" 2>/dev/null && break; sleep 0.1; done
url3d=$(grep -o 'http://[^ ]*' "$dir/serve3d.log")
node tests/web/keystroke.mjs "$url3d" "let h = 0.00" 2 | report "the airfoil's 3D view, 17,584 faces"
