#pragma once
/// A run's record as CSV: a header row of channel names, one row per sample,
/// numbers in shortest round-trip form (so the file reads back bit-identical).
/// Text cells (the header's names) go through CsvTextCell.
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/record.h"

namespace vt {

/// One text cell: quoted when it holds a quote, comma, CR or LF (RFC 4180), and
/// one a spreadsheet would run as a formula (first byte =, +, -, @, tab or CR,
/// unless the whole text is a plain decimal number) gets a leading single quote
/// inside the quotes (OWASP's CSV-injection rule).
std::string CsvTextCell(std::string_view text);

void WriteRecordCsv(std::ostream& out, const Record& record);
/// Any set of named columns of equal length.
void WriteColumnsCsv(std::ostream& out, const std::vector<std::string>& names,
                     const std::vector<std::span<const double>>& columns);

}  // namespace vt
