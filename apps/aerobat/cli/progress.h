// Progress of a long campaign: a bar redrawn in place on a terminal, plain log lines (every 10 %)
// otherwise, so a batch job's log stays readable.
#pragma once

#include <chrono>
#include <cstddef>
#include <iosfwd>
#include <string>

namespace aerobat::cli {

class Progress {
 public:
  /// `interactive`: draw a bar (stderr is a terminal); otherwise log lines.
  Progress(std::ostream& err, std::string what, bool interactive);
  /// Thread-compatible: the caller serialises calls (parallel_for does).
  void update(std::size_t done, std::size_t total);
  /// Ends the bar's line.
  void finish();
  /// Whether stderr is a terminal (and TERM is not "dumb").
  static bool stderr_is_terminal();

 private:
  std::ostream& err_;
  std::string what_;
  bool interactive_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool drawn_ = false;
};

}  // namespace aerobat::cli
