cmake_minimum_required(VERSION 3.20)
# Configures, builds and runs one consumer project against the staged prefix.
#   -DSTAGE=<prefix> -DSRC=<project> -DBUILD=<dir> -DGENERATOR=<generator>
#   "-DCONFIGURE_ARGS=<a|b|..>"  extra configure arguments
#   "-DRUN=<a|b|..>"             program (relative to BUILD) and its arguments; none: build only
#   "-DEXPECT=<regex>"           its output must match
#   "-DMUST_FAIL_ARGS=<a|b|..>"  also configure a second time with these arguments: must fail,
#   "-DFAIL_EXPECT=<regex>"      with an error matching this
include(${CMAKE_CURRENT_LIST_DIR}/common.cmake)
foreach(list CONFIGURE_ARGS RUN MUST_FAIL_ARGS)
  string(REPLACE "|" ";" ${list} "${${list}}")
endforeach()
file(REMOVE_RECURSE "${BUILD}" "${BUILD}-fail")
run(${CMAKE_COMMAND} -S "${SRC}" -B "${BUILD}" -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=Release
    "-DCMAKE_PREFIX_PATH=${STAGE}" ${CONFIGURE_ARGS})
run(${CMAKE_COMMAND} --build "${BUILD}" --parallel 2)
if(RUN)
  list(POP_FRONT RUN program)
  run("${BUILD}/${program}" ${RUN})
  if(NOT last_output MATCHES "${EXPECT}")
    message(FATAL_ERROR "unexpected output (expected /${EXPECT}/): ${last_output}")
  endif()
endif()
if(MUST_FAIL_ARGS)
  execute_process(COMMAND ${CMAKE_COMMAND} -S "${SRC}" -B "${BUILD}-fail" -G "${GENERATOR}"
                          "-DCMAKE_PREFIX_PATH=${STAGE}" ${CONFIGURE_ARGS} ${MUST_FAIL_ARGS}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "configure with ${MUST_FAIL_ARGS}: ${rc}\n${out}${err}")
  if(rc EQUAL 0)
    message(FATAL_ERROR "configuring with ${MUST_FAIL_ARGS} should have failed")
  endif()
  if(NOT "${out}${err}" MATCHES "${FAIL_EXPECT}")
    message(FATAL_ERROR "configuring with ${MUST_FAIL_ARGS} failed, but not with /${FAIL_EXPECT}/")
  endif()
  file(REMOVE_RECURSE "${BUILD}-fail")
endif()
