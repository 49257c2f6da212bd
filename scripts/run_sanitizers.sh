#!/usr/bin/env bash
# The whole test suite built and run under AddressSanitizer and UndefinedBehaviorSanitizer (CMake preset
# `sanitize`, folder build-sanitize/): any memory error, leak or undefined behaviour fails a test. The mpirun
# equivalence test is left out there: Open MPI itself is not leak-clean under LeakSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
cmake --preset sanitize >/dev/null
cmake --build --preset sanitize -j"$(nproc)"
ctest --preset sanitize -j"$(nproc)"
