# Runs one case of the bad-input command-line tests (docs/robustness.md, "Inputs") and the plan determinism check
# ("Determinism"): every bad value gives a non-zero exit and exactly one line on stderr, never a crash.
#   cmake -DERRT=<errt executable> -DDATA=<tests/data> -DWORK=<scratch dir> -DCASE=<name> -P RobustnessCliTest.cmake
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/CliTestCommon.cmake)
set(TIMEOUT 300)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(MAP "${DATA}/cave1_known30.bt")
set(WORLD "${DATA}/two_rooms.bt")
set(START 10.5 17.5 1.5)
set(FAST --tuning "${DATA}/mission_fast.yaml" --planning-charge 0.1 --quiet --no-plots)

# Bad OctoMap files in WORK: empty.bt (0 bytes), header.bt (a header and no data), cut.bt (two_rooms.bt cut short),
# garbage.bt (not an OctoMap file).
function(bad_octomap_files)
  file(WRITE "${WORK}/empty.bt" "")
  file(WRITE "${WORK}/header.bt" "# Octomap OcTree binary file\nid OcTree\nsize 40\nres 1\ndata\n")
  file(SIZE "${WORLD}" size)
  math(EXPR cut "${size} / 2")
  execute_process(COMMAND head -c ${cut} "${WORLD}" OUTPUT_FILE "${WORK}/cut.bt")
  file(WRITE "${WORK}/garbage.bt" "this is not an octree\n")
endfunction()

# The plan JSON without the measured wall-clock figures.
function(plan_without_times json result)
  string(JSON json REMOVE "${json}" time_s)
  string(JSON json REMOVE "${json}" stages)
  set(${result} "${json}" PARENT_SCOPE)
endfunction()

if(CASE STREQUAL "plan_nonfinite_start")
  foreach(x nan inf -inf)
    run("--start: coordinates must be finite" plan --map "${MAP}" --start ${x} 17.5 1.5)
  endforeach()
  run("--start: coordinates must be finite" plan --map "${MAP}" --start 10.5 17.5 nan)
elseif(CASE STREQUAL "output_failures")
  # Standard output that cannot be written (a full disk): an error, not exit 0 with a cut file.
  execute_process(COMMAND "${ERRT}" plan --map "${MAP}" --start ${START} --goals 5 --iterations 200 --json
                  OUTPUT_FILE /dev/full ERROR_VARIABLE err RESULT_VARIABLE rc TIMEOUT ${TIMEOUT})
  if(NOT rc EQUAL 1 OR NOT err MATCHES "^errt: error: cannot write to standard output")
    message(FATAL_ERROR "plan --json > /dev/full: exit ${rc}, stderr: ${err}")
  endif()
  # The help and the version too (they exited 0 with nothing written).
  foreach(flag --help --help-all --version)
    execute_process(COMMAND "${ERRT}" ${flag} OUTPUT_FILE /dev/full ERROR_VARIABLE err RESULT_VARIABLE rc
                    TIMEOUT ${TIMEOUT})
    if(NOT rc EQUAL 1 OR NOT err MATCHES "^errt: error: cannot write to standard output")
      message(FATAL_ERROR "errt ${flag} > /dev/full: exit ${rc}, stderr: ${err}")
    endif()
  endforeach()
  # An output folder that exists but cannot be written: refused before the mission, not after it.
  run("cannot write into the output folder /proc/self" explore --world "${WORLD}" ${FAST} --out /proc/self)
  # A rerun into a mission folder whose write fails leaves no summary.json (written last): no mix of two missions
  # that looks complete.
  run(ok explore --world "${WORLD}" ${FAST} --out "${WORK}/m")
  file(CREATE_LINK /dev/full "${WORK}/m/plans.csv" SYMBOLIC)
  run("error while writing .*plans.csv: No space left on device" explore --world "${WORLD}" ${FAST} --seed 2
      --out "${WORK}/m")
  if(EXISTS "${WORK}/m/summary.json")
    message(FATAL_ERROR "a failed write left a summary.json")
  endif()
  # A folder that holds no mission keeps its pictures (an earlier mission's are removed).
  file(MAKE_DIRECTORY "${WORK}/photos")
  file(WRITE "${WORK}/photos/map.png" "mine")
  run(ok explore --world "${WORLD}" ${FAST} --out "${WORK}/photos")
  if(NOT EXISTS "${WORK}/photos/map.png")
    message(FATAL_ERROR "explore removed a picture from a folder that held no mission")
  endif()
  file(WRITE "${WORK}/photos/map.png" "stale")
  run(ok explore --world "${WORLD}" ${FAST} --out "${WORK}/photos")
  if(EXISTS "${WORK}/photos/map.png")
    message(FATAL_ERROR "an earlier mission's picture stayed next to the new results")
  endif()
  # An OctoMap file whose write fails midway (here: a 1 KiB file size limit, as a full disk would) leaves an
  # earlier one as it was, and no partial file.
  run(ok world generate cave --seed 1 --out "${WORK}/w.bt")
  file(SHA256 "${WORK}/w.bt" before)
  execute_process(COMMAND bash -c "ulimit -f 1; trap '' XFSZ; exec \"$0\" world generate cave --preset large --seed 2 --out \"$1\""
                          "${ERRT}" "${WORK}/w.bt"
                  RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT ${TIMEOUT})
  if(NOT rc EQUAL 2 OR NOT err MATCHES "^errt: error: cannot write the OctoMap file '.*w.bt': File too large\n$")
    message(FATAL_ERROR "a write past the file size limit: exit ${rc}, stderr: ${err}")
  endif()
  file(SHA256 "${WORK}/w.bt" after)
  file(GLOB partial "${WORK}/w.bt.*")
  if(NOT before STREQUAL after OR partial)
    message(FATAL_ERROR "a failed write changed the earlier OctoMap file or left ${partial}")
  endif()
