# Runs one case of the `errt bench exploration` / `errt bench merge` command-line tests on tests/data/two_rooms.bt
# with the fast tuning tests/data/mission_fast.yaml (a few tenths of a second per mission).
#   cmake -DERRT=<errt executable> -DDATA=<tests/data> -DWORK=<scratch dir> -DCASE=<name> -P BenchCliTest.cmake
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/CliTestCommon.cmake)
set(TIMEOUT 300)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(SWEEP --worlds "${DATA}/two_rooms.bt" --tunings "${DATA}/mission_fast.yaml" --planning-charge 0.1 --quiet)

# runs.csv without its last five columns (the wall-clock figures: planning_time_s, planning_time_p50_s,
# planning_time_p95_s, planning_time_max_s, wall_time_s).
function(deterministic_runs file result)
  file(READ "${file}" text)
  string(REGEX REPLACE ",[^,\n]*,[^,\n]*,[^,\n]*,[^,\n]*,[^,\n]*\n" "\n" text "${text}")
  set(${result} "${text}" PARENT_SCOPE)
endfunction()

# summary.md up to its wall-clock section (the last one).
function(deterministic_summary file result)
  file(READ "${file}" text)
  string(FIND "${text}" "## Planning time per call (wall clock)" at)
  if(at LESS 0)
    message(FATAL_ERROR "${file}: no wall-clock section")
  endif()
  string(SUBSTRING "${text}" 0 ${at} text)
  set(${result} "${text}" PARENT_SCOPE)
endfunction()

function(expect_same what a b)
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "${what} differ:\n--- one run\n${a}\n--- merged shards\n${b}")
  endif()
endfunction()

if(CASE STREQUAL "shards_merge")
  # Three runs: shard 1/2 takes runs 0 and 2, shard 2/2 run 1; merged they must equal the unsharded sweep.
  run(ok bench exploration --runs 3 ${SWEEP} --no-plots --out "${WORK}/all")
  run(ok bench exploration --runs 3 ${SWEEP} --no-plots --shard 2/2 --out "${WORK}/s2")
  run(ok bench exploration --runs 3 ${SWEEP} --no-plots --shard 1/2 --out "${WORK}/s1")
  file(STRINGS "${WORK}/s1/runs.csv" s1)
  list(LENGTH s1 n1)
  file(STRINGS "${WORK}/s2/runs.csv" s2)
  list(LENGTH s2 n2)
  if(NOT n1 EQUAL 3 OR NOT n2 EQUAL 2)
    message(FATAL_ERROR "shards hold ${n1} and ${n2} lines, expected 3 (header + runs 0, 2) and 2 (header + run 1)")
  endif()
  # The shards in reverse order: merge re-sorts the rows in the run order.
  run(ok bench merge "${WORK}/s2" "${WORK}/s1" --no-plots --out "${WORK}/merged")
  expect_match("${OUT}" "3 of 3 runs")
  deterministic_runs("${WORK}/all/runs.csv" a)
  deterministic_runs("${WORK}/merged/runs.csv" b)
  expect_same("runs.csv" "${a}" "${b}")
  file(READ "${WORK}/all/coverage.csv" a)
  file(READ "${WORK}/merged/coverage.csv" b)
  expect_same("coverage.csv" "${a}" "${b}")
  deterministic_summary("${WORK}/all/summary.md" a)
  deterministic_summary("${WORK}/merged/summary.md" b)
  expect_same("summary.md" "${a}" "${b}")
  expect_match("${a}" "\\| errt \\| mission_fast \\| two_rooms \\| 3 \\| 3 \\|")
  # A run given twice is rejected; a folder that is not a benchmark folder too.
  run("run 0 .*is in both" bench merge "${WORK}/s1" "${WORK}/all" --out "${WORK}/dup")
  run(".*bench.json" bench merge "${DATA}" --out "${WORK}/bad")
  # Shards of another sweep (other seeds) do not mix.
  run(ok bench exploration --runs 1 --seed-base 7 ${SWEEP} --no-plots --out "${WORK}/other")
  run(".*different sweeps" bench merge "${WORK}/s1" "${WORK}/other" --out "${WORK}/mixed")
  # Nor do shards whose tuning of the same name holds other values (the tuning file was edited in between).
  file(READ "${DATA}/mission_fast.yaml" fast)
  file(MAKE_DIRECTORY "${WORK}/edited")
  file(WRITE "${WORK}/edited/mission_fast.yaml" "${fast}K_nu: 3\n")
  run(ok bench exploration --runs 3 --worlds "${DATA}/two_rooms.bt" --tunings "${WORK}/edited/mission_fast.yaml"
      --planning-charge 0.1 --quiet --no-plots --shard 2/2 --out "${WORK}/s2edited")
  run(".*different sweeps .*tuning_digests" bench merge "${WORK}/s1" "${WORK}/s2edited" --out "${WORK}/mixed2")
