# Shared by the bench/*.sh scripts that time whole processes: source it.
# PRECISION (default 3) is the number of decimals of the times.

median() { sort -g | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }
run_timed() { # run_timed NAME CMD...: sets T_NAME (median s), M_NAME (median MB)
  local name=$1; shift
  local ts=() ms=() i t0 t1 rss
  for ((i = 0; i < REPS; i++)); do
    t0=$EPOCHREALTIME
    /usr/bin/time -v -o "time.$name" "$@" >"log.$name" 2>&1 || { cat "log.$name" >&2; exit 1; }
    t1=$EPOCHREALTIME
    ts+=("$(awk -v a="$t0" -v b="$t1" -v p="${PRECISION:-3}" 'BEGIN { printf "%.*f", p, b - a }')")
    rss=$(awk -F: '/Maximum resident set size/ { gsub(/ /, "", $2); print $2 }' "time.$name")
    ms+=("$(awk -v k="$rss" 'BEGIN { printf "%.0f", k / 1024 }')")
  done
  printf -v "T_$name" '%s' "$(printf '%s\n' "${ts[@]}" | median)"
  printf -v "M_$name" '%s' "$(printf '%s\n' "${ms[@]}" | median)"
  echo "  $name: ${ts[*]} s, ${ms[*]} MB" >&2
}