elseif(CASE STREQUAL "plan_bad_bounds")
  # Goals are sampled inside the bounds: bounds that are not a box are refused before anything is sampled.
  foreach(xmax nan inf -1 0)
    run("--bounds: max must exceed min on every axis, all finite" plan --map "${MAP}" --start ${START}
        --bounds 0 0 0 ${xmax} 27 4)
  endforeach()
  run("--start \\(10.5, 17.5, 1.5\\) is outside the map bounds" plan --map "${MAP}" --start ${START}
      --bounds 0 0 0 5 27 4)
elseif(CASE STREQUAL "plan_bad_counts")
  run("--goals: Value 0 not in range 1 to 10000 " plan --map "${MAP}" --start ${START} --goals 0)
  run("--goals: Value -3 not in range 1 to 10000 " plan --map "${MAP}" --start ${START} --goals -3)
  run("--iterations: Value 0 not in range 1 to 100000000 " plan --map "${MAP}" --start ${START} --iterations 0)
  run("--seed: Value 0 not in range 1 to 4294967295 " plan --map "${MAP}" --start ${START} --seed 0)
  # Not an integer is said as such (CLI11's own check says "not in range" for it).
  run("--goals: Value nan is not an integer" plan --map "${MAP}" --start ${START} --goals nan)
  run("--goals: Value 1.5 is not an integer" plan --map "${MAP}" --start ${START} --goals 1.5)
  run("--iterations: Value abc is not an integer" plan --map "${MAP}" --start ${START} --iterations abc)
  run("--seed: Value 99999999999999999999 not in range 1 to 4294967295" plan --map "${MAP}" --start ${START}
      --seed 99999999999999999999)
