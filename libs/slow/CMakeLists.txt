# fsnav_slow: the slow layer's ports (the model behind the proxy, the memory), one model call
# (refusal → FallbackCause, schema check through fsnav_vlm_reply, tally), and the real
# adapters (VlmProxyPort over fsnav_vlm_client, DdsMemoryPort over DDS request/reply).
# Shared by the verification gate and the deliberator, as nav2_core is by Nav2's servers.
add_library(fsnav_slow STATIC src/ports.cpp src/model_call.cpp)
target_include_directories(fsnav_slow PUBLIC include)
target_link_libraries(fsnav_slow
  PUBLIC fsnav_common fsnav_vlm_client fsnav_vlm_proto nlohmann_json::nlohmann_json
  PRIVATE fsnav_vlm_reply fsnav_warnings)
