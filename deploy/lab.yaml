# The lab graph: the same services as deploy/emulator.yaml, pointed at the hardware. No code changes:
# only the emulator is gone, the mocap bridge talks to the Motive PC, the radio bridge to a Crazyradio.
# Edit the two addresses below (Motive's IP; the Crazyflie's radio URI) and where the vehicle's stand is (the
# controller's stands: its centre of mass as mocap shows the vehicle sitting on it; [] without one: every landing then
# ends on the vehicle's side). To run the services on more than one host,
# see deploy/three_hosts.yaml (hosts:, discovery servers, pogo launch --host).
# Format (include: and how its keys merge): tools/pogo/launch/include/pogo/launch/launch_file.hpp.
include: ./emulator.yaml
graph: lab
remove: [emulator]
processes:
  # Without the emulator to wait for, the bridges start after the recorder, as the cores do.
  - name: mocap-bridge
    command: [pogo-mocap-bridge, --config, ./mocap_bridge.yaml, --set, natnet.server_address=192.168.1.100,
              --set, natnet.local_address=0.0.0.0]
    max_restarts: 10            # Motive restarts or the network blinks: keep trying
    start_after: {process: recorder, delay_s: 1}
  - name: radio-bridge
    command: [pogo-radio-bridge, --config, ./radio_bridge.yaml, --link, "1=radio://0/80/2M/E7E7E7E7E7"]
    start_after: {process: recorder, delay_s: 1}
  - name: controller
    command: [pogo-controller, --config, ./controller.yaml, --set, "stands=[{vehicle_id: 1, position_m: [0.0, -0.3, 0.1]}]"]