elseif(CASE STREQUAL "bad_integers")
  # Unsigned options without a range of their own once took "-1" as their largest value, silently.
  set(MAXSEED 18446744073709551615)
  run("--seed: Value -1 not in range 0 to ${MAXSEED}" explore --world "${WORLD}" --seed -1 ${FAST} --out "${WORK}/x")
  run("--seed: Value 2x is not an integer" explore --world "${WORLD}" --seed 2x ${FAST} --out "${WORK}/x")
  run("--seed: Value -5 not in range 0 to ${MAXSEED}" world generate cave --seed -5 --out "${WORK}/c.bt")
  run("--rooms: Value 2.5 is not an integer" world generate cave --rooms 2.5 --out "${WORK}/c.bt")
  set(SWEEP bench exploration --worlds "${WORLD}" --tunings "${DATA}/mission_fast.yaml" --quiet --no-plots)
  run("--seed-base: Value -1 not in range 0 to ${MAXSEED}" ${SWEEP} --seed-base -1 --out "${WORK}/x")
  run("--seed-base: ${MAXSEED} \\+ 2 runs passes the largest seed" ${SWEEP} --seed-base ${MAXSEED} --runs 2
      --out "${WORK}/x")
  if(EXISTS "${WORK}/x" OR EXISTS "${WORK}/c.bt")
    message(FATAL_ERROR "a bad integer still wrote output")
  endif()
  run("unknown command 'foo' for 'errt'; expected one of: world, nmpc, plan, explore, bench" foo)
  run("unknown command 'foo' for 'errt world'; expected one of: generate, info, import" world foo)
  # An unknown option is named, with the nearest long option of its command (CLI11 said "A subcommand is required"
  # for `errt -x`, and "The following arguments were not expected: 3 --voids").
  run("unknown option '-x' for 'errt' \\(see --help\\)\n" -x)
  run("unknown option '--wrld' for 'errt explore' \\(did you mean '--world'\\?\\)" explore --wrld cave)
  run("unknown option '--resolutoin' for 'errt world import' \\(did you mean '--resolution'\\?\\)"
      world import "${WORK}/a.stl" --resolutoin=1)
  run("unknown option '--voids' for 'errt explore' \\(see --help\\)\n" explore --world cave --voids 3 --out "${WORK}/x")
  run("unknown option '--bogus' for 'errt world'" world --bogus info "${WORK}/a.bt")
  # After `--` CLI11 may hand the rest to a parent command: its own message, not one naming the wrong command.
  run("The following argument was not expected: --x" world info "${WORK}/a.bt" -- --x)
  run(ok --version)
  expect_match("${OUT}" "^errt [0-9]+\\.[0-9]+\\.[0-9]+")
  # An option without its value: CLI11 took the next flag as the value (a folder named --no-plots was made, the
  # flag lost) or an empty one as 0. Negative numbers stay values.
  run("--out: expected a value, got the option --no-plots" explore --world "${WORLD}" --out --no-plots --quiet)
  run("--out: empty value" explore --world "${WORLD}" --out= --no-plots)
  run("--map: expected a value, got the option --start" plan --map --start ${START})
  run("--planning-charge: empty value" explore --world "${WORLD}" --planning-charge= ${FAST})
  run("--worlds: expected a value, got the option --runs" bench exploration --worlds --runs 1)
  # Nothing after the option: CLI11 said "1 required FLOAT missing" for --state, which takes 8.
  run("--state: expected 8 values, got none" nmpc --path "${WORK}/line.csv" --state)
  run("--out: expected a value, got none" explore --world "${WORLD}" --out)
  run("--start \\(-1, 2, 3\\) is outside the map bounds" plan --map "${MAP}" --start -1 2 3)
  if(EXISTS "${WORK}/--no-plots" OR EXISTS "--no-plots")
    message(FATAL_ERROR "a flag was taken as the output folder")
  endif()
  # Leading zeros are decimal (CLI11 alone reads 010 as octal 8).
  run(ok plan --map "${MAP}" --start ${START} --goals 010 --iterations 100 --json)
  string(JSON goals LENGTH "${OUT}" candidates)
  if(NOT goals EQUAL 10)
    message(FATAL_ERROR "--goals 010 gave ${goals} candidates, expected 10")
  endif()
elseif(CASE STREQUAL "plan_unknown_planner")
  run("--planner: foo not in \\{errt,rrtstar,nbvp,frontier\\}" plan --map "${MAP}" --start ${START} --planner foo)
