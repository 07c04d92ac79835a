# fsnav_vlm_reply: model text → one JSON object, and the JSON each typed task must return.
# Shared by the proxy (it checks every reply) and its clients (the schemas they send).
add_library(fsnav_vlm_reply STATIC src/parser.cpp src/schemas.cpp)
target_include_directories(fsnav_vlm_reply PUBLIC include)
target_link_libraries(fsnav_vlm_reply
  PUBLIC fsnav_common fsnav_vlm_proto nlohmann_json::nlohmann_json PRIVATE fsnav_warnings)

# The reply parser's fuzz target: libFuzzer under clang, a corpus replay driver otherwise.
add_executable(fuzz_vlm_reply_parser src/fuzz_parser.cpp src/parser.cpp)
target_include_directories(fuzz_vlm_reply_parser PRIVATE include ${PROJECT_SOURCE_DIR}/common/include)
target_link_libraries(fuzz_vlm_reply_parser PRIVATE nlohmann_json::nlohmann_json fsnav_warnings)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  target_compile_options(fuzz_vlm_reply_parser PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_vlm_reply_parser PRIVATE -fsanitize=fuzzer,address,undefined)
else()
  target_compile_definitions(fuzz_vlm_reply_parser PRIVATE FSNAV_FUZZ_REPLAY_DRIVER)
endif()
