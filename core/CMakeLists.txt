# eiha_core: the EIHA engine and its analysis. Pure C++20 + Eigen, no Qt.
set(CMAKE_AUTOMOC OFF)
eiha_add_library(eiha_core DIRS ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/analysis)
target_link_libraries(eiha_core PUBLIC Eigen3::Eigen)
# The instruction-set specific kernel paths: only these files get the extended
# instruction sets; the binary picks a path at start-up from what the CPU reports.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/distance_kernel_popcnt.cpp
  PROPERTIES COMPILE_OPTIONS "-mpopcnt;-ffp-contract=off")
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/distance_kernel_avx2.cpp
  PROPERTIES COMPILE_OPTIONS "-mavx2;-mpopcnt;-ffp-contract=off")
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/distance_kernel_avx512.cpp
  PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512bw;-mavx512vl;-mavx512vpopcntdq;-mavx2;-mpopcnt;-ffp-contract=off")
