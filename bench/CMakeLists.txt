find_package(benchmark REQUIRED)

# Google Benchmark programs: measured by `build/bin/hlsm_bench_*`, never asserted in tests.
add_executable(hlsm_bench_alfred alfred_load_bench.cpp)
target_link_libraries(hlsm_bench_alfred PRIVATE hlsm_alfred benchmark::benchmark)

add_executable(hlsm_bench_sim sim_bench.cpp)
target_link_libraries(hlsm_bench_sim PRIVATE hlsm_sim benchmark::benchmark)

add_executable(hlsm_bench_mapping mapping_bench.cpp)
target_link_libraries(hlsm_bench_mapping PRIVATE hlsm_mapping benchmark::benchmark)
add_executable(hlsm_bench_interaction_mask interaction_mask_bench.cpp)
target_link_libraries(hlsm_bench_interaction_mask PRIVATE hlsm_lowlevel benchmark::benchmark)

add_executable(hlsm_bench_lowlevel lowlevel_bench.cpp)
target_link_libraries(hlsm_bench_lowlevel PRIVATE hlsm_lowlevel benchmark::benchmark)

add_executable(hlsm_bench_nn nn_bench.cpp)
target_link_libraries(hlsm_bench_nn PRIVATE hlsm_nn benchmark::benchmark)
