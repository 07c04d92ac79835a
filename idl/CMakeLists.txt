# DDS types: idlc's generated C wrapped in one static library (DESIGN.md §7).
idlc_generate(TARGET fsnav_idl_gen FILES ${CMAKE_CURRENT_SOURCE_DIR}/fsnav.idl WARNINGS no-implicit-extensibility)
add_library(fsnav_msgs STATIC ${CMAKE_CURRENT_BINARY_DIR}/fsnav.c)
target_include_directories(fsnav_msgs PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(fsnav_msgs PUBLIC CycloneDDS::ddsc)
add_dependencies(fsnav_msgs fsnav_idl_gen)
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/fsnav.c PROPERTIES GENERATED TRUE)

# gRPC API of the VLM proxy.
set(proto_src ${CMAKE_CURRENT_SOURCE_DIR}/vlm.proto)
set(proto_out ${CMAKE_CURRENT_BINARY_DIR})
set(proto_generated
  ${proto_out}/vlm.pb.cc ${proto_out}/vlm.pb.h
  ${proto_out}/vlm.grpc.pb.cc ${proto_out}/vlm.grpc.pb.h)
get_target_property(grpc_cpp_plugin gRPC::grpc_cpp_plugin LOCATION)
add_custom_command(
  OUTPUT ${proto_generated}
  COMMAND protobuf::protoc
  ARGS --cpp_out=${proto_out} --grpc_out=${proto_out}
       --plugin=protoc-gen-grpc=${grpc_cpp_plugin}
       -I ${CMAKE_CURRENT_SOURCE_DIR} ${proto_src}
  DEPENDS ${proto_src}
  COMMENT "protoc vlm.proto")
add_library(fsnav_vlm_proto STATIC ${proto_out}/vlm.pb.cc ${proto_out}/vlm.grpc.pb.cc)
target_include_directories(fsnav_vlm_proto PUBLIC ${proto_out})
target_link_libraries(fsnav_vlm_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
