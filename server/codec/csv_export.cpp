#include "server/codec/csv_export.h"

#include <charconv>

namespace vt {

void WriteColumnsCsv(std::ostream& out, const std::vector<std::string>& names,
                     const std::vector<std::span<const double>>& columns) {
  for (size_t c = 0; c < names.size(); ++c) out << (c ? "," : "") << names[c];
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
