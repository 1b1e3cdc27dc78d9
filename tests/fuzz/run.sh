#!/usr/bin/env bash
# Runs every libFuzzer target of a DAVIT_FUZZ build for a bounded time (`make fuzz`).
#   tests/fuzz/run.sh BUILD_DIR [SECONDS] [TARGET...]
# SECONDS per target (default 60). Each target starts from its seed folders (BUILD_DIR/
# tests/fuzz/fuzz_<t>.seeds) and keeps what it learns in BUILD_DIR/fuzz-corpus/<t>; crash,
# leak and timeout inputs go to BUILD_DIR/fuzz-findings/<t>/; tests/fuzz/dict/<t>.dict, when
# present, is the target's dictionary of keywords. Prints the executions, the
# coverage and any finding of each target; exits 1 when a target found something.
set -uo pipefail
build=${1:?usage: run.sh BUILD_DIR [SECONDS] [TARGET...]}
seconds=${2:-60}
shift $(( $# >= 2 ? 2 : 1 ))
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(gdf nemoh stl study vessel cache_rows)
fi
status=0
summary=()
for t in "${targets[@]}"; do
  exe="$build/tests/fuzz/fuzz_$t"
  seeds_file="$build/tests/fuzz/fuzz_$t.seeds"
  if [ ! -x "$exe" ] || [ ! -f "$seeds_file" ]; then
    echo "fuzz: $exe is not built (configure with the fuzz preset)" >&2
    exit 2
  fi
  corpus="$build/fuzz-corpus/$t"
  findings="$build/fuzz-findings/$t"
  log="$build/fuzz-logs/$t.log"
  mkdir -p "$corpus" "$findings" "$(dirname "$log")"
  mapfile -t seeds < <(grep -v '^$' "$seeds_file")
  dict=()
  here=$(dirname "$0")
  if [ -f "$here/dict/$t.dict" ]; then
    dict=(-dict="$here/dict/$t.dict")
  fi
  echo "fuzz: $t for ${seconds} s (log $log)"
  # -seed fixed so that a run can be repeated; -timeout: an input taking 10 s is a finding.
  nice -n 10 "$exe" "$corpus" "${seeds[@]}" -max_total_time="$seconds" -seed=1 -timeout=10 \
    -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 -artifact_prefix="$findings/" "${dict[@]}" \
    > "$log" 2>&1
  rc=$?
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$')
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$')
  cov=$(grep -o 'cov: [0-9]* ft: [0-9]*' "$log" | tail -1)
  crashes=$(find "$findings" -type f | sort)
  line="$t: ${execs:-?} executions, ${rate:-?}/s, ${cov:-no coverage line}, exit $rc"
  if [ -n "$crashes" ] || [ $rc -ne 0 ]; then
    status=1
    line="$line; FINDINGS: $(echo "$crashes" | tr '\n' ' ')"
    grep -m 3 -E 'ERROR: |fuzz finding:|runtime error' "$log" | sed 's/^/    /'
  fi
  echo "  $line"
  summary+=("$line")
done
echo "fuzz summary (${seconds} s each):"
printf '  %s\n' "${summary[@]}"
exit $status
