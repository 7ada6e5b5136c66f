# Example programs in numbered steps; each runs as a test (label `example`).
add_executable(pkmfe_case_study case_study.cpp)
target_link_libraries(pkmfe_case_study PRIVATE pkmfe::pkmfe pkmfe_warnings)
if(PKMFE_BUILD_TESTS)
  add_test(NAME example.case_study COMMAND pkmfe_case_study)
  set_tests_properties(example.case_study PROPERTIES LABELS example)
endif()

# ex1_pkm and the README's program use the typed outcome of the results (status, ok(),
# accessors throwing ResultError). They are built when the results have it.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_INCLUDES ${PKMFE_BUILD_INCLUDE} ${PKMFE_GENERATED_INCLUDE})
set(CMAKE_REQUIRED_LIBRARIES Eigen3::Eigen)
check_cxx_source_compiles([[
#include <pkmfe/solver/analysis.hpp>
#include <pkmfe/solver/status.hpp>
int main() {
  pkmfe::StaticResult r;
  const pkmfe::Status s = r.status;
  return r.ok() && s == pkmfe::Status::ok ? 0 : 1;
}]] PKMFE_RESULTS_HAVE_STATUS)
unset(CMAKE_REQUIRED_INCLUDES)
unset(CMAKE_REQUIRED_LIBRARIES)
if(NOT PKMFE_RESULTS_HAVE_STATUS)
  message(WARNING "the results have no `Status status` / ok() yet: ex1_pkm and the README "
                  "program are not built")
  return()
endif()

add_executable(pkmfe_ex1_pkm ex1_pkm.cpp)
target_link_libraries(pkmfe_ex1_pkm PRIVATE pkmfe::core pkmfe_warnings)
if(PKMFE_BUILD_TESTS)
  add_test(NAME example.ex1_pkm COMMAND pkmfe_ex1_pkm)
  set_tests_properties(example.ex1_pkm PROPERTIES LABELS example
                       PASS_REGULAR_EXPRESSION "all checks passed")
endif()

# The first ```cpp block of README.md's "Using the library" section, extracted at build time,
# compiled with the project's warnings and run (label `example`).
set(readme_cpp ${CMAKE_CURRENT_BINARY_DIR}/readme_using_the_library.cpp)
add_custom_command(OUTPUT ${readme_cpp}
  COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
          "-DSECTION=## Using the library" -DOUT=${readme_cpp}
          -P ${PROJECT_SOURCE_DIR}/cmake/extract_readme_block.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/cmake/extract_readme_block.cmake
  COMMENT "README.md: the program of \"Using the library\"")
add_executable(pkmfe_readme_example ${readme_cpp})
target_link_libraries(pkmfe_readme_example PRIVATE pkmfe::pkmfe pkmfe_warnings)
if(PKMFE_BUILD_TESTS)
  add_test(NAME example.readme COMMAND pkmfe_readme_example)
  set_tests_properties(example.readme PROPERTIES LABELS example)
endif()
