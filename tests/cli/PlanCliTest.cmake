# Runs one case of the `errt plan` command-line tests on tests/data/cave1_known30.bt (the paper cave, seed 1,
# 30 % explored from its start (10.5, 17.5, 1.5); written by ExplorationProblem.ShippedMapIsThePaperCave).
#   cmake -DERRT=<errt executable> -DMAP=<.bt> -DCASE=<name> -DWORK=<scratch dir> -P PlanCliTest.cmake
# A case fails with FATAL_ERROR; bad input must give a non-zero exit and exactly one line on stderr.
# The command runs in WORK (so the built-in presets are shown to work away from the source tree).
cmake_minimum_required(VERSION 3.25)

if(NOT WORK)
  set(WORK "${CMAKE_CURRENT_BINARY_DIR}")
endif()
file(MAKE_DIRECTORY "${WORK}")

set(RUN_DIRECTORY "${WORK}")
include(${CMAKE_CURRENT_LIST_DIR}/CliTestCommon.cmake)

# expect_exit_code(<code>): the last run() exited with <code>.
function(expect_exit_code code)
  if(NOT RC EQUAL ${code})
    message(FATAL_ERROR "exit code ${RC}, expected ${code}\nstderr: ${ERR}")
  endif()
endfunction()

# check_plan(<planner>): the JSON fields of one call.
function(check_plan planner)
  run(ok plan --map "${MAP}" --start 10.5 17.5 1.5 --goals 10 --iterations 500 --seed 2 --planner ${planner} --json)
  string(JSON status GET "${OUT}" status)
  if(NOT status STREQUAL "selected")
    message(FATAL_ERROR "${planner}: status '${status}', expected 'selected'\n${OUT}")
  endif()
  string(JSON time GET "${OUT}" time_s)
  foreach(stage goals_s tree_s improve_s gain_s nmpc_s select_s)
    string(JSON value GET "${OUT}" stages ${stage})
    if(NOT value MATCHES "^[0-9.e+-]+$")
      message(FATAL_ERROR "${planner}: stages.${stage} is '${value}'")
    endif()
  endforeach()
  string(JSON selected GET "${OUT}" selected)
  string(JSON n LENGTH "${OUT}" candidates)
  if(NOT n EQUAL 10 OR selected GREATER_EQUAL n)
    message(FATAL_ERROR "${planner}: ${n} candidates, selected ${selected}")
  endif()
  foreach(key goal reached length info_gain actuation cost path)
    string(JSON type ERROR_VARIABLE missing TYPE "${OUT}" candidates ${selected} ${key})
    if(missing)
      message(FATAL_ERROR "${planner}: candidates[${selected}] has no '${key}'")
    endif()
  endforeach()
  string(JSON reached GET "${OUT}" candidates ${selected} reached)
  string(JSON gain GET "${OUT}" candidates ${selected} info_gain)
  string(JSON points LENGTH "${OUT}" candidates ${selected} path)
  string(JSON x GET "${OUT}" candidates ${selected} path 0 0)
  string(JSON y GET "${OUT}" candidates ${selected} path 0 1)
  if(NOT reached STREQUAL "ON" OR NOT gain GREATER 0 OR points LESS 2 OR NOT x EQUAL 10.5 OR NOT y EQUAL 17.5)
    message(FATAL_ERROR "${planner}: selected candidate: reached ${reached}, gain ${gain}, ${points} points from "
                        "(${x}, ${y})")
  endif()
  # The top-level path is the selected candidate's.
  string(JSON plan_points LENGTH "${OUT}" path)
  math(EXPR k "${points} - 1")
  string(JSON last GET "${OUT}" path ${k})
  string(JSON last_candidate GET "${OUT}" candidates ${selected} path ${k})
  if(NOT plan_points EQUAL points OR NOT last STREQUAL last_candidate)
    message(FATAL_ERROR "${planner}: path has ${plan_points} points ending ${last}, the selected candidate ${points} "
                        "ending ${last_candidate}")
  endif()
endfunction()

