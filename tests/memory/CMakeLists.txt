# memory_store tests (DDS domains 80-99).
foreach(unit semantic_grid view_ranking recall_ladder keyframe_store malformed_writes memory_service memory_config
        query_queue map_archive)
  fsnav_test(memory ${unit} LIBS fsnav_memory_store)
endforeach()
fsnav_test(memory floors_3d LIBS fsnav_memory_store fsnav_sim_bridge)  # renders a generated building
fsnav_test(memory memory_process LIBS fsnav_memory_store LABELS multiprocess)
add_dependencies(test_memory_memory_process memory_store)
