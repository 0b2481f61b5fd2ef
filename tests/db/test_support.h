#pragma once
// Helpers for the storage tests: a temporary folder removed at scope exit and
// synthetic runs whose series can be regenerated from their id-free seed, so
// a test can check a series read back against what must have been written.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "db/database.h"

namespace vt_test {

class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "vt-db-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

/// Channel c, sample i of the synthetic series with this seed.
inline double SyntheticValue(uint64_t seed, size_t c, size_t i) {
  return static_cast<double>(seed) * 1000.0 + static_cast<double>(c) + static_cast<double>(i) * 1e-3;
}

/// Owns the arrays a NewRun's SeriesView points into.
struct SyntheticRun {
  std::vector<std::vector<double>> data;
  db::NewRun run;
};

/// A run with `channels` channels ("t", "c1", ...) of `samples` samples whose
/// values are SyntheticValue(seed, c, i); the seed is stored in the label.
inline SyntheticRun MakeSyntheticRun(uint64_t seed, size_t channels = 4, size_t samples = 100) {
  SyntheticRun s;
  s.data.assign(channels, std::vector<double>(samples));
  for (size_t c = 0; c < channels; ++c) {
    for (size_t i = 0; i < samples; ++i) s.data[c][i] = c == 0 ? static_cast<double>(i) * 0.01 : SyntheticValue(seed, c, i);
  }
  s.run.label = std::to_string(seed);
  s.run.scenario = seed % 2 ? "paper-case1" : "paper-case2";
  s.run.controller = seed % 3 ? "pid" : "tlc";
  s.run.engine_version = "test";
  s.run.itae = {static_cast<double>(seed % 97), static_cast<double>(seed % 13), 0.5};
  for (size_t c = 0; c < channels; ++c) {
    std::string name = "c";  // appended, not "c" + ...: GCC 12 warns falsely (-Wrestrict) on that
    name += std::to_string(c);
    s.run.series.names.push_back(c == 0 ? "t" : name);
    s.run.series.channels.emplace_back(s.data[c]);
  }
  return s;
}

inline db::NewJob MakeJob(const std::string& label = "", db::JobStatus status = db::JobStatus::kQueued,
                          const std::string& spec_json = "{}") {
  db::NewJob job;
  job.label = label;
  job.status = status;
  job.spec_json = spec_json;
  return job;
}

}  // namespace vt_test