elseif(CASE STREQUAL "plan_bad_map_file")
  bad_octomap_files()
  run("--map: '[^']*empty.bt' is empty \\(0 bytes\\)" plan --map "${WORK}/empty.bt" --start ${START})
  run("--map: .*header.bt' is truncated" plan --map "${WORK}/header.bt" --start ${START})
  run("--map: .*cut.bt' is truncated or corrupt" plan --map "${WORK}/cut.bt" --start ${START})
  run("--map: '[^']*garbage.bt' is not an OctoMap file" plan --map "${WORK}/garbage.bt" --start ${START})
  run("--map: cannot open '[^']*no_such.bt': no such file" plan --map "${WORK}/no_such.bt" --start ${START})
elseif(CASE STREQUAL "plan_start_in_obstacle")
  run("--start: the robot at \\(1.5, 1.5, 1\\) is in collision" plan --map "${WORLD}" --start 1.5 1.5 1.0)
elseif(CASE STREQUAL "plan_fully_known")
  # No unknown space: a status, not an error.
  run(ok plan --map "${WORLD}" --start 2.5 2.5 1.5 --goals 5 --iterations 200 --json)
  string(JSON status GET "${OUT}" status)
  string(JSON n LENGTH "${OUT}" candidates)
  if(NOT status STREQUAL "exploration_complete" OR NOT n EQUAL 0)
    message(FATAL_ERROR "fully known map: status '${status}', ${n} candidates\n${OUT}")
  endif()
elseif(CASE STREQUAL "plan_determinism")
  # Two processes, the same seed: the same JSON apart from the measured times (numbers are printed so that they
  # read back to the same double, so equal text is a bit-identical plan). Another seed gives another plan.
  set(ARGS plan --map "${MAP}" --start ${START} --goals 10 --iterations 500 --json)
  run(ok ${ARGS} --seed 3)
  plan_without_times("${OUT}" a)
  run(ok ${ARGS} --seed 3)
  plan_without_times("${OUT}" b)
  run(ok ${ARGS} --seed 4)
  plan_without_times("${OUT}" c)
  string(JSON status GET "${a}" status)
  if(NOT status STREQUAL "selected")
    message(FATAL_ERROR "status '${status}', expected 'selected'")
  endif()
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "same seed, different plans:\n${a}\n${b}")
  endif()
  if(a STREQUAL c)
    message(FATAL_ERROR "seeds 3 and 4 gave the same plan: the comparison cannot fail")
  endif()
elseif(CASE STREQUAL "explore_nonfinite_start")
  foreach(x nan inf -inf)
    run("--start: MissionOptions: 'start' is not finite" explore --world "${WORLD}" --start ${x} 2.5 1.5 ${FAST}
        --out "${WORK}/x")
  endforeach()
elseif(CASE STREQUAL "explore_bad_resolution")
  foreach(r -1 nan inf -inf)
    run("--resolution: .* must be a finite number >= 0" explore --world "${WORLD}" --resolution ${r} ${FAST}
        --out "${WORK}/x")
  endforeach()
  if(EXISTS "${WORK}/x")
    message(FATAL_ERROR "a bad resolution still created the output folder")
  endif()
elseif(CASE STREQUAL "explore_bad_time_limit")
  foreach(t 0 -5 nan inf)
    run("--time-limit: MissionOptions: 'time_limit' is ${t}; it must be finite and > 0" explore --world "${WORLD}"
        --time-limit ${t} ${FAST} --out "${WORK}/x")
  endforeach()
elseif(CASE STREQUAL "explore_unknown_planner")
  run("--planner: expected errt, nbvp or frontier, got 'foo'" explore --world "${WORLD}" --planner foo ${FAST}
      --out "${WORK}/x")
elseif(CASE STREQUAL "explore_bad_world_file")
  bad_octomap_files()
  run(".*empty.bt' is empty \\(0 bytes\\)" explore --world "${WORK}/empty.bt" ${FAST} --out "${WORK}/x")
  run(".*cut.bt' is truncated or corrupt" explore --world "${WORK}/cut.bt" ${FAST} --out "${WORK}/x")
  run("World::load: '[^']*garbage.bt' is not an OctoMap file" explore --world "${WORK}/garbage.bt" ${FAST}
      --out "${WORK}/x")
  file(WRITE "${WORK}/empty.stl" "")
  run("MeshImporter: .*empty.stl' is empty" explore --world "${WORK}/empty.stl" ${FAST} --out "${WORK}/x")
