# pogo-foxglove-bridge: the running graph live in Foxglove and Lichtblick over the Foxglove WebSocket protocol (as
# foxglove_bridge serves a ROS graph). Open Foxglove or Lichtblick, "Open connection", "Foxglove WebSocket", and give
# ws://127.0.0.1:8765 (the emulated graph on domain N: port 8765 + 128 N). Every key is required.
server:
  # Loopback: only browsers on this host see the graph. Binding 0.0.0.0 or the lab network's address exposes every
  # topic of the graph, unauthenticated and unencrypted, to anyone who can reach the port (the protocol has neither);
  # do it on purpose, on a network you trust, or reach this port through an SSH tunnel instead
  # (ssh -L 8765:127.0.0.1:8765 HOST).
  address: 127.0.0.1
  port: 8765              # foxglove_bridge's default, the one Foxglove and Lichtblick suggest
  name: pogodrone         # the server's name the client shows
clients:
  max_clients: 16         # connections beyond are closed with the reason (try again later)
  # Each client's send queue: a client that reads slower than the graph writes loses its own oldest messages
  # (best-effort topics first) beyond this and is told so; it never holds the graph or the other clients back.
  queue_bytes: 4194304
  drop_notice_interval_s: 1.0   # how often a slow client is told what it lost
  # The most samples a second of each vehicle that go to the clients, per topic (the first of each interval, by the
  # samples' own stamps); a topic not named goes at its own rate. A plot needs no more than the screen's 60 Hz, and a
  # fleet's telemetry (100 Hz per vehicle) is the bulk of what a client is sent.
  rate_limits_hz:
    pogo/radio/telemetry: 30
# The 3-D panel's derived channels (pogo/view/transforms: world to vehicle/N from pogo/state; pogo/view/scene: each
# vehicle's body, stick, goal and trail): what the graph's samples do not say of the drawing.
view:
  stick_rest_length_m: 0.01788  # as the controller's bhc.rest_length_m: the stick is drawn at z / (b3 . e3), at most this
  stick_min_length_m: 0.004     # ... and at least this (bhc.min_length_m, the plunger's stop)
  trail_s: 2.0                  # each vehicle's trail: its last 2 s
  scene_rate_hz: 30             # each vehicle's drawing with its trail (~4 kB) at most this often; its frame moves
                                # it at every state (60 Hz)
  world_frame: world            # the mocap's frame, the 3-D panel's display frame
# Goals and emergency stops from the view: off. When on, the server offers clientPublish (JSON) on pogo/goal/request:
# in Foxglove's or Lichtblick's Publish panel, topic pogo/goal/request, schema pogo::msg::Goal, a message such as
# {"vehicle_id": 1, "mode": "GOAL_HOVER", "position_m": {"x": 0, "y": 0, "z": 0.3}} or
# {"vehicle_id": 1, "mode": "GOAL_EMERGENCY_STOP"}. Each takes the path of `pogo goal`: the controller accepts or refuses
# it with the reason, which that client is shown as a status. Anyone who reaches the port can then fly the vehicles:
# keep server.address on loopback. In a secured graph the bridge then authenticates as pogo-foxglove-control, the one
# identity allowed to write goals (pogo-foxglove-bridge, the default, is read-only).
control:
  enabled: false
  vehicles: [1]                 # the vehicles the view may command
  repeat_s: 0.5                 # a goal is sent again this often until the controller answers (as pogo goal)
  answer_timeout_s: 3.0         # no answer by then: "no controller answered"
