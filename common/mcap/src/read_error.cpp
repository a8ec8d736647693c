#include "read_error.hpp"

#include <array>
#include <string_view>

namespace pogo::mcap {

namespace {

constexpr std::array<ReadProblem, 8> kAll = {
    ReadProblem::kNotMcap,          ReadProblem::kTruncated,        ReadProblem::kBadCrc,
    ReadProblem::kBadRecord,        ReadProblem::kUnknownCompression, ReadProblem::kDecompressFailed,
    ReadProblem::kNoSummary,        ReadProblem::kIo};

pogo::proto::Errc closest_errc(ReadProblem p) {
  using pogo::proto::Errc;
  switch (p) {
    case ReadProblem::kTruncated: return Errc::kTruncated;
    case ReadProblem::kUnknownCompression: return Errc::kUnknownType;
    case ReadProblem::kIo: return Errc::kIo;
    case ReadProblem::kNotMcap: return Errc::kBadVersion;
    default: return Errc::kBadValue;
  }
}

}  // namespace

const char* problem_name(ReadProblem p) {
  switch (p) {
    case ReadProblem::kNotMcap: return "not-mcap";
    case ReadProblem::kTruncated: return "truncated";
    case ReadProblem::kBadCrc: return "bad-crc";
    case ReadProblem::kBadRecord: return "bad-record";
    case ReadProblem::kUnknownCompression: return "unknown-compression";
    case ReadProblem::kDecompressFailed: return "decompress-failed";
    case ReadProblem::kNoSummary: return "no-summary";
    case ReadProblem::kIo: return "io";
  }
  return "unknown";
}

std::optional<ReadProblem> read_problem_of(const pogo::proto::Error& error) {
  const std::string_view m = error.message;
  for (const ReadProblem p : kAll) {
    const std::string_view name = problem_name(p);
    if (m.size() > name.size() && m.substr(0, name.size()) == name && m[name.size()] == ':') return p;
  }
  return std::nullopt;
}

namespace detail {

pogo::proto::Error read_error(ReadProblem problem, const std::string& file, const std::string& details) {
  return pogo::proto::make_error(closest_errc(problem), std::string(problem_name(problem)) + ": " + file + ": " + details);
}

std::string record_at(const char* what, std::uint64_t offset) {
  return std::string(what) + " record at byte " + std::to_string(offset);
}

std::string opcode_text(std::uint8_t opcode) {
  const char* hex = "0123456789abcdef";
  return std::string("opcode 0x") + hex[opcode >> 4] + hex[opcode & 15];
}

}  // namespace detail
}  // namespace pogo::mcap
