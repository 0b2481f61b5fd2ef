// Stored scenarios (the `scenarios` table of schema version 4).
#include "scenario_rows.h"

#include <sqlite3.h>

#include "database.h"

namespace db {
namespace {

ScenarioRow ReadRow(const Statement& s) {
  return {s.Text(0), s.Text(1), s.Int(2), s.Int(3)};
}

}  // namespace

bool InsertScenario(Connection& c, const std::string& name, const std::string& spec_json) {
  const int64_t now = NowMs();
  auto q = c.Prepare(
      "INSERT INTO scenarios (name, spec_json, created_at, updated_at) VALUES (?, ?, ?, ?) "
      "ON CONFLICT (name) DO NOTHING");
  q->Bind(1, name);
  q->Bind(2, spec_json);
  q->Bind(3, now);
  q->Bind(4, now);
  q->Run();
  return c.Changes() > 0;
}

std::optional<ScenarioRow> GetScenario(Connection& c, const std::string& name) {
  auto q = c.Prepare("SELECT name, spec_json, created_at, updated_at FROM scenarios WHERE name = ?");
  q->Bind(1, name);
  if (!q->Step()) return std::nullopt;
  return ReadRow(*q);
}

std::vector<ScenarioRow> ListScenarios(Connection& c) {
  auto q = c.Prepare("SELECT name, spec_json, created_at, updated_at FROM scenarios ORDER BY name");
  std::vector<ScenarioRow> out;
  while (q->Step()) out.push_back(ReadRow(*q));
  return out;
}

bool UpdateScenario(Connection& c, const std::string& name, const std::string& spec_json) {
  auto q = c.Prepare("UPDATE scenarios SET spec_json = ?, updated_at = ? WHERE name = ?");
  q->Bind(1, spec_json);
  q->Bind(2, NowMs());
  q->Bind(3, name);
  q->Run();
  return c.Changes() > 0;
}

bool DeleteScenario(Connection& c, const std::string& name) {
  auto q = c.Prepare("DELETE FROM scenarios WHERE name = ?");
  q->Bind(1, name);
  q->Run();
  return c.Changes() > 0;
}

}  // namespace db
