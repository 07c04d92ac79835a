# vlm_proxy (DESIGN.md §1, §4, §7): budgets, watchdog, breaker and backends in fsnav_vlm
# (no gRPC headers), the gRPC server in fsnav_vlm_server, the client in fsnav_vlm_client.
# The reply parser and the task reply schemas, shared by the proxy and its clients.
add_library(fsnav_vlm_reply STATIC src/reply_parser.cpp src/reply_schemas.cpp)
target_include_directories(fsnav_vlm_reply PUBLIC include)
target_link_libraries(fsnav_vlm_reply
  PUBLIC fsnav_common fsnav_vlm_proto nlohmann_json::nlohmann_json PRIVATE fsnav_warnings)

add_library(fsnav_vlm STATIC
  src/budget.cpp
  src/circuit_breaker.cpp
  src/latency_histogram.cpp
  src/sim_backend.cpp
  src/dds_oracle.cpp
  src/openai_backend.cpp
  src/replay_backend.cpp
  src/proxy_settings.cpp
  src/backend_factory.cpp
  src/proxy.cpp
  src/admin.cpp)
target_include_directories(fsnav_vlm PUBLIC include PRIVATE src)
target_link_libraries(fsnav_vlm
  PUBLIC fsnav_vlm_reply fsnav_common fsnav_vlm_proto nlohmann_json::nlohmann_json
  PRIVATE CURL::libcurl fsnav_warnings)

add_library(fsnav_vlm_server STATIC src/server.cpp)
target_include_directories(fsnav_vlm_server PUBLIC include)
target_link_libraries(fsnav_vlm_server PUBLIC fsnav_vlm PRIVATE gRPC::grpc++ fsnav_warnings)

# What the verification gate, the deliberator and fsnav-ctl link to talk to the proxy.
add_library(fsnav_vlm_client STATIC src/client.cpp)
target_include_directories(fsnav_vlm_client PUBLIC include)
target_link_libraries(fsnav_vlm_client PUBLIC fsnav_vlm_reply fsnav_vlm_proto PRIVATE gRPC::grpc++ fsnav_warnings)

add_executable(vlm_proxy main.cpp)
target_link_libraries(vlm_proxy PRIVATE fsnav_vlm_server fsnav_common fsnav_warnings)

# The reply parser's fuzz target: libFuzzer under clang, a corpus replay driver otherwise.
add_executable(fuzz_vlm_reply_parser src/fuzz_reply_parser.cpp src/reply_parser.cpp)
target_include_directories(fuzz_vlm_reply_parser PRIVATE include ${PROJECT_SOURCE_DIR}/common/include)
target_link_libraries(fuzz_vlm_reply_parser PRIVATE nlohmann_json::nlohmann_json fsnav_warnings)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  target_compile_options(fuzz_vlm_reply_parser PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_vlm_reply_parser PRIVATE -fsanitize=fuzzer,address,undefined)
else()
  target_compile_definitions(fuzz_vlm_reply_parser PRIVATE FSNAV_FUZZ_REPLAY_DRIVER)
endif()
