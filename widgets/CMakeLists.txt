# eiha_widgets: Qt Widgets and QCustomPlot views. No business logic: views are
# fed plain data by app/.
eiha_add_library(eiha_widgets DIRS ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eiha_widgets
  PUBLIC eiha_core Qt6::Core Qt6::Gui Qt6::Widgets Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6)
