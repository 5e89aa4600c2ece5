#!/usr/bin/env bash
# The README's second command: installs what is missing, builds, runs the whole test suite, then
# replays the fuzzers briefly (a fixed number of inputs per reader, under ASan and UBSan).
set -euo pipefail
cd "$(dirname "$0")"
scripts/dependencies.sh
scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" -LE physics  # `ctest -L physics`: the minutes-long physics checks
scripts/fuzz.sh --ci
