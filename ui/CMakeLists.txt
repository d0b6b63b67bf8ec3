# The GL scene renderer has no Qt: the headless renderer (OSMesa) shares it.
add_library(scaffold_render STATIC scene_renderer.cpp track_layer.cpp)
target_link_libraries(scaffold_render PUBLIC scaffold_sim)

# Headless rendering through OSMesa (no Qt, no display).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(scaffold_headless STATIC osmesa_render.cpp video.cpp media.cpp)
# PNG and video encoding: a module opened at run time (ui/media.h), built beside the binary.
add_library(scaffold_media MODULE media_module.cpp)
set_target_properties(scaffold_media PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app)
target_include_directories(scaffold_media PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(scaffold_media PRIVATE opencv_core opencv_imgcodecs opencv_videoio)
add_dependencies(scaffold_headless scaffold_media)
target_compile_definitions(scaffold_headless PRIVATE SCAFFOLD_MEDIA_MODULE_PATH="$<TARGET_FILE:scaffold_media>")
# Only OSMesa's header: the library is opened at run time (osmesa_render.cpp), when something
# is first drawn offscreen.
target_include_directories(scaffold_headless PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(scaffold_headless PUBLIC scaffold_render ${CMAKE_DL_LIBS})

if(NOT SCAFFOLD_BUILD_UI)
  return()
endif()

# The Qt6 Widgets workstation.
set(CMAKE_AUTOMOC ON)
add_library(scaffold_ui STATIC main_window.cpp main_window_files.cpp main_window_layout.cpp teaching_commands.cpp teaching_commands_live.cpp run_presenter.cpp teaching_toolbar.cpp status_line.cpp study_recorder.cpp
  feedback_dock.cpp playback_dock.cpp datasets_dock.cpp history_dock.cpp analysis_dock.cpp
  background_task.cpp shortcuts.cpp teleop_loop.cpp recent_files.cpp video_export.cpp
  world_view.cpp speed_plot.cpp evaluate_view.cpp learning_curve_view.cpp selection_view.cpp camera_panel.cpp
  demo_bar.cpp wording.cpp figure_writer.cpp save_dialog.cpp drive_keys.cpp user_guide.cpp signal_watch.cpp)
target_link_libraries(scaffold_ui PUBLIC scaffold_render scaffold_headless scaffold_sim Qt6::Widgets Qt6::OpenGLWidgets Qt6::Concurrent Qt6::Charts Qt6::Svg)
