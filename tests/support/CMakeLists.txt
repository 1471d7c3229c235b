# eiha_test_support: what only the tests and benchmarks need, kept out of the
# workbench's libraries: the reference information distance, drum tracks
# synthesised from real samples, onset scoring, a PostgreSQL server of its own.
add_library(eiha_test_support STATIC
  drum_track.cpp drum_track.h
  loopback_port.cpp loopback_port.h
  onset_scoring.cpp onset_scoring.h
  postgres_server.cpp postgres_server.h
  reference_distance.cpp reference_distance.h)
target_include_directories(eiha_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(eiha_test_support PUBLIC eiha_devices PRIVATE Qt6::Sql PkgConfig::SNDFILE)
eiha_set_warnings(eiha_test_support)
