// Storage figures (docs/storage.md): inserting a 300 s run with its full
// record, listing a page sorted by ITAE sum among 10,000 runs, reading a
// decimated series, and the file size per run, per page size and series
// encoding (0 raw float64, 1 zstd lossless, 2 zstd float32). Run:
//   ./build/bench/db_bench --benchmark_min_time=2
// The database files live in $TMPDIR (default /tmp) and are removed at exit.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <memory>

#include "db/database.h"
#include "db/series_codec.h"
#include "engine/controller_registry.h"
#include "engine/simulator.h"
#include "server/store/run_storage.h"

namespace {

namespace fs = std::filesystem;

// A real 300 s paper-case1 run of tlc at h = 0.01 with the full record:
// 30,001 samples of every vt::Record channel.
struct RealRun {
  vt::Scenario scenario = vt::FindScenario("paper-case1");
  vt::ControllerConfig config{"tlc", {}, {}};
  vt::SimResult result;
  RealRun() {
    auto controller = vt::MakeController(config);
    result = vt::Simulate(scenario, *controller);
  }
};

const RealRun& TheRun() {
  static const RealRun run;
  return run;
}

class TempFolder {
 public:
  TempFolder() {
    std::string tmpl = (fs::temp_directory_path() / "vt-db-bench-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp");
    path_ = tmpl;
  }
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

int64_t FileBytes(db::Database& d) {
  d.connection().Exec("PRAGMA wal_checkpoint(TRUNCATE)");
  return d.connection().QueryInt("PRAGMA page_count") * d.connection().QueryInt("PRAGMA page_size");
}

// Arg: the page size of the file (65536 is the default, 4096 SQLite's).
db::OpenOptions WithPageSize(int64_t page_size) {
  db::OpenOptions o;
  o.page_size = static_cast<int>(page_size);
  return o;
}

db::NewRun Row(const RealRun& r, int64_t encoding) {
  db::NewRun row = vt::MakeNewRun(r.scenario, r.config, r.result, {"bench"});
  row.series_encoding = static_cast<db::SeriesEncoding>(encoding);
  return row;
}

// Args: page size, encoding.
void PageSizesAndEncodings(benchmark::internal::Benchmark* b) {
  b->ArgNames({"page_size", "encoding"});
  for (int64_t page : {65536, 16384, 4096}) {
    for (int64_t encoding : {0, 1, 2}) b->Args({page, encoding});
  }
}

// The insert: encoding the series and writing it in one transaction.
void BM_InsertFullRun(benchmark::State& state) {
  const RealRun& r = TheRun();
  TempFolder dir;
  db::Database database(dir.File("insert.db"), WithPageSize(state.range(0)));
  const db::NewRun row = Row(r, state.range(1));
  for (auto _ : state) {
    const int64_t id = database.InsertRun(row);
    state.PauseTiming();
    database.DeleteRun(id);  // keeps the file at one run; freed pages are reused, as in a long-lived file
    state.ResumeTiming();
  }
  state.counters["samples"] = static_cast<double>(r.result.record.samples);
  state.counters["channels"] = static_cast<double>(row.series.channels.size());
  state.counters["MB"] = static_cast<double>(row.series.channels.size() * r.result.record.samples * 8) / 1e6;
}
BENCHMARK(BM_InsertFullRun)->Apply(PageSizesAndEncodings)->Unit(benchmark::kMillisecond)->UseRealTime();

// Encoding alone (what the server does on the request's thread before the
// write is queued): every channel of the record. Arg: the encoding.
void BM_EncodeFullRun(benchmark::State& state) {
  const RealRun& r = TheRun();
  const db::NewRun row = Row(r, state.range(0));
  size_t bytes = 0;
  for (auto _ : state) {
    const db::EncodedSeries encoded = db::EncodeSeries(row.series, row.series_encoding);
    bytes = encoded.bytes();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["MB_in"] = static_cast<double>(row.series.channels.size() * r.result.record.samples * 8) / 1e6;
  state.counters["MB_out"] = static_cast<double>(bytes) / 1e6;
}
BENCHMARK(BM_EncodeFullRun)->Arg(1)->Arg(2)->ArgName("encoding")->Unit(benchmark::kMillisecond);

// Decoding every channel of one stored record from memory. Arg: the encoding.
void BM_DecodeFullRun(benchmark::State& state) {
  const RealRun& r = TheRun();
  const db::NewRun row = Row(r, state.range(0));
  const db::EncodedSeries encoded = db::EncodeSeries(row.series, row.series_encoding);
  const auto samples = static_cast<int64_t>(r.result.record.samples);
  for (auto _ : state) {
    for (size_t c = 0; c < encoded.blobs.size(); ++c) {
      benchmark::DoNotOptimize(db::DecodeChannel(encoded.blobs[c], samples, encoded.encodings[c]).data());
    }
  }
}
BENCHMARK(BM_DecodeFullRun)->Arg(1)->Arg(2)->ArgName("encoding")->Unit(benchmark::kMillisecond);

void BM_BytesPerFullRun(benchmark::State& state) {
  const RealRun& r = TheRun();
  const db::NewRun row = Row(r, state.range(1));
  constexpr int kRuns = 5;
  double per_run = 0;
  for (auto _ : state) {
    TempFolder dir;
    db::Database database(dir.File("size.db"), WithPageSize(state.range(0)));
    const int64_t empty = FileBytes(database);
    for (int i = 0; i < kRuns; ++i) database.InsertRun(row);
    per_run = static_cast<double>(FileBytes(database) - empty) / kRuns;
  }
  const double raw = static_cast<double>(row.series.channels.size() * r.result.record.samples * 8);
  state.counters["bytes_per_run"] = per_run;
  state.counters["raw_bytes"] = raw;
  state.counters["ratio_to_raw"] = raw / per_run;
  state.counters["runs_per_10GB"] = 10e9 / per_run;
}
BENCHMARK(BM_BytesPerFullRun)->Apply(PageSizesAndEncodings)->Unit(benchmark::kMillisecond)->Iterations(1);

// The decimated read of one full run alone in a file.
void BM_DecimatedOneRun(benchmark::State& state) {
  const RealRun& r = TheRun();
  TempFolder dir;
  db::Database database(dir.File("one.db"), WithPageSize(state.range(0)));
  const int64_t id = database.InsertRun(Row(r, state.range(1)));
  for (auto _ : state) {
    const auto d = database.GetSeriesDecimated(id, {}, 2000);
    benchmark::DoNotOptimize(d->channels.data());
  }
}
BENCHMARK(BM_DecimatedOneRun)->Apply(PageSizesAndEncodings)->Unit(benchmark::kMillisecond);

// The whole series of one full run read into memory (CSV export, the API without max_points).
void BM_WholeSeriesOneRun(benchmark::State& state) {
  const RealRun& r = TheRun();
  TempFolder dir;
  db::Database database(dir.File("whole.db"), WithPageSize(state.range(0)));
  const int64_t id = database.InsertRun(Row(r, state.range(1)));
  for (auto _ : state) {
    const auto s = database.GetSeries(id);
    benchmark::DoNotOptimize(s->channels.data());
  }
}
BENCHMARK(BM_WholeSeriesOneRun)->Apply(PageSizesAndEncodings)->Unit(benchmark::kMillisecond);

// 10,000 stored runs with real metadata (scenario, params and metrics JSON of
// the real run, spread ITAE values, tags). Their series are 2 samples each so
// the file stays at ~150 MB instead of ~100 GB; one run among them (the last)
// has the full 30,001-sample record for the series benchmarks.
class TenThousandRuns {
 public:
  TenThousandRuns() : database_(dir_.File("many.db")) {
    const RealRun& r = TheRun();
    db::NewRun row = vt::MakeNewRun(r.scenario, r.config, r.result, {"bench"});
    std::vector<std::vector<double>> tiny(row.series.channels.size(), std::vector<double>(2, 1.0));
    db::NewRun small = row;
    small.series.channels.clear();
    for (const auto& c : tiny) small.series.channels.emplace_back(c);
    db::Transaction tx(database_.connection());
    for (int i = 0; i < 10'000; ++i) {
      small.itae = {static_cast<double>((i * 7919) % 10'007), static_cast<double>(i % 101), 0.5};
      small.tags = {i % 2 ? "odd" : "even"};
      small.created_at_ms = 1'797'000'000'000 + i * 1000;
      database_.InsertRun(small);
    }
    tx.Commit();
    full_id_ = database_.InsertRun(row);
  }
  db::Database& database() { return database_; }
  int64_t full_id() const { return full_id_; }

 private:
  TempFolder dir_;
  db::Database database_;
  int64_t full_id_{0};
};

TenThousandRuns& Many() {
  static TenThousandRuns many;
  return many;
}

void BM_PageOf50ByItaeSum(benchmark::State& state) {
  db::Database& database = Many().database();
  db::RunQuery q;
  q.sort = "itae_sum";
  q.limit = 50;
  // A page from the middle: the cursor of page 100.
  if (state.range(0) == 1) {
    db::RunQuery walk = q;
    for (int p = 0; p < 100; ++p) walk.cursor = database.ListRuns(walk).next_cursor;
    q.cursor = walk.cursor;
  }
  for (auto _ : state) {
    const auto page = database.ListRuns(q);
    if (page.items.size() != 50) state.SkipWithError("short page");
    benchmark::DoNotOptimize(page.items.data());
  }
  state.counters["runs_stored"] = static_cast<double>(database.CountRuns());
}
BENCHMARK(BM_PageOf50ByItaeSum)->Arg(0)->Arg(1)->ArgName("from_page_100")->Unit(benchmark::kMillisecond);

void BM_DecimatedSeries(benchmark::State& state) {
  TenThousandRuns& many = Many();
  std::vector<std::string> channels;
  if (state.range(0) == 3) channels = {"x", "y", "tau1"};
  size_t points = 0;
  for (auto _ : state) {
    const auto d = many.database().GetSeriesDecimated(many.full_id(), channels, 2000);
    points = 0;
    for (const auto& c : d->channels) points += c.values.size();
    benchmark::DoNotOptimize(points);
  }
  state.counters["points_total"] = static_cast<double>(points);
}
BENCHMARK(BM_DecimatedSeries)->Arg(41)->Arg(3)->ArgName("channels")->Unit(benchmark::kMillisecond);

void BM_WholeSeries(benchmark::State& state) {
  TenThousandRuns& many = Many();
  for (auto _ : state) {
    const auto s = many.database().GetSeries(many.full_id());
    benchmark::DoNotOptimize(s->channels.data());
  }
}
BENCHMARK(BM_WholeSeries)->Unit(benchmark::kMillisecond);

// The tuner's write per evaluation: one row plus the job's best-so-far.
void BM_AppendEvaluation(benchmark::State& state) {
  TempFolder dir;
  db::Database database(dir.File("evals.db"));
  db::NewJob job;
  job.status = db::JobStatus::kRunning;
  const int64_t id = database.CreateJob(job);
  db::NewEvaluation e;
  e.params_json = R"({"omega_11":1.25,"omega_12":1.5,"omega_13":0.75,"xi_1":0.9,"kappa":0.01})";
  e.metrics_json = R"({"itae":[2.991,2.643,0.102],"objective":5.736})";
  for (auto _ : state) {
    e.objective = 1000.0 - static_cast<double>(e.index);
    database.AppendEvaluation(id, e);
    ++e.index;
  }
}
BENCHMARK(BM_AppendEvaluation)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
