#include "sessions/csv_table.h"

#include <QFile>
#include <QSaveFile>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace eiha::sessions {

std::optional<size_t> CsvTable::column(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  return std::nullopt;
}

size_t CsvTable::requireColumn(const std::string& name, const std::string& file) const {
  if (auto index = column(name)) return *index;
  throw std::runtime_error(file + ": line 1: no column '" + name + "' in the header");
}

CsvTable CsvTable::read(const std::string& path) {
  QFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::ReadOnly))
    throw std::runtime_error("cannot read " + path + ": " + file.errorString().toStdString());
  const QByteArray bytes = file.readAll();
  if (bytes.contains('\0')) throw std::runtime_error(path + " is not a CSV text file (it contains binary data)");
  std::string text = bytes.toStdString();
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // UTF-8 byte order mark

  CsvTable table;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false, fieldStarted = false;
  int line = 1, recordLine = 1;
  auto endRecord = [&] {
    record.push_back(field);
    field.clear();
    fieldStarted = false;
    const bool blank = record.size() == 1 && record[0].empty();
    if (!blank) {
      if (table.header.empty()) {
        table.header = record;
      } else {
        if (record.size() != table.header.size())
          throw std::runtime_error(path + ": line " + std::to_string(recordLine) + ": " +
                                   std::to_string(record.size()) + " fields, the header has " +
                                   std::to_string(table.header.size()));
        table.rows.push_back(record);
        table.rowLines.push_back(recordLine);
      }
    }
    record.clear();
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '"' && !fieldStarted) {
      quoted = true;
      fieldStarted = true;
    } else if (c == ',') {
      record.push_back(field);
      field.clear();
      fieldStarted = false;
    } else if (c == '\r') {
      continue;
    } else if (c == '\n') {
      endRecord();
      ++line;
      recordLine = line;
    } else {
      field += c;
      fieldStarted = true;
    }
  }
  if (quoted) throw std::runtime_error(path + ": line " + std::to_string(recordLine) + ": unterminated quoted field");
  if (!field.empty() || !record.empty()) endRecord();
  if (table.header.empty()) throw std::runtime_error(path + " is empty (no CSV header)");
  return table;
}

std::string CsvTable::quote(const std::string& field) {
  if (field.find_first_of(",\"\n\r") == std::string::npos) return field;
  std::string out = "\"";
  for (char c : field) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string CsvTable::number(double value) {
  if (std::isnan(value)) return "nan";
  char buffer[64];
  auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, end);
}

double CsvTable::parseNumber(const std::string& text, const std::string& file, int line, const std::string& column) {
  if (text == "nan" || text == "NaN") return std::nan("");
  double value = 0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty())
    throw std::runtime_error(file + ": line " + std::to_string(line) + ": column " + column + ": '" + text +
                             "' is not a number");
  return value;
}

int64_t CsvTable::parseInteger(const std::string& text, const std::string& file, int line, const std::string& column) {
  int64_t value = 0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty())
    throw std::runtime_error(file + ": line " + std::to_string(line) + ": column " + column + ": '" + text +
                             "' is not an integer");
  return value;
}

void CsvTable::write(const std::string& path) const {
  QSaveFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::WriteOnly))
    throw std::runtime_error("cannot write " + path + ": " + file.errorString().toStdString());
  auto writeRecord = [&](const std::vector<std::string>& record) {
    std::string line;
    for (size_t i = 0; i < record.size(); ++i) line += (i ? "," : "") + quote(record[i]);
    line += "\n";
    file.write(line.data(), static_cast<qint64>(line.size()));
  };
  writeRecord(header);
  for (const auto& row : rows) writeRecord(row);
  if (!file.commit()) throw std::runtime_error("cannot write " + path + ": " + file.errorString().toStdString());
}

}  // namespace eiha::sessions
