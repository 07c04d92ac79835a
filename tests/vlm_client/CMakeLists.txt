fsnav_test(vlm_client endpoint LIBS fsnav_vlm_client)
