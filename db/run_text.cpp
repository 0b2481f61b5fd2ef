#include "run_text.h"

#include <vector>

namespace db {

void StoreRunTexts(Connection& c, int64_t id, RunTextFormat format) {
  if (!format) return;
  const std::optional<RunRow> row = ReadRunRow(c, id);
  if (!row) return;
  auto q = c.Prepare("UPDATE runs SET api_item_json = ?, api_detail_json = ? WHERE id = ?");
  q->Bind(1, format(*row, false));
  q->Bind(2, format(*row, true));
  q->Bind(3, id);
  q->Run();
}

int64_t FillMissingRunTexts(Connection& c, RunTextFormat format) {
  if (!format) return 0;
  std::vector<int64_t> ids;
  {
    auto q = c.Prepare("SELECT id FROM runs WHERE api_item_json = '' OR api_detail_json = '' ORDER BY id");
    while (q->Step()) ids.push_back(q->Int(0));
  }
  for (int64_t id : ids) StoreRunTexts(c, id, format);
  return static_cast<int64_t>(ids.size());
}

}  // namespace db
