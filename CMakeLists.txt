cmake_minimum_required(VERSION 3.20)
project(pkmfe VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Finite-element stiffness and elastodynamics of parallel kinematic machines")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PKMFE_BUILD_TESTS "Build the unit tests and validation cases" ON)
option(PKMFE_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" ON)
option(PKMFE_BUILD_APPS "Build the pkmfe command" ON)
option(PKMFE_WERROR "Treat warnings in pkmfe's own code as errors" ON)
option(PKMFE_BUILD_FUZZER "Build the model reader fuzzer (clang++ with -fsanitize=fuzzer-no-link; .ci/fuzz.sh)" OFF)
# `mpirun -np N pkmfe optimize` (optimize/distributed.hpp): AUTO uses MPI when it is found, ON
# requires it, OFF builds the threaded command only.
set(PKMFE_WITH_MPI AUTO CACHE STRING "MPI processes for pkmfe optimize: AUTO, ON or OFF")
set_property(CACHE PKMFE_WITH_MPI PROPERTY STRINGS AUTO ON OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CHOLMOD REQUIRED)
find_package(spectra REQUIRED CONFIG PATHS /usr/share/spectra/cmake)
find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(SUNDIALS 6 REQUIRED CONFIG)  # transient analysis (IDA, CVODE)
find_package(PNG REQUIRED)  # heat maps of sweeps (io/png)
find_package(OpenSSL REQUIRED)  # SHA-256 of the input file (io/input/sha256)
find_package(muparser REQUIRED)  # expressions in model files (io/input/expression)
find_package(Pagmo REQUIRED CONFIG)  # design optimisation (optimize/; needs Boost, TBB headers)
set(PKMFE_MPI FALSE)  # optimize/ built with MPI (OpenMPI: Debian openmpi-bin, libopenmpi-dev)
if(PKMFE_WITH_MPI STREQUAL "AUTO")
  find_package(MPI COMPONENTS CXX)
  set(PKMFE_MPI ${MPI_CXX_FOUND})
elseif(PKMFE_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  set(PKMFE_MPI TRUE)
endif()
message(STATUS "pkmfe optimize over MPI processes: ${PKMFE_MPI}")

# Warning flags for our own targets only.
add_library(pkmfe_warnings INTERFACE)
target_compile_options(pkmfe_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${PKMFE_WERROR}>:-Werror>)

# ---- the libraries ----------------------------------------------------------------------------
# The source folders stay at the root; the code includes its own headers with the project
# prefix (<pkmfe/solver/system.hpp>), exactly as an installed consumer does. In the build tree
# that prefix is a directory whose `pkmfe` entry is a link to the source root; the generated
# version header lives in a second include directory under the same prefix.
set(PKMFE_BUILD_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/include)
set(PKMFE_GENERATED_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${PKMFE_BUILD_INCLUDE} ${PKMFE_GENERATED_INCLUDE}/pkmfe)
if(NOT EXISTS ${PKMFE_BUILD_INCLUDE}/pkmfe)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${PKMFE_BUILD_INCLUDE}/pkmfe SYMBOLIC)
endif()
configure_file(cmake/version.hpp.in ${PKMFE_GENERATED_INCLUDE}/pkmfe/version.hpp @ONLY)

# pkmfe::core: elements, models, solver, kinematics, studies (Eigen in its headers; CHOLMOD, Spectra and
# SUNDIALS behind them).
file(GLOB_RECURSE PKMFE_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/elements/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/models/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/solver/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/kinematics/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/studies/*.cpp)
add_library(pkmfe_core ${PKMFE_CORE_SOURCES})
add_library(pkmfe::core ALIAS pkmfe_core)
target_include_directories(pkmfe_core PUBLIC
  $<BUILD_INTERFACE:${PKMFE_BUILD_INCLUDE}>
  $<BUILD_INTERFACE:${PKMFE_GENERATED_INCLUDE}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Spectra is header-only: needed to compile, not to link, so the package does not ask for it.
target_link_libraries(pkmfe_core PUBLIC Eigen3::Eigen Threads::Threads
                      PRIVATE CHOLMOD::CHOLMOD $<BUILD_INTERFACE:Spectra::Spectra>
                              SUNDIALS::ida_shared
                              SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
                              $<BUILD_INTERFACE:pkmfe_warnings>)
set_target_properties(pkmfe_core PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME core
                      OUTPUT_NAME pkmfe_core)

# pkmfe::io: model files in, results out, the pipelines of the commands (yaml-cpp, JSON, PNG).
file(GLOB_RECURSE PKMFE_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
add_library(pkmfe_io ${PKMFE_IO_SOURCES})
add_library(pkmfe::io ALIAS pkmfe_io)
target_link_libraries(pkmfe_io PUBLIC pkmfe_core
                      PRIVATE yaml-cpp $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> PNG::PNG
                              OpenSSL::Crypto muparser::muparser
                              $<BUILD_INTERFACE:pkmfe_warnings>)
set_target_properties(pkmfe_io PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME io
                      OUTPUT_NAME pkmfe_io)

# pkmfe_optimize: design optimisation with pagmo2 behind `pkmfe optimize` (optimize/). Not
# installed (pagmo stays a dependency of the command only, not of the library packages).
file(GLOB PKMFE_OPTIMIZE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/optimize/*.cpp)
add_library(pkmfe_optimize STATIC ${PKMFE_OPTIMIZE_SOURCES})
target_link_libraries(pkmfe_optimize PUBLIC pkmfe_io
                      PRIVATE Pagmo::pagmo yaml-cpp nlohmann_json::nlohmann_json
                              $<BUILD_INTERFACE:pkmfe_warnings>)
if(PKMFE_MPI)
  target_link_libraries(pkmfe_optimize PRIVATE MPI::MPI_CXX)
  target_compile_definitions(pkmfe_optimize PRIVATE PKMFE_WITH_MPI=1)
endif()

# pkmfe::pkmfe: both.
add_library(pkmfe INTERFACE)
add_library(pkmfe::pkmfe ALIAS pkmfe)
target_link_libraries(pkmfe INTERFACE pkmfe_core pkmfe_io)
set_target_properties(pkmfe PROPERTIES EXPORT_NAME pkmfe)

# Installed headers: every .hpp of the library rooms except `detail/` folders and the
# implementation-only headers below (helpers of the io code and of the command: they use types
# of private dependencies or make no promise of stability). tests/install checks that each
# installed header compiles on its own against the installed prefix, so a public header that
# includes one of these fails there.
set(PKMFE_PRIVATE_HEADERS
  io/input/sha256.hpp             # the input hash of results.json
  io/input/trajectory_yaml.hpp    # the reader's trajectory part (YAML::Node in its interface)
  io/output/output.hpp            # atomic writes, CSV/XML quoting of the writers
  io/output/png.hpp               # the raster and libpng writer of the heat maps and plots
  io/output/sweep_output.hpp      # the command's sweep files (its interface uses the raster)
  io/output/transient_output.hpp  # the command's transient files (includes output.hpp)
  io/pipelines/sweep_partial.hpp  # the resume file of `pkmfe sweep`
)
foreach(h ${PKMFE_PRIVATE_HEADERS})
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${h})
    message(AUTHOR_WARNING "PKMFE_PRIVATE_HEADERS: ${h} does not exist (moved or renamed?)")
  endif()
endforeach()

# ---- the command ------------------------------------------------------------------------------
if(PKMFE_BUILD_APPS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/apps/CMakeLists.txt)
  add_subdirectory(apps)
endif()

# ---- tests, validation, benchmarks ------------------------------------------------------------
if(PKMFE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/validation/CMakeLists.txt)
    add_subdirectory(validation)
  endif()
endif()
if(PKMFE_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# ---- install and package config ---------------------------------------------------------------
# Headers (PKMFE_PRIVATE_HEADERS above are left out).
foreach(dir elements solver models kinematics studies io)
  set(_excl)
  foreach(h ${PKMFE_PRIVATE_HEADERS})
    if(h MATCHES "^${dir}/(.*)$")
      # install(DIRECTORY) matches REGEX against the full path: anchor it at this room.
      string(REPLACE "." "\\." _re "/${dir}/${CMAKE_MATCH_1}$")
      list(APPEND _excl REGEX "${_re}" EXCLUDE)
    endif()
  endforeach()
  install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pkmfe/${dir}
          FILES_MATCHING PATTERN "*.hpp" PATTERN "detail" EXCLUDE ${_excl})
endforeach()
install(FILES pkmfe.hpp ${PKMFE_GENERATED_INCLUDE}/pkmfe/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pkmfe)

# Two export sets, so that a consumer of pkmfe::core never needs io's dependencies: the config
# loads core always and io (with pkmfe::pkmfe) when yaml-cpp and libpng are found or asked for.
set(PKMFE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/pkmfe)
install(TARGETS pkmfe_core EXPORT pkmfeCoreTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS pkmfe_io pkmfe EXPORT pkmfeIoTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT pkmfeCoreTargets NAMESPACE pkmfe:: DESTINATION ${PKMFE_CMAKE_DIR})
install(EXPORT pkmfeIoTargets NAMESPACE pkmfe:: DESTINATION ${PKMFE_CMAKE_DIR})
include(CMakePackageConfigHelpers)
get_target_property(PKMFE_CORE_TYPE pkmfe_core TYPE)
get_target_property(PKMFE_IO_TYPE pkmfe_io TYPE)
configure_package_config_file(cmake/pkmfeConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/pkmfeConfig.cmake INSTALL_DESTINATION ${PKMFE_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/pkmfeConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pkmfeConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/pkmfeConfigVersion.cmake
              cmake/FindCHOLMOD.cmake
        DESTINATION ${PKMFE_CMAKE_DIR})

# ---- example programs (numbered steps; each run as a test) -------------------------------------
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/examples/cpp/CMakeLists.txt)
  add_subdirectory(examples/cpp)
endif()
