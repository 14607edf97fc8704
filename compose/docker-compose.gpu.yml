# Run with: docker compose -f compose/docker-compose.yml -f compose/docker-compose.gpu.yml --env-file compose/.env up --build
# The vla_server forwards to a real openpi policy server (pi0.5-DROID by default) on the GPU. Build
# the openpi image from Physical-Intelligence/openpi first (its scripts/docker/serve_policy.Dockerfile)
# and tag it ${OPENPI_IMAGE}; it downloads the checkpoint on first start into the openpi-cache volume.

services:
  openpi:
    image: ${OPENPI_IMAGE:-openpi_server:latest}
    restart: unless-stopped
    command: ["uv", "run", "scripts/serve_policy.py", "policy:checkpoint", "--policy.config=${OPENPI_CONFIG:-pi05_droid}", "--policy.dir=${OPENPI_CHECKPOINT:-gs://openpi-assets/checkpoints/pi05_droid}"]
    volumes:
      - openpi-cache:/openpi_assets
    environment:
      OPENPI_DATA_HOME: /openpi_assets
    deploy:
      resources:
        reservations:
          devices:
            - driver: nvidia
              count: 1
              capabilities: [gpu]

  vla_server:
    build:
      context: ..
      dockerfile: compose/Dockerfile
      args:
        WITH_TORCH: "1"
    environment:
      PIGEY_VLA_BACKEND: openpi
      PIGEY_OPENPI_URL: ws://openpi:8000
    depends_on:
      openpi:
        condition: service_started

volumes:
  openpi-cache:
