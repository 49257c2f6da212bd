#!/usr/bin/env bash
# The whole test suite built and run under AddressSanitizer and UndefinedBehaviorSanitizer (CMake preset
# `sanitize`, folder build-sanitize/): any memory error, leak or undefined behaviour fails a test. The mpirun
# equivalence test is left out there (Open MPI itself is not leak-clean under LeakSanitizer), and so are the tests
# that run no instrumented code (the layering script, the node render tests), which the ordinary suite already runs.
# The preset compiles at -O1 -g1, the level AddressSanitizer is documented for: -O2 -g took about 1.6 times as long
# to compile (74 s against 48 s for models/multibody/multibody_model.cpp on the 2-core VM).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
cmake --preset sanitize >/dev/null
cmake --build --preset sanitize -j"$(nproc)"
ctest --preset sanitize -j"$(nproc)"
