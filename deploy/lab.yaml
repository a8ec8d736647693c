# The lab graph: the same services as deploy/emulator.yaml, pointed at the hardware. No code changes:
# only the emulator is gone, the mocap bridge talks to the Motive PC, the radio bridge to a Crazyradio.
# Edit the two addresses below (Motive's IP; the Crazyflie's radio URI), and in deploy/dds/profiles.xml
# whitelist the lab interface only if services run on more than one host.
graph: lab
grace_period_s: 3
processes:
  # First, so that it has subscribed before any sample flows and the recording holds each core's whole
  # input history (pogo replay needs it). Every topic to $(runs)/<POGO_RUN_NAME or start time>.mcap
  # ($(runs): $POGO_RUNS_DIR, else runs/ in the working directory)
  # (deploy/recorder.yaml). Not required: a full disk mid-flight ends the recording, not the flight;
  # a recorder that cannot start at all keeps the graph from starting.
  - name: recorder
    command: [pogo-recorder, --config, ./recorder.yaml, --out, "$(runs)"]
    ready_line: "recording [0-9]+ topics"
  - name: mocap-bridge
    command: [pogo-mocap-bridge, --config, ./mocap_bridge.yaml, --set, natnet.server_address=192.168.1.100,
              --set, natnet.local_address=0.0.0.0]
    required: true
    restart: on-failure
    max_restarts: 10
    start_after: {process: recorder, delay_s: 1}
  - name: estimator
    command: [pogo-estimator, --config, ./estimator.yaml]
    required: true
    restart: on-failure
    max_restarts: 3
    start_after: {process: recorder, delay_s: 1}
  - name: controller
    command: [pogo-controller, --config, ./controller.yaml]
    required: true
    restart: on-failure
    max_restarts: 3
    start_after: {process: recorder, delay_s: 1}
  - name: radio-bridge
    command: [pogo-radio-bridge, --config, ./radio_bridge.yaml, --link, "1=radio://0/80/2M/E7E7E7E7E7"]
    required: true
    restart: on-failure
    max_restarts: 3
    start_after: {process: recorder, delay_s: 1}
