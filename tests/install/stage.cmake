cmake_minimum_required(VERSION 3.20)
# Installs the current build into a staging prefix and checks what it holds: the libraries, the
# package config, the command, the public headers and none of the private ones; no installed
# header names a private dependency or a detail/ header.
#   -DBUILD_DIR=<pkmfe build tree> -DSTAGE=<prefix> "-DPRIVATE_HEADERS=<list>"
#   -DWITH_APP=ON|OFF (the command was built)
include(${CMAKE_CURRENT_LIST_DIR}/common.cmake)
file(REMOVE_RECURSE "${STAGE}")
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${STAGE}")
foreach(f include/pkmfe/pkmfe.hpp include/pkmfe/version.hpp include/pkmfe/solver/status.hpp
          include/pkmfe/io/input/model_reader.hpp)
  if(NOT EXISTS "${STAGE}/${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
foreach(f pkmfeConfig.cmake pkmfeConfigVersion.cmake pkmfeCoreTargets.cmake pkmfeIoTargets.cmake
          FindCHOLMOD.cmake)
  file(GLOB found "${STAGE}/lib*/cmake/pkmfe/${f}")
  if(NOT found)
    message(FATAL_ERROR "not installed: lib/cmake/pkmfe/${f}")
  endif()
endforeach()
foreach(h ${PRIVATE_HEADERS})
  if(EXISTS "${STAGE}/include/pkmfe/${h}")
    message(FATAL_ERROR "private header installed: include/pkmfe/${h}")
  endif()
endforeach()
file(GLOB_RECURSE headers "${STAGE}/include/pkmfe/*.hpp")
foreach(h ${headers})
  if(h MATCHES "/detail/")
    message(FATAL_ERROR "detail header installed: ${h}")
  endif()
  file(STRINGS "${h}" bad REGEX
       "^[ \t]*#[ \t]*include[ \t]*[<\"](yaml-cpp/|nlohmann/|png\\.h|cholmod|Spectra/|sundials/|ida/|cvode/|nvector/|CLI/|.*detail/)")
  if(bad)
    message(FATAL_ERROR "${h}: an installed header includes a private dependency: ${bad}")
  endif()
endforeach()
# The installed command runs.
if(WITH_APP)
  run("${STAGE}/bin/pkmfe" --version)
endif()
