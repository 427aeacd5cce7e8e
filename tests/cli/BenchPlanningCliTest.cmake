# Runs one case of the `errt bench planning` command-line tests on the shipped snapshots (benchmarks/data).
#   cmake -DERRT=<errt executable> -DCASE=<name> -DWORK=<scratch dir> -P BenchPlanningCliTest.cmake
# Case `log` runs a tiny benchmark (1 run, 300 iterations, 5 goals) and parses the OMPL Benchmark log it writes:
# the experiment header, the four planners, one run each, the extra run properties (length, information gain,
# actuation, total cost) and one value per property in the run line; when ompl_benchmark_statistics is on the
# PATH it checks the SQLite database it made (with python3's sqlite3), else that the command said it is absent.
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/CliTestCommon.cmake)

if(NOT WORK)
  set(WORK "${CMAKE_CURRENT_BINARY_DIR}/bench_planning")
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(TIMEOUT 240)
set(EXTRA_PROPERTIES "length REAL" "information gain REAL" "actuation REAL" "total cost REAL")

# parse_log(<file> <runs> <planners...>): the log's structure, planner by planner.
function(parse_log file runs)
  set(planners ${ARGN})
  list(LENGTH planners nplanners)
  # One list element per line: the ';' of the run lines and the brackets (which group list elements) are escaped.
  file(READ "${file}" text)
  string(REPLACE ";" "<sc>" text "${text}")
  string(REPLACE "[" "<lb>" text "${text}")
  string(REPLACE "]" "<rb>" text "${text}")
  string(REPLACE "\n" ";" lines "${text}")
  list(LENGTH lines n)
  list(FIND lines "Experiment errt planning ${SNAPSHOT}" at)
  if(at LESS 0)
    message(FATAL_ERROR "${file}: no line 'Experiment errt planning ${SNAPSHOT}'")
  endif()
  list(FIND lines "${runs} runs per planner" at)
  if(at LESS 0)
    message(FATAL_ERROR "${file}: no line '${runs} runs per planner'")
  endif()
  list(FIND lines "${nplanners} planners" i)
  if(i LESS 0)
    message(FATAL_ERROR "${file}: no line '${nplanners} planners'")
  endif()
  math(EXPR i "${i} + 1")
  foreach(planner ${planners})
    list(GET lines ${i} name)
    if(NOT name STREQUAL "geometric_${planner}")
      message(FATAL_ERROR "${file}: planner '${name}' at line ${i}, expected 'geometric_${planner}'")
    endif()
    math(EXPR i "${i} + 1")
    list(GET lines ${i} line)
    if(NOT line MATCHES "^([0-9]+) common properties$")
      message(FATAL_ERROR "${file}: ${planner}: expected '<k> common properties', got '${line}'")
    endif()
    math(EXPR i "${i} + 1 + ${CMAKE_MATCH_1}")
    list(GET lines ${i} line)
    if(NOT line MATCHES "^([0-9]+) properties for each run$")
      message(FATAL_ERROR "${file}: ${planner}: expected '<m> properties for each run', got '${line}'")
    endif()
    set(m ${CMAKE_MATCH_1})
    set(names "")
    foreach(k RANGE 1 ${m})
      math(EXPR j "${i} + ${k}")
      list(GET lines ${j} property)
      list(APPEND names "${property}")
    endforeach()
    foreach(property ${EXTRA_PROPERTIES} "time REAL" "solved BOOLEAN" "status ENUM")
      list(FIND names "${property}" found)
      if(found LESS 0)
        message(FATAL_ERROR "${file}: ${planner}: no run property '${property}' in: ${names}")
      endif()
    endforeach()
    math(EXPR i "${i} + ${m} + 1")
    list(GET lines ${i} line)
    if(NOT line STREQUAL "${runs} runs")
      message(FATAL_ERROR "${file}: ${planner}: expected '${runs} runs', got '${line}'")
    endif()
    foreach(r RANGE 1 ${runs})
      math(EXPR i "${i} + 1")
      list(GET lines ${i} line)
      string(REGEX MATCHALL "<sc> " separators "${line}")
      list(LENGTH separators values)
      if(NOT values EQUAL m)
        message(FATAL_ERROR "${file}: ${planner}: run ${r} has ${values} values for ${m} properties: '${line}'")
      endif()
    endforeach()
    # Skip the progress block (if any) up to the planner's closing '.'.
    while(i LESS n)
      list(GET lines ${i} line)
      math(EXPR i "${i} + 1")
      if(line STREQUAL ".")
        break()
      endif()
    endwhile()
  endforeach()
