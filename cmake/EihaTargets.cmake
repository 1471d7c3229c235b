# Helpers shared by every folder's CMakeLists.txt.

# Warnings for the project's own targets.
function(eiha_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
endfunction()

# A static library made of every .cpp/.h in the given folders (non-recursive),
# with the project root as include root (#include "core/agent.h").
function(eiha_add_library target)
  cmake_parse_arguments(ARG "" "" "DIRS" ${ARGN})
  set(sources)
  foreach(dir IN LISTS ARG_DIRS)
    file(GLOB found CONFIGURE_DEPENDS ${dir}/*.cpp ${dir}/*.h)
    list(APPEND sources ${found})
  endforeach()
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
  eiha_set_warnings(${target})
endfunction()
