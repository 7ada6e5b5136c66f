# The pkmfe command: a thin CLI11 front end over the library's io/pipelines (solve, simulate,
# sweep) and optimize/ (optimize).
find_package(CLI11 2 CONFIG REQUIRED)

add_executable(pkmfe_cli main.cpp)
set_target_properties(pkmfe_cli PROPERTIES OUTPUT_NAME pkmfe)
target_link_libraries(pkmfe_cli PRIVATE pkmfe::pkmfe pkmfe_optimize CLI11::CLI11 nlohmann_json::nlohmann_json
                      pkmfe_warnings)
install(TARGETS pkmfe_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