# check_baseline(<planner>): an NBV-style or frontier plan has no candidates, and its path in the JSON.
function(check_baseline planner)
  run(ok plan --map "${MAP}" --start 10.5 17.5 1.5 --goals 10 --iterations 500 --seed 2 --planner ${planner} --json)
  string(JSON status GET "${OUT}" status)
  string(JSON points LENGTH "${OUT}" path)
  string(JSON x GET "${OUT}" path 0 0)
  string(JSON y GET "${OUT}" path 0 1)
  if(NOT status STREQUAL "selected" OR points LESS 2 OR NOT x EQUAL 10.5 OR NOT y EQUAL 17.5)
    message(FATAL_ERROR "${planner}: status '${status}', ${points} path points from (${x}, ${y})\n${OUT}")
  endif()
endfunction()

# expect_json(<expected> <path...>): the JSON value at <path> of the last output.
function(expect_json expected)
  string(JSON value GET "${OUT}" ${ARGN})
  if(NOT value STREQUAL "${expected}")
    message(FATAL_ERROR "JSON ${ARGN} is '${value}', expected '${expected}'")
  endif()
endfunction()

# A planner configuration file in WORK.
function(config name)
  string(REPLACE ";" "\n" text "${ARGN}")
  file(WRITE "${WORK}/${name}" "# test configuration\n${text}\n")
endfunction()

if(CASE STREQUAL "json")
  check_plan(errt)
elseif(CASE STREQUAL "rrtstar")
  check_plan(rrtstar)
elseif(CASE STREQUAL "baselines")
  check_baseline(nbvp)
  check_baseline(frontier)
elseif(CASE STREQUAL "missing_map")
  run("--map: .*no such file" plan --map "${MAP}.missing" --start 10.5 17.5 1.5)
elseif(CASE STREQUAL "start_outside")
  run("--start .* is outside the map bounds" plan --map "${MAP}" --start 100 17.5 1.5)
elseif(CASE STREQUAL "start_unknown")
  run("--start: .* in unknown space" plan --map "${MAP}" --start 0.5 8.5 0.5)
elseif(CASE STREQUAL "config_preset")
  # Presets are built in; --goals overrides the file (the preset's n_goal is 60).
  foreach(preset greedy conservative)
    run(ok plan --map "${MAP}" --start 10.5 17.5 1.5 --config ${preset} --goals 10 --iterations 500 --json)
    expect_json(selected status)
    expect_json(10 parameters n_goal)
    expect_json(500 parameters iter)
    string(JSON n LENGTH "${OUT}" candidates)
    if(NOT n EQUAL 10)
      message(FATAL_ERROR "${preset}: ${n} candidates, expected 10")
    endif()
    string(JSON knu_${preset} GET "${OUT}" parameters K_nu)
  endforeach()
  if(NOT knu_greedy EQUAL 2 OR NOT knu_conservative EQUAL 0.25)
    message(FATAL_ERROR "K_nu: greedy ${knu_greedy}, conservative ${knu_conservative}")
  endif()
elseif(CASE STREQUAL "config_file")
  config(planner.yaml "n_goal: 7" "K_nu: 0.5" "theta_s: 40" "Q_u: [1, 2, 3]" "iter: 400" "seed: 5")
  run(ok plan --map "${MAP}" --start 10.5 17.5 1.5 --config planner.yaml --json)
  expect_json(7 parameters n_goal)
  expect_json(0.5 parameters K_nu)
  expect_json(400 parameters iter)
  expect_json(5 parameters seed)
  expect_json(3.0 parameters Q_u 2)
  string(JSON theta GET "${OUT}" parameters theta_s_deg)
  if(theta LESS 39.999 OR theta GREATER 40.001)
    message(FATAL_ERROR "theta_s_deg ${theta}, expected 40")
  endif()
  # The command line overrides the file.
  run(ok plan --map "${MAP}" --start 10.5 17.5 1.5 --config planner.yaml --seed 9 --json)
  expect_json(9 parameters seed)
  expect_json(7 parameters n_goal)
elseif(CASE STREQUAL "config_unknown_key")
  config(unknown.yaml "K_nu: 0.5" "K_dd: 1.0")
  run("--config: unknown.yaml:3: key 'K_dd' is unknown \\(did you mean 'K_d'\\?\\); known keys: .*n_goal"
      plan --map "${MAP}" --start 10.5 17.5 1.5 --config unknown.yaml)
