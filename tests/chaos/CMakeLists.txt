fsnav_test(chaos chaos LIBS fsnav_launch fsnav_eval fsnav_sim LABELS chaos)
target_include_directories(test_chaos_chaos PRIVATE ${CMAKE_CURRENT_LIST_DIR})
add_dependencies(test_chaos_chaos sim_bridge reactive_base memory_store verification_gate deliberator vlm_proxy)
