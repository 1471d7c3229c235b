# eiha_resources: condition presets, action definitions, schema migrations and
# other data files, compiled in as Qt resources under ":/eiha/".
file(GLOB_RECURSE resource_files CONFIGURE_DEPENDS
     RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/presets/*
     ${CMAKE_CURRENT_SOURCE_DIR}/migrations/*
     ${CMAKE_CURRENT_SOURCE_DIR}/media/*
     ${CMAKE_CURRENT_SOURCE_DIR}/icons/*
     ${CMAKE_CURRENT_SOURCE_DIR}/*.json)
add_library(eiha_resources STATIC ${CMAKE_CURRENT_SOURCE_DIR}/resources_anchor.cpp)
target_link_libraries(eiha_resources PUBLIC Qt6::Core)
if(resource_files)
  qt_add_resources(eiha_resources eiha_data PREFIX "/eiha" FILES ${resource_files})
endif()
