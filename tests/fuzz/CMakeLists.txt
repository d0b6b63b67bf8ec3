# libFuzzer targets (clang, with AddressSanitizer and UndefinedBehaviorSanitizer). Built in a
# separate tree: cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ (make fuzz).
cmake_minimum_required(VERSION 3.22)
project(ScaffoldFuzz CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(nanoflann REQUIRED)
get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(FLAGS -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_library(fuzz_core STATIC
  ${ROOT}/core/dataset.cpp ${ROOT}/core/lwl.cpp ${ROOT}/core/lwl_kernel.cpp ${ROOT}/core/support.cpp ${ROOT}/core/tuning.cpp
  ${ROOT}/core/operators.cpp ${ROOT}/core/selection.cpp ${ROOT}/core/learner.cpp ${ROOT}/core/history.cpp
  ${ROOT}/core/trace.cpp ${ROOT}/core/session.cpp
  ${ROOT}/core/csv.cpp ${ROOT}/core/stats.cpp ${ROOT}/core/atomic_file.cpp ${ROOT}/core/json_util.cpp
  ${ROOT}/core/session_read.cpp ${ROOT}/core/session_history.cpp ${ROOT}/core/session_settings.cpp ${ROOT}/core/json_stream.cpp ${ROOT}/core/json_lexer.cpp ${ROOT}/core/input_file.cpp ${ROOT}/core/atomic_folder.cpp
  ${ROOT}/sim/track.cpp)
target_include_directories(fuzz_core PUBLIC ${ROOT})
set_source_files_properties(${ROOT}/core/lwl_kernel.cpp PROPERTIES COMPILE_OPTIONS "-Wno-psabi")
target_compile_options(fuzz_core PUBLIC -O1 -g -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_link_libraries(fuzz_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json nanoflann::nanoflann)
foreach(t session track csv)
  add_executable(${t}_fuzz ${t}_fuzz.cpp)
  target_compile_options(${t}_fuzz PRIVATE ${FLAGS})
  target_link_options(${t}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${t}_fuzz PRIVATE fuzz_core)
endforeach()
