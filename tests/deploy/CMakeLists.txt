fsnav_test(deploy compose)

# The compose deployment run for real under rootful podman (DDS domain 169): the image is
# built from this build's binaries, so every binary deploy/stage-runtime copies comes first.
fsnav_test(deploy compose_up LIBS fsnav_eval fsnav_sim nlohmann_json::nlohmann_json)
add_dependencies(test_deploy_compose_up sim_bridge reactive_base memory_store verification_gate deliberator vlm_proxy
                 fsnav-eval fsnav-ctl fsnav-spy fsnav-launch fsnav-map)

# deploy/Dockerfile from source: label deploy-full only (not `deploy`), which scripts/test leaves
# out unless asked for (`scripts/test -L deploy-full`); deploy/README.md.
fsnav_test(deploy full_image NO_AREA_LABEL LABELS deploy-full TIMEOUT 7200)
