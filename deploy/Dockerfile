# fsnav: build stage with the full toolchain, then a slim runtime with the binaries,
# the configuration, the skills and exactly the shared libraries they link.
FROM debian:bookworm AS build
WORKDIR /src
# The package list lives in one place: scripts/setup.
COPY scripts/setup scripts/setup
RUN scripts/setup && rm -rf /var/lib/apt/lists/*
COPY . .
RUN rm -rf build && scripts/build
# The runtime tree: binaries, the shared libraries they link, config/ and skills/.
RUN deploy/stage-runtime /opt/fsnav build/bin

FROM debian:bookworm-slim AS runtime
# Owned by the runtime user: the proxy creates its admin token file under config/ on first start.
COPY --from=build --chown=1000:1000 /opt/fsnav /opt/fsnav
ENV LD_LIBRARY_PATH=/opt/fsnav/lib \
    PATH=/opt/fsnav/bin:$PATH \
    CYCLONEDDS_URI=file:///opt/fsnav/config/cyclonedds.xml
WORKDIR /opt/fsnav
USER 1000:1000
