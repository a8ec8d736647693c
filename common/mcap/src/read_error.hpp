#pragma once
// Reader errors: the message starts with the ReadProblem's name and the file's name, then says where.

#include <cstdint>
#include <string>

#include "pogo/mcap/reader.hpp"

namespace pogo::mcap::detail {

pogo::proto::Error read_error(ReadProblem problem, const std::string& file, const std::string& details);

/// "Schema record at byte 1234" and the like.
std::string record_at(const char* what, std::uint64_t offset);

/// "opcode 0x06".
std::string opcode_text(std::uint8_t opcode);

}  // namespace pogo::mcap::detail
