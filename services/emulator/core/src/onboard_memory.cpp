#include "pogo/emulator/onboard_memory.hpp"

#include <algorithm>
#include <array>

namespace pogo::emulator {
namespace {

enum MemId : std::uint8_t { kEeprom = 0, kTrajectory = 1, kTester = 2, kDeck = 3, kCount = 4 };

struct Memory {
  std::uint8_t type;
  std::uint32_t size;
};
constexpr std::array<Memory, kCount> kMemories{{{crtp::mem_type::kEeprom, kEepromBytes},
                                                {crtp::mem_type::kTrajectory, kTrajectoryBytes},
                                                {crtp::mem_type::kTester, kTesterBytes},
                                                {crtp::mem_type::kDeckMemory, kDeckMemoryBytes}}};
constexpr std::uint8_t kDeckInfoVersion = 2;

bool within(std::uint32_t address, std::size_t length, std::uint32_t size) {
  return address <= size && length <= size - address;
}

}  // namespace

OnboardMemory::OnboardMemory(std::vector<std::uint8_t> eeprom) : eeprom_(std::move(eeprom)), trajectory_(kTrajectoryBytes, 0) {
  eeprom_.resize(kEepromBytes, 0xFF);
  const auto found = crtp::decode_config_block(eeprom_);
  crtp::ConfigBlock block;  // the defaults
  if (found) {
    block = *found;
    block.version = 1;  // a version 0 block keeps its channel, rate and trims under the default address
  }
  if (!found || found->version != 1) {
    const auto bytes = crtp::encode_config_block(block).value();  // from a decoded or the default block: encodable
    std::copy(bytes.begin(), bytes.end(), eeprom_.begin());
  }
  boot_config_ = block;
}

crtp::Downlink OnboardMemory::handle(const crtp::MemCountRequest&) const { return crtp::MemCountReply{kCount}; }

crtp::Downlink OnboardMemory::handle(const crtp::MemDetailsRequest& m) const {
  if (m.id >= kCount) return crtp::MemDetailsReply{m.id, std::nullopt};
  return crtp::MemDetailsReply{m.id, crtp::MemDetails{kMemories[m.id].type, kMemories[m.id].size, std::vector<std::uint8_t>(8, 0)}};
}

bool OnboardMemory::read(std::uint8_t id, std::uint32_t address, std::uint8_t length, std::vector<std::uint8_t>& out) const {
  out.assign(length, 0);
  switch (id) {
    case kEeprom:
      if (!within(address, length, kEepromBytes)) return false;
      std::copy_n(eeprom_.begin() + address, length, out.begin());
      return true;
    case kTrajectory:
      if (!within(address, length, kTrajectoryBytes)) return false;
      std::copy_n(trajectory_.begin() + address, length, out.begin());
      return true;
    case kTester:
      for (std::uint8_t i = 0; i < length; ++i) out[i] = static_cast<std::uint8_t>((address + i) & 0xFF);
      return true;
    case kDeck:
      if (address / kDeckSectionBytes != 0) return false;  // a deck's section: no deck
      if (address == 0 && length > 0) out[0] = kDeckInfoVersion;
      return true;
    default: return false;
  }
}

bool OnboardMemory::write(std::uint8_t id, std::uint32_t address, const std::vector<std::uint8_t>& data) {
  switch (id) {
    case kEeprom:
      if (!within(address, data.size(), kEepromBytes)) return false;
      std::copy(data.begin(), data.end(), eeprom_.begin() + address);
      return true;
    case kTrajectory:
      if (!within(address, data.size(), kTrajectoryBytes)) return false;
      std::copy(data.begin(), data.end(), trajectory_.begin() + address);
      return true;
    case kTester:
      for (std::size_t i = 0; i < data.size(); ++i) {
        if (data[i] != static_cast<std::uint8_t>((address + i) & 0xFF)) ++tester_errors_;
      }
      return true;
    default: return false;  // the deck memory takes writes only into a deck's section: none here
  }
}

crtp::Downlink OnboardMemory::handle(const crtp::MemReadRequest& m) const {
  std::vector<std::uint8_t> data;
  if (!read(m.id, m.address, m.length, data)) return crtp::MemReadReply{m.id, m.address, crtp::kMemStatusIo, {}};
  return crtp::MemReadReply{m.id, m.address, 0, std::move(data)};
}

crtp::Downlink OnboardMemory::handle(const crtp::MemWriteRequest& m) {
  return crtp::MemWriteReply{m.id, m.address, write(m.id, m.address, m.data) ? std::uint8_t{0} : crtp::kMemStatusIo};
}

}  // namespace pogo::emulator
