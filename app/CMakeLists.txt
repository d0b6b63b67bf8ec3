add_library(scaffold_cli STATIC cli_common.cpp cmd_import.cpp cmd_inspect.cpp cmd_study_summary.cpp cmd_predict.cpp cmd_export.cpp
  export_feedback.cpp export_robomimic.cpp export_csv_runs.cpp export_feedback_csv.cpp cmd_evaluate.cpp cmd_reproduce.cpp cmd_soak.cpp
  cmd_render.cpp cmd_video.cpp cmd_reference.cpp cmd_sweep.cpp sweep.cpp sweep_read.cpp sweep_methods.cpp cmd_clone.cpp report.cpp
  report_methods.cpp report_figures.cpp figures.cpp)
target_sources(scaffold_cli PRIVATE cmd_example.cpp)
target_link_libraries(scaffold_cli PUBLIC scaffold_sim scaffold_headless Qt6::Core PRIVATE hdf5::hdf5)
if(SCAFFOLD_BUILD_UI)
  add_executable(scaffold main.cpp gui_main.cpp)
  target_compile_definitions(scaffold PRIVATE SCAFFOLD_VERSION="${PROJECT_VERSION}")  # in the study log
  target_link_libraries(scaffold PRIVATE scaffold_cli scaffold_ui)
else()
  add_executable(scaffold main.cpp gui_stub.cpp)
  target_link_libraries(scaffold PRIVATE scaffold_cli)
endif()

# The example session (File > Open example): made by the scripted teacher at build time, in
# about a second, rather than kept in the repository (2.7 MB); deterministic in its seed.
set(SCAFFOLD_EXAMPLE_SESSION ${PROJECT_BINARY_DIR}/resources/sessions/example.json)
add_custom_command(OUTPUT ${SCAFFOLD_EXAMPLE_SESSION}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/resources/sessions
  COMMAND env -u DISPLAY -u WAYLAND_DISPLAY $<TARGET_FILE:scaffold> example --seed 1 --out ${SCAFFOLD_EXAMPLE_SESSION}
  DEPENDS scaffold ${PROJECT_SOURCE_DIR}/resources/tracks/paper.json
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Making the example session (scaffold example)")
add_custom_target(example_session ALL DEPENDS ${SCAFFOLD_EXAMPLE_SESSION})
