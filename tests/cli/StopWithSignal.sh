#!/bin/bash
# StopWithSignal.sh SIGNAL PATTERN WORKDIR COMMAND [ARGS...]
# Runs COMMAND in the background (stdout to WORKDIR/stdout.txt, stderr to WORKDIR/stderr.txt), waits until its stderr
# matches PATTERN (at most 120 s), sends it SIGNAL, waits for it and prints "sent <SIGNAL>" and "exit <status>".
# A SIGINT this script was started with ignored (a background job of a shell without job control) cannot reach
# the command: SIGTERM is sent instead, and the line says so.
set -u
signal=$1 pattern=$2 work=$3
shift 3
if [ "$signal" = INT ] && (( 0x$(awk '/^SigIgn:/ {print $2}' /proc/$$/status) & 2 )); then
  signal=TERM
fi
set -m  # job control: a background job keeps SIGINT (a script's jobs would ignore it otherwise)
"$@" > "$work/stdout.txt" 2> "$work/stderr.txt" &
pid=$!
trap 'kill -KILL "$pid" 2> /dev/null' EXIT  # never left running (e.g. when the test times out)
for _ in $(seq 2400); do
  grep -q -- "$pattern" "$work/stderr.txt" && break
  kill -0 "$pid" 2> /dev/null || break
  sleep 0.05
done
kill -s "$signal" "$pid" 2> /dev/null
wait "$pid"
status=$?
echo "sent $signal"
echo "exit $status"
