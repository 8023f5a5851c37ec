// The one CSV line splitter of the readers (flight logs, replays, the report's inputs, runs files).
#pragma once

#include <string>
#include <vector>

namespace aerobat::io {

/// Splits one CSV line into its cells (RFC 4180): commas separate cells, a cell in double quotes may
/// hold commas, and "" inside quotes is one quote. A trailing comma gives a last, empty cell. The line
/// must not hold its line end; an empty line gives no cells.
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace aerobat::io
