# Benchmarks: each bench/bench_*.cpp is a Google Benchmark executable. They are
# built with the project but not run by the tests; see docs/performance.md.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source IN LISTS bench_sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  if(name MATCHES "^bench_core_")
    # Engine benchmarks link the engine only.
    target_link_libraries(${name} PRIVATE eiha_core benchmark::benchmark)
  elseif(name MATCHES "^bench_gui")
    # GUI benchmarks drive the real workbench window.
    target_link_libraries(${name} PRIVATE eiha_workbench benchmark::benchmark Qt6::Widgets)
  else()
    target_link_libraries(${name} PRIVATE eiha_runtime eiha_widgets benchmark::benchmark Qt6::Widgets)
  endif()
  target_link_libraries(${name} PRIVATE eiha_test_support)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE EIHA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
# The seek benchmark records its 10-minute trial as the Code mode tests do.
target_sources(bench_gui_seek PRIVATE ${PROJECT_SOURCE_DIR}/tests/app/support_code_trial.cpp)
