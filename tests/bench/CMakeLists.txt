add_executable(scaffold_bench bench_main.cpp)
target_link_libraries(scaffold_bench PRIVATE scaffold_sim scaffold_headless benchmark::benchmark)
target_compile_definitions(scaffold_bench PRIVATE SCAFFOLD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
