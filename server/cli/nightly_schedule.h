#pragma once
/// When the nightly tuning job runs: once a day at a local time of day, in the
/// process's time zone (TZ). Pure computation, no clock and no I/O, so the
/// rules are testable: a slot that was missed while the server (or the
/// scheduler) was down runs once when it comes back, never once per missed day.
#include <ctime>
#include <optional>
#include <string>

namespace vt {

struct TimeOfDay {
  int hour{2};
  int minute{0};
};

/// "HH:MM" (24 h); throws ConfigError(field) otherwise.
TimeOfDay ParseTimeOfDay(const std::string& text, const std::string& field);

/// The latest instant <= now whose local time is `at` (today's slot or yesterday's).
/// On a day where `at` does not exist (DST gap) the slot is the first valid
/// instant after it, as mktime normalises it.
std::time_t MostRecentSlot(std::time_t now, TimeOfDay at);
/// The first instant > now whose local time is `at`.
std::time_t NextSlot(std::time_t now, TimeOfDay at);

struct ScheduleDecision {
  bool run_now{false};      ///< a slot has passed since the last run
  std::time_t wake_at{0};   ///< when to look again if not running now
};

/// A run is due when a slot has passed since `last_run`, when the latest job with
/// the nightly label was submitted, or, while there is none, since `since`, when
/// the scheduler started: a fresh install runs at its first slot (not at install
/// time), and slots missed while down run once.
ScheduleDecision DecideNightly(std::time_t now, TimeOfDay at, std::optional<std::time_t> last_run, std::time_t since);

}  // namespace vt
