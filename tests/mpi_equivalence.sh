#!/usr/bin/env bash
# `mpirun -np 2 lgsim sweep|tune` gives the single-process outputs (issue 9 item 3): samples.csv byte for byte;
# for the tuner the best gains file, the convergence history (all but the wall-time column) and the summary (all
# but wall time, threads and processes). Usage: mpi_equivalence.sh LGSIM MPIEXEC SOURCE_DIR
set -euo pipefail
lgsim=$1 mpiexec=$2 src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mpi=("$mpiexec" --allow-run-as-root --oversubscribe -np 2)
fail=0

sweep=(sweep "$src/scenarios/paper_mixed_runway.yaml" --robustness --vary 'controller.slip_ref=uniform(0.09,0.11)'
       --samples 6 --seed 5 --threads 1 --set end.time_max_s=40)
"$lgsim" "${sweep[@]}" --out "$work/sweep1" >/dev/null
"${mpi[@]}" "$lgsim" "${sweep[@]}" --out "$work/sweep2" >/dev/null
if cmp "$work/sweep1/samples.csv" "$work/sweep2/samples.csv"; then echo "sweep: samples.csv identical"; else fail=1; fi

tune=(tune "$src/scenarios/dry.yaml" --particles 5 --iterations 3 --seed 4 --bounds wide --threads 1)
"$lgsim" "${tune[@]}" --out "$work/tune1" >/dev/null
"${mpi[@]}" "$lgsim" "${tune[@]}" --out "$work/tune2" >/dev/null
if cmp "$work/tune1/best_gains.yaml" "$work/tune2/best_gains.yaml"; then echo "tune: best_gains.yaml identical"; else fail=1; fi
if diff <(cut -d, -f1-6 "$work/tune1/convergence.csv") <(cut -d, -f1-6 "$work/tune2/convergence.csv"); then
  echo "tune: convergence identical"
else
  fail=1
fi
strip() { grep -vE '"(wall_time_s|threads|processes)"' "$1"; }
if diff <(strip "$work/tune1/summary.json") <(strip "$work/tune2/summary.json"); then echo "tune: summary identical"; else fail=1; fi
grep -q '"processes": 2' "$work/tune2/summary.json" || { echo "tune: the MPI run did not use 2 processes"; fail=1; }
# A checkpoint is rank 0's (it holds the whole swarm): a single-process run interrupted after its first iteration
# resumes under mpirun -np 2 to the uninterrupted result.
tune3=(tune "$src/scenarios/dry.yaml" --particles 5 --iterations 4 --seed 4 --bounds wide --threads 1)
"$lgsim" "${tune3[@]}" --out "$work/tune3" >/dev/null
"$lgsim" "${tune3[@]}" --out "$work/tune4" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 3000); do [ -e "$work/tune4.partial/checkpoint.json" ] && break; sleep 0.01; done
kill -INT $pid 2>/dev/null || true
wait $pid && code=0 || code=$?
if [ "$code" = 130 ]; then
  "${mpi[@]}" "$lgsim" "${tune3[@]}" --resume "$work/tune4" >/dev/null
  if cmp "$work/tune3/best_gains.yaml" "$work/tune4/best_gains.yaml" &&
     diff <(cut -d, -f1-6 "$work/tune3/convergence.csv") <(cut -d, -f1-6 "$work/tune4/convergence.csv"); then
    echo "tune: resumed under mpirun to the uninterrupted result"
  else
    fail=1
  fi
  [ ! -e "$work/tune4.partial" ] || { echo "tune: the checkpoint outlived the result"; fail=1; }
else
  echo "tune: the interrupted run ended with $code, not 130"; fail=1
fi
exit $fail
