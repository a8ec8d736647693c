#include "pogo/protocols/result.hpp"

namespace pogo::proto {

const char* errc_name(Errc e) {
  switch (e) {
    case Errc::kTruncated: return "truncated";
    case Errc::kOversized: return "oversized";
    case Errc::kBadVersion: return "bad version";
    case Errc::kBadValue: return "bad value";
    case Errc::kUnknownType: return "unknown type";
    case Errc::kOutOfRange: return "out of range";
    case Errc::kNonFinite: return "non-finite";
    case Errc::kIo: return "i/o error";
    case Errc::kTimeout: return "timeout";
    case Errc::kClosed: return "closed";
    case Errc::kLinkLost: return "link lost";
  }
  return "unknown error";
}

}  // namespace pogo::proto
