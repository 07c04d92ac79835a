fsnav_test(spy spy LIBS fsnav_spy)
add_dependencies(test_spy_spy fsnav-spy fsnav_test_dds_peer)