elseif(CASE STREQUAL "nmpc_bad_path")
  file(WRITE "${WORK}/empty.csv" "")
  file(WRITE "${WORK}/nan.csv" "x,y,z\n0,0,1\nnan,0,1\n")
  file(WRITE "${WORK}/inf.csv" "x,y,z\n0,0,1\n1,inf,1\n")
  run("cannot read '.*no_such.csv'" nmpc --path "${WORK}/no_such.csv")
  run(".*empty.csv: empty file" nmpc --path "${WORK}/empty.csv")
  # A device that never ends is refused after 16 MiB (it was read without end).
  run("'/dev/zero' is larger than 16 MiB; it cannot be a path" nmpc --path /dev/zero)
  run(".*nan.csv:3: 'nan' is not a finite number" nmpc --path "${WORK}/nan.csv")
  run(".*inf.csv:3: 'inf' is not a finite number" nmpc --path "${WORK}/inf.csv")
elseif(CASE STREQUAL "nmpc_bad_state")
  file(WRITE "${WORK}/line.csv" "x,y,z\n0,0,1\n1,0,1\n2,0,1\n")
  run("--state: all 8 entries must be finite numbers" nmpc --path "${WORK}/line.csv" --state nan 0 1 0 0 0 0 0)
  run("--state: all 8 entries must be finite numbers" nmpc --path "${WORK}/line.csv" --state 0 0 1 0 0 0 inf 0)
  run("--state: At least 8 required" nmpc --path "${WORK}/line.csv" --state 0 0 1)
