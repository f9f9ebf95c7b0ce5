# Google Benchmark targets; heavy scenes and timings live here, not in tests.
add_executable(penumbra_benchmarks ReferenceProbeBenchmark.cpp DiscontinuityMeshBenchmark.cpp
  IncrementalUpdateBenchmark.cpp SceneAnalysisBenchmark.cpp BackprojectionBenchmark.cpp)
target_link_libraries(penumbra_benchmarks PRIVATE penumbra_allocator Penumbra::algorithms benchmark::benchmark benchmark::benchmark_main)
target_compile_options(penumbra_benchmarks PRIVATE ${PENUMBRA_WARNINGS})
target_compile_definitions(penumbra_benchmarks PRIVATE
  PENUMBRA_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
