fsnav_test(deploy compose)
fsnav_test(deploy k8s_job)