elseif(CASE STREQUAL "config_out_of_range")
  config(range.yaml "r_s: -1")
  run("--config: range.yaml:2: key 'r_s': parameter 'r_s' is -1; it must be in \\[0.1, 1000\\]"
      plan --map "${MAP}" --start 10.5 17.5 1.5 --config range.yaml)
  config(theta.yaml "theta_s: 200")
  run("--config: theta.yaml:2: key 'theta_s': .*degrees" plan --map "${MAP}" --start 10.5 17.5 1.5 --config theta.yaml)
elseif(CASE STREQUAL "config_wrong_type")
  config(type.yaml "n_goal: many")
  run("--config: type.yaml:2: key 'n_goal': expected an integer, got 'many'"
      plan --map "${MAP}" --start 10.5 17.5 1.5 --config type.yaml)
  # An empty value is named at its key's line, not at the next key's or past the end.
  config(empty.yaml "K_d:" "K_nu: 1")
  run("--config: empty.yaml:2: key 'K_d': has no value\n" plan --map "${MAP}" --start 10.5 17.5 1.5 --config empty.yaml)
  config(empty_last.yaml "K_nu: 1" "K_d: ~")
  run("--config: empty_last.yaml:3: key 'K_d': has no value\n" plan --map "${MAP}" --start 10.5 17.5 1.5
      --config empty_last.yaml)
  config(empty_mission.yaml "K_nu: 1" "mission:" "  speed:" "" "  time_limit: 100")
  run("--tuning: .*empty_mission.yaml:4: key 'mission.speed': has no value\n" explore --world "${MAP}"
      --start 10.5 17.5 1.5 --tuning "${WORK}/empty_mission.yaml")
  config(list.yaml "Q_du: [1, 2]")
  run("--config: list.yaml:2: key 'Q_du': expected a list of 3 numbers or one number"
      plan --map "${MAP}" --start 10.5 17.5 1.5 --config list.yaml)
  run("--config: cannot read 'nosuch' \\(and it is not a preset"
      plan --map "${MAP}" --start 10.5 17.5 1.5 --config nosuch)
  # Integers are decimal, as on the command line (yaml-cpp alone read 010 as 8 and 0x10 as 16).
  config(hex.yaml "seed: 0x10")
  run("--config: hex.yaml:2: key 'seed': expected an integer, got '0x10'"
      plan --map "${MAP}" --start 10.5 17.5 1.5 --config hex.yaml)
  config(octal.yaml "n_goal: 010" "iter: 100")
  run(ok plan --map "${MAP}" --start 10.5 17.5 1.5 --config octal.yaml --json)
  string(JSON goals LENGTH "${OUT}" candidates)
  if(NOT goals EQUAL 10)
    message(FATAL_ERROR "n_goal: 010 gave ${goals} candidates, expected 10")
  endif()
  # A list as a key was a yaml-cpp message without the file.
  config(complex_key.yaml "? [a, b]" ": 1")
  run("--config: complex_key.yaml:2: a key must be plain text, not a list or a map"
      plan --map "${MAP}" --start 10.5 17.5 1.5 --config complex_key.yaml)
  file(MAKE_DIRECTORY "${WORK}/folder.yaml")
  run("--config: '.*folder.yaml' is a folder, not a file" plan --map "${MAP}" --start 10.5 17.5 1.5
      --config "${WORK}/folder.yaml")
  run("--tuning: '.*folder.yaml' is a folder, not a file" explore --world "${MAP}" --start 10.5 17.5 1.5
      --tuning "${WORK}/folder.yaml")
  run("--index: '.*folder.yaml' is a folder, not a file" bench planning --index "${WORK}/folder.yaml")
elseif(CASE STREQUAL "config_duplicate_key")
  # YAML forbids a key twice; a later value must not silently win.
  config(duplicate.yaml "K_nu: 1" "K_d: 2" "K_nu: 7")
  run("--config: duplicate.yaml:4: key 'K_nu' is given twice \\(first at line 2\\)"
      plan --map "${MAP}" --start 10.5 17.5 1.5 --config duplicate.yaml)
