# Multi-process tests of the slow layer against the live model path (DDS domains 170-179); each
# depends on the service binaries it starts (tests/integration/slow_stack.hpp).
fsnav_test(integration gate LIBS fsnav_sim_bridge fsnav_slow fsnav_vlm_client LABELS multiprocess)
add_dependencies(test_integration_gate sim_bridge vlm_proxy verification_gate)
fsnav_test(integration deliberator LIBS fsnav_sim_bridge fsnav_slow fsnav_vlm_client LABELS multiprocess)
add_dependencies(test_integration_deliberator sim_bridge vlm_proxy memory_store deliberator)
fsnav_test(integration base_counters LIBS fsnav_reactive_base)
fsnav_test(integration episode LIBS fsnav_sim_bridge fsnav_slow fsnav_vlm_client LABELS multiprocess)
add_dependencies(test_integration_episode sim_bridge vlm_proxy memory_store deliberator verification_gate reactive_base)
fsnav_test(integration generated_building LIBS fsnav_sim_bridge LABELS multiprocess)
add_dependencies(test_integration_generated_building sim_bridge reactive_base)
# fsnav-eval run unsharded vs. two shards merged, on the real stack it launches (DDS domains 220-225).
fsnav_test(integration reproducible_eval LIBS fsnav_sim_bridge nlohmann_json::nlohmann_json LABELS multiprocess)
add_dependencies(test_integration_reproducible_eval fsnav-eval sim_bridge reactive_base memory_store verification_gate
                 deliberator vlm_proxy)
