#include "pogo/config/install_paths.hpp"

#include <unistd.h>

#include <cstdlib>
#include <string>
#include <stdexcept>
#include <system_error>

namespace pogo::config {

std::filesystem::path executable_dir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

std::filesystem::path deploy_dir() {
  if (const char* env = std::getenv("POGO_DEPLOY_DIR"); env != nullptr && *env != '\0') return env;
  const std::filesystem::path start = executable_dir();
  // Test executables sit deeper in the build tree than bin/; an install has it one level up.
  for (std::filesystem::path dir = start; !dir.empty(); dir = dir.parent_path()) {
    const std::filesystem::path candidate = dir / "share" / "pogodrone" / "deploy";
    std::error_code ec;
    if (std::filesystem::is_directory(candidate, ec)) return candidate;
    if (dir == dir.root_path()) break;
  }
  throw std::runtime_error("cannot find the shipped deploy files (share/pogodrone/deploy in a folder above " +
                           (start.empty() ? std::string("the executable") : start.string()) +
                           "); install the package or set POGO_DEPLOY_DIR");
}

std::filesystem::path state_dir() {
  if (const char* env = std::getenv("POGO_STATE_DIR"); env != nullptr && *env != '\0') return env;
  return std::filesystem::temp_directory_path() / ("pogo-state-" + std::to_string(::getuid()));
}

}  // namespace pogo::config
