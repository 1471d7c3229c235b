# eiha_core: the EIHA engine and its analysis. Pure C++20 + Eigen, no Qt.
set(CMAKE_AUTOMOC OFF)
eiha_add_library(eiha_core DIRS ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/analysis)
target_link_libraries(eiha_core PUBLIC Eigen3::Eigen)
