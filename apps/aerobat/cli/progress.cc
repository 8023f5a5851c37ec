#include "progress.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ostream>

namespace aerobat::cli {

Progress::Progress(std::ostream& err, std::string what, bool interactive)
    : err_(err), what_(std::move(what)), interactive_(interactive), start_(std::chrono::steady_clock::now()) {}

bool Progress::stderr_is_terminal() {
  const char* term = std::getenv("TERM");
  return isatty(STDERR_FILENO) == 1 && !(term && std::strcmp(term, "dumb") == 0);
}

void Progress::update(std::size_t done, std::size_t total) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed_s = std::chrono::duration<double>(now - start_).count();
  const double fraction = total ? static_cast<double>(done) / static_cast<double>(total) : 1.0;
  const double eta_s = done ? elapsed_s * (1.0 - fraction) / fraction : 0.0;
  char line[256];
  if (interactive_) {
    // Redraw at most every 0.1 s, and always at the end.
    if (drawn_ && done < total && std::chrono::duration<double>(now - last_draw_).count() < 0.1) return;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(kWidth - filled), '.');
    std::snprintf(line, sizeof line, "\r%s [%s] %zu/%zu %3.0f%%  %.1f s, eta %.0f s ", what_.c_str(), bar.c_str(),
                  done, total, 100 * fraction, elapsed_s, eta_s);
    err_ << line << std::flush;
    drawn_ = true;
    last_draw_ = now;
    return;
  }
  const int decile = static_cast<int>(fraction * 10.0 + 1e-12);
  if (decile == last_decile_) return;
  last_decile_ = decile;
  std::snprintf(line, sizeof line, "%s: %zu/%zu runs (%.0f%%) after %.1f s\n", what_.c_str(), done, total,
                100 * fraction, elapsed_s);
  err_ << line << std::flush;
}

void Progress::finish() {
  if (interactive_ && drawn_) err_ << "\n" << std::flush;
}

}  // namespace aerobat::cli