endfunction()

if(CASE STREQUAL "log")
  run(ok bench planning --runs 1 --iterations 300 --goals 5 --snapshots cave30 --time-limit 10 --quiet
      --out "${WORK}/out")
  set(log "${WORK}/out/planning_cave30.log")
  if(NOT EXISTS "${log}")
    message(FATAL_ERROR "no log ${log}; stdout:\n${OUT}")
  endif()
  expect_match("${OUT}" "log [^\n]*planning_cave30.log")
  # The seed of the runs is in the log: the base seed, OMPL's global seed and the planners' seed parameters.
  file(READ "${log}" header)
  expect_match("${header}" "\nbase_seed INTEGER = 1\n")
  expect_match("${header}" "\n1 is the random seed\n")
  set(SNAPSHOT cave30)
  parse_log("${log}" 1 ERRT RRTstar NBVP ERRTnoNMPC)
  # ERRT's progress properties are recorded (both ERRT entries: ERRT and ERRTnoNMPC).
  file(READ "${log}" text)
  string(REGEX MATCHALL "5 progress properties for each run\nbest cost REAL\ngoals reached INTEGER\ninformation gain REAL\niterations INTEGER\ntime REAL\n"
         progress "${text}")
  list(LENGTH progress blocks)
  if(NOT blocks EQUAL 2)
    message(FATAL_ERROR "${log}: ${blocks} ERRT progress blocks with 'best cost REAL', 'goals reached INTEGER', "
                        "'information gain REAL', 'iterations INTEGER', expected 2")
  endif()
  # ERRT's scored total (post-run event: the solution path interpolated and evaluated again) is the total ERRT
  # itself selected ('best cost'): the path is scored as it was planned (an interpolation without a rounding
  # tolerance once added points and made them differ by 5 on cave30).
  find_program(PYTHON3 python3 REQUIRED)
  execute_process(COMMAND "${PYTHON3}" -c [=[
import math, sys
lines = open(sys.argv[1]).read().split('\n')
i = lines.index('geometric_ERRT')
while not lines[i].endswith('properties for each run'):
    i += 1
m = int(lines[i].split()[0])
names = lines[i + 1:i + 1 + m]
runs = int(lines[i + 1 + m].split()[0])
for r in range(runs):
    values = [v.strip() for v in lines[i + 2 + m + r].split(';')]
    best = float(values[names.index('best cost REAL')])
    total = float(values[names.index('total cost REAL')])
    if not (math.isfinite(best) and math.isfinite(total)) or abs(best - total) > 1e-6 * max(1.0, abs(best)):
        sys.exit('run %d: best cost %r, scored total cost %r' % (r, best, total))
print('ok', runs)
]=] "${log}" RESULT_VARIABLE rc OUTPUT_VARIABLE checked ERROR_VARIABLE why)
  if(NOT rc EQUAL 0 OR NOT checked MATCHES "^ok 1")
    message(FATAL_ERROR "${log}: ERRT's scored total differs from its own: ${why}${checked}")
  endif()
  find_program(STATISTICS ompl_benchmark_statistics)
  if(STATISTICS)
    expect_match("${OUT}" "database [^\n]*planning.db")
    find_program(PYTHON python3 REQUIRED)
    execute_process(COMMAND "${PYTHON}" -c
      "import sqlite3,sys; c=sqlite3.connect(sys.argv[1]); \
print(c.execute('select count(*) from runs').fetchone()[0], \
sorted(r[0] for r in c.execute('select name from plannerConfigs')), \
[r[1] for r in c.execute('pragma table_info(runs)') if r[1] in ('length','information_gain','actuation','total_cost')])"
      "${WORK}/out/planning.db" RESULT_VARIABLE rc OUTPUT_VARIABLE db ERROR_VARIABLE dberr)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "cannot read the database: ${dberr}")
    endif()
    expect_match("${db}" "^4 \\['geometric_ERRT', 'geometric_ERRTnoNMPC', 'geometric_NBVP', 'geometric_RRTstar'\\]")
    foreach(column length information_gain actuation total_cost)
      expect_match("${db}" "'${column}'")
    endforeach()
  else()
    expect_match("${OUT}" "ompl_benchmark_statistics not found")
  endif()
