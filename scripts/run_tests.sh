#!/usr/bin/env bash
# The test suite: installs what is missing, builds Release with the tests, runs them with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
