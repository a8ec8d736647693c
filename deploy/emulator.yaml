# The emulated graph: the plant emulator stands in for Motive and the Crazyflie, speaking NatNet and
# CRTP over 127.0.0.1, and the four services fly it over Fast DDS exactly as in the lab.
#   pogo launch deploy/emulator.yaml            (deploy/lab.yaml is the same graph on hardware)
# Config paths starting with ./ are relative to this file. Format: tools/pogo/launch/include/pogo/launch/launch_file.hpp.
graph: emulator
grace_period_s: 3
processes:
  - name: emulator
    command: [pogo-emulator, --config, ./emulator_params.yaml, --natnet-port, "1510"]
    required: true
    ready_line: "NatNet server on"
  - name: mocap-bridge
    command: [pogo-mocap-bridge, --config, ./mocap_bridge.yaml, --set, natnet.server_address=127.0.0.1]
    required: true
    restart: on-failure
    max_restarts: 3
    start_after: {process: emulator}
  - name: estimator
    command: [pogo-estimator, --config, ./estimator.yaml]
    required: true
    restart: on-failure
    max_restarts: 3
  - name: controller
    command: [pogo-controller, --config, ./controller.yaml]
    required: true
    restart: on-failure
    max_restarts: 3
  - name: radio-bridge
    command: [pogo-radio-bridge, --config, ./radio_bridge.yaml, --link, "1=udp://127.0.0.1:19950"]
    required: true
    restart: on-failure
    max_restarts: 3
    start_after: {process: emulator}
  # The recorder arrives with the recording issue: every topic to runs/<time>.mcap.
  - name: recorder
    command: [pogo-recorder, --out, ./../runs]
    enabled: false