elseif(CASE STREQUAL "snapshots")
  # Every shipped snapshot, two planners, two runs; no database.
  run(ok bench planning --runs 2 --iterations 200 --goals 5 --planners nbvp,errt_nonmpc --quiet --no-database
      --out "${WORK}/out")
  foreach(name cave10 cave30 cave60)
    set(SNAPSHOT ${name})
    parse_log("${WORK}/out/planning_${name}.log" 2 NBVP ERRTnoNMPC)
  endforeach()
  if(EXISTS "${WORK}/out/planning.db")
    message(FATAL_ERROR "--no-database wrote a database")
  endif()
elseif(CASE STREQUAL "deterministic")
  # The same --seed gives the same runs for every planner (their own random choices included): the summary
  # tables of two invocations agree but for the time column.
  foreach(k 1 2)
    run(ok bench planning --runs 3 --iterations 300 --goals 8 --snapshots cave30 --quiet --no-database
        --out "${WORK}/out${k}")
    string(REGEX REPLACE "([0-9]+/[0-9]+) +[0-9.]+ " "\\1 " table${k} "${OUT}")
    string(REGEX REPLACE "log [^\n]*\n" "" table${k} "${table${k}}")
  endforeach()
  expect_match("${table1}" "geometric_NBVP +3/3")
  if(NOT table1 STREQUAL table2)
    message(FATAL_ERROR "two runs with the same seed differ:\n${table1}\n---\n${table2}")
  endif()
  # Within one invocation the runs differ (run k is seeded with seed + k): ERRT's and RRT*'s trees are not the
  # same three times (once every run replayed the first).
  find_program(PYTHON3 python3 REQUIRED)
  execute_process(COMMAND "${PYTHON3}" -c [=[
import math, sys
lines = open(sys.argv[1]).read().split('\n')
for planner in ('geometric_ERRT', 'geometric_RRTstar'):
    i = lines.index(planner)
    while not lines[i].endswith('properties for each run'):
        i += 1
    m = int(lines[i].split()[0])
    names = lines[i + 1:i + 1 + m]
    runs = int(lines[i + 1 + m].split()[0])
    column = names.index('graph states INTEGER')
    states = {lines[i + 2 + m + r].split(';')[column].strip() for r in range(runs)}
    if len(states) < 2:
        sys.exit('%s: every run has %s tree states' % (planner, states.pop()))
print('ok')
]=] "${WORK}/out1/planning_cave30.log" RESULT_VARIABLE rc OUTPUT_VARIABLE checked ERROR_VARIABLE why)
  if(NOT rc EQUAL 0 OR NOT checked MATCHES "^ok")
    message(FATAL_ERROR "the runs of one invocation are all alike: ${why}${checked}")
  endif()
