cmake_minimum_required(VERSION 3.20)
# Runs the pkmfe command once and checks its exit code and output.
#   -DPKMFE=<binary> -DARGS=<arguments separated by |> -DRC=<expected exit code>
#   -DSTDERR=<substrings separated by |, all expected in stderr>
#   -DSTDOUT=<substrings separated by |, all expected in stdout>
#   -DONE_LINE=1: stderr must be exactly one line
string(REPLACE "|" ";" args "${ARGS}")
execute_process(COMMAND ${PKMFE} ${args}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                TIMEOUT 120)
message(STATUS "pkmfe ${args}\n-- exit ${rc}\n-- stdout:\n${out}-- stderr:\n${err}")
if(NOT "${rc}" STREQUAL "${RC}")
  message(FATAL_ERROR "exit code ${rc}, expected ${RC}")
endif()
foreach(stream STDERR STDOUT)
  if(stream STREQUAL "STDERR")
    set(text "${err}")
  else()
    set(text "${out}")
  endif()
  if(DEFINED ${stream} AND NOT "${${stream}}" STREQUAL "")
    string(REPLACE "|" ";" wanted "${${stream}}")
    foreach(w IN LISTS wanted)
      string(FIND "${text}" "${w}" pos)
      if(pos EQUAL -1)
        message(FATAL_ERROR "'${w}' not found in ${stream}")
      endif()
    endforeach()
  endif()
endforeach()
if(ONE_LINE)
  string(REGEX MATCHALL "\n" newlines "${err}")
  list(LENGTH newlines n)
  if(NOT n EQUAL 1)
    message(FATAL_ERROR "stderr has ${n} lines, expected one")
  endif()
endif()
