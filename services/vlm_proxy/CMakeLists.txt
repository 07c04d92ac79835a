# vlm_proxy (DESIGN.md §1, §4, §7): budgets, watchdog, breaker and backends in fsnav_vlm_proxy
# (no gRPC headers), the gRPC server in fsnav_vlm_proxy_server. The reply parser and schemas
# (libs/vlm_reply) and the client (libs/vlm_client) are libraries of their own.

add_library(fsnav_vlm_proxy STATIC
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
target_include_directories(fsnav_vlm_proxy PUBLIC include PRIVATE src)
target_link_libraries(fsnav_vlm_proxy
  PUBLIC fsnav_vlm_reply fsnav_vlm_client fsnav_common fsnav_vlm_proto nlohmann_json::nlohmann_json
  PRIVATE CURL::libcurl fsnav_warnings)

add_library(fsnav_vlm_proxy_server STATIC src/server.cpp)
target_include_directories(fsnav_vlm_proxy_server PUBLIC include)
target_link_libraries(fsnav_vlm_proxy_server PUBLIC fsnav_vlm_proxy PRIVATE gRPC::grpc++ fsnav_warnings)

add_executable(vlm_proxy main.cpp)
target_link_libraries(vlm_proxy PRIVATE fsnav_vlm_proxy_server fsnav_common fsnav_warnings)

