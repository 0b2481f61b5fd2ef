#include "server/study/paper_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include "server/codec/csv_export.h"
#include "engine/config_error.h"

namespace vt {
namespace {

/// Named columns padded with NaN to a common length (a diverged run stops early).
class Table {
 public:
  void Add(std::string name, std::vector<double> column) {
    names_.push_back(std::move(name));
    columns_.push_back(std::move(column));
  }
  void Write(std::ostream& out) {
    size_t rows = 0;
    for (const auto& c : columns_) rows = std::max(rows, c.size());
    std::vector<std::span<const double>> ptrs;
    for (auto& c : columns_) {
      c.resize(rows, std::numeric_limits<double>::quiet_NaN());
      ptrs.emplace_back(c);
    }
    WriteColumnsCsv(out, names_, ptrs);
  }

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
};

std::vector<double> Difference(std::span<const double> a, std::span<const double> b) {
  std::vector<double> d(a.size());
  for (size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  return d;
}

bool AnyNonZero(const Record& rec, Channel first) {
  for (int a = 0; a < 3; ++a) {
    for (double v : rec[static_cast<Channel>(first + a)]) {
      if (v != 0.0) return true;
    }
  }
  return false;
}

std::string Name(Channel c) { return std::string(ChannelNames()[c]); }

void AddChannels(Table& t, const StudyRun& run, Channel first, int count, bool suffix) {
  for (int a = 0; a < count; ++a) {
    const Channel c = static_cast<Channel>(first + a);
    std::string name = Name(c);
    if (suffix) name.append("_").append(run.config.name);
    const std::span<const double> column = run.result.record[c];
    t.Add(std::move(name), std::vector<double>(column.begin(), column.end()));
  }
}

Table Trajectory(const std::vector<const StudyRun*>& runs) {
  Table t;
  AddChannels(t, *runs.front(), kT, 1, false);
  AddChannels(t, *runs.front(), kXd, 2, false);
  for (const StudyRun* r : runs) AddChannels(t, *r, kX, 2, true);
  return t;
}

Table Tracking(const std::vector<const StudyRun*>& runs) {
  Table t;
  AddChannels(t, *runs.front(), kT, 1, false);
  AddChannels(t, *runs.front(), kXd, 3, false);
  for (const StudyRun* r : runs) AddChannels(t, *r, kX, 3, true);
  return t;
}

Table Control(const std::vector<const StudyRun*>& runs) {
  Table t;
  const StudyRun& first = *runs.front();
  AddChannels(t, first, kT, 1, false);
  const size_t n = first.result.record.samples;
  for (int a = 0; a < 3; ++a) t.Add("tau_max" + std::to_string(a + 1), std::vector<double>(n, first.scenario.tau_max(a)));
  for (int a = 0; a < 3; ++a) t.Add("tau_min" + std::to_string(a + 1), std::vector<double>(n, first.scenario.tau_min(a)));
  for (const StudyRun* r : runs) {
    AddChannels(t, *r, kTauO1, 3, true);
    AddChannels(t, *r, kTau1, 3, true);
  }
  return t;
}

/// True signal, then true - estimate for every controller that estimates it.
Table EstimationError(const std::vector<const StudyRun*>& runs, Channel truth, Channel estimate,
                      const std::string& error_name) {
  Table t;
  AddChannels(t, *runs.front(), kT, 1, false);
  AddChannels(t, *runs.front(), truth, 3, false);
  for (const StudyRun* r : runs) {
    const Record& rec = r->result.record;
    if (!AnyNonZero(rec, estimate)) continue;
    for (int a = 0; a < 3; ++a) {
      t.Add(error_name + std::to_string(a + 1) + "_" + r->config.name,
            Difference(rec[static_cast<Channel>(truth + a)], rec[static_cast<Channel>(estimate + a)]));
    }
  }
  return t;
}

}  // namespace

std::vector<std::string> WritePaperFigures(const std::string& dir, const std::vector<StudyRun>& runs,
                                           const std::string& field) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw ConfigError(field, "cannot create '" + dir + "': " + ec.message());
  struct CaseFigures {
    const char* scenario;
    int first_figure;
  };
  const CaseFigures cases[] = {{"paper-case1", 4}, {"paper-case2", 9}};
  std::vector<std::string> written;
  for (const CaseFigures& c : cases) {
    std::vector<const StudyRun*> case_runs;
    for (const StudyRun& r : runs) {
      if (r.scenario.name == c.scenario && r.result.record.samples > 0) case_runs.push_back(&r);
    }
    if (case_runs.empty()) continue;
    std::vector<std::pair<std::string, Table>> figures;
    figures.emplace_back("trajectory", Trajectory(case_runs));
    figures.emplace_back("tracking", Tracking(case_runs));
    figures.emplace_back("control", Control(case_runs));
    figures.emplace_back("disturbance_error", EstimationError(case_runs, kD1, kDhat1, "d_err"));
    figures.emplace_back("unmodeled_error", EstimationError(case_runs, kXi1, kXihat1, "xi_err"));
    for (size_t i = 0; i < figures.size(); ++i) {
      char name[64];
      std::snprintf(name, sizeof name, "fig%02d_%s.csv", c.first_figure + static_cast<int>(i),
                    figures[i].first.c_str());
      const std::string path = (std::filesystem::path(dir) / name).string();
      std::ofstream out(path);
      if (!out) throw ConfigError(field, "cannot write '" + path + "'");
      figures[i].second.Write(out);
      if (!out) throw ConfigError(field, "failed writing '" + path + "'");
      written.push_back(path);
    }
  }
  return written;
}

}  // namespace vt
