#include "server/cli/nightly_schedule.h"

#include <cstdio>

#include "engine/config_error.h"

namespace vt {
namespace {

/// The instant of local time `at` on the calendar day of `day` shifted by `days`.
std::time_t SlotOnDay(std::time_t day, TimeOfDay at, int days) {
  std::tm tm{};
  localtime_r(&day, &tm);
  tm.tm_mday += days;
  tm.tm_hour = at.hour;
  tm.tm_min = at.minute;
  tm.tm_sec = 0;
  tm.tm_isdst = -1;  // let mktime decide DST for that day
  return std::mktime(&tm);
}

}  // namespace

TimeOfDay ParseTimeOfDay(const std::string& text, const std::string& field) {
  int h = -1, m = -1;
  char extra = 0;
  if (text.size() != 5 || std::sscanf(text.c_str(), "%2d:%2d%c", &h, &m, &extra) != 2 || h < 0 || h > 23 || m < 0 ||
      m > 59) {
    throw ConfigError(field, "expected a time of day HH:MM (00:00 to 23:59), got '" + text + "'");
  }
  return {h, m};
}

std::time_t MostRecentSlot(std::time_t now, TimeOfDay at) {
  const std::time_t today = SlotOnDay(now, at, 0);
  return today <= now ? today : SlotOnDay(now, at, -1);
}

std::time_t NextSlot(std::time_t now, TimeOfDay at) {
  const std::time_t today = SlotOnDay(now, at, 0);
  return today > now ? today : SlotOnDay(now, at, 1);
}

ScheduleDecision DecideNightly(std::time_t now, TimeOfDay at, std::optional<std::time_t> last_run, std::time_t since) {
  const std::time_t slot = MostRecentSlot(now, at);
  ScheduleDecision d;
  d.run_now = last_run.value_or(since) < slot;
  d.wake_at = NextSlot(now, at);
  return d;
}

}  // namespace vt
