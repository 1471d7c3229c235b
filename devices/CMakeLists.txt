# eiha_devices: camera, eye tracker, drum, robot body and the simulated robot
# and partner. Each live device runs in its own QThread.
eiha_add_library(eiha_devices DIRS ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/sim ${CMAKE_CURRENT_SOURCE_DIR}/yarp)
target_link_libraries(eiha_devices
  PUBLIC eiha_core Qt6::Core Qt6::Gui Qt6::Multimedia ${OpenCV_LIBS}
  PRIVATE eiha_resources PkgConfig::ZMQ PkgConfig::RTMIDI PkgConfig::AUBIO PkgConfig::SNDFILE Threads::Threads)
target_include_directories(eiha_devices SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
if(TARGET msgpack-cxx)
  target_link_libraries(eiha_devices PRIVATE msgpack-cxx)
endif()
target_compile_definitions(eiha_devices PRIVATE MSGPACK_NO_BOOST
  EIHA_HAAR_DIR="/usr/share/opencv4/haarcascades")
