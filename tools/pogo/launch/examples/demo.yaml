# A stand-in graph that runs anywhere (POSIX sh only), to try `pogo launch`:
#   build/bin/pogo launch tools/pogo/launch/examples/demo.yaml --duration 3
# The format is documented in tools/pogo/launch/include/pogo/launch/launch_file.hpp.
graph: demo
grace_period_s: 2
env: {POGO_DEMO_RATE_HZ: 4}
processes:
  - name: emulator
    command: [sh, -c, 'echo "booting"; sleep 0.3; echo "emulator listening on 7400"; while :; do sleep 1; echo tick; done']
    required: true
    ready_line: "listening on [0-9]+"
  - name: controller
    command: [sh, -c, 'echo "controller at $POGO_DEMO_RATE_HZ Hz"; while :; do sleep 0.25; echo "setpoint" >&2; done']
    start_after: {process: emulator, delay_s: 0.2}
    restart: on-failure
    max_restarts: 3
    restart_delay_s: 0.5
  - name: flaky_bridge
    command: [sh, -c, 'echo "bridge up"; sleep 0.7; echo "bridge lost" >&2; exit 1']
    start_after: {process: emulator}
    restart: on-failure
    max_restarts: 2
    restart_delay_s: 0.3
  # The recorder arrives with a later issue; parsed and validated, not started.
  - name: recorder
    command: [pogo_recorder, --out, ./runs]
    enabled: false
