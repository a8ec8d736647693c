# The emulated graph with two PogoDrones (vehicle ids 1 and 2, 0.6 m apart): one emulator, one of each
# service, every per-vehicle topic keyed by vehicle id. deploy/emulator.yaml with four commands changed.
#   pogo launch deploy/emulator_two_vehicles.yaml
#   pogo mission --vehicle 1 &  pogo mission --vehicle 2 --at 0.6,0
# Format (include: and how its keys merge): tools/pogo/launch/include/pogo/launch/launch_file.hpp.
include: ./emulator.yaml
graph: emulator-two-vehicles
processes:
  - name: emulator
    command: [pogo-emulator, --config, ./two_vehicles/emulator_params.yaml, --natnet-port, "$(port 1510)", --natnet-data-port, "$(port 1511)",
              --set, "crtp_base_port=$(port 19950)", --set, "firmware.client_base_port=$(port 19850)"]
  - name: mocap-bridge
    command: [pogo-mocap-bridge, --config, ./two_vehicles/mocap_bridge.yaml, --set, natnet.server_address=127.0.0.1,
              --set, "natnet.command_port=$(port 1510)", --set, "natnet.data_port=$(port 1511)"]
  - name: controller
    command: [pogo-controller, --config, ./controller.yaml, --set, "vehicles.ids=[1, 2]", --set,
              "stands=[{vehicle_id: 1, position_m: [0.0, -0.3, 0.1]}, {vehicle_id: 2, position_m: [0.6, -0.3, 0.1]}]"]
  - name: radio-bridge
    command: [pogo-radio-bridge, --config, ./radio_bridge.yaml, --link, "1=udp://127.0.0.1:$(port 19950)", --link, "2=udp://127.0.0.1:$(port 19951)"]
