#pragma once
/// What every route handler is given: the options, the database (one
/// connection per HTTP thread), the metrics, the job pool and the stream slots.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <memory>
#include <string>
#include <thread>
#include <vector>
#include <algorithm>

#include "server/http/http_lib.h"

#include "db/database.h"
#include "server/codec/scenario_catalog.h"
#include "server/codec/step_budget.h"
#include "server/http/memory_budget.h"
#include "server/http/metrics.h"
#include "server/http/sse.h"
#include "server/http/access_log.h"
#include "server/http/static_files.h"
#include "server/jobs/job_pool.h"

namespace vt {

/// Four per core, at least 8: requests also wait on SQLite and the disk.
inline int DefaultThreads() { return std::max(8, 4 * static_cast<int>(std::thread::hardware_concurrency())); }

struct ServerOptions {
  std::string host{"127.0.0.1"};
  int port{8080};                     ///< 0: any free port
  std::string db_path{db::kDefaultPath};
  db::OpenOptions db_options;         ///< busy timeout, WAL bound, write batches (db/database.h)
  std::string web_dir;                ///< empty: no dashboard
  int threads{DefaultThreads()};      ///< threads answering requests (event streams have their own)
  std::string token;                  ///< non-empty: writes need "Authorization: Bearer TOKEN"
  size_t body_limit{1 << 20};         ///< bytes; larger bodies are 413
  long max_steps{1'000'000};          ///< step budget (T / h) of one simulation and of one tuning evaluation
  int max_streams{8};                 ///< concurrent SSE streams (503 beyond), each on a thread of its own
  size_t max_memory{0};              ///< bytes of simulations in progress (503 beyond); 0: DefaultMemoryBudget()
  int max_downloads{4};               ///< heavy downloads (CSV, large series) streaming at once (503 beyond)
  int job_workers{1};                 ///< tuning jobs run at once
  int max_queued_jobs{16};            ///< jobs waiting beyond that are 503
  int keep_alive_seconds{3};          ///< idle keep-alive connections close after this
  int request_timeout_seconds{10};    ///< a request's headers and body must arrive within this (else 408)
  int max_connections{2048};          ///< open connections in all (503 beyond)
  int max_connections_per_address{512};
  std::vector<std::string> allowed_hosts;  ///< Host names served besides IP literals and localhost
  int heartbeat_ms{10'000};           ///< SSE comment line when no event came for this long
  std::string access_log{"-"};        ///< "-": stderr; "": none; else a file appended to
};

struct ApiContext {
  ServerOptions options;
  StepBudget step_budget;             ///< options.max_steps, checked by every route that simulates
  db::DatabasePool db;
  /// The built-ins, then this server's stored scenarios (the calling
  /// thread's connection, opened only when a name is not a built-in).
  ScenarioCatalog scenarios;
  ServerMetrics metrics;
  JobPool jobs;
  StreamSlots streams;
  StreamSlots downloads;              ///< heavy downloads in progress (each holds a request thread)
  MemoryBudget memory;                ///< simulations in progress, by predicted size
  std::unique_ptr<StaticFiles> web;   ///< null without --web
  AccessLog access_log;
  std::atomic<bool> stopping{false};
  /// Set for good once the file proved damaged (the start's quick_check, or
  /// SQLITE_CORRUPT/NOTADB from any request): /api/health says "corrupt".
  std::atomic<bool> db_corrupt{false};
  std::chrono::steady_clock::time_point started{std::chrono::steady_clock::now()};

  explicit ApiContext(ServerOptions o);
};

}  // namespace vt
