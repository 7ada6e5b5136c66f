find_package(GTest REQUIRED)
include(GoogleTest)

# Validation cases: published references and an independent FE code (CalculiX), each with its
# source and tolerance. Set PKMFE_VALIDATION_REPORT=<file.md> to append a Markdown table of the
# results (see docs/validation.md).
file(GLOB PKMFE_VALIDATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(pkmfe_validation ${PKMFE_VALIDATION_SOURCES})
target_include_directories(pkmfe_validation PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pkmfe_validation PRIVATE pkmfe::pkmfe GTest::gtest GTest::gtest_main
                      pkmfe_warnings)
# A GTEST_SKIP (the CalculiX cases without ccx) shows as skipped in ctest, not passed.
gtest_discover_tests(pkmfe_validation DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS validation SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
