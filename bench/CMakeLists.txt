# Micro-benchmarks (Google Benchmark); not tests: they print figures and assert nothing.
find_package(benchmark REQUIRED)
add_executable(micro_benchmarks micro_benchmarks.cpp)
target_link_libraries(micro_benchmarks PRIVATE crosscheck_common crosscheck_compare benchmark::benchmark)
target_compile_definitions(micro_benchmarks PRIVATE CROSSCHECK_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
