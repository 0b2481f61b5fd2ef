// The online backup of a large database while it is written: fills a file to
// --size-mb with runs, starts 8 writers inserting runs, takes db::Backup,
// stops the writers, restores the backup into a new file and checks it.
// Prints the backup's and the restore's time, the writers' throughput during
// the backup, and how many of the runs acknowledged before the backup began
// are in the restored file (all of them, or the backup is wrong).
// Usage: backup_bench [--size-mb N] [--dir DIR]   (default 1024 MB in /tmp)
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "db/backup.h"
#include "db/database.h"

namespace {

double Since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

/// A run of `channels` x `samples` doubles (8 bytes each) labelled with its seed.
struct BenchRun {
  std::vector<std::vector<double>> data;
  db::NewRun run;
  BenchRun(uint64_t seed, size_t channels, size_t samples) : data(channels, std::vector<double>(samples)) {
    for (size_t c = 0; c < channels; ++c) {
      for (size_t i = 0; i < samples; ++i) data[c][i] = static_cast<double>(seed) + 1e-3 * static_cast<double>(i + c);
      run.series.names.push_back(c == 0 ? std::string("t") : "c" + std::to_string(c));
      run.series.channels.emplace_back(data[c]);
    }
    run.label = std::to_string(seed);
    run.scenario = "paper-case1";
    run.controller = "pid";
    run.engine_version = "bench";
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  long size_mb = 1024;
  std::string dir = "/tmp";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--size-mb")) size_mb = std::stol(argv[i + 1]);
    if (!std::strcmp(argv[i], "--dir")) dir = argv[i + 1];
  }
  const std::string live = dir + "/backup-bench-live.db", out = dir + "/backup-bench.backup",
                    restored = dir + "/backup-bench-restored.db";
  for (const auto& f : {live, live + "-wal", live + "-shm", out, restored}) std::filesystem::remove(f);

  auto t = std::chrono::steady_clock::now();
  {
    db::Database database(live);
    const BenchRun big(0, 8, 16'000);  // 1 MB of series per run
    while (static_cast<long>(std::filesystem::file_size(live) >> 20) < size_mb) {
      db::Transaction tx(database.connection());
      for (int i = 0; i < 64; ++i) database.InsertRun(big.run);
      tx.Commit();
    }
  }
  std::printf("filled %s: %.0f MB in %.1f s\n", live.c_str(), std::filesystem::file_size(live) / 1048576.0, Since(t));

  std::mutex mu;
  std::vector<int64_t> acknowledged;
  std::atomic<bool> stop{false};
  std::atomic<int> refused{0};  // writes that gave up after the busy timeout (not acknowledged)
  // Opened here, one after another: eight opens at once would race for the
  // schema check's write lock; each is then used by one writer thread only.
  std::vector<std::unique_ptr<db::Database>> connections;
  for (int w = 0; w < 8; ++w) connections.push_back(std::make_unique<db::Database>(live));
  std::vector<std::thread> writers;
  for (int w = 0; w < 8; ++w) {
    writers.emplace_back([&, w] {
      db::Database& database = *connections[w];
      for (uint64_t seed = 1 + static_cast<uint64_t>(w) * 1'000'000; !stop; ++seed) {
        const BenchRun r(seed, 4, 3000);
        try {
          const int64_t id = database.InsertRun(r.run);
          std::lock_guard<std::mutex> lock(mu);
          acknowledged.push_back(id);
        } catch (const db::Error&) {
          ++refused;
        }
      }
    });
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  std::vector<int64_t> before;
  {
    std::lock_guard<std::mutex> lock(mu);
    before = acknowledged;
  }
  t = std::chrono::steady_clock::now();
  const db::BackupResult b = db::Backup(live, out);
  const double backup_s = Since(t);
  size_t during;
  {
    std::lock_guard<std::mutex> lock(mu);
    during = acknowledged.size() - before.size();
  }
  stop = true;
  for (auto& w : writers) w.join();
  std::printf("backup: %.0f MB (%lld pages of %lld B) in %.1f s while 8 writers stored %zu runs (%.0f runs/s); "
              "%d writes gave up on the busy timeout\n",
              std::filesystem::file_size(out) / 1048576.0, static_cast<long long>(b.pages),
              static_cast<long long>(b.page_size), backup_s, during, during / backup_s, refused.load());

  t = std::chrono::steady_clock::now();
  db::Restore(out, restored);
  std::printf("restore: %.1f s\n", Since(t));
  db::Database check(restored);
  t = std::chrono::steady_clock::now();
  const std::string integrity = check.connection().QueryText("PRAGMA integrity_check");
  std::printf("integrity_check: %s (%.1f s)\n", integrity.c_str(), Since(t));
  size_t present = 0;
  for (const int64_t id : before) present += check.GetRun(id).has_value();
  std::printf("runs acknowledged before the backup began: %zu, present after restore: %zu; runs in the restored "
              "file: %lld (the live file: %zu more were stored)\n",
              before.size(), present, static_cast<long long>(check.CountRuns()), acknowledged.size() - before.size());
  for (const auto& f : {live, live + "-wal", live + "-shm", out, restored}) std::filesystem::remove(f);
  return present == before.size() && integrity == "ok" ? 0 : 1;
}
