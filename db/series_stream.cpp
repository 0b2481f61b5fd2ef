#include "series_stream.h"

#include <algorithm>

#include "errors.h"

namespace db {

SeriesStream::MmapOff::MmapOff(Connection& conn) : c(conn), old_size(conn.QueryInt("PRAGMA mmap_size")) {
  c.Exec("PRAGMA mmap_size = 0");
}

SeriesStream::MmapOff::~MmapOff() {
  try {
    c.Exec("PRAGMA mmap_size = " + std::to_string(old_size));
  } catch (const Error&) {
    // Reads stay unmapped on this connection: slower, never wrong.
  }
}

SeriesStream::SeriesStream(Connection& c) : conn_(c), mmap_off_(c), tx_(c, Transaction::kRead) {}

// The transaction only read: its rollback (the destructor's) ends it like a commit would.
SeriesStream::~SeriesStream() = default;

std::unique_ptr<SeriesStream> SeriesStream::Open(Database& database, int64_t run_id,
                                                 const std::vector<std::string>& channels) {
  std::unique_ptr<SeriesStream> s(new SeriesStream(database.connection()));
  {
    auto q = s->conn_.Prepare("SELECT 1 FROM runs WHERE id = ?");
    q->Bind(1, run_id);
    if (!q->Step()) return nullptr;
  }
  const std::vector<ChannelRef> all = ChannelRefs(s->conn_, run_id);
  s->refs_ = SelectChannels(all, channels);
  s->samples_ = all.empty() ? 0 : static_cast<size_t>(all.front().samples);
  for (const ChannelRef& ref : s->refs_) {
    s->names_.push_back(ref.name);
    s->readers_.push_back(std::make_unique<ChannelReader>(s->conn_));
    s->readers_.back()->Open(ref);
  }
  auto t = std::find_if(all.begin(), all.end(), [](const ChannelRef& r) { return r.name == "t"; });
  if (t != all.end()) {
    s->time_ = std::make_unique<ChannelReader>(s->conn_);
    s->time_->Open(*t);
  }
  return s;
}

void SeriesStream::Read(size_t c, size_t first, std::span<double> out) { readers_.at(c)->Read(first, out); }

void SeriesStream::ReadTime(size_t first, std::span<double> out) {
  if (time_) {
    time_->Read(first, out);
    return;
  }
  for (size_t i = 0; i < out.size(); ++i) out[i] = static_cast<double>(first + i);
}

std::pair<size_t, size_t> SeriesStream::Window(const TimeWindow& window) {
  if (!time_) throw FieldError("t_from", "this run has no time channel to window");
  // First index whose t is not before `bound` (or after it, for the upper end).
  const auto search = [&](double bound, bool upper) {
    size_t lo = 0, hi = samples_;
    double t = 0;
    while (lo < hi) {
      const size_t mid = lo + (hi - lo) / 2;
      time_->Read(mid, std::span<double>(&t, 1));
      if (upper ? !(bound < t) : t < bound) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  };
  const size_t first = search(window.t_from, false);
  const size_t last = std::max(first, search(window.t_to, true));
  return {first, last};
}

}  // namespace db
