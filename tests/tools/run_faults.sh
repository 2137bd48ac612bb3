#!/usr/bin/env bash
# Fault tests of `openpost run` (issue 24): interruptions, kills, concurrent runs and a full disk
# must leave an output folder holding one run's whole set of files (the previous run's or the new
# one's), never a mix, and nothing beside it but the folder.
#
#   run_faults.sh OPENPOST REPO_DIR WORK_DIR CASE
#
# CASE: interrupt_trajectory | interrupt_search | kill_any_time | concurrent_runs | full_disk
set -euo pipefail
openpost=$1 repo=$2 work=$3 case=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work"

fail() { echo "FAIL: $*" >&2; exit 1; }

# Two reference sets: A, a trajectory (trajectory.csv, summary.json); B, a search (and iterations.csv).
deck_a=$repo/examples/nesc_case6_sphere_drop.deck
deck_b=$repo/examples/transfer_burn_search.deck
references() {
  "$openpost" run "$deck_a" -o ref_a >/dev/null
  "$openpost" run "$deck_b" -o ref_b >/dev/null
}
# Which reference set `dir` holds, byte for byte: "a", "b", or "mix".
set_of() {
  local dir=$1
  for ref in a b; do
    if diff -r "$dir" "ref_$ref" >/dev/null 2>&1; then echo "$ref"; return; fi
  done
  echo mix
}
# Only the output folders may be left in the work folder: no staging folder, no lock file.
nothing_beside() {
  local left
  left=$(find . -maxdepth 1 -name '.*openpost*' | head -3)
  [ -z "$left" ] || fail "left beside the output folders: $left"
}
# Waits (up to 240 s: the sanitizer build flies ten times slower) until `file` holds `pattern`.
wait_for() {
  local file=$1 pattern=$2
  for _ in $(seq 2400); do
    grep -q "$pattern" "$file" 2>/dev/null && return
    sleep 0.1
  done
  fail "'$pattern' never appeared in $file"
}

case $case in
interrupt_trajectory)
  # SIGINT while a 20 s coast flies: exit 130, the rows so far and status "interrupted".
  "$openpost" run "$repo/tests/decks/run/long_coast.deck" -o out >stdout.txt 2>stderr.txt &
  pid=$!
  wait_for stderr.txt '\.\.\. t = '
  kill -INT $pid
  status=0; wait $pid || status=$?
  [ $status -eq 130 ] || fail "exit status $status, not 130"
  grep -q '"status": "interrupted"' out/summary.json || fail "summary.json: $(head -3 out/summary.json)"
  grep -q '"reason": "interrupted at t = ' out/summary.json || fail "no interruption time in summary.json"
  [ "$(wc -l < out/trajectory.csv)" -gt 10 ] || fail "trajectory.csv lost its rows"
  grep -q 'SIGINT received' stderr.txt || fail "no word of the signal on standard error"
  nothing_beside
  ;;
interrupt_search)
  # SIGTERM once the search's starting point is reported (iteration 0): exit 143; iterations.csv
  # holds the iterations so far.
  "$openpost" run "$repo/tests/decks/run/long_coast_search.deck" -o out -j 2 >stdout.txt 2>stderr.txt &
  pid=$!
  wait_for stdout.txt '^ *0 '
  kill -TERM $pid
  status=0; wait $pid || status=$?
  [ $status -eq 143 ] || fail "exit status $status, not 143"
  grep -q '"status": "interrupted"' out/summary.json || fail "summary.json: $(head -3 out/summary.json)"
  grep -q '"interrupted": true' out/summary.json || fail "the search block does not say it was interrupted"
  [ "$(grep -c '^[0-9]' out/iterations.csv)" -ge 1 ] || fail "iterations.csv: $(cat out/iterations.csv)"
  [ ! -e out/trajectory.csv ] || fail "a trajectory.csv of another point than the summary's"
  nothing_beside
  ;;
kill_any_time)
  # Runs killed (SIGKILL) at random instants, alternating A and B into one folder, from set A.
  references
  cp -r ref_a out
  for trial in $(seq 40); do
    deck=$deck_a; [ $((trial % 2)) -eq 0 ] || deck=$deck_b
    delay=$(printf '0.%03d' $((RANDOM % 120)))
    timeout -s KILL "$delay" "$openpost" run "$deck" -o out >/dev/null 2>&1 || true
    held=$(set_of out)
    [ "$held" != mix ] || fail "trial $trial (killed after ${delay} s): a mixed set: $(ls out)"
  done
  # The next run removes what the killed ones left.
  "$openpost" run "$deck_a" -o out >/dev/null
  [ "$(set_of out)" = a ] || fail "the run after the kills"
  nothing_beside
  ;;
concurrent_runs)
  # Two runs into one folder at once: the second is kept out (exit 1, and says why) or runs after.
  references
  for round in $(seq 10); do
    "$openpost" run "$deck_a" -o out >a.txt 2>&1 & pid_a=$!
    "$openpost" run "$deck_b" -o out >b.txt 2>&1 & pid_b=$!
    status_a=0; wait $pid_a || status_a=$?
    status_b=0; wait $pid_b || status_b=$?
    for s in "$status_a:a.txt" "$status_b:b.txt"; do
      code=${s%%:*} log=${s#*:}
      if [ "$code" -eq 1 ]; then
        grep -q 'is being written by another openpost run' "$log" || fail "round $round: $(cat "$log")"
      elif [ "$code" -ne 0 ]; then
        fail "round $round: exit $code: $(cat "$log")"
      fi
    done
    [ "$(set_of out)" != mix ] || fail "round $round: a mixed set: $(ls out)"
  done
  nothing_beside
  ;;
full_disk)
  # A disk that fills while the new set is written: exit 5, the previous set whole. First a
  # small tmpfs (where this runs as root and may mount), then a write limit (ulimit -f, with
  # SIGXFSZ ignored so that writes fail as on a full disk), which works everywhere.
  references
  mkdir disk
  if mount -t tmpfs -o size=48k tmpfs disk 2>/dev/null; then
    trap 'umount "$work/disk" 2>/dev/null || true' EXIT
    cp -r ref_b disk/out  # 8 KiB; set A's trajectory.csv (31 KiB) does not fit beside it
    status=0; "$openpost" run "$deck_a" -o disk/out >/dev/null 2>err.txt || status=$?
    [ $status -eq 5 ] || fail "tmpfs: exit status $status, not 5: $(cat err.txt)"
    grep -q 'No space left on device\|disk full' err.txt || fail "tmpfs: the cause is not said: $(cat err.txt)"
    diff -r disk/out ref_b >/dev/null || fail "tmpfs: the previous set was changed"
    [ -z "$(find disk -maxdepth 1 -name '.*openpost*')" ] || fail "tmpfs: left beside the folder: $(ls -a disk)"
    umount disk && trap - EXIT
  else
    echo "full_disk: cannot mount a tmpfs here (not root, or no mount permission): the write-limit part only"
  fi
  cp -r ref_b out
  status=0
  ( trap '' XFSZ; ulimit -f 16; exec "$openpost" run "$deck_a" -o out ) >/dev/null 2>err.txt || status=$?
  [ $status -eq 5 ] || fail "write limit: exit status $status, not 5: $(cat err.txt)"
  [ "$(set_of out)" = b ] || fail "write limit: the previous set was changed"
  nothing_beside
  ;;
*)
  fail "unknown case $case"
  ;;
esac
echo "$case: passed"
