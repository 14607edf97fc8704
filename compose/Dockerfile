# Run with: docker compose -f compose/docker-compose.yml build   (or: docker build -f compose/Dockerfile .)
# One image for every service; the container's command picks it (`pigey serve <service>`).
# It runs the README's setup (scripts/setup.sh: Debian EGL/OSMesa packages, .venv, requirements.lock),
# so the image holds exactly what `make setup` installs on a workstation.
FROM python:3.11-slim-bookworm

ENV DEBIAN_FRONTEND=noninteractive \
    PIP_NO_CACHE_DIR=1 \
    MUJOCO_GL=egl \
    PYOPENGL_PLATFORM=egl \
    PATH=/opt/pigey/.venv/bin:$PATH

WORKDIR /opt/pigey
COPY . .
RUN apt-get update -qq \
    && bash scripts/setup.sh \
    && rm -rf /var/lib/apt/lists/* /root/.cache

# The GPU image (docker-compose.gpu.yml) also installs PyTorch for the vla_server's torch backend.
ARG WITH_TORCH=0
RUN if [ "$WITH_TORCH" = "1" ]; then .venv/bin/pip install --no-deps -r requirements-torch.lock; fi

# The LIBERO-PRO robot bridge's image (docker-compose.libero.yml) also builds .venv-libero.
ARG WITH_LIBERO=0
RUN if [ "$WITH_LIBERO" = "1" ]; then bash scripts/setup.sh --libero && rm -rf /root/.cache; fi

ENTRYPOINT ["pigey"]
CMD ["--help"]
