fsnav_test(common config)