elseif(CASE STREQUAL "outputs")
  run(ok bench exploration --runs 1 ${SWEEP} --keep-runs --out "${WORK}/o")
  file(STRINGS "${WORK}/o/runs.csv" lines)
  list(GET lines 0 header)
  expect_match("${header}" "^run,planner,tuning,world,seed,outcome,coverage_final,time_to_90_s,time_to_100_s,")
  foreach(column distance_to_90_m distance_to_100_m distance_m mission_time_s flight_time_s planning_time_s
                 planning_calls planning_time_p50_s planning_time_p95_s collisions)
    expect_match("${header}" ",${column},|,${column}$")
  endforeach()
  list(GET lines 1 row)
  expect_match("${row}" "^0,errt,mission_fast,two_rooms,1,complete,1,")
  file(STRINGS "${WORK}/o/coverage.csv" header LIMIT_COUNT 1)
  expect_match("${header}" "^run,planner,tuning,world,seed,time_s,distance_m,coverage$")
  foreach(f summary.md bench.json runs/errt-mission_fast-two_rooms-seed1/summary.json
            runs/errt-mission_fast-two_rooms-seed1/trajectory.csv)
    if(NOT EXISTS "${WORK}/o/${f}")
      message(FATAL_ERROR "missing ${f}")
    endif()
  endforeach()
  foreach(f boxplots_two_rooms.png coverage_two_rooms.png)
    if(NOT EXISTS "${WORK}/o/${f}")
      message(FATAL_ERROR "missing ${f}; stderr: ${ERR}")
    endif()
    file(READ "${WORK}/o/${f}" magic LIMIT 4 HEX)
    expect_match("${magic}" "^89504e47")
  endforeach()
  if(NOT EXISTS "${WORK}/o/runs/errt-mission_fast-two_rooms-seed1/tuning.yaml")
    message(FATAL_ERROR "missing the run's tuning.yaml")
  endif()
  # A second sweep into the same folder leaves nothing of the first: with --no-plots and without --keep-runs,
  # the first one's figures, report and run folders are gone (the report is this sweep's).
  run(ok bench exploration --runs 1 --seed-base 5 ${SWEEP} --no-plots --out "${WORK}/o")
  foreach(f boxplots_two_rooms.png coverage_two_rooms.png runs)
    if(EXISTS "${WORK}/o/${f}")
      message(FATAL_ERROR "${f} of the earlier sweep is still there")
    endif()
  endforeach()
  file(READ "${WORK}/o/summary.md" summary)
  expect_match("${summary}" "seeds 5 to 5")
  # A folder that holds no sweep (no bench.json) keeps what it holds.
  file(WRITE "${WORK}/plain/runs/keep.txt" "mine\n")
  run(ok bench exploration --runs 1 ${SWEEP} --no-plots --out "${WORK}/plain")
  if(NOT EXISTS "${WORK}/plain/runs/keep.txt")
    message(FATAL_ERROR "a sweep into a folder without bench.json removed its runs/")
  endif()
