#pragma once
// An unbuffered output file: every write_all hands all its bytes to the kernel with write(2) before
// returning (retrying EINTR and short writes), so nothing written sits in a user-space buffer when the
// process is killed. The first failure is kept and returned by every later call.

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "pogo/protocols/result.hpp"

namespace pogo::mcap::detail {

class FileOutput {
 public:
  /// Creates or truncates `path` (mode 0644).
  static pogo::proto::Result<FileOutput> create(const std::string& path);
  FileOutput(FileOutput&& other) noexcept;
  FileOutput& operator=(FileOutput&& other) noexcept;
  FileOutput(const FileOutput&) = delete;
  FileOutput& operator=(const FileOutput&) = delete;
  ~FileOutput();

  pogo::proto::Status write_all(std::span<const std::uint8_t> bytes);
  /// Closes the descriptor (close(2) errors are reported too: some file systems report ENOSPC there).
  pogo::proto::Status close();
  std::uint64_t bytes_written() const { return bytes_written_; }
  const std::string& path() const { return path_; }

 private:
  FileOutput(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
  pogo::proto::Error io_error(const char* what, int err);
  int fd_ = -1;
  std::string path_;
  std::uint64_t bytes_written_ = 0;
  std::optional<pogo::proto::Error> failure_;
};

}  // namespace pogo::mcap::detail
