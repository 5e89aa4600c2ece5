#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, AddressSanitizer and UndefinedBehaviorSanitizer) into
# build-fuzz/ and runs each for SECONDS (default 20) on its seed corpus in tests/fuzz/corpus/NAME.
# New inputs go to a scratch folder, so the committed corpus only changes when you ask:
#   scripts/fuzz.sh 600 --keep      # ten minutes each, interesting new inputs merged into the corpus
# Prints each target's executions; exits 1 on a finding (the input is left in build-fuzz/findings).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
keep=${2:-}
targets=(plan scene csv layer dump store)
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DPTDOE_FUZZ=ON -DPTDOE_BUILD_TESTS=ON -DPTDOE_NATIVE=OFF >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target "${targets[@]/#/fuzz_}" >/dev/null
findings=build-fuzz/findings
mkdir -p "$findings"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
total=0
failed=0
for target in "${targets[@]}"; do
  scratch=$(mktemp -d)
  dictionary=()
  [[ -f tests/fuzz/$target.dict ]] && dictionary=(-dict="tests/fuzz/$target.dict")
  log=build-fuzz/fuzz_$target.log
  if build-fuzz/tests/fuzz/fuzz_"$target" "$scratch" tests/fuzz/corpus/"$target" "${dictionary[@]}" \
       -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -max_len=131072 \
       -artifact_prefix="$findings/${target}_" -print_final_stats=1 >"$log" 2>&1; then
    status=ok
  else
    status="FINDING (see $log and $findings)"
    failed=1
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || echo 0)
  total=$((total + ${runs:-0}))
  printf 'fuzz_%-6s %10s executions in %ss: %s\n' "$target" "${runs:-0}" "$seconds" "$status"
  if [[ $keep == --keep ]]; then
    build-fuzz/tests/fuzz/fuzz_"$target" -merge=1 tests/fuzz/corpus/"$target" "$scratch" >/dev/null 2>&1 || true
  fi
  rm -rf "$scratch"
done
echo "fuzzing: $total executions in all"
exit $failed
