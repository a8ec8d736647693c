#pragma once
// Parameters of a recording (deploy/recorder.yaml). validate() throws std::invalid_argument naming the
// field; load_recording_params() turns that and every file problem into a config::ParamError.

#include <cstdint>
#include <string>
#include <vector>

#include "pogo/config/param_file.hpp"
#include "pogo/mcap/writer.hpp"

namespace pogo::recorder {

struct RecordingParams {
  mcap::Compression compression = mcap::Compression::kZstd;
  std::uint64_t chunk_size_bytes = 4u << 20;  ///< a chunk closes when its records reach this
  double chunk_duration_s = 1.0;              ///< ... or when its first message is this old (crash-safety horizon)
  std::uint64_t split_size_bytes = 0;         ///< a new file when this one reaches this size; 0: never
  double split_duration_s = 0.0;              ///< a new file when this one spans this long; 0: never
  std::vector<std::string> include;           ///< topic globs; empty: every topic
  std::vector<std::string> exclude;
  std::vector<std::string> metadata_files;    ///< files stored whole in the recording's metadata (configs)

  bool splits() const { return split_size_bytes > 0 || split_duration_s > 0.0; }
  void validate() const;
};

/// Reads the `recorder` keys of section (all required). Relative metadata_files stay as written.
RecordingParams load_recording_params(config::Section section);

mcap::Compression parse_compression(const std::string& name);  ///< "zstd", "lz4", "none"

}  // namespace pogo::recorder
