#include "cursor.h"

#include <charconv>
#include <cmath>

#include "errors.h"

namespace db {

std::string EncodeCursor(const std::string& sort, double key, int64_t id) {
  char buf[64];
  auto end = std::to_chars(buf, buf + sizeof buf, key).ptr;
  return sort + "~" + std::string(buf, end) + "~" + std::to_string(id);
}

Cursor DecodeCursor(const std::string& text, const std::string& expected_sort) {
  const auto bad = [&](const std::string& why) { return FieldError("cursor", why + " (got '" + text + "')"); };
  const auto a = text.find('~');
  const auto b = a == std::string::npos ? a : text.find('~', a + 1);
  if (b == std::string::npos) throw bad("is not a cursor returned by this listing");
  Cursor c;
  c.sort = text.substr(0, a);
  if (c.sort != expected_sort) throw bad("was made for sort '" + c.sort + "', not '" + expected_sort + "'");
  const char* first = text.data() + a + 1;
  const char* last = text.data() + b;
  auto r1 = std::from_chars(first, last, c.key);
  if (r1.ec != std::errc() || r1.ptr != last || std::isnan(c.key)) throw bad("has a malformed key");
  // Times, ids and indexes are whole numbers a double holds exactly; only an
  // ITAE key may be +inf (the diverged runs' place at the end).
  const std::string column = c.sort.empty() || c.sort[0] != '-' ? c.sort : c.sort.substr(1);
  const bool whole = column == "created" || column == "id" || column == "index";
  constexpr double kExact = 9007199254740992.0;  // 2^53
  if (whole ? (std::trunc(c.key) != c.key || std::fabs(c.key) > kExact) : c.key == -HUGE_VAL) {
    throw bad("has a key out of range");
  }
  auto r2 = std::from_chars(text.data() + b + 1, text.data() + text.size(), c.id);
  if (r2.ec != std::errc() || r2.ptr != text.data() + text.size() || c.id < 0) throw bad("has a malformed id");
  return c;
}

}  // namespace db
