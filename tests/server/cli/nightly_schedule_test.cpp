#include <gtest/gtest.h>

#include <cstdlib>
#include <ctime>

#include "engine/config_error.h"
#include "server/cli/nightly_schedule.h"

namespace vt {
namespace {

/// Runs the test body in a time zone and restores the previous one.
class InZone {
 public:
  explicit InZone(const char* tz) {
    const char* old = std::getenv("TZ");
    had_ = old != nullptr;
    if (had_) old_ = old;
    setenv("TZ", tz, 1);
    tzset();
  }
  ~InZone() {
    if (had_) setenv("TZ", old_.c_str(), 1);
    else unsetenv("TZ");
    tzset();
  }

 private:
  bool had_{false};
  std::string old_;
};

std::time_t Local(int y, int mon, int d, int h, int m) {
  std::tm tm{};
  tm.tm_year = y - 1900;
  tm.tm_mon = mon - 1;
  tm.tm_mday = d;
  tm.tm_hour = h;
  tm.tm_min = m;
  tm.tm_isdst = -1;
  return std::mktime(&tm);
}

constexpr TimeOfDay k0200{2, 0};

TEST(NightlySchedule, ParsesTimeOfDayAndRejectsOthers) {
  EXPECT_EQ(ParseTimeOfDay("02:30", "NIGHTLY_AT").minute, 30);
  for (const char* bad : {"2:30", "24:00", "12:60", "ab:cd", "02:00x", ""}) {
    EXPECT_THROW(ParseTimeOfDay(bad, "NIGHTLY_AT"), ConfigError) << bad;
  }
}

TEST(NightlySchedule, NextSlotIsTodayBeforeTheTimeAndTomorrowAfter) {
  InZone zone("UTC");
  EXPECT_EQ(NextSlot(Local(2026, 3, 10, 1, 0), k0200), Local(2026, 3, 10, 2, 0));
  EXPECT_EQ(NextSlot(Local(2026, 3, 10, 2, 0), k0200), Local(2026, 3, 11, 2, 0));
  EXPECT_EQ(NextSlot(Local(2026, 3, 10, 23, 0), k0200), Local(2026, 3, 11, 2, 0));
}

TEST(NightlySchedule, FollowsTheConfiguredTimeZone) {
  InZone zone("Asia/Tokyo");  // UTC+9, no DST
  const std::time_t next = NextSlot(Local(2026, 6, 1, 12, 0), k0200);
  std::tm utc{};
  gmtime_r(&next, &utc);
  EXPECT_EQ(utc.tm_hour, 17);  // 02:00 in Tokyo is 17:00 UTC the day before
  EXPECT_EQ(utc.tm_mday, 1);
}

TEST(NightlySchedule, KeepsLocalTimeAcrossDaylightSavingChanges) {
  InZone zone("Europe/Berlin");
  // The night of 28-29 March 2026 has 23 hours in Berlin; 03:00 still comes at 03:00 local.
  const std::time_t before = Local(2026, 3, 28, 12, 0);
  const std::time_t next = NextSlot(before, TimeOfDay{3, 0});
  std::tm local{};
  localtime_r(&next, &local);
  EXPECT_EQ(local.tm_hour, 3);
  EXPECT_EQ(local.tm_mday, 29);
  EXPECT_EQ(next - before, 14 * 3600);  // 15 wall-clock hours minus the lost hour
}

TEST(NightlySchedule, DoesNotRunBeforeTheFirstSlot) {
  InZone zone("UTC");
  const std::time_t started = Local(2026, 3, 10, 12, 0);
  const ScheduleDecision d = DecideNightly(started, k0200, std::nullopt, started);
  EXPECT_FALSE(d.run_now);
  EXPECT_EQ(d.wake_at, Local(2026, 3, 11, 2, 0));
}

TEST(NightlySchedule, AFreshInstallRunsAtItsFirstSlot) {
  InZone zone("UTC");
  const std::time_t started = Local(2026, 3, 10, 12, 0);  // no job with the label yet
  EXPECT_FALSE(DecideNightly(Local(2026, 3, 11, 1, 59), k0200, std::nullopt, started).run_now);
  EXPECT_TRUE(DecideNightly(Local(2026, 3, 11, 2, 0), k0200, std::nullopt, started).run_now);
}

TEST(NightlySchedule, RunsWhenTheSlotHasPassedSinceTheLastRun) {
  InZone zone("UTC");
  const ScheduleDecision d = DecideNightly(Local(2026, 3, 11, 2, 0), k0200, Local(2026, 3, 10, 2, 0), Local(2026, 3, 1, 0, 0));
  EXPECT_TRUE(d.run_now);
}

TEST(NightlySchedule, DoesNotRunTwiceForTheSameSlot) {
  InZone zone("UTC");
  const ScheduleDecision d = DecideNightly(Local(2026, 3, 11, 2, 5), k0200, Local(2026, 3, 11, 2, 0), Local(2026, 3, 1, 0, 0));
  EXPECT_FALSE(d.run_now);
  EXPECT_EQ(d.wake_at, Local(2026, 3, 12, 2, 0));
}

TEST(NightlySchedule, SlotsMissedWhileDownRunOnceNotOncePerDay) {
  InZone zone("UTC");
  // Down from the 10th to the 14th: four slots passed, one run is due...
  std::time_t now = Local(2026, 3, 14, 9, 0);
  std::optional<std::time_t> last = Local(2026, 3, 10, 2, 0);
  int runs = 0;
  for (int poll = 0; poll < 5; ++poll) {
    const ScheduleDecision d = DecideNightly(now, k0200, last, Local(2026, 3, 1, 0, 0));
    if (d.run_now) {
      ++runs;
      last = now;  // the job is submitted now
    }
    now += 60;
  }
  EXPECT_EQ(runs, 1);
  // ...and the next one at the next slot.
  EXPECT_EQ(DecideNightly(now, k0200, last, Local(2026, 3, 1, 0, 0)).wake_at, Local(2026, 3, 15, 2, 0));
}

}  // namespace
}  // namespace vt
