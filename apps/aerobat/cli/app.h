// The aerobat command line: `aerobat <subcommand> ...`. main() only forwards here, so the whole CLI,
// parsing included, can be tested from strings.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace aerobat::cli {

/// Runs one command line (args exclude the program name). Results go to `out`, diagnostics to `err`.
/// @return the process exit code: 0 on success, 1 for bad input or an unconverged result that the
///         user asked to be strict about (--strict), 2 for a usage error, 3 for an internal error.
int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// main()'s entry: forwards to the above with std::cout / std::cerr.
int run(int argc, char** argv);

}  // namespace aerobat::cli
