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
