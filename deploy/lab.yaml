# The lab graph: the same services as deploy/emulator.yaml, pointed at the hardware. No code changes:
# only the emulator is gone, the mocap bridge talks to the Motive PC, the radio bridge to a Crazyradio.
# Edit the two addresses below (Motive's IP; the Crazyflie's radio URI), and in deploy/dds/profiles.xml
# whitelist the lab interface only if services run on more than one host.
graph: lab
grace_period_s: 3
processes:
  - name: mocap-bridge
    command: [pogo-mocap-bridge, --config, ./mocap_bridge.yaml, --set, natnet.server_address=192.168.1.100,
              --set, natnet.local_address=0.0.0.0]
    required: true
    restart: on-failure
    max_restarts: 10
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
    command: [pogo-radio-bridge, --config, ./radio_bridge.yaml, --link, "1=radio://0/80/2M/E7E7E7E7E7"]
    required: true
    restart: on-failure
    max_restarts: 3
  - name: recorder
    command: [pogo-recorder, --out, ./../runs]
    enabled: false
