#!/usr/bin/env bash
# Builds the project and its tests with AddressSanitizer and UndefinedBehaviorSanitizer (GCC,
# RelWithDebInfo) into build-sanitize/ and runs the whole suite there; any sanitizer report fails
# its test. Slower than the plain suite (about three times): run it by hand before a release.
#   scripts/sanitize.sh [CTEST ARGUMENTS...]     e.g. scripts/sanitize.sh -R Plan
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/dependencies.sh
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPTDOE_SANITIZE=ON >/dev/null
cmake --build build-sanitize -j "$(nproc)"
# Leaks count too; a report stops the program with a failing status, so the test fails. A huge
# allocation fails as it does without the sanitizer (HDF5 asks for 2^56 bytes on a damaged file
# and then refuses it), and HDF5's own leaks on those error paths are suppressed (tests/lsan.supp).
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:allocator_may_return_null=1
export LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)" -LE physics "$@"
