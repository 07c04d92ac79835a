fsnav_test(deploy compose)

# The Kubernetes Job: schema (npm kubernetes-models) and shard arithmetic on fake stacks (domains 160-168).
fsnav_test(deploy k8s_job LIBS fsnav_eval LABELS dds)
add_dependencies(test_deploy_k8s_job fsnav-eval fsnav_test_eval_fake_stack)

# The compose deployment run for real under rootful podman (DDS domain 169): the image is
# built from this build's binaries, so every binary deploy/stage-runtime copies comes first.
fsnav_test(deploy compose_up LIBS fsnav_eval fsnav_sim_bridge nlohmann_json::nlohmann_json)
add_dependencies(test_deploy_compose_up sim_bridge reactive_base memory_store verification_gate deliberator vlm_proxy
                 fsnav-eval fsnav-ctl fsnav-spy fsnav-launch fsnav-map)

# deploy/Dockerfile from source: label deploy-full only (not `deploy`), which scripts/test leaves
# out unless asked for (`scripts/test -L deploy-full`); deploy/README.md.
fsnav_test(deploy full_image NO_AREA_LABEL LABELS deploy-full TIMEOUT 7200)
