#include "server/http/routes/downloads.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <memory>
#include <thread>

#include "db/decimate.h"
#include "db/errors.h"
#include "db/series_codec.h"
#include "db/series_stream.h"
#include "server/codec/csv_export.h"
#include "server/http/errors.h"
#include "server/http/request.h"

namespace vt {
namespace {

/// A slot of the download cap, held from the handler to the response's end.
class DownloadSlot {
 public:
  explicit DownloadSlot(StreamSlots& slots) : slots_(slots) {
    if (!slots_.TryAcquire()) {
      throw ApiError(ErrorCode::kUnavailable, "too many downloads in progress (at most " +
                                                  std::to_string(slots_.max()) + " at once); retry later");
    }
  }
  ~DownloadSlot() { slots_.Release(); }
  DownloadSlot(const DownloadSlot&) = delete;
  DownloadSlot& operator=(const DownloadSlot&) = delete;

 private:
  StreamSlots& slots_;
};

/// Numbers in shortest round-trip form, separated by commas.
void AppendNumber(std::string& out, double v, bool json) {
  if (!std::isfinite(v) && json) {
    out += "null";
    return;
  }
  char buffer[32];
  const auto res = std::to_chars(buffer, buffer + sizeof(buffer), v);
  out.append(buffer, res.ptr);
}

/// What a streamed response keeps between two calls of its provider: the
/// database snapshot, the download slot, the position. `next` appends the
/// following piece to `out` and returns false once everything was appended.
struct Download {
  std::unique_ptr<DownloadSlot> slot;
  std::unique_ptr<db::SeriesStream> series;
  std::function<bool(std::string& out)> next;
};

/// VESSELTUNE_DEBUG_SLOT_RELEASE_DELAY_MS (a debugging aid, unset in use): a
/// finished download keeps its slot this much longer, as on a server slowed by
/// a sanitizer or a loaded machine, so tests can show that they wait for the
/// vesseltune_downloads_in_progress gauge rather than for time to pass.
std::chrono::milliseconds SlotReleaseDelay() {
  static const std::chrono::milliseconds delay = [] {
    const char* v = std::getenv("VESSELTUNE_DEBUG_SLOT_RELEASE_DELAY_MS");
    return std::chrono::milliseconds(v ? std::clamp(std::atol(v), 0L, 10'000L) : 0L);
  }();
  return delay;
}

/// Streams `download` chunked; errors end the response (the connection closes
/// and the client sees a truncated body), never the process.
void Provide(Response& res, const char* content_type, std::shared_ptr<Download> download) {
  res.set_chunked_content_provider(
      content_type,
      [download](size_t, httplib::DataSink& sink) {
        try {
          std::string out;
          const bool more = download->next(out);
          if (!out.empty() && !sink.write(out.data(), out.size())) return false;
          if (!more) sink.done();
          return true;
        } catch (const std::exception& e) {
          const json line = {{"level", "error"}, {"error", std::string("a download stopped: ") + e.what()}};
          std::cerr << line.dump(-1, ' ', false, json::error_handler_t::replace) + "\n" << std::flush;
          return false;
        }
      },
      // The response is over (sent, failed or abandoned): the snapshot and the slot go now.
      [download](bool) {
        download->next = nullptr;
        download->series.reset();
        if (download->slot && SlotReleaseDelay().count() > 0) std::this_thread::sleep_for(SlotReleaseDelay());
        download->slot.reset();
      });
}

std::string NotFound(int64_t id) { return "no run " + std::to_string(id); }

}  // namespace

void StreamRunCsv(ApiContext& ctx, int64_t run_id, Response& res) {
  auto d = std::make_shared<Download>();
  d->series = db::SeriesStream::Open(ctx.db.Get(), run_id);
  if (!d->series) throw ApiError(ErrorCode::kNotFound, NotFound(run_id));
  d->slot = std::make_unique<DownloadSlot>(ctx.downloads);
  db::SeriesStream& s = *d->series;
  // One buffer per channel, a chunk of rows at a time.
  auto columns = std::make_shared<std::vector<std::vector<double>>>(s.names().size());
  auto row = std::make_shared<size_t>(0);
  auto header = std::make_shared<bool>(true);
  d->next = [&s, columns, row, header](std::string& out) {
    if (*header) {
      for (size_t c = 0; c < s.names().size(); ++c) out += (c ? "," : "") + CsvTextCell(s.names()[c]);
      out += '\n';
      *header = false;
    }
    // About kDownloadChunkSamples x 4 numbers (~300 kB of text) per piece,
    // however many channels: a piece is built, copied once into its chunk
    // frame by the library, then sent.
    const size_t rows = std::max<size_t>(64, kDownloadChunkSamples * 4 / std::max<size_t>(1, columns->size()));
    const size_t n = std::min(rows, s.samples() - *row);
    for (size_t c = 0; c < columns->size(); ++c) {
      (*columns)[c].resize(n);
      s.Read(c, *row, (*columns)[c]);
    }
    for (size_t r = 0; r < n; ++r) {
      for (size_t c = 0; c < columns->size(); ++c) {
        if (c) out += ',';
        AppendNumber(out, (*columns)[c][r], false);
      }
      out += '\n';
    }
    *row += n;
    return *row < s.samples();
  };
  res.set_header("Content-Disposition", "attachment; filename=\"run-" + std::to_string(run_id) + ".csv\"");
  Provide(res, "text/csv; charset=utf-8", d);
}

namespace {

/// The series response, channel by channel: each channel's "t" array then its
/// "values" array, each written in chunks. A decimated channel is reduced
/// first (one streamed pass over it), so only its kept points are held.
class SeriesWriter {
 public:
  SeriesWriter(db::SeriesStream& s, int64_t run_id, size_t first, size_t last, bool decimated, size_t max_points)
      : s_(s), run_id_(run_id), first_(first), last_(last), decimated_(decimated), max_points_(max_points) {}

  bool Next(std::string& out) {
    if (channel_ == kHeader) {
      out += "{\"run_id\":" + std::to_string(run_id_) + ",\"source_samples\":" + std::to_string(s_.samples()) +
             ",\"decimated\":" + (decimated_ ? "true" : "false") + ",\"channels\":[";
      channel_ = 0;
      StartChannel(out);
      return true;
    }
    if (channel_ >= s_.names().size()) {
      out += "]}";
      return false;
    }
    const size_t count = decimated_ ? kept_values_.size() : last_ - first_;
    const size_t n = std::min(kDownloadChunkSamples, count - pos_);
    buffer_.resize(n);
    if (decimated_) {
      const std::vector<double>& from = in_values_ ? kept_values_ : kept_t_;
      std::copy(from.begin() + static_cast<long>(pos_), from.begin() + static_cast<long>(pos_ + n), buffer_.begin());
    } else if (in_values_) {
      s_.Read(channel_, first_ + pos_, buffer_);
    } else {
      s_.ReadTime(first_ + pos_, buffer_);
    }
    for (size_t i = 0; i < n; ++i) {
      if (pos_ + i > 0) out += ',';
      AppendNumber(out, buffer_[i], true);
    }
    pos_ += n;
    if (pos_ < count) return true;
    pos_ = 0;
    if (!in_values_) {
      out += "],\"values\":[";
      in_values_ = true;
      return true;
    }
    out += "]}";
    ++channel_;
    if (channel_ < s_.names().size()) {
      out += ',';
      StartChannel(out);
    }
    return true;
  }

 private:
  static constexpr size_t kHeader = static_cast<size_t>(-1);

  void StartChannel(std::string& out) {
    if (channel_ >= s_.names().size()) return;
    out += "{\"name\":" + json(s_.names()[channel_]).dump() + ",\"t\":[";
    in_values_ = false;
    pos_ = 0;
    if (decimated_) Decimate();
  }

  void Decimate() {
    db::MinMaxDecimator decimator(last_ - first_, max_points_);
    for (size_t at = first_; at < last_; at += kDownloadChunkSamples) {
      buffer_.resize(std::min(kDownloadChunkSamples, last_ - at));
      s_.Read(channel_, at, buffer_);
      decimator.Add(buffer_);
    }
    decimator.Finish();
    kept_values_ = decimator.values();
    kept_t_.resize(decimator.indices().size());
    for (size_t i = 0; i < kept_t_.size(); ++i) {
      s_.ReadTime(first_ + decimator.indices()[i], std::span<double>(&kept_t_[i], 1));
    }
  }

  db::SeriesStream& s_;
  const int64_t run_id_;
  const size_t first_, last_;
  const bool decimated_;
  const size_t max_points_;
  size_t channel_{kHeader};
  bool in_values_{false};
  size_t pos_{0};
  std::vector<double> buffer_;
  std::vector<double> kept_t_, kept_values_;  // the current channel's points when decimated
};

}  // namespace

SeriesCost SeriesRequestCost(size_t first, size_t last, size_t points, size_t channels, size_t block) {
  SeriesCost cost;
  cost.sent = points * channels;  // values (each goes with its time stamp)
  const size_t blocks = last > first ? (last - 1) / block - first / block + 1 : 0;
  cost.decoded = blocks * block * (channels + 1);  // the channels and "t"
  return cost;
}

void StreamRunSeries(ApiContext& ctx, int64_t run_id, const SeriesQuery& query, Response& res) {
  auto d = std::make_shared<Download>();
  try {
    d->series = db::SeriesStream::Open(ctx.db.Get(), run_id, query.channels);
  } catch (const db::FieldError& e) {
    // A well-formed list naming a channel the run does not have: an invalid value, not a malformed query.
    throw ApiError(ErrorCode::kInvalidField, e.message(), e.field());
  }
  if (!d->series) throw ApiError(ErrorCode::kNotFound, NotFound(run_id));
  db::SeriesStream& s = *d->series;
  size_t first = 0, last = s.samples();
  if (query.window) std::tie(first, last) = s.Window(*query.window);
  const bool decimated = last - first > std::max<size_t>(query.max_points, 2);
  const size_t points = decimated ? query.max_points : last - first;
  if (SeriesRequestCost(first, last, points, s.names().size(), db::kBlockSamples).heavy()) {
    d->slot = std::make_unique<DownloadSlot>(ctx.downloads);
  }
  auto writer = std::make_shared<SeriesWriter>(s, run_id, first, last, decimated, query.max_points);
  d->next = [writer](std::string& out) { return writer->Next(out); };
  Provide(res, "application/json", d);
}

}  // namespace vt
