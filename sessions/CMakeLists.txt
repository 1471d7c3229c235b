# eiha_sessions: the study store (SQLite file or PostgreSQL), the recorder, annotations, exports and imports.
eiha_add_library(eiha_sessions DIRS ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eiha_sessions
  PUBLIC eiha_core Qt6::Core Qt6::Sql
  PRIVATE eiha_resources ${OpenCV_LIBS})
target_include_directories(eiha_sessions SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
