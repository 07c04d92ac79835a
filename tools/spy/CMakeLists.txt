find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
find_package(Boost 1.74 REQUIRED)

# The IDL text recordings and the bridge carry as their schema, regenerated when it changes.
set(fsnav_idl_text ${CMAKE_CURRENT_BINARY_DIR}/fsnav_idl_text.cpp)
add_custom_command(OUTPUT ${fsnav_idl_text}
  COMMAND ${CMAKE_COMMAND} -DIDL=${PROJECT_SOURCE_DIR}/idl/fsnav.idl -DOUT=${fsnav_idl_text}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_idl.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/idl/fsnav.idl ${CMAKE_CURRENT_SOURCE_DIR}/embed_idl.cmake
  COMMENT "Embedding idl/fsnav.idl")

add_library(fsnav_spy STATIC src/spy.cpp src/idl_ops.cpp src/topic_codec.cpp src/recording.cpp src/recorder.cpp
  src/replay_pacing.cpp src/serialized_samples.cpp src/mcap_bytes.cpp src/mcap_writer.cpp src/mcap_reader.cpp
  src/mcap_recording.cpp src/fsnav_idl.cpp ${fsnav_idl_text})
target_include_directories(fsnav_spy PUBLIC include)
target_link_libraries(fsnav_spy PUBLIC fsnav_common nlohmann_json::nlohmann_json
  PRIVATE fsnav_json_fields PkgConfig::ZSTD PkgConfig::LZ4 fsnav_warnings)

# Boost.Beast stays in its own library: only the bridge's translation unit includes it.
add_library(fsnav_spy_bridge STATIC src/foxglove_bridge.cpp)
target_link_libraries(fsnav_spy_bridge PUBLIC fsnav_spy PRIVATE Boost::headers Threads::Threads fsnav_warnings)

add_executable(fsnav-spy main.cpp src/spy_commands.cpp)
target_link_libraries(fsnav-spy PRIVATE fsnav_spy fsnav_spy_bridge fsnav_warnings)
