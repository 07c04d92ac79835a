add_library(fsnav_common STATIC
  src/base64.cpp
  src/command_line.cpp
  src/config.cpp
  src/domain_claim.cpp
  src/file_lock.cpp
  src/image.cpp
  src/jpeg_decoder.cpp
  src/jpeg_encoder.cpp
  src/log.cpp
  src/process.cpp
  src/service.cpp
  src/shutdown.cpp
  src/dds/participant.cpp
  src/dds/peer_monitor.cpp
  src/dds/qos.cpp
  src/dds/reader.cpp
  src/dds/request_reply.cpp
  src/dds/waitset.cpp)
target_include_directories(fsnav_common PUBLIC include)
target_link_libraries(fsnav_common
  PUBLIC fsnav_msgs CycloneDDS::ddsc Eigen3::Eigen spdlog::spdlog yaml-cpp
  PRIVATE fsnav_warnings OpenCV::core OpenCV::imgproc OpenCV::imgcodecs libjpeg-turbo::turbojpeg)
