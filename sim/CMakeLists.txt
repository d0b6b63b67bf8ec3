# The racetrack world: no Qt here.
add_library(scaffold_sim STATIC
  track.cpp world.cpp camera.cpp features.cpp teleop.cpp episode.cpp policy.cpp evaluation.cpp demonstrator.cpp
  teacher.cpp teacher_settings.cpp correction_check.cpp learner_tape.cpp teaching.cpp protocol.cpp replay.cpp support_map.cpp reference.cpp cloning.cpp
  methods.cpp intervention.cpp coach.cpp live_practice.cpp)
# The workstation's teacher suggestions and its example session.
target_sources(scaffold_sim PRIVATE suggestions.cpp example.cpp)
# The shipped files (tracks, the example session), found from the binary or the source tree.
target_sources(scaffold_sim PRIVATE resources.cpp)
target_compile_definitions(scaffold_sim PRIVATE SCAFFOLD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(scaffold_sim PUBLIC scaffold_core box2d::box2d opencv_core opencv_imgproc)
target_include_directories(scaffold_sim PUBLIC ${PROJECT_SOURCE_DIR} ${OpenCV_INCLUDE_DIRS})
