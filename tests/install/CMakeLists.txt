# Packaging test (label `install`): `cmake --install` of this build into a staging prefix, then
# a consumer project configured with find_package(pkmfe CONFIG REQUIRED), built and run.
add_test(NAME install.consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DSTAGE=${CMAKE_CURRENT_BINARY_DIR}/stage
                 -DCONSUMER_SRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DCONSUMER_BUILD=${CMAKE_CURRENT_BINARY_DIR}/consumer-build
                 "-DGENERATOR=${CMAKE_GENERATOR}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.cmake)
set_tests_properties(install.consumer PROPERTIES LABELS install TIMEOUT 600)
