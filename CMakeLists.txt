cmake_minimum_required(VERSION 3.25)
project(EihaWorkbench VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Workbench for turn-taking trials with the Extended Interaction History Architecture")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(EIHA_BUILD_TESTS "Build the unit tests" ON)
option(EIHA_BUILD_BENCHMARKS "Build the benchmarks" ON)
# libFuzzer targets in fuzz/ (clang only; scripts/fuzz builds them in build-fuzz/).
# Every project library is then compiled with AddressSanitizer and fuzzer coverage.
option(EIHA_FUZZ "Build the libFuzzer targets (clang, AddressSanitizer)" OFF)
if(EIHA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "EIHA_FUZZ needs clang (e.g. CXX=clang++-15)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address)
endif()

include(cmake/EihaTargets.cmake)

# Third-party dependencies (all Debian 12 packages, see scripts/packages.txt).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Sql Multimedia PrintSupport Test)
find_package(QCustomPlotQt6 REQUIRED)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs objdetect videoio)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZMQ REQUIRED IMPORTED_TARGET libzmq)
pkg_check_modules(RTMIDI REQUIRED IMPORTED_TARGET rtmidi)
pkg_check_modules(AUBIO REQUIRED IMPORTED_TARGET aubio)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
find_package(msgpack-cxx QUIET)
find_package(Threads REQUIRED)

set(CMAKE_AUTOMOC ON)

add_subdirectory(core)
add_subdirectory(resources)
add_subdirectory(devices)
add_subdirectory(sessions)
add_subdirectory(widgets)
add_subdirectory(app)

if(EIHA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(EIHA_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(EIHA_FUZZ)
  add_subdirectory(fuzz)
endif()
