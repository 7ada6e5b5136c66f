cmake_minimum_required(VERSION 3.20)
# Installs the current build into a staging prefix, then configures, builds and runs the
# consumer project against it with find_package(pkmfe CONFIG REQUIRED).
#   -DBUILD_DIR=<pkmfe build tree> -DSTAGE=<prefix> -DCONSUMER_SRC=<dir> -DCONSUMER_BUILD=<dir>
#   -DGENERATOR=<CMake generator>
file(REMOVE_RECURSE "${STAGE}" "${CONSUMER_BUILD}")
function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${ARGV}\n${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGV}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${STAGE}")
foreach(f include/pkmfe/pkmfe.hpp include/pkmfe/io/input/model_reader.hpp bin/pkmfe)
  if(NOT EXISTS "${STAGE}/${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
file(GLOB config "${STAGE}/lib*/cmake/pkmfe/pkmfeConfig.cmake")
if(NOT config)
  message(FATAL_ERROR "pkmfeConfig.cmake not installed")
endif()
run(${CMAKE_COMMAND} -S "${CONSUMER_SRC}" -B "${CONSUMER_BUILD}" -G "${GENERATOR}"
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${STAGE}")
run(${CMAKE_COMMAND} --build "${CONSUMER_BUILD}")
run("${CONSUMER_BUILD}/consumer")
if(NOT last_output MATCHES "tip deflection -1\\.90")
  message(FATAL_ERROR "unexpected consumer output: ${last_output}")
endif()
# The installed command runs too.
run("${STAGE}/bin/pkmfe" --version)
