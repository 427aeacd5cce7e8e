#!/bin/bash
# StopWithSignal.sh SIGNAL PATTERN WORKDIR COMMAND [ARGS...]
# Runs COMMAND in the background (stdout to WORKDIR/stdout.txt, stderr to WORKDIR/stderr.txt), waits until its stderr
# matches PATTERN (at most 300 s), sends it SIGNAL, waits for it and prints "exit <status>".
set -u
signal=$1 pattern=$2 work=$3
shift 3
set -m  # job control: a background job keeps SIGINT (a script's jobs would ignore it otherwise)
"$@" > "$work/stdout.txt" 2> "$work/stderr.txt" &
pid=$!
for _ in $(seq 6000); do
  grep -q -- "$pattern" "$work/stderr.txt" && break
  kill -0 "$pid" 2> /dev/null || break
  sleep 0.05
done
kill -s "$signal" "$pid" 2> /dev/null
wait "$pid"
echo "exit $?"
