# Google Benchmark: reading the long CMU clip with our reader and with Assimp, and FK of it.
add_executable(bench_io bench_io.cpp)
target_link_libraries(bench_io PRIVATE evo_testsupport assimp::assimp benchmark::benchmark)
# A quick run in ctest keeps the benchmark building and working; figures come from a full run.
add_test(NAME bench_io_smoke COMMAND bench_io --benchmark_min_time=0.01)
set_tests_properties(bench_io_smoke PROPERTIES LABELS bench)

add_executable(bench_deform bench_deform.cpp)
target_link_libraries(bench_deform PRIVATE evo_testsupport benchmark::benchmark)
add_test(NAME bench_deform_smoke COMMAND bench_deform --benchmark_min_time=0.01)
set_tests_properties(bench_deform_smoke PROPERTIES LABELS bench)

add_executable(bench_amplify bench_amplify.cpp)
target_link_libraries(bench_amplify PRIVATE evo_testsupport benchmark::benchmark)
add_test(NAME bench_amplify_smoke COMMAND bench_amplify --benchmark_min_time=0.01)
set_tests_properties(bench_amplify_smoke PROPERTIES LABELS bench)
foreach(bench bench_io bench_deform bench_amplify)
  target_compile_options(${bench} PRIVATE ${EVO_TEST_WARNINGS})
endforeach()
