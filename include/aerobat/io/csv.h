// CSV shared by the readers and writers: the line splitter (flight logs, runs files, everything below), a
// small table with named columns (the comparison's metrics and logs, read back by the report), and the
// writers' row and header lines.
#pragma once

#include <string>
#include <vector>

namespace aerobat::io {

/// Splits one CSV line into its cells (RFC 4180): commas separate cells, a cell in double quotes may
/// hold commas, and "" inside quotes is one quote. A trailing comma gives a last, empty cell. The line
/// must not hold its line end; an empty line gives no cells.
std::vector<std::string> split_csv_line(const std::string& line);

/// A decimal number written as the writers print it and a person types it: optional sign, digits with
/// an optional point, optional exponent; or nan / inf / infinity (any case, optional sign) when
/// `allow_non_finite`. Nothing else: no hexadecimal ("0x10" is not 16), no leading or trailing space,
/// no empty text. Values beyond the double range (1e999) are rejected, not turned into infinity.
/// @return false for any other text (the caller names file, line and field in its InputError)
bool parse_decimal(const std::string& text, double& value, bool allow_non_finite = true);

/// A whole CSV file: lines starting with '#' and empty lines skipped, the first other line the header,
/// every row checked to have the header's cell count. The one CSV reader of the report and the campaigns:
/// every error names the file, the line, the column and the offending text.
class CsvFile {
 public:
  /// Reads the file `path`.
  /// @throws InputError naming the file (and line) if it cannot be read, has no header, or a row has
  ///         the wrong number of cells (a short row names its first missing column).
  explicit CsvFile(std::string path);
  /// Reads `text` as if it were the file `source` (for messages).
  static CsvFile parse(const std::string& text, std::string source);
  std::size_t size() const { return rows_.size(); }
  const std::vector<std::string>& columns() const { return columns_; }
  /// The index of a column. @throws InputError naming the file, the header's line and the column, with
  ///         `problem` as the message ("missing column" unless the caller says more).
  std::size_t column(const std::string& name, const std::string& problem = "missing column") const;
  const std::string& text(std::size_t row, std::size_t column) const { return rows_[row][column]; }
  /// The file's line of a row (1-based).
  int line(std::size_t row) const { return lines_[row]; }
  /// A cell as a number (nan and inf accepted, as the writers print them).
  /// @throws InputError naming the file, line, column and cell if it is not a number.
  double number(std::size_t row, std::size_t column) const;
  /// A cell as a finite number. @throws InputError naming the file, line, column and cell if it is not
  ///         a number, or is nan or inf.
  double finite(std::size_t row, std::size_t column) const;
  const std::string& path() const { return path_; }

 private:
  CsvFile() = default;
  void read(const std::string& text);
  std::string path_;
  int header_line_ = 0;
  std::vector<std::string> columns_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<int> lines_;
};

/// One CSV line of numbers with its line end: each value printed with %.<precision>g, comma-separated
/// (precision 15 is what every writer uses unless its format says otherwise).
std::string csv_row(const std::vector<double>& values, int precision = 15);
/// The same with a precision per cell. @throws InternalError unless precision.size() == values.size().
std::string csv_row(const std::vector<double>& values, const std::vector<int>& precision);

/// A CSV header line with its line end: the names comma-separated, as they are (names need no quotes).
std::string csv_header(const std::vector<std::string>& names);

}  // namespace aerobat::io
