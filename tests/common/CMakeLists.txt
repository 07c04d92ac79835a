add_executable(fsnav_test_dds_peer ${CMAKE_CURRENT_LIST_DIR}/dds_peer.cpp)
target_link_libraries(fsnav_test_dds_peer PRIVATE fsnav_common fsnav_warnings)

fsnav_test(common config)
fsnav_test(common service_args)
foreach(unit dds_roundtrip dds_liveliness dds_request_reply dds_durability dds_domains)
  fsnav_test(common ${unit} LABELS dds)
  add_dependencies(test_common_${unit} fsnav_test_dds_peer)
endforeach()
