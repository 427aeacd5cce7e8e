#!/usr/bin/env bash
# One entry point for setting up, building and running ERRT on Debian 12.
#
#   ./dev.sh run [ARGS] install what is missing, build, run the main job: `errt explore` on the built-in cave
#                       (extra ARGS go to `errt explore` and replace the defaults, e.g. --seed 2)
#   ./dev.sh test       install what is missing, build, run all tests and the installed-package consumer
#   ./dev.sh results    regenerate the main tables and the figures of docs/results.md (about 10 minutes)
#   ./dev.sh sanitize   build with ASan + UBSan in build-sanitize/ and run the unit tests
#   ./dev.sh fuzz [S]   install clang if missing, build the libFuzzer targets in build-fuzz/, run each S s (30)
#   ./dev.sh deps       only install the Debian packages the project needs
#
# Environment: BUILD_DIR (default build), JOBS (default: number of cores), ERRT_WERROR=1 for -Werror.
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(
  cmake g++ make pkg-config git
  libompl-dev liboctomap-dev coinor-libipopt-dev libeigen3-dev
  libboost-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libyaml-cpp-dev libcli11-dev libassimp-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-matplotlib ompl-demos doxygen
)
# Only for `./dev.sh fuzz`: clang and its sanitizer / libFuzzer runtimes (a recommendation of clang, so named here).
FUZZ_PACKAGES=(clang libclang-rt-14-dev)
BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-$(nproc)}

log() { printf '[dev.sh] %s\n' "$*"; }

install_deps() {  # install_deps [packages...] (default: PACKAGES)
  local missing=() wanted=("$@")
  [ ${#wanted[@]} -eq 0 ] && wanted=("${PACKAGES[@]}")
  for p in "${wanted[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  log "installing Debian packages: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

configure_and_build() {  # configure_and_build <dir> [cmake args...]
  local dir=$1
  shift
  local werror=OFF
  [ "${ERRT_WERROR:-0}" = "1" ] && werror=ON
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DERRT_WARNINGS_AS_ERRORS="$werror" "$@" >"$dir.configure.log" 2>&1 ||
    { cat "$dir.configure.log"; return 1; }
  cmake --build "$dir" -j "$JOBS"
}

run_consumer() {  # build tests/consumer against an installed copy of the package
  local prefix="$BUILD_DIR/install"
  [ "${BUILD_DIR#/}" != "$BUILD_DIR" ] || prefix="$PWD/$prefix"
  cmake --install "$BUILD_DIR" --prefix "$prefix" >/dev/null
  cmake -S tests/consumer -B "$BUILD_DIR/consumer" -DCMAKE_PREFIX_PATH="$prefix" >"$BUILD_DIR/consumer.log" 2>&1 ||
    { cat "$BUILD_DIR/consumer.log"; return 1; }
  cmake --build "$BUILD_DIR/consumer" -j "$JOBS" >>"$BUILD_DIR/consumer.log" 2>&1 ||
    { cat "$BUILD_DIR/consumer.log"; return 1; }
  LD_LIBRARY_PATH="$prefix/lib:${LD_LIBRARY_PATH:-}" "$BUILD_DIR/consumer/errt_consumer"
  log "installed-package consumer: OK"
}

cmd=${1:-}
[ $# -gt 0 ] && shift
case "$cmd" in
  deps)
    install_deps
    ;;
  run)
    install_deps
    mkdir -p "$BUILD_DIR"
    configure_and_build "$BUILD_DIR" -DERRT_BUILD_TESTS=OFF -DERRT_BUILD_BENCHMARKS=OFF
    # An exploration mission on the built-in cave with the greedy tuning: results and pictures in $out. An option
    # given in ARGS replaces its default here (CLI11 refuses an option given twice). With ARGS, the results go to
    # errt explore's own default folder (named after world, tuning, planner and seed) unless ARGS give --out or OUT_DIR
    # is set, so that another mission does not overwrite the main job's folder.
    args=()
    defaults=("--world cave" "--tuning greedy")
    if [ $# -eq 0 ] || [ -n "${OUT_DIR:-}" ]; then
      defaults+=("--out ${OUT_DIR:-results/cave}")
    fi
    for default in "${defaults[@]}"; do
      option=${default%% *}
      given=0
      for a in "$@"; do
        [ "$a" = "$option" ] || [ "${a#"$option"=}" != "$a" ] && given=1
      done
      [ $given -eq 1 ] || args+=("$option" "${default#* }")
    done
    "$BUILD_DIR/src/cli/errt" explore "${args[@]}" "$@"
    ;;
  results)
    # docs/results.md: the cave experiment (10 greedy + 10 conservative missions), the baselines side by side, and
    # the planning benchmark (ompl::tools::Benchmark); figures are copied into docs/images/.
    install_deps
    mkdir -p "$BUILD_DIR"
    configure_and_build "$BUILD_DIR" -DERRT_BUILD_TESTS=OFF -DERRT_BUILD_BENCHMARKS=OFF -DERRT_BUILD_EXAMPLES=OFF
    errt="$BUILD_DIR/src/cli/errt"
    "$errt" bench exploration --runs 10 --tunings greedy,conservative --worlds cave --keep-runs --out results/bench-cave
    "$errt" bench exploration --runs 10 --planners errt,nbvp,frontier --tunings greedy --worlds cave \
      --out results/bench-baselines
    "$errt" bench planning --runs 10 --out results/bench-planning
    cp results/bench-cave/boxplots_cave.png docs/images/bench-cave-boxplots.png
    cp results/bench-cave/coverage_cave.png docs/images/bench-cave-coverage.png
    cp results/bench-baselines/boxplots_cave.png docs/images/bench-baselines-boxplots.png
    cp results/bench-baselines/coverage_cave.png docs/images/bench-baselines-coverage.png
    log "tables: results/bench-cave/summary.md, results/bench-baselines/summary.md, results/bench-planning/"
    ;;
  test)
    install_deps
    mkdir -p "$BUILD_DIR"
    # Tests, benchmarks and examples on explicitly: `run` and `results` switch them off in the same cache.
    configure_and_build "$BUILD_DIR" -DERRT_BUILD_TESTS=ON -DERRT_BUILD_BENCHMARKS=ON -DERRT_BUILD_EXAMPLES=ON
    ctest --test-dir "$BUILD_DIR" --output-on-failure --no-tests=error -j "$JOBS"
    run_consumer
    ;;
  sanitize)
    install_deps
    BUILD_DIR=build-sanitize
    mkdir -p "$BUILD_DIR"
    configure_and_build "$BUILD_DIR" -DERRT_SANITIZE=ON -DERRT_BUILD_TESTS=ON -DERRT_BUILD_BENCHMARKS=OFF -DERRT_BUILD_EXAMPLES=OFF \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo
    # assimp 5.2 leaks its partly built scene on malformed meshes (tests/fuzz/lsan.supp); ERRT's own leaks still fail.
    ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 LSAN_OPTIONS=suppressions=$PWD/tests/fuzz/lsan.supp \
      ctest --test-dir "$BUILD_DIR" --output-on-failure --no-tests=error -j "$JOBS"
    ;;
  fuzz)
    # tests/fuzz/run_fuzzers.sh: clang build of the library and the four fuzz targets, each run on its seed corpus.
    install_deps
    install_deps "${FUZZ_PACKAGES[@]}"
    BUILD_DIR=build-fuzz JOBS="$JOBS" CXX=clang++ tests/fuzz/run_fuzzers.sh "${1:-30}"
    ;;
  *)
    sed -n '2,11p' "$0"
    exit 2
    ;;
esac
