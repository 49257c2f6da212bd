#!/usr/bin/env bash
# `mpirun -np 2 lgsim sweep|tune` gives the single-process outputs (issue 9 item 3): samples.csv byte for byte;
# for the tuner the best gains file, the convergence history (all but the wall-time column) and the summary (all
# but wall time, threads and processes); and checkpoints move between process counts both ways. Usage:
# mpi_equivalence.sh LGSIM MPIEXEC SOURCE_DIR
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

# A sweep's checkpoint is rank 0's (it gathers each batch's rows): a single-process sweep interrupted by SIGINT,
# resumed under mpirun -np 2 and interrupted again there, then resumed by one process, gives the uninterrupted
# samples.csv. 384 samples: batches of 32 with one process, 64 with two, so both interruptions find work left.
# Under mpirun the signal goes to the lgsim processes themselves (Open MPI's mpirun, signalled itself, passes it on
# as SIGTERM but kills the ranks a second later: README "Reliability"); in the second run to rank 1 only, so that
# this also checks that a signal to any one rank stops the whole sweep after rank 0 has saved the batch.
sweep5=(sweep "$src/scenarios/wet.yaml" --set model=reduced --vary 'initial.speed_mps=uniform(50,80)'
        --samples 384 --seed 2 --threads 1)
"$lgsim" "${sweep5[@]}" --out "$work/sweep5" >/dev/null
partial=$work/sweep6.partial
batches() { ls "$partial" | grep -c '^batch-'; }
# interrupt SIGNAL FILE TARGET COMMAND...: runs COMMAND, waits for FILE, sends SIGNAL to the command itself
# (TARGET self) or to its lgsim rank of that index (TARGET 0, 1, ...; `all` for every rank); returns its exit code.
interrupt() {
  local signal=$1 file=$2 target=$3
  shift 3
  "$@" >"$work/interrupted.log" 2>&1 &
  local pid=$! ranks= rank
  for _ in $(seq 1 3000); do [ -e "$file" ] && break; sleep 0.01; done
  if [ "$target" = self ]; then
    ranks=$pid
  else
    for rank in $(pgrep -P "$pid" -x lgsim); do  # Open MPI's mpirun starts the local ranks itself
      if [ "$target" = all ] || tr '\0' '\n' <"/proc/$rank/environ" | grep -qx "OMPI_COMM_WORLD_RANK=$target"; then
        ranks="$ranks $rank"
      fi
    done
  fi
  kill -"$signal" $ranks 2>/dev/null || true
  wait "$pid" && return 0 || return $?
}
interrupt INT "$partial/checkpoint.json" self "$lgsim" "${sweep5[@]}" --out "$work/sweep6" && code=0 || code=$?
saved=$(batches)
if [ "$code" != 130 ]; then
  echo "sweep: the single-process run ended with $code, not 130"; cat "$work/interrupted.log"; fail=1
else
  next=$(printf '%s/batch-%06d.json' "$partial" "$saved")
  interrupt INT "$next" 1 "${mpi[@]}" "$lgsim" "${sweep5[@]}" --resume "$work/sweep6" && code=0 || code=$?
  if [ "$code" != 130 ] || ! grep -q 'stopped by SIGINT' "$work/interrupted.log" || [ "$(batches)" -le "$saved" ]; then
    echo "sweep: the run resumed under mpirun -np 2 ended with $code, not 130 after a batch of its own"
    cat "$work/interrupted.log"; fail=1
  elif [ -e "$work/sweep6" ]; then
    echo "sweep: an interrupted run left something that looks like a result"; fail=1
  else
    "$lgsim" "${sweep5[@]}" --resume "$work/sweep6" >/dev/null
    if cmp "$work/sweep5/samples.csv" "$work/sweep6/samples.csv"; then
      echo "sweep: interrupted, resumed under mpirun, interrupted, resumed by one process: samples.csv identical"
    else
      fail=1
    fi
    [ ! -e "$partial" ] || { echo "sweep: the checkpoint outlived the result"; fail=1; }
  fi
fi
# And from mpirun to mpirun: interrupted under -np 2 by SIGTERM to every rank, resumed under -np 2.
rm -rf "$work/sweep6"
interrupt TERM "$partial/checkpoint.json" all "${mpi[@]}" "$lgsim" "${sweep5[@]}" --out "$work/sweep6" && code=0 || code=$?
if [ "$code" != 143 ] || [ -e "$work/sweep6" ]; then
  echo "sweep: the run under mpirun -np 2 ended with $code, not 143 with a checkpoint only"
  cat "$work/interrupted.log"; fail=1
else
  "${mpi[@]}" "$lgsim" "${sweep5[@]}" --resume "$work/sweep6" >/dev/null
  if cmp "$work/sweep5/samples.csv" "$work/sweep6/samples.csv"; then
    echo "sweep: interrupted under mpirun, resumed under mpirun: samples.csv identical"
  else
    fail=1
  fi
fi
exit $fail
