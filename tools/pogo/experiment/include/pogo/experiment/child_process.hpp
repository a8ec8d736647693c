#pragma once
// A process the experiment starts and stops: the graph (`pogo launch FILE`) and each flight's recorder. Its output
// goes to a log file; stop() asks it to end with SIGINT, as an operator would, and kills it only after the grace.

#include <filesystem>
#include <string>
#include <sys/types.h>
#include <vector>

namespace pogo::experiment {

class ChildProcess {
 public:
  /// Starts argv[0] (a path) with the arguments; throws std::runtime_error naming it when it cannot start.
  ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& log);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Whether the process still runs (reaps it once it has ended).
  bool running();
  /// Waits up to within_s for a line of its log that contains `text`; false when it did not come (or the process died).
  bool wait_for_log(const std::string& text, double within_s);
  /// SIGINT, then SIGKILL after grace_s; returns the exit status as the shell gives it (128 + signal when killed).
  int stop(double grace_s);
  const std::filesystem::path& log() const { return log_; }

 private:
  pid_t pid_ = -1;
  int status_ = -1;
  std::filesystem::path log_;
};

}  // namespace pogo::experiment
