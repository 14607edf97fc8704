# Run with: docker compose -f compose/docker-compose.yml -f compose/docker-compose.robot.yml --env-file compose/.env up --build
# The real Franka through the DROID NUC's zerorpc server (port 4242 on DROID_NUC_HOST), and
# perception with an open-vocabulary detector (Gemini Robotics-ER; GEMINI_API_KEY in compose/.env).
# The simulator-only methods are then absent: `pigey run` reports success as null.

services:
  robot_bridge:
    environment:
      PIGEY_ROBOT_BACKEND: droid
      PIGEY_DROID_ADDRESS: tcp://${DROID_NUC_HOST:?set DROID_NUC_HOST in compose/.env}:4242
      # The cameras (docs/cameras.md): a camera config inside the container, e.g. mount a folder with
      # `volumes: ["./cameras:/etc/pigey/cameras:ro"]`, set PIGEY_CAMERA_CONFIG=/etc/pigey/cameras/cameras.yaml
      # in compose/.env, and pass the devices (`devices: ["/dev/video0"]`, or USB access for RealSense/ZED).
      # Empty: observations carry robot state only.
      PIGEY_CAMERA_CONFIG: ${PIGEY_CAMERA_CONFIG:-}

  perception:
    environment:
      PIGEY_DETECTOR: gemini
      GEMINI_API_KEY: ${GEMINI_API_KEY:?set GEMINI_API_KEY in compose/.env}
      PIGEY_TABLE_Z_M: ${PIGEY_TABLE_Z_M:-0.0}
