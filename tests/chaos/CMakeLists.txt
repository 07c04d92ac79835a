fsnav_test(chaos chaos LIBS fsnav_launch fsnav_eval fsnav_sim_bridge LABELS chaos)
add_dependencies(test_chaos_chaos sim_bridge reactive_base memory_store verification_gate deliberator vlm_proxy)

# The live backend swap: fsnav-eval and fsnav-ctl run as real processes; the second
# backend is tests/vlm's HTTP stub speaking the OpenAI API.
fsnav_test(chaos backend_swap LIBS fsnav_launch fsnav_eval fsnav_sim_bridge nlohmann_json::nlohmann_json LABELS chaos)
add_dependencies(test_chaos_backend_swap sim_bridge reactive_base memory_store verification_gate deliberator vlm_proxy
                 fsnav-eval fsnav-ctl)
