fsnav_test(deploy compose)
fsnav_test(deploy k8s_job LIBS fsnav_eval LABELS dds)
add_dependencies(test_deploy_k8s_job fsnav-eval fsnav_test_eval_fake_stack)
