cmake_minimum_required(VERSION 3.22)
project(Scaffold VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the learner and simulator are numerically heavy.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(SCAFFOLD_BUILD_TESTS "Build the unit and integration tests" ON)
option(SCAFFOLD_BUILD_BENCH "Build the Google Benchmark targets" ON)
option(SCAFFOLD_NATIVE "Compile for the build machine's ISA (-march=native)" OFF)
option(SCAFFOLD_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(SCAFFOLD_BUILD_UI "Build the Qt6 Widgets workstation" ON)
# Sources compile in batches of 8 (unity builds): each file pulls in Eigen, nlohmann-json, Qt or
# GoogleTest, whose parsing and template instantiation cost most of its compile time, and a
# batch pays it once: a clean build is 2.6 times faster (README.md); an edit recompiles its
# batch. Names private to a file (anonymous namespaces) must therefore be distinct within a
# target. Files with their own compile options (the LWL kernel) are compiled alone.
option(SCAFFOLD_UNITY "Compile each target's sources in batches (unity builds)" ON)
if(SCAFFOLD_UNITY)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

if(SCAFFOLD_NATIVE)
  add_compile_options(-march=native)
endif()
if(SCAFFOLD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-deprecated-enum-enum-conversion)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(nanoflann REQUIRED)
find_package(box2d REQUIRED)
# core and imgproc are linked; imgcodecs and videoio only into the media module (ui/media.h).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
if(SCAFFOLD_BUILD_UI)
  find_package(Qt6 REQUIRED COMPONENTS Core Widgets OpenGLWidgets Concurrent Charts Svg Test)
else()
  find_package(Qt6 REQUIRED COMPONENTS Core)
endif()
find_package(Threads REQUIRED)
# The robomimic-layout export (app/export_robomimic.cpp): Debian's serial libhdf5, C API.
# FindHDF5 checks its C component with a C test program, so C is enabled (no C sources).
enable_language(C)
find_package(HDF5 REQUIRED COMPONENTS C)

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(ui)  # the renderer and OSMesa host always; the Qt workstation if SCAFFOLD_BUILD_UI
add_subdirectory(app)

if(SCAFFOLD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(SCAFFOLD_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests/bench)
endif()
