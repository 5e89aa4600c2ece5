#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, AddressSanitizer and UndefinedBehaviorSanitizer) into
# build-fuzz/ and runs each on its seed corpus in tests/fuzz/corpus/NAME (seeds and past findings).
#   scripts/fuzz.sh --ci            a fixed number of inputs per target from a fixed seed (about
#                                   a minute and a half in all here; run_tests.sh runs this)
#   scripts/fuzz.sh 600 [--keep]    ten minutes a target; --keep merges new inputs into the corpus
# Prints each target's executions; exits 1 on a finding (its input is left in build-fuzz/findings).
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-20}
keep=${2:-}
targets=(${PTDOE_FUZZ_TARGETS:-plan scene csv layer dump store})  # PTDOE_FUZZ_TARGETS="store" for one
# Inputs a target runs in --ci mode: about 15 s each on this machine.
declare -A ci_runs=([plan]=12000 [scene]=30000 [csv]=30000 [layer]=150000 [dump]=150000 [store]=2000)
# -O1 with line tables: quick to build, and the sanitizers' reports still name the lines.
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DPTDOE_FUZZ=ON -DPTDOE_BUILD_TESTS=OFF -DPTDOE_NATIVE=OFF >/dev/null
mkdir -p build-fuzz
if ! cmake --build build-fuzz -j "$(nproc)" --target "${targets[@]/#/fuzz_}" >build-fuzz/build.log 2>&1; then
  cat build-fuzz/build.log >&2
  exit 1
fi
findings=build-fuzz/findings
mkdir -p "$findings"
# A huge allocation fails as it does without the sanitizer (malloc returns null, new throws), so
# that HDF5 can refuse a damaged file as it does in production; HDF5's own leaks on those error
# paths are suppressed (tests/lsan.supp), ours are not.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:allocator_may_return_null=1
export LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
total=0
failed=0
started=$SECONDS
for target in "${targets[@]}"; do
  scratch=$(mktemp -d)
  options=(-timeout=10 -rss_limit_mb=4096 -max_len=131072 -artifact_prefix="$findings/${target}_" -print_final_stats=1)
  [[ -f tests/fuzz/$target.dict ]] && options+=(-dict="tests/fuzz/$target.dict")
  if [[ $mode == --ci ]]; then
    options+=(-runs="${ci_runs[$target]}" -seed=1)
  else
    options+=(-max_total_time="$mode")
  fi
  log=build-fuzz/fuzz_$target.log
  begin=$SECONDS
  if build-fuzz/tests/fuzz/fuzz_"$target" "$scratch" tests/fuzz/corpus/"$target" "${options[@]}" >"$log" 2>&1; then
    status=ok
  else
    status="FINDING (see $log and $findings)"
    failed=1
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || true)
  total=$((total + ${runs:-0}))
  printf 'fuzz_%-6s %9s executions in %4ss: %s\n' "$target" "${runs:-0}" "$((SECONDS - begin))" "$status"
  if [[ $keep == --keep ]]; then
    build-fuzz/tests/fuzz/fuzz_"$target" -merge=1 tests/fuzz/corpus/"$target" "$scratch" >/dev/null 2>&1 || true
  fi
  rm -rf "$scratch"
done
echo "fuzzing: $total executions in all in $((SECONDS - started)) s"
exit $failed
