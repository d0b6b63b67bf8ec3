include(GoogleTest)
# Under the sanitizers, -O3 makes the test sources (GoogleTest macros, Eigen) about three times
# slower to compile than -O1 (learner_test.cpp, compiled both ways side by side); their run
# time is spent in the libraries they call, which keep the build type's optimisation.
if(SCAFFOLD_SANITIZE)
  add_compile_options(-O1)
endif()
set(SCAFFOLD_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)

set(SCAFFOLD_REPRODUCE_DIR ${CMAKE_CURRENT_BINARY_DIR}/reproduce_quick)
add_test(NAME reproduce_quick_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${SCAFFOLD_REPRODUCE_DIR})
set_tests_properties(reproduce_quick_clean PROPERTIES FIXTURES_SETUP reproduce_quick LABELS integration)

function(scaffold_test name label)
  add_executable(${name} ${ARGN})
  # imgcodecs and videoio: the tests read back the images and videos written.
  target_link_libraries(${name} PRIVATE scaffold_sim GTest::gtest GTest::gtest_main opencv_imgcodecs opencv_videoio)
  target_compile_definitions(${name} PRIVATE SCAFFOLD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             SCAFFOLD_BINARY="$<TARGET_FILE:scaffold>" SCAFFOLD_REPRODUCE_DIR="${SCAFFOLD_REPRODUCE_DIR}")
  if(SCAFFOLD_BUILD_UI)
    target_compile_definitions(${name} PRIVATE SCAFFOLD_HAS_UI=1)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} TIMEOUT 900 FIXTURES_REQUIRED reproduce_quick
                       DISCOVERY_TIMEOUT 60 TEST_FILTER "-*.LinearTime*")
  # The guards of the linear-time fixes: each takes seconds (more under the sanitizers); the
  # quadratic code they replace took minutes to forever on the same input.
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} TIMEOUT 120
                       DISCOVERY_TIMEOUT 60 TEST_FILTER "*.LinearTime*")
endfunction()

scaffold_test(core_tests unit
  core/lwl_test.cpp core/lwl_kernel_test.cpp core/support_test.cpp core/tuning_test.cpp core/operators_test.cpp
  core/selection_test.cpp core/learner_test.cpp core/history_test.cpp core/trace_test.cpp core/session_test.cpp core/csv_test.cpp
  core/atomic_file_test.cpp core/json_util_test.cpp core/stats_test.cpp core/dataset_test.cpp
  core/session_read_test.cpp core/session_history_test.cpp core/session_settings_test.cpp core/json_stream_test.cpp core/json_lexer_test.cpp core/input_file_test.cpp core/atomic_folder_test.cpp core/parallel_test.cpp core/sorted_rows_test.cpp core/evaluation_record_test.cpp core/study_log_test.cpp core/study_summary_test.cpp)
scaffold_test(sim_tests unit
  sim/track_test.cpp sim/world_test.cpp sim/camera_test.cpp sim/features_test.cpp
  sim/teleop_test.cpp sim/episode_test.cpp sim/policy_test.cpp sim/evaluation_test.cpp
  sim/replay_test.cpp sim/support_map_test.cpp sim/teaching_test.cpp sim/teacher_test.cpp sim/correction_check_test.cpp sim/learner_tape_test.cpp sim/teacher_settings_test.cpp sim/demonstrator_test.cpp
  sim/protocol_test.cpp sim/reference_test.cpp sim/intervention_test.cpp sim/methods_test.cpp sim/coach_test.cpp
  sim/suggestions_test.cpp sim/example_test.cpp sim/live_practice_test.cpp sim/resources_test.cpp)
# Closed-loop learning checks, minutes in a sanitizer build: Release only (make test excludes them there).
scaffold_test(learning_tests integration sim/cloning_test.cpp)
scaffold_test(cli_tests integration app/cli_test.cpp app/cmd_import_test.cpp app/cmd_inspect_test.cpp app/cli_outputs_test.cpp app/export_test.cpp app/gui_main_test.cpp app/cmd_study_summary_test.cpp app/main_test.cpp)
scaffold_test(reproduce_tests integration app/reproduce_test.cpp)
scaffold_test(render_tests integration app/render_test.cpp)
scaffold_test(sweep_tests integration app/sweep_test.cpp app/sweep_read_test.cpp app/sweep_methods_test.cpp app/report_methods_test.cpp)
add_dependencies(sweep_tests scaffold)
target_link_libraries(sweep_tests PRIVATE scaffold_cli)
target_link_libraries(reproduce_tests PRIVATE Qt6::Core)  # QXmlStreamReader: the SVGs
scaffold_test(app_unit_tests unit app/figures_test.cpp app/cli_common_test.cpp app/report_test.cpp app/export_feedback_csv_test.cpp)
target_link_libraries(app_unit_tests PRIVATE scaffold_cli)
add_dependencies(render_tests scaffold)
add_dependencies(reproduce_tests scaffold)
add_dependencies(cli_tests scaffold example_session)  # the workstation opens the example

