#include "database.h"

#include "disk_reserve.h"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <thread>
#include <unordered_map>

#include "schema.h"

namespace db {
namespace {

Connection OpenConfigured(const std::string& path, const OpenOptions& options) {
  if (options.create_parent_dirs) {
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    std::error_code ec;
    if (!parent.empty()) std::filesystem::create_directories(parent, ec);  // open reports a real failure
  }
  return Connection(path, options.busy_timeout_ms);
}

// Switching a new file to WAL needs an exclusive lock and SQLite answers BUSY
// at once, without its busy handler, while another connection is opening the
// same file: retry within the busy timeout.
std::string EnableWal(Connection& c, int busy_timeout_ms) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(busy_timeout_ms);
  for (;;) {
    try {
      return c.QueryText("PRAGMA journal_mode = WAL");
    } catch (const Error& e) {
      if ((e.code() & 0xff) != SQLITE_BUSY || std::chrono::steady_clock::now() > deadline) throw;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
}

}  // namespace

Database::Database(const std::string& path, const OpenOptions& options)
    : path_(path), conn_(OpenConfigured(path, options)), run_text_(options.run_text) {
  // Refuse a newer file before anything below touches it (even the journal mode).
  if (const int found = schema_version(); found > kSchemaVersion) throw SchemaTooNewError(found, kSchemaVersion);
  // WAL: readers never block the writer nor each other. NORMAL: a commit is
  // atomic and survives a process crash; the last commits before a power loss
  // or OS crash may be rolled back (never corrupted). See docs/storage.md.
  // The page size can only be chosen before the first table and before WAL.
  if (conn_.QueryInt("PRAGMA page_count") == 0) conn_.Exec("PRAGMA page_size = " + std::to_string(options.page_size));
  conn_.Exec("PRAGMA mmap_size = " + std::to_string(options.mmap_bytes));
  const std::string mode = EnableWal(conn_, options.busy_timeout_ms);
  if (mode != "wal") throw Error(SQLITE_ERROR, "cannot enable WAL on '" + path + "' (journal_mode is " + mode + ")");
  conn_.Exec("PRAGMA synchronous = NORMAL; PRAGMA foreign_keys = ON");
  // A WAL that grew under a burst shrinks back to this when it restarts.
  conn_.Exec("PRAGMA journal_size_limit = " + std::to_string(options.wal_limit_bytes));
  Migrate(conn_, run_text_);
  EnsureDiskReserve(path);
}

int Database::schema_version() { return static_cast<int>(conn_.QueryInt("PRAGMA user_version")); }


std::string Database::QuickCheck() { return conn_.QueryText("PRAGMA quick_check"); }

struct DatabasePool::Impl {
  std::mutex mutex;
  std::unordered_map<std::thread::id, std::unique_ptr<Database>> by_thread;
  std::unique_ptr<WriteQueue> writer;  // started by the first Write; stopped before the connections close
  ~Impl() { writer.reset(); }
};

DatabasePool::DatabasePool(std::string path, OpenOptions options)
    : path_(std::move(path)), options_(options), impl_(std::make_unique<Impl>()) {}

DatabasePool::~DatabasePool() = default;

Database& DatabasePool::Get() {
  const auto id = std::this_thread::get_id();
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    auto it = impl_->by_thread.find(id);
    if (it != impl_->by_thread.end()) return *it->second;
  }
  // Opened outside the lock: opening may wait on the busy timeout.
  auto opened = std::make_unique<Database>(path_, options_);
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return *impl_->by_thread.emplace(id, std::move(opened)).first->second;
}

void DatabasePool::Write(const std::function<void(Database&)>& job, size_t bytes, bool alone) {
  WriteQueue* writer;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    if (!impl_->writer) impl_->writer = std::make_unique<WriteQueue>(path_, options_);
    writer = impl_->writer.get();
  }
  writer->Run(job, bytes, alone);
}

WriteQueueStats DatabasePool::write_stats() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->writer ? impl_->writer->stats() : WriteQueueStats{};
}

std::string ResolveDatabasePath(const std::string& flag_value) {
  if (!flag_value.empty()) return flag_value;
  if (const char* env = std::getenv("VESSELTUNE_DB"); env && *env) return env;
  return kDefaultPath;
}

int64_t NowMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace db
