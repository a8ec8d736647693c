# pogo-mocap-bridge for two vehicles (deploy/emulator_two_vehicles.yaml); otherwise as deploy/mocap_bridge.yaml.
source: natnet                  # natnet (OptiTrack Motive) or vrpn
reconnect_after_s: 1.0          # re-CONNECT (or reconnect VRPN) after this long without a frame
wait_for_subscribers:           # before streaming, so that a recording holds the estimator's whole input
  readers: [estimator, radio-bridge, recorder]  # the pose topic's readers, by launch process name; under pogo
                                # launch only those the graph starts are waited for (POGO_GRAPH_PROCESSES)
  timeout_s: 5.0                # then stream anyway (logged): a graph without a recorder costs this once
natnet:
  server_address: 127.0.0.1     # Motive's address (the emulator in deploy/emulator.yaml)
  command_port: 1510
  local_address: 127.0.0.1      # our command socket binds here; frames come back to it (unicast)
  transport: unicast            # unicast or multicast
  multicast_group: 239.255.42.99
  multicast_interface: 127.0.0.1
  data_port: 1511
  up_axis: y                    # y: Motive's default Y-up, converted to Z-up; z: stream is already Z-up
vrpn:
  server_address: 127.0.0.1
  port: 3883                    # trackers are the vehicles' rigid_body_name, sensor vrpn_sensor (default 0, as Motive)
  rate_hz: 120                  # the trackers' report rate: a frame is what they sent in one period of it
  up_axis: y                    # y: Motive's default Y-up, converted to Z-up; z: the stream is already Z-up
vehicles:
  - vehicle_id: 1
    rigid_body_name: cf1
  - vehicle_id: 2
    rigid_body_name: cf2
