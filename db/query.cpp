#include "query.h"

#include <charconv>
#include <cstdio>
#include <ctime>

#include "errors.h"

namespace db {
namespace {

int ParseLimit(const std::string& text) {
  int v = 0;
  auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || v < 1 || v > kMaxPageSize) {
    throw FieldError("limit", "must be an integer in [1, " + std::to_string(kMaxPageSize) + "], got '" + text + "'");
  }
  return v;
}

bool ParseDigits(const std::string& s, size_t pos, size_t n, int* out) {
  if (pos + n > s.size()) return false;
  int v = 0;
  for (size_t i = pos; i < pos + n; ++i) {
    if (s[i] < '0' || s[i] > '9') return false;
    v = v * 10 + (s[i] - '0');
  }
  *out = v;
  return true;
}

// Days since 1970-01-01 of a proleptic Gregorian date (Howard Hinnant's algorithm).
int64_t DaysFromCivil(int64_t y, unsigned m, unsigned d) {
  y -= m <= 2;
  const int64_t era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<int64_t>(doe) - 719468;
}

}  // namespace

int64_t ParseTimeMs(const std::string& text, const std::string& field) {
  const auto bad = [&] {
    return FieldError(field, "expected an ISO 8601 UTC time like 2026-12-14T19:00:00Z or Unix milliseconds, got '" +
                                 text + "'");
  };
  int64_t ms = 0;
  auto r = std::from_chars(text.data(), text.data() + text.size(), ms);
  if (!text.empty() && r.ec == std::errc() && r.ptr == text.data() + text.size()) return ms;

  int y, mo, d, h = 0, mi = 0, s = 0, frac = 0;
  if (!ParseDigits(text, 0, 4, &y) || text.size() < 10 || text[4] != '-' || !ParseDigits(text, 5, 2, &mo) ||
      text[7] != '-' || !ParseDigits(text, 8, 2, &d)) {
    throw bad();
  }
  size_t pos = 10;
  int offset_min = 0;
  if (pos < text.size()) {
    if ((text[pos] != 'T' && text[pos] != ' ') || !ParseDigits(text, pos + 1, 2, &h) || text.size() < pos + 9 ||
        text[pos + 3] != ':' || !ParseDigits(text, pos + 4, 2, &mi) || text[pos + 6] != ':' ||
        !ParseDigits(text, pos + 7, 2, &s)) {
      throw bad();
    }
    pos += 9;
    if (pos < text.size() && text[pos] == '.') {
      ++pos;
      int digits = 0;
      while (pos < text.size() && text[pos] >= '0' && text[pos] <= '9') {
        if (digits < 3) frac = frac * 10 + (text[pos] - '0');
        ++digits;
        ++pos;
      }
      if (digits == 0) throw bad();
      for (int i = digits; i < 3; ++i) frac *= 10;
    }
    if (pos == text.size()) throw bad();  // a time needs its zone: Z or an offset
    if (text[pos] == 'Z' && pos + 1 == text.size()) {
      pos = text.size();
    } else if ((text[pos] == '+' || text[pos] == '-') && text.size() == pos + 6 && text[pos + 3] == ':') {
      int oh, om;
      if (!ParseDigits(text, pos + 1, 2, &oh) || !ParseDigits(text, pos + 4, 2, &om)) throw bad();
      offset_min = (text[pos] == '+' ? 1 : -1) * (oh * 60 + om);
    } else {
      throw bad();
    }
  }
  if (mo < 1 || mo > 12 || d < 1 || d > 31 || h > 23 || mi > 59 || s > 60) throw bad();
  const int64_t days = DaysFromCivil(y, static_cast<unsigned>(mo), static_cast<unsigned>(d));
  return ((days * 24 + h) * 60 + mi - offset_min) * 60'000 + s * 1000 + frac;
}

std::string FormatTimeMs(int64_t ms) {
  const std::time_t secs = static_cast<std::time_t>(ms >= 0 ? ms / 1000 : (ms - 999) / 1000);
  const int millis = static_cast<int>(ms - static_cast<int64_t>(secs) * 1000);
  std::tm tm{};
  gmtime_r(&secs, &tm);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900, tm.tm_mon + 1,
                tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, millis);
  return buf;
}

RunQuery RunQuery::FromParams(const std::map<std::string, std::string>& params) {
  RunQuery q;
  for (const auto& [key, value] : params) {
    if (key == "scenario") q.filter.scenario = value;
    else if (key == "controller") q.filter.controller = value;
    else if (key == "tag") q.filter.tag = value;
    else if (key == "label") q.filter.label = value;
    else if (key == "status") q.filter.status = value;
    else if (key == "created_after" || key == "created_from") q.filter.created_from_ms = ParseTimeMs(value, key);
    else if (key == "created_before" || key == "created_to") q.filter.created_to_ms = ParseTimeMs(value, key);
    else if (key == "sort") q.sort = value;
    else if (key == "limit") q.limit = ParseLimit(value);
    else if (key == "cursor") q.cursor = value;
    else {
      throw FieldError(key, "is not a run filter (use scenario, controller, tag, label, status, created_after, "
                            "created_before, sort, limit, cursor)");
    }
  }
  return q;
}

JobQuery JobQuery::FromParams(const std::map<std::string, std::string>& params) {
  JobQuery q;
  for (const auto& [key, value] : params) {
    if (key == "label") {
      q.label = value;
    } else if (key == "status") {
      q.status = JobStatusFromString(value);
      if (!q.status) {
        throw FieldError("status", "must be queued, running, done, failed, cancelled or interrupted, got '" + value +
                                       "'");
      }
    } else if (key == "limit") {
      q.limit = ParseLimit(value);
    } else if (key == "cursor") {
      q.cursor = value;
    } else {
      throw FieldError(key, "is not a tuning job filter (use label, status, limit, cursor)");
    }
  }
  return q;
}

}  // namespace db
