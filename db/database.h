#pragma once
/// The vesseltune database: runs with their series, comparisons, tuning jobs
/// and evaluations in one SQLite file (docs/storage.md).
///
/// Open() sets journal_mode=WAL, synchronous=NORMAL, foreign_keys=ON and a busy
/// timeout, then migrates the schema forward (PRAGMA user_version) in one
/// transaction; a file newer than this build throws SchemaTooNewError and is
/// left untouched. One Database is one connection: use it from one thread at a
/// time (DatabasePool hands each thread its own). Every write is one
/// transaction: a run and its whole series are committed together or not at all.
/// Several writes are made atomic together (a comparison's runs and the
/// comparison) with `db::Transaction tx(database.connection()); ...;
/// tx.Commit();` around them: the inner writes become savepoints.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "job.h"
#include "query.h"
#include "run.h"
#include "run_text.h"
#include "sqlite.h"
#include "write_queue.h"
#include "writer.h"

namespace db {

/// The schema version this build writes (PRAGMA user_version).
inline constexpr int kSchemaVersion = 6;
/// Used when neither --db nor VESSELTUNE_DB says otherwise.
inline constexpr const char* kDefaultPath = "./data/vesseltune.db";

struct OpenOptions {
  int busy_timeout_ms{5000};
  /// Create missing parent folders of the file (./data/ for the default path).
  bool create_parent_dirs{true};
  /// Page size of a new file (an existing file keeps its own). 16 KiB,
  /// measured with compressed series (docs/storage.md, "Page size"): a
  /// float32 run takes 27 % less file than at 64 KiB (a compressed channel's
  /// last overflow page is mostly empty), a lossless one 2 %, at the same
  /// insert and read CPU within noise; 4 KiB saves 2-5 % more file for more
  /// overflow pages per channel.
  int page_size{16384};
  /// Memory-mapped reads of the first this-many bytes of the file (0: off).
  int64_t mmap_bytes{int64_t{1} << 30};
  /// The -wal file's bound (docs/storage.md, "Concurrent writes"): the WAL is
  /// truncated back to this when it restarts (journal_size_limit), and the
  /// server's writer runs a TRUNCATE checkpoint after a commit that leaves it larger.
  int64_t wal_limit_bytes{int64_t{64} << 20};
  /// The server's writer closes a batch of queued writes once it holds this
  /// many bytes or jobs (db/write_queue.h): the WAL holds at most
  /// wal_limit_bytes + one batch.
  size_t batch_bytes{size_t{16} << 20};
  int batch_jobs{64};
  /// The server's writer runs a PASSIVE checkpoint after a commit once the
  /// WAL holds this many bytes (and at wal_limit_bytes / 2 if that is less):
  /// a 300 s lossless run is about 5 MB, so one checkpoint (two fsyncs) per
  /// three such runs when they come one at a time.
  int64_t checkpoint_bytes{int64_t{16} << 20};
  /// How long the writer's TRUNCATE checkpoint (WAL over its limit only) waits
  /// for readers still reading the WAL before it is skipped.
  int wal_truncate_wait_ms{100};
  /// The API text stored beside each run (run_text.h), given by the program
  /// that opens the file (the server's store layer: `WithRunText`); nullptr
  /// stores runs without it.
  RunTextFormat run_text{nullptr};
};

class Database {
 public:
  explicit Database(const std::string& path, const OpenOptions& options = {});
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  const std::string& path() const { return path_; }
  /// PRAGMA user_version of the open file (kSchemaVersion after Open).
  int schema_version();
  /// PRAGMA quick_check: "ok" or the problems found. Reads the whole file
  /// (seconds for a GB): for diagnostics, not for health probes.
  std::string QuickCheck();

  // ---- runs ----
  /// Inserts the run and its series in one transaction; returns its id.
  /// The series must have equal-length channels with distinct names.
  int64_t InsertRun(const NewRun& run);
  std::optional<RunRow> GetRun(int64_t id);
  /// Rows without scenario_json (empty): a listing does not show it.
  Page<RunRow> ListRuns(const RunQuery& query);
  /// The run's API text (db/run_text.h): the list item, or with the scenario
  /// spec its own page. nullopt when it does not exist.
  std::optional<std::string> GetRunText(int64_t id, bool include_scenario);
  /// ListRuns as API text: the same rows, order and cursor, each item its
  /// stored list text, joined with commas and appended to `items` (the
  /// caller's body, so a page is copied once). Reads no other column.
  /// Returns the next cursor, empty on the last page.
  std::string AppendRunTexts(const RunQuery& query, std::string& items);
  int64_t CountRuns(const RunFilter& filter = {});
  /// The run's series: every channel, or those named (in that order; an
  /// unknown name is FieldError("channels")). nullopt when the run does not exist.
  std::optional<Series> GetSeries(int64_t run_id, const std::vector<std::string>& channels = {});
  /// Min/max decimation (db/decimate.h) of each channel to at most max_points
  /// points, against the channel named "t" (sample index when there is none).
  /// With a window only the samples with t_from <= t <= t_to are read and
  /// decimated (a zoomed plot gets real samples); the window needs "t".
  std::optional<DecimatedSeries> GetSeriesDecimated(int64_t run_id, const std::vector<std::string>& channels,
                                                    size_t max_points, std::optional<TimeWindow> window = {});
  /// Replaces the run's tags (one transaction). false when it does not exist.
  bool SetRunTags(int64_t id, const std::vector<std::string>& tags);
  /// Deletes the run, its series and its comparison memberships; evaluations
  /// that kept it lose their run id. false when it did not exist.
  bool DeleteRun(int64_t id);