elseif(CASE STREQUAL "bad_input")
  run("--snapshots: unknown snapshot 'cave99'; .* lists: cave10, cave30, cave60"
      bench planning --snapshots cave99 --out "${WORK}/out")
  run("--planners: unknown planner 'prm'" bench planning --planners errt,prm --out "${WORK}/out")
  run("--time-limit must be a positive" bench planning --time-limit 0 --out "${WORK}/out")
  # OMPL's clock overflows above about 9.2e9 s: the runs stopped at once and gave other paths.
  run("--time-limit must be a positive number of seconds, at most 1e6" bench planning --time-limit 1e10
      --out "${WORK}/out")
  run("--planners: 'rrtstar' is given twice" bench planning --planners rrtstar,errt,rrtstar --out "${WORK}/out")
  run("--snapshots: 'cave10' is given twice" bench planning --snapshots cave10,cave10 --out "${WORK}/out")
  if(EXISTS "${WORK}/out")
    message(FATAL_ERROR "bad input still created the output folder")
  endif()
  run("--index: cannot read '.*nosuch.yaml'" bench planning --index "${WORK}/nosuch.yaml" --out "${WORK}/out")
  # An entry without a field: its line and the field, not yaml-cpp's "invalid node".
  file(WRITE "${WORK}/idx.yaml" "snapshots:\n  - name: a\n    file: a.bt\n    start: [1, 1, 1]\n"
             "    bounds: [0, 0, 0, 2, 2, 2]\n")
  run("--index: /[^ ]*idx.yaml:2: the snapshot has no 'explored'" bench planning --index "${WORK}/idx.yaml"
      --out "${WORK}/out")
  # `world:` is documentation and may be empty; any other key needs a value, named at its own line.
  file(WRITE "${WORK}/idx.yaml" "snapshots:\n  - name: a\n    world:\n    file: a.bt\n    start: [1, 1, 1]\n"
             "    bounds: [0, 0, 0, 2, 2, 2]\n")
  run("--index: /[^ ]*idx.yaml:2: the snapshot has no 'explored'" bench planning --index "${WORK}/idx.yaml"
      --out "${WORK}/out")
  file(WRITE "${WORK}/idx.yaml" "snapshots:\n  - name: a\n    explored:\n    file: a.bt\n")
  run("--index: /[^ ]*idx.yaml:3: key 'snapshots.explored': has no value\n" bench planning
      --index "${WORK}/idx.yaml" --out "${WORK}/out")
  run("--runs: Value 0 not in range 1 to 1000000 " bench planning --runs 0 --out "${WORK}/out")
  # A snapshot's name names its log: one given twice lost a log, one with '/' wrote it elsewhere.
  file(WRITE "${WORK}/twice.yaml" "snapshots:\n"
             "  - {name: a, file: a.bt, explored: 0.3, start: [1, 1, 1], bounds: [0, 0, 0, 2, 2, 2]}\n"
             "  - {name: a, file: b.bt, explored: 0.6, start: [1, 1, 1], bounds: [0, 0, 0, 2, 2, 2]}\n")
  run("--index: .*twice.yaml:3: snapshot name 'a' is used twice" bench planning --index "${WORK}/twice.yaml"
      --out "${WORK}/out")
  file(WRITE "${WORK}/path.yaml" "snapshots:\n"
             "  - {name: ../up, file: a.bt, explored: 0.3, start: [1, 1, 1], bounds: [0, 0, 0, 2, 2, 2]}\n")
  run("--index: .*path.yaml:2: snapshot name '../up' must be letters, digits" bench planning
      --index "${WORK}/path.yaml" --out "${WORK}/out")
  # A config that names a planner would be overridden by --planners: refused, as bench exploration refuses it.
  file(WRITE "${WORK}/planner.yaml" "planner: nbvp\n")
  run("--config: sets planner 'nbvp'; a benchmark takes its planners from --planners" bench planning
      --config "${WORK}/planner.yaml" --out "${WORK}/out")
  # The index is read as strictly as the other YAML inputs (a key given twice, an unknown key and a NaN fraction
  # were taken).
  file(WRITE "${WORK}/strict.yaml" "snapshots:\n"
             "  - {name: a, name: b, file: a.bt, explored: 0.3, start: [1, 1, 1], bounds: [0, 0, 0, 2, 2, 2]}\n")
  run("--index: .*strict.yaml:2: key 'snapshots.name' is given twice" bench planning --index "${WORK}/strict.yaml"
      --out "${WORK}/out")
  file(WRITE "${WORK}/strict.yaml" "snapshots:\n"
             "  - {name: a, fle: a.bt, explored: 0.3, start: [1, 1, 1], bounds: [0, 0, 0, 2, 2, 2]}\n")
  run("--index: .*strict.yaml:2: key 'snapshots.fle' is unknown \\(did you mean 'file'\\?\\)" bench planning
      --index "${WORK}/strict.yaml" --out "${WORK}/out")
  file(WRITE "${WORK}/strict.yaml" "snapshots:\n"
             "  - {name: a, file: a.bt, explored: .nan, start: [1, 1, 1], bounds: [0, 0, 0, 2, 2, 2]}\n")
  run("--index: .*strict.yaml:2: key 'explored': expected a finite number" bench planning
      --index "${WORK}/strict.yaml" --out "${WORK}/out")
  file(WRITE "${WORK}/strict.yaml" "just a scalar\n")
  run("--index: .*strict.yaml: the configuration must be a map of keys to values" bench planning
      --index "${WORK}/strict.yaml" --out "${WORK}/out")
  # A folder that cannot be written is refused before the first run (OMPL wrote its log elsewhere, and exit 0).
  set(RUN_DIRECTORY "${WORK}")
  run("cannot write into the output folder /proc/self" bench planning --snapshots cave30 --runs 1
      --planners rrtstar --iterations 100 --goals 3 --quiet --no-database --out /proc/self)
  # A log that cannot be written (a full disk) is an error, not "log ..." and exit 0 with a log elsewhere.
  file(MAKE_DIRECTORY "${WORK}/full")
  file(CREATE_LINK /dev/full "${WORK}/full/planning_cave30.log" SYMBOLIC)
  run("error while writing .*planning_cave30.log: No space left on device" bench planning --snapshots cave30
      --runs 1 --planners rrtstar --iterations 100 --goals 3 --quiet --no-database --out "${WORK}/full")
  file(GLOB stray "${WORK}/ompl_*.log")
  if(stray)
    message(FATAL_ERROR "a log was written elsewhere: ${stray}")
  endif()
else()
  message(FATAL_ERROR "unknown case '${CASE}'")
endif()
