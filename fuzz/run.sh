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
# the binaries built now are the ones run (`cargo fuzz run` would rebuild
# from whatever the sources are by then)
bin="target/$(rustc -vV | sed -n 's/^host: //p')/release"

for t in "${targets[@]}"; do
  mkdir -p "corpus/$t" "artifacts/$t"
  log="$(mktemp)"
  echo "== fuzz $t: $secs s"
  before=$(find "artifacts/$t" -type f | wc -l)
  if ! "$bin/$t" -artifact_prefix="artifacts/$t/" -dict=blk.dict -max_total_time="$secs" \
      -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 "corpus/$t" ../scripts >"$log" 2>&1; then
    tail -n 60 "$log"
    after=$(find "artifacts/$t" -type f | wc -l)
    if [ "$after" -gt "$before" ]; then
      echo "fuzz $t: FINDING (input saved under fuzz/artifacts/$t/)" >&2
    else
      echo "fuzz $t: the fuzzer failed without a finding (see the log above)" >&2
    fi
    rm -f "$log"
    exit 1
  fi
  # the last status line (coverage, features, corpus) and the final stats
  grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -n 1 || true
  grep -E '^stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb)' "$log" || true
  echo "corpus: $(find "corpus/$t" -type f | wc -l) files"
  rm -f "$log"
done
