# cmake -DCHECK=<check_room_includes.cmake> -DSOURCE=<tree> -DSCRATCH=<folder> -DALLOWED=<a,b>
#       -P include_check_refuses.cmake
# Copies the evaluation room (and a jobs header) to SCRATCH, checks that the copy passes with
# evaluation's real dependencies (ALLOWED), then adds one forbidden include at a time and
# checks that the include check fails with the file, the line and the room it reached.
cmake_minimum_required(VERSION 3.16)

file(REMOVE_RECURSE "${SCRATCH}")
file(MAKE_DIRECTORY "${SCRATCH}/server/jobs" "${SCRATCH}/core")
file(COPY "${SOURCE}/server/evaluation" DESTINATION "${SCRATCH}/server" PATTERN web EXCLUDE)
file(COPY "${SOURCE}/server/jobs/job_store.h" DESTINATION "${SCRATCH}/server/jobs")
file(COPY "${SOURCE}/core/types.h" DESTINATION "${SCRATCH}/core")
set(plan "${SCRATCH}/server/evaluation/evaluation_plan.cpp")
file(READ "${plan}" plan_text)
file(STRINGS "${plan}" plan_lines)
list(LENGTH plan_lines plan_line_count)
math(EXPR added_line "${plan_line_count} + 1")

# Runs the check on one folder of SCRATCH; sets `rc` and `out` in the caller.
macro(run_check name dir allowed)
  execute_process(COMMAND ${CMAKE_COMMAND} -DNAME=${name} -DDIR=${SCRATCH}/${dir} -DALLOWED=${allowed}
                          -DROOT=${SCRATCH} -P ${CHECK}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
endmacro()

function(expect_refusal what expected)
  if(rc EQUAL 0)
    message(FATAL_ERROR "${what}: the check passed:\n${out}")
  endif()
  string(REGEX REPLACE "[ \n\t]+" " " flat "${out}")
  if(NOT flat MATCHES "${expected}")
    message(FATAL_ERROR "${what}: expected a message matching '${expected}', got:\n${out}")
  endif()
  message(STATUS "${what}: refused as expected")
endfunction()

run_check(evaluation server/evaluation "${ALLOWED}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the untouched copy of server/evaluation fails the check:\n${out}")
endif()

# An upward include: evaluation does not depend on jobs.
file(WRITE "${plan}" "${plan_text}#include \"server/jobs/job_store.h\"\n")
run_check(evaluation server/evaluation "${ALLOWED}")
expect_refusal("evaluation including server/jobs"
  "server/evaluation/evaluation_plan.cpp:${added_line}: #include \"server/jobs/job_store.h\": 'jobs' is not a dependency of 'evaluation'")

# The same file reached by a relative path.
file(WRITE "${plan}" "${plan_text}#include \"../jobs/job_store.h\"\n")
run_check(evaluation server/evaluation "${ALLOWED}")
expect_refusal("evaluation including ../jobs"
  "evaluation_plan.cpp:${added_line}: #include \"../jobs/job_store.h\": 'jobs' is not a dependency")

# A file directly in server/ is in no room.
file(WRITE "${plan}" "${plan_text}#include \"server/job_store.h\"\n")
run_check(evaluation server/evaluation "${ALLOWED}")
expect_refusal("evaluation including server/job_store.h" "evaluation_plan.cpp:${added_line}: .*in no room")

# A layer: core includes nothing but core.
file(APPEND "${SCRATCH}/core/types.h" "#include <sim/rollout.h>\n")
run_check(core core "")
expect_refusal("core including sim" "core/types.h:[0-9]+: #include <sim/rollout.h>: 'sim' is not a dependency of 'core'")

file(REMOVE_RECURSE "${SCRATCH}")
