#include "server/codec/csv_export.h"

#include <charconv>

namespace vt {
namespace {

/// -1.5, +2e-3: digits, sign, point and exponent only, the whole text one number.
bool IsPlainNumber(std::string_view text) {
  if (text.find_first_not_of("0123456789+-.eE") != std::string_view::npos) return false;
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), value);
  return res.ec == std::errc() && res.ptr == text.data() + text.size();
}

}  // namespace

std::string CsvTextCell(std::string_view text) {
  const bool formula = !text.empty() && std::string_view("=+-@\t\r").find(text.front()) != std::string_view::npos &&
                       !IsPlainNumber(text);
  if (!formula && text.find_first_of("\",\r\n") == std::string_view::npos) return std::string(text);
  std::string out = formula ? "\"'" : "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + '"';
}

void WriteColumnsCsv(std::ostream& out, const std::vector<std::string>& names,
                     const std::vector<std::span<const double>>& columns) {
  for (size_t c = 0; c < names.size(); ++c) out << (c ? "," : "") << CsvTextCell(names[c]);
  out << "\n";
  const size_t rows = columns.empty() ? 0 : columns.front().size();
  char buf[32];
  std::string line;
  for (size_t r = 0; r < rows; ++r) {
    line.clear();
    for (size_t c = 0; c < columns.size(); ++c) {
      if (c) line += ',';
      auto res = std::to_chars(buf, buf + sizeof buf, columns[c][r]);
      line.append(buf, res.ptr);
    }
    line += '\n';
    out << line;
  }
}

void WriteRecordCsv(std::ostream& out, const Record& record) {
  std::vector<std::string> names;
  std::vector<std::span<const double>> columns;
  for (int c = 0; c < kChannelCount; ++c) {
    names.emplace_back(ChannelNames()[c]);
    columns.push_back(record[static_cast<Channel>(c)]);
  }
  WriteColumnsCsv(out, names, columns);
}

}  // namespace vt
