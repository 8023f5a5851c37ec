// Subcommands of the aerobat CLI (private to src/cli).
#pragma once

#include <CLI/CLI.hpp>

#include <iosfwd>
#include <string>

namespace aerobat::cli {

/// Options shared by the commands that run the lifting line.
struct LiftingLineArgs {
  std::string planform;
  std::string alpha = "0:90:1";
  std::string solver = "newton";
  std::string section_law;  ///< "" = the planform's
  int stations = 0;         ///< 0 = the planform's
  int fourier_terms = 0;    ///< 0 = the planform's
  std::string output;       ///< "" = default for the command
  bool strict = false;
};

struct SweepArgs : LiftingLineArgs {
  std::string plate = "all";
  bool per_station = false;
};

struct FitArgs : LiftingLineArgs {};

void add_sweep_command(CLI::App& app, SweepArgs& args);
void add_fit_command(CLI::App& app, FitArgs& args);
int run_sweep(const SweepArgs& args, std::ostream& out, std::ostream& err);
int run_fit(const FitArgs& args, std::ostream& out, std::ostream& err);

}  // namespace aerobat::cli