elseif(CASE STREQUAL "nmpc_bad_config")
  file(WRITE "${WORK}/line.csv" "x,y,z\n0,0,1\n1,0,1\n2,0,1\n")
  file(WRITE "${WORK}/key.yaml" "n_pp: 20\n")
  file(WRITE "${WORK}/horizon.yaml" "n_p: 0\n")
  file(WRITE "${WORK}/ts.yaml" "Ts: -0.5\n")
  run(".*key.yaml:1: key 'n_pp' is unknown" nmpc --path "${WORK}/line.csv" --config "${WORK}/key.yaml")
  run(".*horizon.yaml:1: key 'n_p': 0 is too small; expected an integer >= 1" nmpc --path "${WORK}/line.csv"
      --config "${WORK}/horizon.yaml")
  run(".*ts.yaml: sampling time Ts must be > 0, got -0.5" nmpc --path "${WORK}/line.csv" --config "${WORK}/ts.yaml")
  file(WRITE "${WORK}/mu.yaml" "solver:\n  ipopt:\n    mu_init: 0.1\n")
  run(".*mu.yaml:3: key 'solver.ipopt.mu_init': set at every solve; use solver.initial_barrier" nmpc
      --path "${WORK}/line.csv" --config "${WORK}/mu.yaml")
  # The linear solver only through solver.linear_solver (it decides the MUMPS lock and the parallel solves).
  file(WRITE "${WORK}/ls.yaml" "solver:\n  ipopt:\n    linear_solver: mumps\n")
  run(".*ls.yaml:3: key 'solver.ipopt.linear_solver': use solver.linear_solver \\(frontal or mumps\\)" nmpc
      --path "${WORK}/line.csv" --config "${WORK}/ls.yaml")
  file(WRITE "${WORK}/bad_ls.yaml" "solver:\n  linear_solver: ma57\n")
  run(".*bad_ls.yaml:2: key 'solver.linear_solver'.*frontal.*mumps" nmpc --path "${WORK}/line.csv"
      --config "${WORK}/bad_ls.yaml")
  file(WRITE "${WORK}/mumps.yaml" "solver:\n  linear_solver: mumps\n  print_level: 5\n")
  run(ok nmpc --path "${WORK}/line.csv" --config "${WORK}/mumps.yaml")
  expect_match("${OUT}${ERR}" "running with linear solver mumps")
  # Ipopt's log goes to stdout: not with --json, whose output it would break.
  run("--json: solver.print_level 5 prints Ipopt's log on stdout" nmpc --path "${WORK}/line.csv"
      --config "${WORK}/mumps.yaml" --json)
  file(WRITE "${WORK}/ipopt_print.yaml" "solver:\n  ipopt:\n    print_level: 5\n")
  run("--json: solver.ipopt.print_level \\(5\\) is an Ipopt output option" nmpc --path "${WORK}/line.csv"
      --config "${WORK}/ipopt_print.yaml" --json)
  # An Ipopt option that Ipopt does not know or whose value it refuses names the file (it did not) and its line.
  file(WRITE "${WORK}/unknown_ipopt.yaml" "solver:\n  ipopt:\n    bogus_option: 3\n")
  string(CONCAT expected "--config: .*unknown_ipopt.yaml:3: key 'solver.ipopt.bogus_option': "
                "NmpcSolver: unknown Ipopt option 'bogus_option'\n")
  run("${expected}" nmpc --path "${WORK}/line.csv" --config "${WORK}/unknown_ipopt.yaml")
  file(WRITE "${WORK}/bad_ipopt.yaml" "solver:\n  ipopt:\n    tol: 1e-6\n    max_iter: abc\n")
  string(CONCAT expected "--config: .*bad_ipopt.yaml:4: key 'solver.ipopt.max_iter': "
                "NmpcSolver: invalid value 'abc' for Ipopt option 'max_iter' \\(an integer in \\[0, 2147483647\\]\\)\n")
  run("${expected}" nmpc --path "${WORK}/line.csv" --config "${WORK}/bad_ipopt.yaml")
  # A value Ipopt's registry refuses says what it accepts, and leaves stdout (the JSON) empty: Ipopt printed its
  # own message there. An integer beyond int is refused (it was wrapped: 4294967297 iterations became 1).
  file(WRITE "${WORK}/range_ipopt.yaml" "solver:\n  ipopt:\n    tol: -1\n")
  string(CONCAT expected "--config: .*range_ipopt.yaml:3: key 'solver.ipopt.tol': "
                "NmpcSolver: invalid value '-1' for Ipopt option 'tol' \\(a number > 0\\)\n")
  run("${expected}" nmpc --path "${WORK}/line.csv" --config "${WORK}/range_ipopt.yaml" --json)
  if(NOT OUT STREQUAL "")
    message(FATAL_ERROR "a refused Ipopt value wrote to stdout:\n${OUT}")
  endif()
  file(WRITE "${WORK}/wrap_ipopt.yaml" "solver:\n  ipopt:\n    max_iter: 4294967297\n")
  run("--config: .*wrap_ipopt.yaml:3: .*invalid value '4294967297' for Ipopt option 'max_iter'" nmpc
      --path "${WORK}/line.csv" --config "${WORK}/wrap_ipopt.yaml")
  file(WRITE "${WORK}/choice_ipopt.yaml" "solver:\n  ipopt:\n    mu_strategy: fast\n")
  string(CONCAT expected "--config: .*choice_ipopt.yaml:3: .*invalid value 'fast' for Ipopt option 'mu_strategy' "
                "\\(one of monotone, adaptive\\)\n")
  run("${expected}" nmpc --path "${WORK}/line.csv" --config "${WORK}/choice_ipopt.yaml")
  # An empty value is named at its key's line (the parser marks it at the next key's).
  file(WRITE "${WORK}/empty_ipopt.yaml" "solver:\n  ipopt:\n\nn_p: 10\n")
  run("--config: .*empty_ipopt.yaml:2: key 'solver.ipopt': has no value\n" nmpc --path "${WORK}/line.csv"
      --config "${WORK}/empty_ipopt.yaml")
  file(WRITE "${WORK}/empty_option.yaml" "solver:\n  ipopt:\n    tol:\n")
  run("--config: .*empty_option.yaml:3: key 'solver.ipopt.tol': has no value\n" nmpc --path "${WORK}/line.csv"
      --config "${WORK}/empty_option.yaml")
  # An empty `solver:` section keeps the solver's defaults.
  file(WRITE "${WORK}/empty_solver.yaml" "n_p: 10\nsolver:\n")
  run(ok nmpc --path "${WORK}/line.csv" --config "${WORK}/empty_solver.yaml")
  file(WRITE "${WORK}/scalar_solver.yaml" "n_p: 10\nsolver: 3\n")
  run("--config: .*scalar_solver.yaml:2: 'solver' must be a map of keys to values\n" nmpc --path "${WORK}/line.csv"
      --config "${WORK}/scalar_solver.yaml")
  run("--config: cannot read '.*no_such.yaml'" nmpc --path "${WORK}/line.csv" --config "${WORK}/no_such.yaml")
  # A folder given as the file: named, not a C++ library message ("basic_filebuf::underflow ...").
  run("--config: '.*' is a folder, not a file" nmpc --path "${WORK}/line.csv" --config "${WORK}")
