# libFuzzer targets: one executable per fuzz/fuzz_<name>.cpp. With EIHA_FUZZ ON
# every project source is compiled with -fsanitize=fuzzer-no-link,address (top-level
# CMakeLists.txt); the targets add -fsanitize=fuzzer. scripts/fuzz builds and runs
# them; docs/reliability.md has the results.
#
# The targets link eiha_core, and compile the device and session sources they
# parse with (listed below, with what those need to link) instead of the whole
# eiha_devices / eiha_sessions / eiha_runtime: on a shared 2-core machine the
# sanitized build of every library takes over an hour, this one a few minutes.
# A new dependency of a fuzzed file shows here as a link error of its target.
set(src ${PROJECT_SOURCE_DIR})

# Device parsers (Pupil messages, MIDI, actions.json, gaze CSV replay).
add_library(eiha_fuzz_devices STATIC
  ${src}/devices/midi_parser.cpp ${src}/devices/pupil_messages.cpp ${src}/devices/action_library.cpp
  ${src}/devices/gaze_csv_replay.cpp ${src}/devices/gaze_csv_replay.h ${src}/devices/gaze_attention.cpp
  ${src}/devices/face_detector.cpp ${src}/devices/live_source.cpp ${src}/devices/live_source.h
  ${src}/devices/frame_source.cpp ${src}/devices/session_clock.cpp ${src}/devices/logging.cpp)
target_include_directories(eiha_fuzz_devices PUBLIC ${src})
target_include_directories(eiha_fuzz_devices SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(eiha_fuzz_devices PUBLIC eiha_core Qt6::Core Qt6::Gui ${OpenCV_LIBS})
if(TARGET msgpack-cxx)
  target_link_libraries(eiha_fuzz_devices PRIVATE msgpack-cxx)
endif()
target_compile_definitions(eiha_fuzz_devices PRIVATE MSGPACK_NO_BOOST EIHA_HAAR_DIR="/usr/share/opencv4/haarcascades")

# Session importers (ELAN .eaf, BORIS, trial and coded-event CSV, Pupil Player gaze CSV)
# and the store they insert into.
set(session_sources)
foreach(name eaf_file boris_import trial_csv pupil_gaze_import annotation_import csv_table database schema_manager
             annotation_dao coding_dao event_dao experience_dao frame_dao media_dao sensor_dao sql_util trial_dao
             trial_tracks records recorder_lock logging)
  list(APPEND session_sources ${src}/sessions/${name}.cpp)
endforeach()
add_library(eiha_fuzz_sessions STATIC ${session_sources})
target_include_directories(eiha_fuzz_sessions PUBLIC ${src})
target_link_libraries(eiha_fuzz_sessions PUBLIC eiha_core eiha_resources Qt6::Core Qt6::Sql)

# Condition presets.
add_library(eiha_fuzz_runtime STATIC ${src}/app/runtime/parameters_json.cpp)
target_include_directories(eiha_fuzz_runtime PUBLIC ${src})
target_link_libraries(eiha_fuzz_runtime PUBLIC eiha_core eiha_resources Qt6::Core)

file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source IN LISTS fuzz_sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  if(name MATCHES "^fuzz_(eaf|boris|coding_csv|sessions_csv)$")
    target_link_libraries(${name} PRIVATE eiha_fuzz_sessions)
  elseif(name STREQUAL "fuzz_preset_json")
    target_link_libraries(${name} PRIVATE eiha_fuzz_runtime)
  else()
    target_link_libraries(${name} PRIVATE eiha_fuzz_devices)
  endif()
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  eiha_set_warnings(${name})
endforeach()
