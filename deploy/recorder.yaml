# pogo-recorder: every topic to MCAP (deploy/emulator.yaml runs it; pogo info/play/replay/report read it).
# Every key is required; units in the names.
recorder:
  compression: zstd            # zstd, lz4 or none (Foxglove and Lichtblick read all three)
  chunk_size_bytes: 4194304    # a chunk closes at 4 MiB of records ...
  chunk_duration_s: 1.0        # ... or once it is a second old: what a SIGKILLed recorder can lose
  split_size_bytes: 0          # a new file at this size; 0: never
  split_duration_s: 0          # a new file after this long; 0: never
  include: []                  # topic globs; [] records every topic
  # The */frame topics carry the same samples as the per-vehicle ones (a whole frame's, for the services' hot path):
  # recorded once, per vehicle, which is what pogo replay, report and play read.
  exclude: ["pogo/*/frame"]
  # Stored whole in the recording's metadata, so `pogo replay` re-runs the cores with the run's own
  # parameters. Relative to this file.
  metadata_files: [estimator.yaml, controller.yaml, mocap_bridge.yaml, radio_bridge.yaml, emulator_params.yaml]
# The 3-D panel's views, recorded beside the states they are drawn from (pogo/view/transforms, pogo/view/scene:
# Foxglove's schemas), so the recording opens in Foxglove's and Lichtblick's 3-D panel; as deploy/foxglove_bridge.yaml.
view:
  stick_rest_length_m: 0.01788  # the controller's bhc.rest_length_m: the stick is drawn at z / (b3 . e3), at most this
  stick_min_length_m: 0.004     # ... and at least this (bhc.min_length_m)
  trail_s: 2.0
  scene_rate_hz: 30             # each vehicle's drawing with its trail (~4 kB) at most this often; its frame moves
                                # it at every state (60 Hz)
  world_frame: world