elseif(CASE STREQUAL "world_bad_input")
  bad_octomap_files()
  run(".*empty.bt' is empty \\(0 bytes\\)" world info "${WORK}/empty.bt")
  run(".*cut.bt' is truncated or corrupt" world info "${WORK}/cut.bt")
  foreach(r 0 -1 nan)
    run("MeshImporter: .*resolution ${r} must be positive and finite" world import "${DATA}/meshes/box_room.stl"
        --resolution ${r} --out "${WORK}/x.bt")
  endforeach()
  run("MeshImporter: .*the start must be a finite point" world import "${DATA}/meshes/box_room.stl" --resolution 0.5
      --start nan 1 1 --out "${WORK}/x.bt")
  run("MeshImporter: cannot open .*no_such.stl': no such file" world import "${WORK}/no_such.stl" --resolution 0.5
      --out "${WORK}/x.bt")
  foreach(size "0 10 4" "-5 10 4" "nan 10 4")
    separate_arguments(size)
    run("CaveOptions: size.x = .* must be positive and finite" world generate cave --size ${size}
        --out "${WORK}/x.bt")
  endforeach()
  run("CaveOptions: rooms = -1 must lie in \\[1, 100000\\]" world generate cave --rooms -1 --out "${WORK}/x.bt")
  if(EXISTS "${WORK}/x.bt")
    message(FATAL_ERROR "bad input still wrote x.bt")
  endif()
  # Degenerate triangles are dropped, counted and reported: a warning, not an error.
  run(ok world import "${DATA}/meshes/degenerate.obj" --resolution 0.5 --out "${WORK}/d.bt")
  expect_match("${ERR}" "dropped 3 of 15 triangles as degenerate")
  expect_match("${OUT}" "degenerate=3")
elseif(CASE STREQUAL "bench_bad_input")
  set(SWEEP bench exploration --worlds "${WORLD}" --tunings "${DATA}/mission_fast.yaml" --quiet --no-plots)
  run("--runs: Value 0 not in range 1 to 1000000" ${SWEEP} --runs 0 --out "${WORK}/x")
  foreach(t 0 -1 nan)
    run("--time-limit: MissionOptions: 'time_limit' is ${t}; it must be finite and > 0" ${SWEEP}
        --time-limit ${t} --out "${WORK}/x")
  endforeach()
  run("--planners: unknown planner 'foo'" ${SWEEP} --planners foo --out "${WORK}/x")
  run("--shard 'x': expected I/N" ${SWEEP} --shard x --out "${WORK}/x")
  bad_octomap_files()
  run(".*empty.bt' is empty \\(0 bytes\\)" bench exploration --worlds "${WORK}/empty.bt" --quiet --out "${WORK}/x")
  run(".*cut.bt' is truncated or corrupt" bench exploration --worlds "${WORK}/cut.bt" --quiet --out "${WORK}/x")
  run(".*cannot open .*no_such.bt': no such file" bench exploration --worlds "${WORK}/no_such.bt" --quiet
      --out "${WORK}/x")
  if(EXISTS "${WORK}/x")
    message(FATAL_ERROR "bad input still created the output folder")
  endif()
else()
  message(FATAL_ERROR "unknown case ${CASE}")
endif()
