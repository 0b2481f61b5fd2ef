#pragma once
/// Keyset cursors: "<sort>~<key>~<id>" where key is the sort column's value of
/// the last row returned (shortest round-trip text for doubles). The sort is
/// part of the cursor so a cursor cannot be replayed against another order.
#include <cstdint>
#include <string>

namespace db {

struct Cursor {
  std::string sort;
  double key{0.0};
  int64_t id{0};
};

std::string EncodeCursor(const std::string& sort, double key, int64_t id);
/// FieldError("cursor") when malformed or made for another sort.
Cursor DecodeCursor(const std::string& text, const std::string& expected_sort);

}  // namespace db
