# Packaging tests (label `install`): `cmake --install` of this build into a staging prefix (the
# fixture), then consumer projects configured with find_package(pkmfe CONFIG), built and run:
#   install.headers        every installed header compiles on its own
#   install.consumer_core  pkmfe::core alone, with yaml-cpp, libpng and nlohmann_json hidden
#   install.consumer_io    pkmfe::io: a model file in, results.json out
#   install.consumer       pkmfe::pkmfe (both)
# (install.stage also runs the installed command when it is built.)
set(stage ${CMAKE_CURRENT_BINARY_DIR}/stage)
set(script_dir ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME install.stage
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSTAGE=${stage}
                 "-DPRIVATE_HEADERS=${PKMFE_PRIVATE_HEADERS}" -DWITH_APP=$<TARGET_EXISTS:pkmfe_cli>
                 -P ${script_dir}/stage.cmake)
set_tests_properties(install.stage PROPERTIES LABELS install FIXTURES_SETUP pkmfe_stage)

# pkmfe_consumer_test(NAME <name> SOURCE <dir> [RUN <program> <args>...] [EXPECT <regex>]
#                     [CONFIGURE_ARGS <args>...] [MUST_FAIL_ARGS <args>... FAIL_EXPECT <regex>])
function(pkmfe_consumer_test)
  cmake_parse_arguments(T "" "NAME;SOURCE;EXPECT;FAIL_EXPECT" "RUN;CONFIGURE_ARGS;MUST_FAIL_ARGS"
                        ${ARGN})
  # Lists travel to the script with '|' between their items (';' does not survive add_test).
  string(REPLACE ";" "|" run "${T_RUN}")
  string(REPLACE ";" "|" configure_args "${T_CONFIGURE_ARGS}")
  string(REPLACE ";" "|" must_fail "${T_MUST_FAIL_ARGS}")
  add_test(NAME install.${T_NAME}
           COMMAND ${CMAKE_COMMAND} -DSTAGE=${stage} -DSRC=${script_dir}/${T_SOURCE}
                   -DBUILD=${CMAKE_CURRENT_BINARY_DIR}/${T_SOURCE}-build
                   "-DGENERATOR=${CMAKE_GENERATOR}" "-DRUN=${run}" "-DEXPECT=${T_EXPECT}"
                   "-DCONFIGURE_ARGS=${configure_args}" "-DMUST_FAIL_ARGS=${must_fail}"
                   "-DFAIL_EXPECT=${T_FAIL_EXPECT}"
                   -P ${script_dir}/consumer.cmake)
  set_tests_properties(install.${T_NAME} PROPERTIES LABELS install TIMEOUT 1200
                       FIXTURES_REQUIRED pkmfe_stage)
endfunction()

pkmfe_consumer_test(NAME headers SOURCE headers)
pkmfe_consumer_test(NAME consumer_core SOURCE consumer-core RUN consumer_core
  EXPECT "core: tip deflection -1\\.90"
  CONFIGURE_ARGS -DEXPECT_NO_IO=ON -DCMAKE_DISABLE_FIND_PACKAGE_yaml-cpp=ON
                 -DCMAKE_DISABLE_FIND_PACKAGE_PNG=ON -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON
  # Asking for io while its dependencies are hidden: the package is not found.
  MUST_FAIL_ARGS -DPKMFE_COMPONENTS=core,io
  FAIL_EXPECT "pkmfe::io needs yaml-cpp and libpng, not found")
pkmfe_consumer_test(NAME consumer_io SOURCE consumer-io
  RUN consumer_io ${PROJECT_SOURCE_DIR}/examples/cantilever.yaml
      ${CMAKE_CURRENT_BINARY_DIR}/consumer-io-out
  EXPECT "results.json written; tip uz -1\\.90")
pkmfe_consumer_test(NAME consumer SOURCE consumer RUN consumer EXPECT "tip deflection -1\\.90")
