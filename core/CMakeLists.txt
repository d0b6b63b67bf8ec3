# The FPS learner: no Qt, Box2D or OpenCV here.
add_library(scaffold_core STATIC
  dataset.cpp lwl.cpp lwl_kernel.cpp support.cpp tuning.cpp operators.cpp selection.cpp sorted_rows.cpp
  learner.cpp history.cpp trace.cpp session.cpp session_read.cpp session_history.cpp session_settings.cpp csv.cpp evaluation_record.cpp study_log.cpp study_summary.cpp
  stats.cpp atomic_file.cpp atomic_folder.cpp json_util.cpp json_stream.cpp json_lexer.cpp input_file.cpp parallel.cpp)
target_include_directories(scaffold_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(scaffold_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json nanoflann::nanoflann Threads::Threads)
# The kernel copies contract multiply-adds to FMA where the ISA has it (see lwl_kernel.cpp).
set_source_files_properties(lwl_kernel.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=fast;-Wno-psabi")
