#!/usr/bin/env bash
# Monte Carlo runs from the command line (issue 20): the same seed gives byte-identical
# samples.csv and statistics.json on 1 and 2 threads; a run killed (SIGKILL) or interrupted
# (SIGINT) and then resumed (--resume) loses no sample, flies none twice, and ends with the files
# of one uninterrupted run.
#
#   monte_runs.sh OPENPOST DECK WORK_DIR CASE [MPIRUN]
#
# CASE: threads | kill_resume | interrupt_resume | mpi_ranks (1 process against mpirun -np 2)
set -euo pipefail
openpost=$1 deck=$2 work=$3 case=$4 mpirun=${5:-mpirun}
rm -rf "$work" && mkdir -p "$work" && cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
same() { cmp -s "$1/samples.csv" "$2/samples.csv" && cmp -s "$1/statistics.json" "$2/statistics.json"; }

"$openpost" run "$deck" -o one -j 1 >/dev/null 2>&1 || fail "the reference run failed"
rows=$(grep -c '^[0-9]' one/samples.csv)
[ "$rows" -gt 100 ] || fail "the reference run has $rows samples"
case $case in
threads)
  "$openpost" run "$deck" -o two -j 2 >/dev/null 2>&1 || fail "the 2-thread run failed"
  same one two || fail "1 and 2 threads differ"
  ;;
mpi_ranks)
  # Two ranks on however many cores there are (--oversubscribe), one thread each; as root,
  # OpenMPI wants to be told it may run.
  as_root=(); [ "$(id -u)" -eq 0 ] && as_root=(--allow-run-as-root)
  "$mpirun" "${as_root[@]}" --oversubscribe -np 2 "$openpost" run "$deck" -o ranks -j 1 >out.txt 2>&1 \
    || fail "mpirun -np 2 failed: $(cat out.txt)"
  grep -q "on 2 MPI ranks" out.txt || fail "the run was not shared by 2 ranks: $(cat out.txt)"
  same one ranks || fail "1 process and 2 MPI ranks differ"
  ;;
kill_resume | interrupt_resume)
  signal=KILL; [ "$case" = interrupt_resume ] && signal=INT
  "$openpost" run "$deck" -o part -j 1 >/dev/null 2>err.txt &
  pid=$!
  # Until some samples are in the journal, then the signal.
  journal=.part.openpost-new/samples.journal.csv
  for _ in $(seq 1000); do [ "$(grep -c '^[0-9]' $journal 2>/dev/null)" -ge 100 ] && break; sleep 0.01; done
  kill -$signal $pid || fail "the run ended before the signal"
  wait $pid || true
  if [ "$signal" = INT ]; then
    grep -q '"status": "interrupted"' part/summary.json || fail "the interrupted run did not say so"
    kept=$(grep -c '^[0-9]' part/samples.csv)
  else
    kept=$(grep -c '^[0-9]' .part.openpost-new/samples.journal.csv)
  fi
  [ "$kept" -gt 0 ] && [ "$kept" -lt "$rows" ] || fail "the signal came with $kept of $rows samples done: not in the run"
  "$openpost" run "$deck" -o part -j 2 --resume >out.txt 2>&1 || fail "--resume failed: $(cat out.txt)"
  grep -q "already flown (--resume)" out.txt || fail "--resume kept nothing: $(cat out.txt)"
  same one part || fail "the resumed run's files differ from one uninterrupted run's"
  ;;
*) fail "unknown case $case" ;;
esac
echo "$case: passed"
