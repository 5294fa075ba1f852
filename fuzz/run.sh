#!/usr/bin/env bash
# Fuzzes blk with cargo-fuzz (libFuzzer) on the stable toolchain.
#   bash fuzz/run.sh [SECONDS_PER_TARGET] [TARGET ...]     (default 60 s; parse check run)
# Seeds: every script and snapshot under scripts/ (read-only), grown into
# fuzz/corpus/TARGET; tokens from fuzz/blk.dict. A crash, a panic, a
# timeout (> 20 s for one input) or > 2 GB of memory is a finding: the input
# is saved under fuzz/artifacts/TARGET/ and the script fails.
set -euo pipefail
cd "$(dirname "$0")"
secs="${1:-60}"
shift || true
targets=("$@")
[ "${#targets[@]}" -gt 0 ] || targets=(parse check run)

if ! command -v cargo-fuzz >/dev/null 2>&1; then
  cargo install cargo-fuzz --locked --version 0.13.2
fi
export RUSTC_BOOTSTRAP=1
cargo fuzz build -s none

for t in "${targets[@]}"; do
  mkdir -p "corpus/$t"
  log="$(mktemp)"
  echo "== fuzz $t: $secs s"
  if ! cargo fuzz run "$t" -s none "corpus/$t" ../scripts -- \
      -dict=blk.dict -max_total_time="$secs" -timeout=20 -rss_limit_mb=2048 \
      -print_final_stats=1 >"$log" 2>&1; then
    tail -n 60 "$log"
    echo "fuzz $t: FINDING (input saved under fuzz/artifacts/$t/)" >&2
    rm -f "$log"
    exit 1
  fi
  # the last status line (coverage, features, corpus) and the final stats
  grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -n 1 || true
  grep -E '^stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb)' "$log" || true
  echo "corpus: $(find "corpus/$t" -type f | wc -l) files"
  rm -f "$log"
done
