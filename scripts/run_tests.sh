#!/usr/bin/env bash
# The test suite: installs what is missing, builds Release with the tests and runs them (ctest), then the same suite
# under AddressSanitizer and UndefinedBehaviorSanitizer (scripts/run_sanitizers.sh, build-sanitize/), then fuzzes
# the input paths for about a minute (scripts/fuzz.sh, clang/libFuzzer, build-fuzz/). Any failure stops it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
bash scripts/run_sanitizers.sh
bash scripts/fuzz.sh
