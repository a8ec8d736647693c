// Every verb registers itself from its own file, and `pogo --help` lists them in their ranks' order: a verb whose
// registration the linker dropped, or two verbs registered under one name, fail here.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "commands.hpp"

namespace pogo::cli {
namespace {

TEST(Verbs, EveryVerbIsRegisteredOnceInHelpOrder) {
  CLI::App app{"pogo"};
  for (const Adder add : registered_verbs()) (void)add(app);
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
  EXPECT_EQ(names, (std::vector<std::string>{"sim", "sweep", "launch", "goal", "topic", "service", "mocap", "mission", "experiment", "param", "log",
                                             "emulator", "info", "play", "report", "identify", "replay", "clock", "security", "fleet"}));
}

}  // namespace
}  // namespace pogo::cli
