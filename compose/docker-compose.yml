# Run with: docker compose -f compose/docker-compose.yml --env-file compose/.env up --build
# (first: `pigey certs` writes compose/certs; copy compose/.env.example to compose/.env and set its
# secrets). The whole stack on one machine: a zenoh router and one container per service, all from
# one image. The fabric is mutually authenticated: TLS with a certificate per service, and the
# router's access-control list (zenoh-router.json5) lets each service do only its own part (only
# the orchestrator, tamp and vla_server may move the arm). Services find each other only through the
# router endpoint in PIGEY_ZENOH_CONNECT, so any of them can move to another machine by pointing
# that endpoint at the router (see the README, "Across machines"). Published ports bind loopback
# unless ZENOH_BIND / VLA_WS_BIND / ORCHESTRATOR_BIND say otherwise.

x-pigey-service: &pigey-service
  image: pigey:${PIGEY_IMAGE_TAG:-latest}
  build:
    context: ..
    dockerfile: compose/Dockerfile
  restart: unless-stopped
  volumes: &pigey-certs
    - ./certs:/certs:ro
  environment: &pigey-env
    PIGEY_NAMESPACE: ${PIGEY_NAMESPACE:-default}
    PIGEY_ZENOH_MODE: client
    PIGEY_ZENOH_CONNECT: tls/router:7447
    PIGEY_LOG_FORMAT: json
    PIGEY_LOG_LEVEL: ${PIGEY_LOG_LEVEL:-info}
  depends_on:
    router:
      condition: service_started

services:
  router:
    image: eclipse/zenoh:${ZENOH_VERSION:-1.10.2}
    restart: unless-stopped
    command: ["-c", "/etc/zenoh/router.json5"]
    volumes:
      - ./zenoh-router.json5:/etc/zenoh/router.json5:ro
      - ./certs:/certs:ro
    ports:
      - "${ZENOH_BIND:-127.0.0.1}:${ZENOH_PORT:-7447}:7447"

  robot_bridge:
    <<: *pigey-service
    command: ["serve", "robot_bridge"]
    environment:
      <<: *pigey-env
      PIGEY_ZENOH_CONFIG: /certs/robot_bridge/zenoh.json5
      PIGEY_ROBOT_BACKEND: ${PIGEY_ROBOT_BACKEND:-mujoco}
      PIGEY_ROBOT_SCENE: ${PIGEY_ROBOT_SCENE:-tabletop}
    healthcheck: &health
      test: ["CMD", "pigey", "health", "robot_bridge", "--zenoh-connect", "tls/router:7447"]
      interval: 10s
      timeout: 8s
      retries: 12
      start_period: 20s

  perception:
    <<: *pigey-service
    command: ["serve", "perception"]
    environment:
      <<: *pigey-env
      PIGEY_ZENOH_CONFIG: /certs/perception/zenoh.json5
      PIGEY_DETECTOR: ${PIGEY_DETECTOR:-sim}
    healthcheck:
      <<: *health
      test: ["CMD", "pigey", "health", "perception", "--zenoh-connect", "tls/router:7447"]
    depends_on:
      robot_bridge:
        condition: service_healthy

  tamp:
    <<: *pigey-service
    command: ["serve", "tamp"]
    environment:
      <<: *pigey-env
      PIGEY_ZENOH_CONFIG: /certs/tamp/zenoh.json5
    healthcheck:
      <<: *health
      test: ["CMD", "pigey", "health", "tamp", "--zenoh-connect", "tls/router:7447"]
    depends_on:
      robot_bridge:
        condition: service_healthy
      perception:
        condition: service_healthy

  vla_server:
    <<: *pigey-service
    command: ["serve", "vla_server", "--ws-port", "8000"]
    environment:
      <<: *pigey-env
      PIGEY_ZENOH_CONFIG: /certs/vla_server/zenoh.json5
      PIGEY_VLA_BACKEND: ${PIGEY_VLA_BACKEND:-scripted}
      PIGEY_VLA_WS_HOST: 0.0.0.0
      PIGEY_VLA_API_KEY: "${PIGEY_VLA_API_KEY:?set PIGEY_VLA_API_KEY in compose/.env, the openpi websocket is published}"
    ports:
      - "${VLA_WS_BIND:-127.0.0.1}:${VLA_WS_PORT:-8000}:8000"
    healthcheck:
      <<: *health
      test: ["CMD", "pigey", "health", "vla_server", "--zenoh-connect", "tls/router:7447"]
    depends_on:
      robot_bridge:
        condition: service_healthy

  orchestrator:
    <<: *pigey-service
    command: ["serve", "orchestrator", "--http-port", "8080"]
    environment:
      <<: *pigey-env
      PIGEY_ZENOH_CONFIG: /certs/orchestrator/zenoh.json5
      PIGEY_HTTP_HOST: 0.0.0.0
      PIGEY_API_TOKEN: "${PIGEY_API_TOKEN:?set PIGEY_API_TOKEN in compose/.env, the API is published off loopback}"
      PIGEY_REASONER: ${PIGEY_REASONER:-offline}
      PIGEY_TRACE_DIR: /traces
      ANTHROPIC_API_KEY: ${ANTHROPIC_API_KEY:-}
      PIGEY_ANTHROPIC_MODEL: ${PIGEY_ANTHROPIC_MODEL:-}
      OPENAI_BASE_URL: ${OPENAI_BASE_URL:-}
      OPENAI_API_KEY: ${OPENAI_API_KEY:-}
      PIGEY_OPENAI_MODEL: ${PIGEY_OPENAI_MODEL:-}
    ports:
      - "${ORCHESTRATOR_BIND:-0.0.0.0}:${ORCHESTRATOR_PORT:-8080}:8080"
    volumes:
      - ./certs:/certs:ro
      - ${PIGEY_TRACES:-./traces}:/traces
    healthcheck:
      <<: *health
      test: ["CMD", "pigey", "health", "orchestrator", "--zenoh-connect", "tls/router:7447"]
    depends_on:
      robot_bridge:
        condition: service_healthy
      perception:
        condition: service_healthy
      tamp:
        condition: service_healthy
      vla_server:
        condition: service_healthy
