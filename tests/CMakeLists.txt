# Tests mirror the source tree. Every tests/<layer>/test_*.cpp becomes its own
# executable (so one layer's work in progress never blocks another's tests),
# registered with CTest through gtest_discover_tests.
find_package(GTest REQUIRED)
include(GoogleTest)

# A Qt-aware test main: one process-wide QApplication, offscreen platform.
add_library(eiha_test_qt_main STATIC support/qt_test_main.cpp)
target_link_libraries(eiha_test_qt_main PUBLIC GTest::gtest Qt6::Widgets Qt6::Test)
target_include_directories(eiha_test_qt_main PUBLIC ${PROJECT_SOURCE_DIR})

# eiha_add_tests(LAYER libs... [QT]) - one executable per test_*.cpp in tests/LAYER.
function(eiha_add_tests layer)
  cmake_parse_arguments(ARG "QT" "" "LIBS" ${ARGN})
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/test_*.cpp)
  file(GLOB helper_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/support_*.cpp)
  foreach(source IN LISTS test_sources)
    get_filename_component(name ${source} NAME_WE)
    set(target ${layer}_${name})
    add_executable(${target} ${source} ${helper_sources})
    target_link_libraries(${target} PRIVATE ${ARG_LIBS} eiha_test_support GTest::gmock)
    if(ARG_QT)
      target_link_libraries(${target} PRIVATE eiha_test_qt_main)
    else()
      target_link_libraries(${target} PRIVATE GTest::gtest_main)
    endif()
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
    target_compile_definitions(${target} PRIVATE
      EIHA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      EIHA_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
      EIHA_BINARY_DIR="${PROJECT_BINARY_DIR}")
    gtest_discover_tests(${target}
      DISCOVERY_TIMEOUT 120
      PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 600)
  endforeach()
endfunction()

eiha_add_tests(core LIBS eiha_core)
eiha_add_tests(devices QT LIBS eiha_devices eiha_resources)
eiha_add_tests(sessions QT LIBS eiha_sessions eiha_resources)
eiha_add_tests(widgets QT LIBS eiha_widgets)
eiha_add_tests(app QT LIBS eiha_workbench eiha_runtime eiha_widgets)

# The video writer's test decodes each recorded frame with libjpeg itself.
find_package(JPEG REQUIRED)
target_link_libraries(sessions_test_video_file_writer PRIVATE JPEG::JPEG)