elseif(CASE STREQUAL "config_one_document")
  # yaml-cpp reads a file's first document only; a second one must not be silently dropped.
  config(two.yaml "K_d: 1" "---" "K_d: 2")
  run("--config: .*two.yaml:3: a second YAML document starts here; the file must hold one"
      plan --map "${MAP}" --start 10.5 17.5 1.5 --config two.yaml)
  run("--tuning: .*two.yaml:3: a second YAML document starts here" explore --world "${MAP}" --start 10.5 17.5 1.5
      --tuning "${WORK}/two.yaml")
  file(WRITE "${WORK}/line.csv" "x,y,z\n0,0,1\n1,0,1\n")
  run("--config: .*two.yaml:3: a second YAML document starts here" nmpc --path "${WORK}/line.csv"
      --config "${WORK}/two.yaml")
  run("--tunings: .*two.yaml:3: a second YAML document starts here" bench exploration --worlds "${MAP}"
      --tunings "${WORK}/two.yaml" --out "${WORK}/bx")
  run("--index: .*two.yaml:3: a second YAML document starts here" bench planning --index "${WORK}/two.yaml"
      --out "${WORK}/bp")
  config(trailing.yaml "K_d: 1" "---")
  run("--config: .*trailing.yaml:3: a second YAML document starts here" plan --map "${MAP}" --start 10.5 17.5 1.5
      --config trailing.yaml)
  config(bare.yaml "K_d: 1" "..." "" "# the next document has no ---" "K_d: 2")
  run("--config: .*bare.yaml:6: a second YAML document starts here" plan --map "${MAP}" --start 10.5 17.5 1.5
      --config bare.yaml)
  # A UTF-8 byte order mark does not hide the `---` (the parser's offsets skip it).
  string(ASCII 239 187 191 bom)
  file(WRITE "${WORK}/bom.yaml" "${bom}K_d: 1\n---\nK_d: 2\n")
  run("--config: .*bom.yaml:2: a second YAML document starts here" plan --map "${MAP}" --start 10.5 17.5 1.5
      --config "${WORK}/bom.yaml")
  # Content the parser could not place in the first document (yaml-cpp dropped it silently), a `...` inside a
  # block scalar and a `---x` included.
  config(block.yaml "  a: |" "    ..." "b: 2")
  run("--config: .*block.yaml:4: invalid YAML: content after the end of the document" plan --map "${MAP}"
      --start 10.5 17.5 1.5 --config block.yaml)
  config(dedent.yaml "  K_d: 1" "K_nu: 2")
  run("--config: .*dedent.yaml:3: invalid YAML: content after the end of the document \\(check its indentation\\)"
      plan --map "${MAP}" --start 10.5 17.5 1.5 --config dedent.yaml)
  # A document end marker, a leading document start and a directive are one document; range 0 is RRT*'s automatic
  # range.
  config(ended.yaml "iter: 50" "...")
  run(ok plan --map "${MAP}" --start 10.5 17.5 1.5 --config ended.yaml --json)
  file(WRITE "${WORK}/directive.yaml" "%YAML 1.2\n---\niter: 50\nrange: 0\n...\n")
  run(ok plan --map "${MAP}" --start 10.5 17.5 1.5 --config "${WORK}/directive.yaml" --json)
  string(JSON status GET "${OUT}" status)
  if(NOT status MATCHES "^(selected|no_candidate)$")
    message(FATAL_ERROR "range 0: status ${status}")
  endif()
  # A file that never ends is refused after 16 MiB.
  run("--config: '/dev/zero' is larger than 16 MiB; it cannot be a configuration"
      plan --map "${MAP}" --start 10.5 17.5 1.5 --config /dev/zero)
elseif(CASE STREQUAL "map_dependent_errors")
  # Valid on their own, wrong for this map: exit 2 and one line naming what is wrong, never an overflow or a hang.
  config(grid.yaml "g_res: 1.5")
  run("ExplorationProblem: parameter 'g_res' is 1.5; it must be 0 \\(the map's own resolution\\) or a positive integer multiple of the map's resolution 1"
      plan --map "${MAP}" --start 10.5 17.5 1.5 --config grid.yaml)
  expect_exit_code(2)
  foreach(far 1e300 1e7)
    run("PlanningMap: bounds .* would make a grid of .* voxels \\(at most 268435456\\)"
        plan --map "${MAP}" --start 10.5 17.5 1.5 --bounds 0 8 0 ${far} 25 4)
    expect_exit_code(2)
  endforeach()
else()
  message(FATAL_ERROR "unknown case '${CASE}'")
endif()
