#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace eiha::sessions {

/// A CSV file as a header and rows of text fields (RFC 4180: comma separated,
/// fields with commas, quotes or newlines in double quotes, "" for a quote).
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> rowLines;  ///< 1-based line number of each row in the file

  /// Index of the column called `name`, or nullopt.
  std::optional<size_t> column(const std::string& name) const;
  /// Index of `name`; throws std::runtime_error "FILE: no column 'name'".
  size_t requireColumn(const std::string& name, const std::string& file) const;

  /// Reads a CSV file; throws std::runtime_error naming the file and the line
  /// (unterminated quote, a row with a different number of fields, binary data).
  static CsvTable read(const std::string& path);
  /// Writes atomically (temporary file, then rename); throws std::runtime_error naming the file.
  void write(const std::string& path) const;

  /// One field quoted as needed.
  static std::string quote(const std::string& field);
  /// A number in the shortest text that reads back to the same double ("nan" for NaN).
  static std::string number(double value);
  /// Parses a number field; throws std::runtime_error "FILE:LINE: column C: 'text' is not a number".
  static double parseNumber(const std::string& text, const std::string& file, int line, const std::string& column);
  static int64_t parseInteger(const std::string& text, const std::string& file, int line, const std::string& column);
};

}  // namespace eiha::sessions