  // ---- comparisons ----
  /// A set of existing run ids (FieldError("run_ids") naming one that does not exist).
  int64_t InsertComparison(const std::string& label, const std::string& spec_json,
                           const std::vector<int64_t>& run_ids);
  std::optional<ComparisonRow> GetComparison(int64_t id);
  /// Newest first.
  Page<ComparisonRow> ListComparisons(int limit, const std::string& cursor);

  // ---- tuning jobs ----
  int64_t CreateJob(const NewJob& job);
  std::optional<JobRow> GetJob(int64_t id);
  /// Newest first; GET /api/tunings?label=nightly&limit=1 is the latest nightly.
  Page<JobRow> ListJobs(const JobQuery& query);
  /// Sets the status (and started_at on the first running, finished_at on
  /// done/failed/cancelled/interrupted, error when given; running records
  /// this process as the job's owner for start-up recovery). With a non-empty
  /// only_from the change happens only if the current status is one of them
  /// (compare-and-set for cancel/resume). false when the job does not exist or
  /// the condition did not hold. Works on a full disk (db/disk_reserve.h).
  bool SetJobStatus(int64_t job_id, JobStatus status, std::span<const JobStatus> only_from = {},
                    const std::string& error = "");
  void SetJobResult(int64_t job_id, const std::string& result_json);
  /// Stores one evaluation and, in the same transaction, the job's best so far
  /// when its objective is lower. With `run`, that run (and its series) is
  /// stored too and linked. An index already stored is Error (SQLITE_CONSTRAINT):
  /// no evaluation is counted twice.
  AppendResult AppendEvaluation(int64_t job_id, const NewEvaluation& evaluation, const NewRun* run = nullptr);
  /// By index, ascending; cursor from the previous page.
  Page<EvaluationRow> ListEvaluations(int64_t job_id, int limit, const std::string& cursor);
  /// All of them by index (to resume a job).
  std::vector<EvaluationRow> AllEvaluations(int64_t job_id);
  bool DeleteJob(int64_t job_id);
  /// Jobs per status name (for /metrics); every status present, zero or not.
  std::map<std::string, int64_t> CountJobsByStatus();

  /// Start-up recovery: every job still `running` whose process is gone
  /// becomes `interrupted`, evaluations untouched (db/job_owner.h: a process
  /// on this host is probed; one on another host is gone once its job was
  /// not updated for foreign_stale_ms). Jobs of live processes, such as a
  /// `vesseltune tune` beside a restarting server, are left running. Call at
  /// start-up (the server, the tuner). Returns the ids marked.
  std::vector<int64_t> RecoverInterruptedJobs(int64_t foreign_stale_ms = 10 * 60 * 1000);

  /// The underlying connection, for tests and tools.
  Connection& connection() { return conn_; }

 private:
  int64_t InsertRunLocked(const NewRun& run);
  bool SetJobStatusOnce(int64_t job_id, JobStatus status, std::span<const JobStatus> only_from,
                        const std::string& error);
  std::string path_;
  Connection conn_;
  RunTextFormat run_text_;
};

/// One Database per thread for a shared file (cpp-httplib runs handlers on a
/// pool): Get() opens the calling thread's connection on first use.
class DatabasePool {
 public:
  explicit DatabasePool(std::string path, OpenOptions options = {});
  ~DatabasePool();
  DatabasePool(const DatabasePool&) = delete;
  DatabasePool& operator=(const DatabasePool&) = delete;
  Database& Get();
  /// Runs a write on the pool's one writer thread (db/write_queue.h): queued in
  /// order, committed together with the writes waiting beside it, returns once
  /// committed and rethrows what the job threw. The job gets the writer's
  /// connection; `bytes` is about what it writes; `alone` for a job that
  /// opens its own transactions.
  void Write(const std::function<void(Database&)>& job, size_t bytes = 0, bool alone = false);
  /// The writer's counters (zero before the first Write).
  WriteQueueStats write_stats();
  const std::string& path() const { return path_; }

 private:
  struct Impl;
  std::string path_;
  OpenOptions options_;
  std::unique_ptr<Impl> impl_;
};

/// Unix time in milliseconds (the created_at/updated_at clock).
int64_t NowMs();

/// The database path a command uses: --db when given, else $VESSELTUNE_DB,
/// else kDefaultPath.
std::string ResolveDatabasePath(const std::string& flag_value);

}  // namespace db
