#pragma once
// The emulated firmware's memory subsystem (crtp_mem.c and the handlers a bare Crazyflie 2.1 registers, in the
// firmware's order), as cflib's Memory class and cfclient meet it:
//   0  EEPROM (type 0x00, 8191 bytes): the configuration block at address 0 (config_block.hpp), erased (0xFF) beyond.
//      Reads and writes within it; beyond its end EIO. It survives a power cycle (eeprom()); at boot a block that does
//      not decode is replaced by the defaults (channel 80, 2M, E7E7E7E7E7) and a version 0 block is upgraded to
//      version 1 with the default address, as configblockeeprom.c does.
//   1  trajectory memory (0x12, 4096 bytes of RAM for the high-level commander, which is not emulated)
//   2  memory tester (0x15, 4096 bytes): a read gives each address's low byte; a write is checked against the same
//      pattern and every byte that differs counts in memTst.errCntW (reset by the param memTst.resetW)
//   3  deck memory (0x19, 0x50000000 bytes): the info section (its version, 2, then no decks: zeros) reads; the decks'
//      sections and every write answer EIO, as with no deck attached
// An id beyond these gets the firmware's two-byte answer [2, id]. Persistent params are kept by OnboardParams, not in
// these EEPROM bytes (the firmware's key-value store there is not emulated).

#include <cstdint>
#include <vector>

#include "pogo/crtp/codec.hpp"
#include "pogo/crtp/config_block.hpp"

namespace pogo::emulator {

inline constexpr std::uint32_t kEepromBytes = 8191;  ///< EEPROM_SIZE 0x1FFF: the 24AA64's last byte is not reachable
inline constexpr std::uint32_t kTrajectoryBytes = 4096;
inline constexpr std::uint32_t kTesterBytes = 4096;
inline constexpr std::uint32_t kDeckSectionBytes = 0x10000000;
inline constexpr std::uint32_t kDeckMemoryBytes = kDeckSectionBytes * 5;  ///< the info section and four decks'

class OnboardMemory {
 public:
  /// Boots on an EEPROM as it was (empty: a blank chip): the configuration block checked as the firmware does.
  explicit OnboardMemory(std::vector<std::uint8_t> eeprom = {});

  crtp::Downlink handle(const crtp::MemCountRequest&) const;
  crtp::Downlink handle(const crtp::MemDetailsRequest& m) const;
  crtp::Downlink handle(const crtp::MemReadRequest& m) const;
  crtp::Downlink handle(const crtp::MemWriteRequest& m);

  const std::vector<std::uint8_t>& eeprom() const { return eeprom_; }
  /// The block the firmware booted with: what it listens on until its next boot.
  const crtp::ConfigBlock& boot_config() const { return boot_config_; }
  std::uint32_t tester_write_errors() const { return tester_errors_; }
  void reset_tester_errors() { tester_errors_ = 0; }

 private:
  bool read(std::uint8_t id, std::uint32_t address, std::uint8_t length, std::vector<std::uint8_t>& out) const;
  bool write(std::uint8_t id, std::uint32_t address, const std::vector<std::uint8_t>& data);

  std::vector<std::uint8_t> eeprom_;
  std::vector<std::uint8_t> trajectory_;
  crtp::ConfigBlock boot_config_;
  std::uint32_t tester_errors_ = 0;
};

}  // namespace pogo::emulator