# The robomimic export read back with h5py (Debian's python3-h5py and python3-numpy, which
# the system interpreter has; a python3 earlier on PATH, e.g. pyenv's, may lack them).
find_program(SCAFFOLD_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(SCAFFOLD_PYTHON3 python3 REQUIRED)
add_test(NAME export_h5py COMMAND ${SCAFFOLD_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/app/export_h5py_test.py
         $<TARGET_FILE:scaffold> ${CMAKE_CURRENT_BINARY_DIR}/export_h5py)
set_tests_properties(export_h5py PROPERTIES LABELS integration TIMEOUT 120)

if(SCAFFOLD_BUILD_UI)
# Workstation tests need an X display: run under xvfb-run.
set(CMAKE_AUTOMOC ON)
# One binary holds every test class; ctest runs each class as its own test (ui_tests NAME).
set(SCAFFOLD_UI_TESTS main_window main_window_files main_window_layout feedback_dock run_presenter run_presenter_suggestions teaching_commands teleop_loop world_view shortcuts
  background_task demo_bar
  history_dock wording speed_plot evaluate_view save_dialog teaching_toolbar status_line datasets_dock learning_curve_view drive_keys user_guide teaching_commands_live recent_files playback_dock study_recorder signal_watch)
set(SCAFFOLD_UI_TEST_SOURCES ui/ui_test_main.cpp)
foreach(t ${SCAFFOLD_UI_TESTS})
  list(APPEND SCAFFOLD_UI_TEST_SOURCES ui/${t}_test.cpp)
endforeach()
add_executable(ui_tests ${SCAFFOLD_UI_TEST_SOURCES})
target_link_libraries(ui_tests PRIVATE scaffold_ui Qt6::Test opencv_imgcodecs opencv_videoio)
add_dependencies(ui_tests example_session)  # File > Open example
target_compile_definitions(ui_tests PRIVATE SCAFFOLD_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SCAFFOLD_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
find_program(XVFB_RUN xvfb-run REQUIRED)
foreach(t ${SCAFFOLD_UI_TESTS})
  add_test(NAME ui_${t} COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:ui_tests> ${t})
  set_tests_properties(ui_${t} PROPERTIES LABELS gui TIMEOUT 300)
endforeach()
# The scene renderer's colours and drawing, headless (OSMesa): no display needed.
add_executable(render_unit_tests ui/scene_renderer_test.cpp ui/track_layer_test.cpp ui/media_test.cpp ui/video_test.cpp)
target_link_libraries(render_unit_tests PRIVATE scaffold_headless GTest::gtest GTest::gtest_main opencv_imgcodecs)
target_compile_definitions(render_unit_tests PRIVATE SCAFFOLD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(render_unit_tests PROPERTIES LABELS unit TIMEOUT 120 DISCOVERY_TIMEOUT 60)
# The report's figures and their ticks: QtCharts on the offscreen platform, no display needed.
add_executable(figure_tests ui/figure_test_main.cpp ui/figure_writer_test.cpp ui/chart_axis_test.cpp)
target_link_libraries(figure_tests PRIVATE scaffold_ui GTest::gtest opencv_imgcodecs)
target_compile_definitions(figure_tests PRIVATE SCAFFOLD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(figure_tests PROPERTIES LABELS unit TIMEOUT 120 DISCOVERY_TIMEOUT 60)
find_program(XDOTOOL xdotool REQUIRED)
add_test(NAME ui_quit_real_binary COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" ${CMAKE_CURRENT_SOURCE_DIR}/ui/quit_test.sh $<TARGET_FILE:scaffold>)
set_tests_properties(ui_quit_real_binary PROPERTIES LABELS gui TIMEOUT 120)
endif()
