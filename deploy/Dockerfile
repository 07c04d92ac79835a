# fsnav: build stage with the full toolchain, then a slim runtime with the binaries,
# the configuration, the skills and exactly the shared libraries they link.
FROM debian:bookworm AS build
WORKDIR /src
# The package list lives in one place: scripts/setup.
COPY scripts/setup scripts/setup
RUN scripts/setup && rm -rf /var/lib/apt/lists/*
COPY . .
RUN rm -rf build && scripts/build
# Collect the shared libraries the binaries need, except the C runtime the base image has.
RUN mkdir -p /opt/fsnav/lib /opt/fsnav/bin \
 && cp build/bin/sim_bridge build/bin/reactive_base build/bin/memory_store build/bin/verification_gate \
       build/bin/deliberator build/bin/vlm_proxy build/bin/fsnav-* /opt/fsnav/bin/ \
 && for b in /opt/fsnav/bin/*; do ldd "$b" | awk '/=> \// {print $3}'; done | sort -u \
    | grep -v -E '/(libc|libm|libpthread|libdl|librt|ld-linux[^/]*)\.so' \
    | xargs -I{} cp -L {} /opt/fsnav/lib/ \
 && cp -r config skills /opt/fsnav/

FROM debian:bookworm-slim AS runtime
# Owned by the runtime user: the proxy creates its admin token file under config/ on first start.
COPY --from=build --chown=1000:1000 /opt/fsnav /opt/fsnav
ENV LD_LIBRARY_PATH=/opt/fsnav/lib \
    PATH=/opt/fsnav/bin:$PATH \
    CYCLONEDDS_URI=file:///opt/fsnav/config/cyclonedds.xml
WORKDIR /opt/fsnav
USER 1000:1000
