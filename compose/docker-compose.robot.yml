# Run with: docker compose -f compose/docker-compose.yml -f compose/docker-compose.robot.yml --env-file compose/.env up --build
# The real Franka through the DROID NUC's zerorpc server (port 4242 on DROID_NUC_HOST), and
# perception with an open-vocabulary detector (Gemini Robotics-ER; GEMINI_API_KEY in compose/.env).
# The simulator-only methods are then absent: `pigey run` reports success as null.

services:
  robot_bridge:
    environment:
      PIGEY_ROBOT_BACKEND: droid
      PIGEY_DROID_ADDRESS: tcp://${DROID_NUC_HOST:?set DROID_NUC_HOST in compose/.env}:4242

  perception:
    environment:
      PIGEY_DETECTOR: gemini
      GEMINI_API_KEY: ${GEMINI_API_KEY:?set GEMINI_API_KEY in compose/.env}
      PIGEY_TABLE_Z_M: ${PIGEY_TABLE_Z_M:-0.0}
