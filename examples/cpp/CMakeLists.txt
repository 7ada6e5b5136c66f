# Example programs in numbered steps; each runs as a test (label `example`).
add_executable(pkmfe_case_study case_study.cpp)
target_link_libraries(pkmfe_case_study PRIVATE pkmfe::pkmfe pkmfe_warnings)
if(PKMFE_BUILD_TESTS)
  add_test(NAME example.case_study COMMAND pkmfe_case_study)
  set_tests_properties(example.case_study PROPERTIES LABELS example)
endif()

# A small PKM through the API, in numbered steps, every result's status checked.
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
  set_tests_properties(example.readme PROPERTIES LABELS example)  # exit 0: both paths checked
endif()
