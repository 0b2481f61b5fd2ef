#include "integrity.h"

#include <sqlite3.h>

#include "errors.h"
#include "sqlite.h"

namespace db {

bool IsCorruption(int sqlite_code) {
  const int primary = sqlite_code & 0xff;
  return primary == SQLITE_CORRUPT || primary == SQLITE_NOTADB;
}

std::vector<std::string> CheckIntegrity(Connection& conn, bool thorough) {
  std::vector<std::string> problems;
  try {
    Query q = conn.Prepare(thorough ? "PRAGMA integrity_check(100)" : "PRAGMA quick_check(100)");
    while (q->Step()) {
      std::string line = q->Text(0);
      if (line != "ok") problems.push_back(std::move(line));
    }
  } catch (const Error& e) {
    if (!IsCorruption(e.code())) throw;
    problems.push_back(e.what());
  }
  return problems;
}

}  // namespace db
