fsnav_test(vlm budget LIBS fsnav_vlm_proxy)
fsnav_test(vlm breaker LIBS fsnav_vlm_proxy)
fsnav_test(vlm reply_parser LIBS fsnav_vlm_reply)
fsnav_test(vlm sim_backend LIBS fsnav_vlm_proxy)
fsnav_test(vlm openai_backend LIBS fsnav_vlm_proxy)
fsnav_test(vlm proxy LIBS fsnav_vlm_proxy)
fsnav_test(vlm server LIBS fsnav_vlm_proxy_server fsnav_vlm_client gRPC::grpc++)
fsnav_test(vlm process LIBS fsnav_vlm_client)
add_dependencies(test_vlm_process vlm_proxy fsnav-ctl)

# The reply parser's fuzz target over the seed corpus, bounded: libFuzzer runs a fixed
# number of inputs; the replay driver a fixed number of seeded mutations per seed.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(fuzz_args -runs=50000 -seed=1 ${CMAKE_CURRENT_SOURCE_DIR}/vlm/fuzz_corpus)
else()
  set(fuzz_args -mutations=500 -seed=1 ${CMAKE_CURRENT_SOURCE_DIR}/vlm/fuzz_corpus)
endif()
add_test(NAME vlm.fuzz_reply_parser COMMAND fuzz_vlm_reply_parser ${fuzz_args})
set_tests_properties(vlm.fuzz_reply_parser PROPERTIES LABELS "vlm" TIMEOUT 120)
