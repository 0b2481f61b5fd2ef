#include "run_text.h"

#include <atomic>
#include <vector>

namespace db {
namespace {

std::atomic<RunTextFormat> g_format{nullptr};

}  // namespace

void InstallRunTextFormat(RunTextFormat format) { g_format.store(format); }

RunTextFormat InstalledRunTextFormat() { return g_format.load(); }

void StoreRunTexts(Connection& c, int64_t id) {
  const RunTextFormat format = InstalledRunTextFormat();
  if (!format) return;
  const std::optional<RunRow> row = ReadRunRow(c, id);
  if (!row) return;
  auto q = c.Prepare("UPDATE runs SET api_item_json = ?, api_detail_json = ? WHERE id = ?");
  q->Bind(1, format(*row, false));
  q->Bind(2, format(*row, true));
  q->Bind(3, id);
  q->Run();
}

int64_t FillMissingRunTexts(Connection& c) {
  if (!InstalledRunTextFormat()) return 0;
  std::vector<int64_t> ids;
  {
    auto q = c.Prepare("SELECT id FROM runs WHERE api_item_json = '' OR api_detail_json = '' ORDER BY id");
    while (q->Step()) ids.push_back(q->Int(0));
  }
  for (int64_t id : ids) StoreRunTexts(c, id);
  return static_cast<int64_t>(ids.size());
}

}  // namespace db
