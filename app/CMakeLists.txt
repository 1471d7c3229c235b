# app/: the two executables and the wiring they share.
#   eiha_runtime   - trial wiring shared by the GUI and the CLI (robot, partner,
#                    devices, agent, recorder on one session clock)
#   eiha           - the headless command-line tool (one file per subcommand in cli/)
#   eiha-workbench - the Qt GUI

configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/app/version.h @ONLY)

eiha_add_library(eiha_runtime DIRS ${CMAKE_CURRENT_SOURCE_DIR}/runtime)
target_include_directories(eiha_runtime PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(eiha_runtime PUBLIC eiha_core eiha_devices eiha_sessions eiha_resources Qt6::Core
  PRIVATE QCustomPlotQt6::QCustomPlotQt6 Qt6::Widgets Qt6::PrintSupport)  # sweep.cpp: the sweep plot (PNG)

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.h)
add_executable(eiha ${cli_sources})
target_link_libraries(eiha PRIVATE eiha_runtime Qt6::Widgets)  # cmd_sweep.cpp: QApplication for --png
eiha_set_warnings(eiha)

# The GUI's windows and trial wiring are a library (eiha_workbench) so that the
# app tests and GUI benchmarks drive the real window; the executable is main.cpp.
file(GLOB gui_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/workbench/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/workbench/*.h)
list(REMOVE_ITEM gui_sources ${CMAKE_CURRENT_SOURCE_DIR}/workbench/main.cpp)
add_library(eiha_workbench STATIC ${gui_sources})
target_link_libraries(eiha_workbench PUBLIC eiha_runtime eiha_widgets Qt6::Widgets)
eiha_set_warnings(eiha_workbench)
add_executable(eiha-workbench ${CMAKE_CURRENT_SOURCE_DIR}/workbench/main.cpp)
target_link_libraries(eiha-workbench PRIVATE eiha_workbench)
eiha_set_warnings(eiha-workbench)

install(TARGETS eiha eiha-workbench RUNTIME DESTINATION bin)
