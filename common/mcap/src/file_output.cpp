#include "file_output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace pogo::mcap::detail {

using pogo::proto::Errc;
using pogo::proto::Error;

pogo::proto::Result<FileOutput> FileOutput::create(const std::string& path) {
  int fd = -1;
  do {
    fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  } while (fd < 0 && errno == EINTR);
  if (fd < 0) {
    const int err = errno;
    return pogo::proto::make_error(Errc::kIo, "cannot create " + path + ": " + std::strerror(err));
  }
  return FileOutput(fd, path);
}

FileOutput::FileOutput(FileOutput&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      path_(std::move(other.path_)),
      bytes_written_(other.bytes_written_),
      failure_(std::move(other.failure_)) {}

FileOutput& FileOutput::operator=(FileOutput&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
    path_ = std::move(other.path_);
    bytes_written_ = other.bytes_written_;
    failure_ = std::move(other.failure_);
  }
  return *this;
}

FileOutput::~FileOutput() {
  if (fd_ >= 0) ::close(fd_);
}

Error FileOutput::io_error(const char* what, int err) {
  failure_ = pogo::proto::make_error(Errc::kIo, std::string(what) + " " + path_ + " at byte " +
                                                    std::to_string(bytes_written_) + ": " + std::strerror(err));
  return *failure_;
}

pogo::proto::Status FileOutput::write_all(std::span<const std::uint8_t> bytes) {
  if (failure_) return *failure_;
  if (fd_ < 0) return pogo::proto::make_error(Errc::kClosed, "write to closed file " + path_);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return io_error("cannot write", errno);
    }
    if (n == 0) return io_error("cannot write", EIO);  // a regular file never accepts 0 of >0 bytes
    done += static_cast<std::size_t>(n);
    bytes_written_ += static_cast<std::uint64_t>(n);
  }
  return pogo::proto::ok_status();
}

pogo::proto::Status FileOutput::close() {
  if (fd_ < 0) {
    if (failure_) return *failure_;
    return pogo::proto::ok_status();
  }
  const int fd = std::exchange(fd_, -1);
  // close(2) is not retried on EINTR: on Linux the descriptor is released either way.
  if (::close(fd) != 0 && errno != EINTR) return io_error("cannot close", errno);
  if (failure_) return *failure_;
  return pogo::proto::ok_status();
}

}  // namespace pogo::mcap::detail