elseif(CASE STREQUAL "stopped_by_signal")
  # SIGTERM once the first run is reported: the second mission is cut short and not kept; the first run is, with
  # its report; bench.json says how many runs the folder holds and why; `bench merge` takes the folder. On the
  # built-in cave, whose missions take seconds (the two rooms might be done before the signal arrives).
  execute_process(COMMAND /usr/bin/python3 "${CMAKE_CURRENT_LIST_DIR}/StopWithSignal.py" TERM "^run 1 of 2 .*: complete"
                          "${WORK}"
                          "${ERRT}" bench exploration --runs 2 --planners errt --tunings greedy --worlds cave
                          --no-plots --out "${WORK}/b"
                  OUTPUT_VARIABLE status TIMEOUT ${TIMEOUT})
  file(READ "${WORK}/stderr.txt" err)
  expect_match("${status}" "^signal SIGTERM\n$")
  expect_match("${err}" "errt: error: stopped by SIGTERM after 1 of 2 runs; they are in ${WORK}/b/\n$")
  file(STRINGS "${WORK}/b/runs.csv" rows)
  list(LENGTH rows lines)
  if(NOT lines EQUAL 2)
    message(FATAL_ERROR "runs.csv holds ${lines} lines, expected the header and the first run:\n${rows}")
  endif()
  file(READ "${WORK}/b/bench.json" bench)
  string(JSON here GET "${bench}" runs_here)
  string(JSON planned GET "${bench}" runs_planned)
  string(JSON by GET "${bench}" stopped_by)
  if(NOT here EQUAL 1 OR NOT planned EQUAL 2 OR NOT by STREQUAL "SIGTERM")
    message(FATAL_ERROR "bench.json: runs_here ${here}, runs_planned ${planned}, stopped_by ${by}: expected 1, 2, SIGTERM")
  endif()
  file(READ "${WORK}/b/summary.md" summary)
  expect_match("${summary}" "1 of 2 runs")
  run(ok bench merge "${WORK}/b" --no-plots --out "${WORK}/m")
  expect_match("${ERR}" "1 of 2 runs are missing: 1 \\(errt greedy cave seed 2\\)")
elseif(CASE STREQUAL "bad_shard")
  foreach(shard 0/2 3/2 x 1/0 2)
    run("--shard '${shard}': expected I/N" bench exploration ${SWEEP} --shard ${shard} --out "${WORK}/x")
  endforeach()
elseif(CASE STREQUAL "unknown_planner")
  run("--planners: unknown planner 'rrtstar'" bench exploration ${SWEEP} --planners errt,rrtstar --out "${WORK}/x")
  if(EXISTS "${WORK}/x")
    message(FATAL_ERROR "a bad planner list still created the output folder")
  endif()
elseif(CASE STREQUAL "bad_tuning")
  run(".*no_such_tuning" bench exploration --worlds "${DATA}/two_rooms.bt" --tunings greedy,no_such_tuning
      --out "${WORK}/x")
  # A tuning that a mission of the sweep refuses (g_res no multiple of the world's resolution) fails before the
  # first run, not at its own first run after the others.
  file(READ "${DATA}/mission_fast.yaml" fast)
  file(WRITE "${WORK}/gres.yaml" "${fast}g_res: 0.7\n")
  run(".*--tunings .*gres.yaml on --worlds .*two_rooms.bt: ExplorationMission: parameter 'g_res' is 0.7" bench
      exploration --worlds "${DATA}/two_rooms.bt" --tunings "${DATA}/mission_fast.yaml,${WORK}/gres.yaml"
      --planning-charge 0.1 --quiet --out "${WORK}/y")
  if(EXISTS "${WORK}/y")
    message(FATAL_ERROR "a tuning the missions refuse still created the output folder")
  endif()
  # Two tunings whose names give one file name: the second's run folders would overwrite the first's.
  file(WRITE "${WORK}/a b.yaml" "${fast}")
  file(WRITE "${WORK}/a_b.yaml" "${fast}")
  run("--tunings: the names 'a b' and 'a_b' give the same file name 'a_b'" bench exploration --worlds
      "${DATA}/two_rooms.bt" --tunings "${WORK}/a b.yaml,${WORK}/a_b.yaml" --keep-runs --quiet --out "${WORK}/z")
else()
  message(FATAL_ERROR "unknown case ${CASE}")
endif()
