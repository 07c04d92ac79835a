# fsnav_vlm_client: the vlm_proxy's published client (gRPC stays in client.cpp) and the
# endpoint reader (address, admin token) that the gate, the deliberator and fsnav-ctl need.
add_library(fsnav_vlm_client STATIC src/client.cpp src/endpoint.cpp)
target_include_directories(fsnav_vlm_client PUBLIC include)
target_link_libraries(fsnav_vlm_client
  PUBLIC fsnav_common fsnav_vlm_proto PRIVATE gRPC::grpc++ fsnav_warnings)
