#!/usr/bin/env bash
# Hash every file that every script in scripts/ (and scripts/errors/) writes, one line per file:
# "<script> <path below --out> <sha256>". A refactor must leave this list unchanged:
#   bash bench/output-hashes.sh > before.txt   (on the old commit)
#   bash bench/output-hashes.sh > after.txt && diff before.txt after.txt
# BLK=path/to/blk overrides the binary (default: a fresh release build).
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ -z "${BLK:-}" ]]; then
  cargo build --release --quiet
  BLK=target/release/blk
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
find scripts -name '*.blk' | LC_ALL=C sort | while read -r script; do
  out="$work/out"
  rm -rf "$out" && mkdir -p "$out"
  # scripts read files next to themselves; errors are part of the record (exit status too)
  status=0
  "$BLK" run "$script" --out "$out" >"$work/stdout" 2>"$work/stderr" || status=$?
  echo "$script exit=$status stdout=$(sha256sum <"$work/stdout" | cut -c1-16) stderr=$(sha256sum <"$work/stderr" | cut -c1-16)"
  (cd "$out" && find . -type f | LC_ALL=C sort | while read -r f; do
    echo "$script ${f#./} $(sha256sum <"$f" | cut -c1-16)"
  done)
done
