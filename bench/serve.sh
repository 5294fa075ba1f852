#!/usr/bin/env bash
# blk serve: a keystroke to a redrawn picture, in Debian chromium, with the
# release build. Runs tests/web/page.mjs against `blk serve` on a copy of
# scripts/channel_loop.blk and prints its timings (median of 9 edits: the
# whole time, blk's run, and the page's part: request, SVG, drawing).
# Usage: bash bench/serve.sh        (after scripts/ci/install-deps.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
dir=$(mktemp -d)
trap 'kill $server 2>/dev/null || true; rm -rf "$dir"' EXIT
mkdir -p "$dir/lib" "$dir/shots"
cp scripts/channel_loop.blk "$dir/"
cp scripts/lib/columns.blk "$dir/lib/"
printf 'block H = box((0, 0, 0), (2, 1, 1))\nrefine H with pair3d(n = [3, 2, 2, 2, 3, 2, 3], pattern = 4)\n' > "$dir/solid.blk"
./target/release/blk serve "$dir/channel_loop.blk" --port 0 > "$dir/serve.log" &
server=$!
for _ in $(seq 50); do grep -q http "$dir/serve.log" 2>/dev/null && break; sleep 0.1; done
url=$(grep -o 'http://[^ ]*' "$dir/serve.log")
node tests/web/page.mjs "$url" "$dir/channel_loop.blk" "$dir/shots" "$dir/solid.blk" \
  | python3 -c 'import json,sys; r=json.loads(sys.stdin.read().splitlines()[-1])["redraw_ms"]; print("keystroke to picture: median %.1f ms (blk run %.1f ms, page %.1f ms)" % (r["median"], r["run"], r["page"]))'
