#pragma once
/// A run's record as CSV: a header row of channel names, one row per sample,
/// numbers in shortest round-trip form (so the file reads back bit-identical).
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "engine/record.h"

namespace vt {

void WriteRecordCsv(std::ostream& out, const Record& record);
/// Any set of named columns of equal length.
void WriteColumnsCsv(std::ostream& out, const std::vector<std::string>& names,
                     const std::vector<std::span<const double>>& columns);

}  // namespace vt
