# Multi-process tests of the slow layer against the live model path (DDS domains 170-179).
fsnav_test(integration gate LIBS fsnav_sim fsnav_slow fsnav_vlm_client LABELS multiprocess)
fsnav_test(integration deliberator LIBS fsnav_sim fsnav_slow fsnav_vlm_client LABELS multiprocess)
fsnav_test(integration base_counters LIBS fsnav_reactive)
fsnav_test(integration episode LIBS fsnav_sim fsnav_slow fsnav_vlm_client LABELS multiprocess)
fsnav_test(integration generated_building LIBS fsnav_sim LABELS multiprocess)
