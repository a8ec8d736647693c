#include "pogo/mcap/reader.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "file_read.hpp"
#include "read_error.hpp"

namespace pogo::mcap {

namespace {

/// A read-only private mapping of a whole file. The file may grow while mapped (a recording in
/// progress); only the bytes present at open() are read.
class Mapping {
 public:
  Mapping(const void* data, std::size_t size) : data_(data), size_(size) {}
  Mapping(const Mapping&) = delete;
  Mapping& operator=(const Mapping&) = delete;
  ~Mapping() { ::munmap(const_cast<void*>(data_), size_); }
  std::span<const std::uint8_t> bytes() const { return {static_cast<const std::uint8_t*>(data_), size_}; }

 private:
  const void* data_;
  std::size_t size_;
};

}  // namespace

struct Reader::Impl {
  std::string file;
  std::unique_ptr<Mapping> mapping;
  std::vector<std::uint8_t> owned;
  std::span<const std::uint8_t> bytes;
  FileInfo info;
  std::vector<std::uint64_t> loose_messages;

  pogo::proto::Status learn() {
    if (bytes.size() < kMagic.size() || !std::equal(kMagic.begin(), kMagic.end(), bytes.begin())) {
      return detail::read_error(ReadProblem::kNotMcap, file,
                                "does not begin with the MCAP magic (0x89 M C A P 0 \\r \\n)");
    }
    bool metadata_incomplete = false;
    if (auto problem = detail::read_summary(bytes, file, info, metadata_incomplete)) {
      detail::scan_file(bytes, file, problem, info, loose_messages);
    } else if (metadata_incomplete || (info.chunk_indexes.empty() && info.statistics.message_count > 0)) {
      // An unchunked file's messages can only be found by scanning; so can metadata a wrong index lost.
      FileInfo scanned;
      detail::scan_file(bytes, file, std::nullopt, scanned, loose_messages);
      if (metadata_incomplete) info.metadata = std::move(scanned.metadata);
      if (!info.chunk_indexes.empty()) loose_messages.clear();  // an indexed file's index is authoritative
    }
    return pogo::proto::ok_status();
  }
};

Reader::Reader(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Reader::Reader(Reader&&) noexcept = default;
Reader& Reader::operator=(Reader&&) noexcept = default;
Reader::~Reader() = default;

pogo::proto::Result<Reader> Reader::open(const std::string& path) {
  int fd = -1;
  do {
    fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  } while (fd < 0 && errno == EINTR);
  if (fd < 0) {
    const int err = errno;
    return detail::read_error(ReadProblem::kIo, path, std::string("cannot open: ") + std::strerror(err));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    const int err = errno;
    ::close(fd);
    return detail::read_error(ReadProblem::kIo, path,
                              S_ISREG(st.st_mode) ? std::string("cannot stat: ") + std::strerror(err) : "not a regular file");
  }
  auto impl = std::make_unique<Impl>();
  impl->file = path;
  if (st.st_size > 0) {
    const auto size = static_cast<std::size_t>(st.st_size);
    void* data = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
    if (data == MAP_FAILED) {
      const int err = errno;
      ::close(fd);
      return detail::read_error(ReadProblem::kIo, path, std::string("cannot map: ") + std::strerror(err));
    }
    impl->mapping = std::make_unique<Mapping>(data, size);
    impl->bytes = impl->mapping->bytes();
  }
  ::close(fd);
  if (auto s = impl->learn(); !s) return s.error();
  return Reader(std::move(impl));
}

pogo::proto::Result<Reader> Reader::from_bytes(std::vector<std::uint8_t> bytes, std::string name) {
  auto impl = std::make_unique<Impl>();
  impl->file = std::move(name);
  impl->owned = std::move(bytes);
  impl->bytes = impl->owned;
  if (auto s = impl->learn(); !s) return s.error();
  return Reader(std::move(impl));
}

const FileInfo& Reader::info() const { return impl_->info; }

pogo::proto::Status Reader::for_each_message(const std::function<bool(const Channel&, const Message&)>& visit,
                                             std::uint64_t start_ns, std::uint64_t end_ns) const {
  MessageFilter filter;
  filter.start_ns = start_ns;
  filter.end_ns = end_ns;
  return for_each_message(visit, filter);
}

pogo::proto::Status Reader::for_each_message(const std::function<bool(const Channel&, const Message&)>& visit,
                                             const MessageFilter& filter) const {
  return detail::deliver_messages(impl_->bytes, impl_->file, impl_->info, impl_->loose_messages, filter, visit);
}

std::vector<DamagedChunk> Reader::damaged_chunks() const {
  std::vector<DamagedChunk> out = impl_->info.skipped_chunks;
  (void)detail::deliver_messages(impl_->bytes, impl_->file, impl_->info, impl_->loose_messages, MessageFilter{},
                                 [](const Channel&, const Message&) { return true; }, &out);
  std::sort(out.begin(), out.end(), [](const DamagedChunk& a, const DamagedChunk& b) { return a.offset < b.offset; });
  return out;
}

Reader::Verification Reader::verify() const {
  Verification v;
  v.chunks = damaged_chunks();
  v.layout = detail::check_layout(impl_->bytes, impl_->file, impl_->info.has_summary ? impl_->info.summary_start : 0);
  return v;
}

}  // namespace pogo::mcap
