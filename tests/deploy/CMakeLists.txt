fsnav_test(deploy compose)
