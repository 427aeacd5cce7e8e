#!/usr/bin/env bash
# Build the libFuzzer targets with clang in build-fuzz/ and run each on its seed corpus (tests/fuzz/corpus/<target>)
# for a short time; exit 1 when any of them finds something (a crash, a leak, UB, an unexpected exception, a
# timeout). New inputs go to build-fuzz/corpus/<target>, reproducers to build-fuzz/artifacts/<target>/.
#
#   tests/fuzz/run_fuzzers.sh [SECONDS] [TARGET...]   (default: 30 s each, every target)
#
# Environment: BUILD_DIR (default build-fuzz), JOBS (build parallelism, default: number of cores), CXX (clang++),
# FUZZ_SEED (libFuzzer's -seed; default 0: a new random seed each run; CI fixes it so that a run can be repeated).
set -euo pipefail
cd "$(dirname "$0")/../.."

SECONDS_EACH=${1:-30}
[ $# -gt 0 ] && shift
TARGETS=("$@")
[ ${#TARGETS[@]} -eq 0 ] && TARGETS=(fuzz_octree_file fuzz_planner_config fuzz_mesh_import fuzz_plan)
BUILD_DIR=${BUILD_DIR:-build-fuzz}
JOBS=${JOBS:-$(nproc)}
CXX=${CXX:-clang++}
FUZZ_SEED=${FUZZ_SEED:-0}
case "$CXX" in *clang*) ;; *) CXX=clang++ ;; esac

log() { printf '[run_fuzzers] %s\n' "$*"; }

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
mkdir -p "$BUILD_DIR"
cmake -S . -B "$BUILD_DIR" -DCMAKE_CXX_COMPILER="$CXX" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_SHARED_LIBS=OFF \
  -DERRT_BUILD_FUZZERS=ON -DERRT_BUILD_TESTS=OFF -DERRT_BUILD_BENCHMARKS=OFF -DERRT_BUILD_EXAMPLES=OFF \
  "${launcher[@]}" >"$BUILD_DIR/configure.log" 2>&1 || { cat "$BUILD_DIR/configure.log"; exit 1; }
cmake --build "$BUILD_DIR" -j "$JOBS" --target "${TARGETS[@]}"

# Per-target limits: inputs longer than the largest seed add little; a plan call is small by construction.
max_len() {
  case "$1" in
    fuzz_plan) echo 96 ;;
    *) echo 4096 ;;
  esac
}

failed=()
for t in "${TARGETS[@]}"; do
  work="$BUILD_DIR/corpus/$t"
  artifacts="$BUILD_DIR/artifacts/$t/"
  mkdir -p "$work" "$artifacts"
  log "$t: ${SECONDS_EACH} s"
  # The repository's seeds are read only (second directory); new inputs are written to the first.
  # One process in the foreground (no -jobs): its exit status is the verdict.
  if ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1 \
    LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0" \
    "$BUILD_DIR/tests/fuzz/$t" "$work" "tests/fuzz/corpus/$t" -max_total_time="$SECONDS_EACH" -seed="$FUZZ_SEED" -timeout=30 \
    -rss_limit_mb=2048 -max_len="$(max_len "$t")" -artifact_prefix="$artifacts" -print_final_stats=1 \
    >"$BUILD_DIR/$t.log" 2>&1; then
    grep -E '^stat::number_of_executed_units|^#[0-9]+ *DONE' "$BUILD_DIR/$t.log" | tail -2 || true
  else
    log "$t FAILED: see $BUILD_DIR/$t.log and $artifacts"
    grep -E 'ERROR|SUMMARY|runtime error|deadly signal|Test unit written' "$BUILD_DIR/$t.log" | head -20 || true
    failed+=("$t")
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  log "findings in: ${failed[*]}"
  exit 1
fi
log "no findings (${#TARGETS[@]} targets, ${SECONDS_EACH} s each)"
