# One service per fsnav process. DDS uses the loopback configuration, so every
# container shares the host's network namespace; FSNAV_DOMAIN picks the DDS domain.
# The VLM backend is chosen by FSNAV_VLM_BACKEND (sim | openai | replay).
# Validate with: docker-compose -f deploy/docker-compose.yml config
version: "3.8"

x-fsnav: &fsnav
  image: fsnav:${FSNAV_TAG:-latest}
  build:
    context: ..
    dockerfile: deploy/Dockerfile
  network_mode: host
  ipc: host
  restart: unless-stopped
  init: true            # an init reaps children and passes signals on: `down` is quick
  environment:
    CYCLONEDDS_URI: file:///opt/fsnav/config/cyclonedds.xml
  volumes:
    - ../config/cyclonedds.xml:/opt/fsnav/config/cyclonedds.xml:ro
    - fsnav-logs:/opt/fsnav/logs
    - fsnav-cache:/opt/fsnav/cache

services:
  sim_bridge:
    <<: *fsnav
    command: ["sim_bridge", "--domain", "${FSNAV_DOMAIN:-0}", "--config-dir", "config", "--log-dir", "logs"]
    healthcheck: &present
      test: ["CMD-SHELL", "fsnav-spy --domain ${FSNAV_DOMAIN:-0} list --json --wait 1 | grep -q '\"service\": \"sim_bridge\"'"]
      interval: 15s
      timeout: 10s
      retries: 3
  reactive_base:
    <<: *fsnav
    command: ["reactive_base", "--domain", "${FSNAV_DOMAIN:-0}", "--config-dir", "config", "--log-dir", "logs"]
    healthcheck:
      <<: *present
      test: ["CMD-SHELL", "fsnav-spy --domain ${FSNAV_DOMAIN:-0} list --json --wait 1 | grep -q '\"service\": \"reactive_base\"'"]
  memory_store:
    <<: *fsnav
    command: ["memory_store", "--domain", "${FSNAV_DOMAIN:-0}", "--config-dir", "config", "--log-dir", "logs"]
    healthcheck:
      <<: *present
      test: ["CMD-SHELL", "fsnav-spy --domain ${FSNAV_DOMAIN:-0} list --json --wait 1 | grep -q '\"service\": \"memory_store\"'"]
  verification_gate:
    <<: *fsnav
    command: ["verification_gate", "--domain", "${FSNAV_DOMAIN:-0}", "--config-dir", "config", "--log-dir", "logs"]
    healthcheck:
      <<: *present
      test: ["CMD-SHELL", "fsnav-spy --domain ${FSNAV_DOMAIN:-0} list --json --wait 1 | grep -q '\"service\": \"verification_gate\"'"]
  deliberator:
    <<: *fsnav
    command: ["deliberator", "--domain", "${FSNAV_DOMAIN:-0}", "--config-dir", "config", "--log-dir", "logs"]
    volumes:
      - ../config/cyclonedds.xml:/opt/fsnav/config/cyclonedds.xml:ro
      - ../skills:/opt/fsnav/skills:ro
      - fsnav-logs:/opt/fsnav/logs
    healthcheck:
      <<: *present
      test: ["CMD-SHELL", "fsnav-spy --domain ${FSNAV_DOMAIN:-0} list --json --wait 1 | grep -q '\"service\": \"deliberator\"'"]
  vlm_proxy:
    <<: *fsnav
    command: ["vlm_proxy", "--domain", "${FSNAV_DOMAIN:-0}", "--config-dir", "config", "--log-dir", "logs",
              "--backend", "${FSNAV_VLM_BACKEND:-sim}"]
    environment:
      CYCLONEDDS_URI: file:///opt/fsnav/config/cyclonedds.xml
      OPENAI_API_KEY: ${OPENAI_API_KEY:-}
    healthcheck:
      <<: *present
      test: ["CMD-SHELL", "fsnav-spy --domain ${FSNAV_DOMAIN:-0} list --json --wait 1 | grep -q '\"service\": \"vlm_proxy\"'"]

volumes:
  fsnav-logs:
  fsnav-cache:
