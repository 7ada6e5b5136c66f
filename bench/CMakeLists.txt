# Google Benchmark programs (not run by ctest, except quick smoke runs that keep them compiling
# and working). Results and the commands that produced them: docs/performance.md.
find_package(benchmark REQUIRED)

add_executable(pkmfe_bench_frame bench_frame.cpp)
target_include_directories(pkmfe_bench_frame PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(pkmfe_bench_frame PRIVATE pkmfe::pkmfe CHOLMOD::CHOLMOD benchmark::benchmark
                      pkmfe_warnings)

# Smallest size, one iteration per stage: a few hundred milliseconds.
add_test(NAME bench_frame_smoke
         COMMAND pkmfe_bench_frame --smoke --sizes=100 --benchmark_filter=/N:100/)
set_tests_properties(bench_frame_smoke PROPERTIES LABELS bench-smoke TIMEOUT 120)
# The pkmfe-solve-like pipeline (--pipeline) once per shape at N = 100.
add_test(NAME bench_frame_pipeline_smoke
         COMMAND pkmfe_bench_frame --pipeline --sizes=100)
set_tests_properties(bench_frame_pipeline_smoke PROPERTIES LABELS bench-smoke TIMEOUT 120)

# Transient analyses on the case study (a timing harness printing a Markdown table).
add_executable(pkmfe_bench_transient bench_transient.cpp)
target_include_directories(pkmfe_bench_transient PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(pkmfe_bench_transient PRIVATE pkmfe::pkmfe pkmfe_warnings)
add_test(NAME bench_transient_smoke COMMAND pkmfe_bench_transient --smoke)
set_tests_properties(bench_transient_smoke PROPERTIES LABELS bench-smoke TIMEOUT 300)

add_executable(pkmfe_bench_case_study bench_case_study.cpp)
target_include_directories(pkmfe_bench_case_study PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(pkmfe_bench_case_study PRIVATE PKMFE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(pkmfe_bench_case_study PRIVATE pkmfe::pkmfe benchmark::benchmark
                      pkmfe_warnings)

# Default mesh only, three poses, and a one-slice sweep on one thread: a few seconds.
add_test(NAME bench_case_study_smoke
         COMMAND pkmfe_bench_case_study --smoke --refine=1 --threads=1)
set_tests_properties(bench_case_study_smoke PROPERTIES LABELS bench-smoke TIMEOUT 120)

# Inverse kinematics per pose: generic Newton (mechanism files) vs the families' closed forms.
add_executable(pkmfe_bench_kinematics bench_kinematics.cpp)
target_link_libraries(pkmfe_bench_kinematics PRIVATE pkmfe::pkmfe pkmfe_warnings)
add_test(NAME bench_kinematics_smoke COMMAND pkmfe_bench_kinematics --smoke)
set_tests_properties(bench_kinematics_smoke PROPERTIES LABELS bench-smoke TIMEOUT 120)

# Mobility of long, finely cut members (the null-space analysis on a nearly singular K).
add_executable(pkmfe_bench_mobility bench_mobility.cpp)
target_link_libraries(pkmfe_bench_mobility PRIVATE pkmfe::pkmfe pkmfe_warnings)
add_test(NAME bench_mobility_smoke COMMAND pkmfe_bench_mobility --smoke)
set_tests_properties(bench_mobility_smoke PROPERTIES LABELS bench-smoke TIMEOUT 120)

# Dense against sparse generalized eigen solve on small models (EigenOptions::dense_threshold).
add_executable(pkmfe_bench_eigen_crossover bench_eigen_crossover.cpp)
target_link_libraries(pkmfe_bench_eigen_crossover PRIVATE pkmfe::pkmfe pkmfe_warnings)
add_test(NAME bench_eigen_crossover_smoke COMMAND pkmfe_bench_eigen_crossover --smoke)
set_tests_properties(bench_eigen_crossover_smoke PROPERTIES LABELS bench-smoke TIMEOUT 120)

# Sweep throughput of each family at its example grid (one thread, CPU time per pose).
add_executable(pkmfe_bench_family_sweeps bench_family_sweeps.cpp)
target_compile_definitions(pkmfe_bench_family_sweeps PRIVATE PKMFE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(pkmfe_bench_family_sweeps PRIVATE pkmfe::pkmfe pkmfe_warnings)
add_test(NAME bench_family_sweeps_smoke COMMAND pkmfe_bench_family_sweeps --smoke)
set_tests_properties(bench_family_sweeps_smoke PROPERTIES LABELS bench-smoke TIMEOUT 120)
