// A writer killed with SIGKILL at random moments never leaves a half-written
// run behind, and loses nothing it had committed.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <set>
#include <thread>

#include "test_support.h"

namespace {

using vt_test::TempDir;

constexpr size_t kChannels = 6;
constexpr size_t kSamples = 4000;

void Report(int fd, char op, int64_t id) {
  char line[32];
  const int n = std::snprintf(line, sizeof line, "%c %lld\n", op, static_cast<long long>(id));
  if (write(fd, line, static_cast<size_t>(n)) != n) _exit(3);
}

// The child: inserts runs and deletes the oldest now and then, reporting each
// committed change on the pipe. It never returns; SIGKILL ends it.
[[noreturn]] void WriterLoop(const std::string& path, int fd, uint64_t first_seed) {
  try {
    db::Database database(path);
    std::vector<int64_t> live;
    for (uint64_t seed = first_seed;; ++seed) {
      auto s = vt_test::MakeSyntheticRun(seed, kChannels, kSamples);
      const int64_t id = database.InsertRun(s.run);
      Report(fd, 'I', id);
      live.push_back(id);
      if (seed % 3 == 0) {
        Report(fd, 'D', live.front());  // about to delete: may or may not commit
        database.DeleteRun(live.front());
        Report(fd, 'd', live.front());
        live.erase(live.begin());
      }
    }
  } catch (...) {
    _exit(2);
  }
}

struct Reported {
  std::set<int64_t> committed;      // inserted and not deleted
  std::set<int64_t> maybe_deleted;  // a delete was under way at the kill
};

void ReadReports(int fd, Reported* r) {
  std::string text;
  char buf[4096];
  for (ssize_t n; (n = read(fd, buf, sizeof buf)) > 0;) text.append(buf, static_cast<size_t>(n));
  size_t pos = 0;
  while (pos < text.size()) {
    const size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;  // a torn last line cannot happen (one write per line), but be safe
    const char op = text[pos];
    const int64_t id = std::stoll(text.substr(pos + 2, end - pos - 2));
    if (op == 'I') r->committed.insert(id);
    if (op == 'D') r->maybe_deleted.insert(id);
    if (op == 'd') {
      r->committed.erase(id);
      r->maybe_deleted.erase(id);
    }
    pos = end + 1;
  }
}

TEST(Atomicity, SigkilledWriterLeavesOnlyWholeRunsAndKeepsEveryCommit) {
  TempDir dir;
  const std::string path = dir.File("kill.db");
  { db::Database create(path); }
  std::mt19937 rng(20261214);
  std::uniform_int_distribution<int> delay_ms(5, 80);
  Reported reported;
  size_t runs_seen_total = 0;
  for (int round = 0; round < 20; ++round) {
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      close(fds[0]);
      WriterLoop(path, fds[1], static_cast<uint64_t>(round) * 1'000'000 + 1);
    }
    close(fds[1]);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(rng)));
    ASSERT_EQ(kill(pid, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the writer stopped by itself, status " << status;
    ReadReports(fds[0], &reported);
    close(fds[0]);

    db::Database database(path);
    ASSERT_EQ(database.connection().QueryText("PRAGMA integrity_check"), "ok") << "round " << round;
    ASSERT_EQ(database.connection().QueryText("PRAGMA foreign_key_check"), "") << "round " << round;
    std::set<int64_t> present;
    for (db::RunQuery q; ;) {
      q.limit = 1000;
      const auto page = database.ListRuns(q);
      for (const auto& r : page.items) present.insert(r.id);
      if (page.next_cursor.empty()) break;
      q.cursor = page.next_cursor;
    }
    // Everything committed is there (a delete under way may have committed).
    for (int64_t id : reported.committed) {
      if (reported.maybe_deleted.count(id)) continue;
      ASSERT_TRUE(present.count(id)) << "lost run " << id << " round " << round;
    }
    // At most the one insert under way at the kill committed without its report.
    size_t unreported = 0;
    for (int64_t id : present) unreported += !reported.committed.count(id);
    ASSERT_LE(unreported, 1u) << "round " << round;
    // Every run present is whole: its row and every sample of every channel.
    for (int64_t id : present) {
      const auto row = database.GetRun(id);
      ASSERT_TRUE(row);
      ASSERT_EQ(row->channels, static_cast<int64_t>(kChannels));
      ASSERT_EQ(row->samples, static_cast<int64_t>(kSamples));
      const auto series = database.GetSeries(id);
      ASSERT_TRUE(series);
      ASSERT_EQ(series->names.size(), kChannels) << "run " << id;
      const uint64_t seed = std::stoull(row->label);
      for (size_t c = 1; c < kChannels; ++c) {
        ASSERT_EQ(series->channels[c].size(), kSamples);
        for (size_t i = 0; i < kSamples; ++i) {
          ASSERT_EQ(series->channels[c][i], vt_test::SyntheticValue(seed, c, i)) << "run " << id;
        }
      }
    }
    // What the next round's reports are checked against: the file as it is now.
    reported.committed = present;
    reported.maybe_deleted.clear();
    runs_seen_total += present.size();
  }
  EXPECT_GT(runs_seen_total, 20u) << "the writer hardly wrote: the kills tested nothing";
}

}  // namespace
