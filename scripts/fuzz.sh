#!/usr/bin/env bash
# Fuzzes the input paths with libFuzzer (clang, -fsanitize=fuzzer,address,undefined): the scenario loader, the
# aircraft loader, the ADRC gains file and --set overrides, each for FUZZ_SECONDS (default 15 s, so about a minute
# in all), starting from its regression corpus tests/fuzz/corpus/<target>/. New inputs that raise coverage go to
# build-fuzz/corpus/<target>/ (not the repository); an input that crashes, hangs (> 10 s) or trips a sanitizer is
# written to build-fuzz/artifacts/ and fails the script: fix the bug, then copy the input into
# tests/fuzz/corpus/<target>/ so that the ordinary tests replay it (ctest fuzz_corpus_<target>).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
seconds="${FUZZ_SECONDS:-15}"
san="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLGSIM_BUILD_TESTS=OFF \
  -DLGSIM_BUILD_BENCH=OFF -DLGSIM_FUZZ=ON -DCMAKE_CXX_FLAGS="$san -fsanitize=fuzzer-no-link" \
  -DCMAKE_EXE_LINKER_FLAGS="$san" >/dev/null
targets=(scenario_file aircraft_file gains_file set_override)
cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]/#/fuzz_}"
mkdir -p build-fuzz/artifacts
status=0
for t in "${targets[@]}"; do
  mkdir -p "build-fuzz/corpus/$t"
  echo "fuzz: $t for ${seconds} s"
  if ! ./build-fuzz/tests/fuzz/fuzz_"$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -artifact_prefix="build-fuzz/artifacts/${t}-" -print_final_stats=1 \
      "build-fuzz/corpus/$t" "tests/fuzz/corpus/$t" 2>build-fuzz/fuzz-"$t".log; then
    echo "fuzz: $t found a failure: see build-fuzz/fuzz-$t.log and build-fuzz/artifacts/" >&2
    tail -40 build-fuzz/fuzz-"$t".log >&2
    status=1
  fi
  grep -E "stat::number_of_executed_units|stat::new_units_added" build-fuzz/fuzz-"$t".log | sed "s/^/  $t: /" || true
done
exit "$status"
