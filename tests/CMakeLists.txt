find_package(GTest REQUIRED)
include(GoogleTest)

# One unit-test executable from every tests/<module>/*_test.cpp (tests mirror the sources).
file(GLOB_RECURSE PKMFE_TEST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/elements/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/solver/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/models/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/kinematics/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/studies/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/io/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/optimize/*_test.cpp)
add_executable(pkmfe_tests ${PKMFE_TEST_SOURCES})
target_include_directories(pkmfe_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# libpng: the PNG test reads the images back with libpng itself, not with pkmfe's code; CHOLMOD:
# the factor test compares CholmodFactor with CHOLMOD called directly.
find_package(PNG REQUIRED)
target_link_libraries(pkmfe_tests PRIVATE pkmfe::pkmfe pkmfe_optimize PNG::PNG CHOLMOD::CHOLMOD
                      GTest::gtest GTest::gtest_main pkmfe_warnings)
target_compile_definitions(pkmfe_tests PRIVATE
  PKMFE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(pkmfe_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/apps/CMakeLists.txt)
  add_subdirectory(apps)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/install/CMakeLists.txt)
  add_subdirectory(install)
endif()

# Allocation counting interposes malloc: its own executable.
add_executable(pkmfe_alloc_tests alloc/refill_alloc_test.cpp)
target_include_directories(pkmfe_alloc_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pkmfe_alloc_tests PRIVATE pkmfe::pkmfe GTest::gtest GTest::gtest_main pkmfe_warnings)
gtest_discover_tests(pkmfe_alloc_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The model reader's libFuzzer target (.ci/fuzz.sh builds it in the sanitized clang++ build of
# .ci/clang-build.sh, which compiles everything with -fsanitize=fuzzer-no-link).
if(PKMFE_BUILD_FUZZER)
  add_executable(pkmfe_model_reader_fuzz fuzz/model_reader_fuzz.cpp)
  target_link_libraries(pkmfe_model_reader_fuzz PRIVATE pkmfe::pkmfe pkmfe_warnings)
  target_link_options(pkmfe_model_reader_fuzz PRIVATE -fsanitize=fuzzer)
endif()
