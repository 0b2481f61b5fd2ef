#pragma once
/// A stored run and its time series, as the storage layer sees them: JSON
/// columns are opaque text (the server builds and parses them), numbers that
/// queries filter or sort on are real columns.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace db {

/// One row of the runs table (everything but the series).
struct RunRow {
  int64_t id{0};
  int64_t created_at_ms{0};         ///< Unix time, milliseconds, UTC
  std::string label;                ///< free user name, may be empty
  std::vector<std::string> tags;    ///< free strings, stored as data
  std::string scenario;             ///< scenario name (filterable)
  std::string scenario_json;        ///< the full scenario as it ran
  std::string controller;           ///< controller name (filterable)
  std::string params_json;          ///< resolved parameters
  std::string engine_version;       ///< git describe of the build that ran it
  std::string status;               ///< "done" or "diverged"
  std::string metrics_json;
  std::array<double, 3> itae{};     ///< ITAE x, y, psi (eq. 65), for sorting
  double itae_sum{0.0};             ///< itae[0] + itae[1] + itae[2]
  double wall_ms{0.0};              ///< simulation wall time
  int64_t samples{0};               ///< samples per channel in the series
  int64_t channels{0};              ///< number of channels in the series
};

class SeriesSpool;

/// A read-only view of series data to store: the caller keeps the arrays alive
/// for the call (a vt::Record is stored without copying it).
struct SeriesView {
  std::vector<std::string> names;
  std::vector<std::span<const double>> channels;  ///< all the same length
};

/// How a channel's samples are stored (db/series_codec.h).
enum class SeriesEncoding : int { kRawFloat64 = 0, kZstdFloat64 = 1, kZstdFloat32 = 2 };

/// A series encoded for storing, channel by channel (db::EncodeSeries).
struct EncodedSeries {
  std::vector<SeriesEncoding> encodings;
  std::vector<std::vector<uint8_t>> blobs;
  size_t bytes() const {
    size_t n = 0;
    for (const auto& b : blobs) n += b.size();
    return n;
  }
};

/// A series read back: channels in stored order (or the order asked for).
struct Series {
  std::vector<std::string> names;
  std::vector<std::vector<double>> channels;  ///< [channel][sample]
  size_t samples() const { return channels.empty() ? 0 : channels.front().size(); }
};

/// Everything needed to insert a run; id, itae_sum, samples are derived.
struct NewRun {
  std::optional<int64_t> created_at_ms;  ///< default: now
  std::string label;
  std::vector<std::string> tags;
  std::string scenario;
  std::string scenario_json{"{}"};
  std::string controller;
  std::string params_json{"{}"};
  std::string engine_version;
  std::string status{"done"};
  std::string metrics_json{"{}"};
  std::array<double, 3> itae{};
  double wall_ms{0.0};
  SeriesView series;
  /// Lossless by default; kZstdFloat32 stores float32 (lossy, docs/storage.md).
  SeriesEncoding series_encoding{SeriesEncoding::kZstdFloat64};
  /// The series already encoded with EncodeSeries (so that a writer thread
  /// only writes); null: encoded by InsertRun.
  const EncodedSeries* encoded{nullptr};
  /// The series encoded block by block as it was simulated (series_spool.h),
  /// in place of `series`; its blobs are written from its spill file.
  const SeriesSpool* spooled{nullptr};
};

/// One channel reduced for plotting, with its own time stamps because the
/// samples kept differ from channel to channel.
struct DecimatedChannel {
  std::string name;
  std::vector<double> t;
  std::vector<double> values;
};

/// A closed time interval [t_from, t_to] of a stored series (seconds).
struct TimeWindow {
  double t_from{0.0};
  double t_to{0.0};
};

struct DecimatedSeries {
  size_t source_samples{0};  ///< samples per channel before decimation
  bool decimated{false};     ///< false when the whole series fitted in max_points
  std::vector<DecimatedChannel> channels;
};

}  // namespace db
