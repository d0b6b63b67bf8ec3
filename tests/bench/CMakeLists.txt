# simdjson only for BM_ParseSimdjsonOnDemand, the comparison behind the choice of parser.
find_package(simdjson REQUIRED)
add_executable(scaffold_bench bench_main.cpp io_bench.cpp scaling_bench.cpp)
target_link_libraries(scaffold_bench PRIVATE scaffold_sim scaffold_headless benchmark::benchmark simdjson::simdjson)
target_compile_definitions(scaffold_bench PRIVATE SCAFFOLD_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SCAFFOLD_BINARY="$<TARGET_FILE:scaffold>")
add_dependencies(scaffold_bench scaffold)
