#pragma once
/// Listing queries: filters, sort, cursor (keyset) pagination. A cursor is an
/// opaque string carrying the sort key and id of the last row returned, so a
/// page starts strictly after it: inserts between pages never make a row
/// appear twice or be skipped.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "job.h"

namespace db {

inline constexpr int kDefaultPageSize = 50;
inline constexpr int kMaxPageSize = 1000;

template <class T>
struct Page {
  std::vector<T> items;
  std::string next_cursor;  ///< empty on the last page
};

struct RunFilter {
  std::optional<std::string> scenario;
  std::optional<std::string> controller;
  std::optional<std::string> tag;            ///< runs having this tag
  std::optional<std::string> label;
  std::optional<std::string> status;
  std::optional<int64_t> created_from_ms;    ///< created_at >= this
  std::optional<int64_t> created_to_ms;      ///< created_at < this
};

/// Sort keys: "created", "itae_sum", "itae_x", "itae_y", "itae_psi", "id";
/// a leading '-' means descending. Ties are broken by id in the same direction.
struct RunQuery {
  RunFilter filter;
  std::string sort{"-created"};
  int limit{kDefaultPageSize};
  std::string cursor;

  /// From URL/CLI parameters: scenario, controller, tag, label, status,
  /// created_after / created_from, created_before / created_to (ISO 8601 UTC
  /// like 2026-12-14T19:00:00Z, or Unix ms), sort, limit, cursor.
  /// Any other key is a FieldError naming it; so are bad values.
  static RunQuery FromParams(const std::map<std::string, std::string>& params);
};

struct JobQuery {
  std::optional<std::string> label;
  std::optional<JobStatus> status;
  int limit{kDefaultPageSize};
  std::string cursor;  ///< newest first (by id descending)

  /// Keys: label, status, limit, cursor; anything else is a FieldError.
  static JobQuery FromParams(const std::map<std::string, std::string>& params);
};

struct ComparisonRow {
  int64_t id{0};
  int64_t created_at_ms{0};
  std::string label;
  std::string spec_json;
  std::vector<int64_t> run_ids;  ///< in the order given (deleted runs drop out)
};

/// Parses "2026-12-14T19:00:00Z" (also with .sss, or a +hh:mm offset) or a Unix
/// millisecond integer. FieldError(field) otherwise.
int64_t ParseTimeMs(const std::string& text, const std::string& field);
/// "2026-12-14T19:00:00.123Z".
std::string FormatTimeMs(int64_t ms);

}  // namespace db
