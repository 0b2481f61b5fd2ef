#include "server/cli/tune_progress.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace vt {
namespace {

/// Redraws at most this often: a fast objective finishes thousands of
/// evaluations a second, and a terminal is slower than that.
constexpr auto kRedrawInterval = std::chrono::milliseconds(100);
constexpr int kBarWidth = 24;

int TerminalColumns(std::FILE* out) {
  winsize ws{};
  if (ioctl(fileno(out), TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0) return ws.ws_col;
  return 80;
}

std::string Seconds(double s) {
  char buf[32];
  if (!std::isfinite(s) || s < 0) return "?";
  if (s < 10) std::snprintf(buf, sizeof buf, "%.1f s", s);
  else if (s < 60) std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  else std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s) / 3600, static_cast<int>(s) / 60 % 60);
  return buf;
}

}  // namespace

TuneProgress::TuneProgress(std::FILE* out, bool bar) : out_(out), bar_(bar) {}

bool TuneProgress::UseBar() {
  const char* term = std::getenv("TERM");
  return isatty(fileno(stderr)) == 1 && !(term != nullptr && std::strcmp(term, "dumb") == 0);
}

void TuneProgress::ClearBar() {
  if (!drawn_) return;
  std::fputs("\r\033[K", out_);
  drawn_ = false;
}

void TuneProgress::Message(const std::string& text) {
  ClearBar();
  std::fprintf(out_, "%s\n", text.c_str());
  if (bar_ && last_.budget > 0) Draw(true);
  std::fflush(out_);
}

void TuneProgress::Baseline(double objective) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "tune: baseline (defaults) objective %.6g", objective);
  Message(buf);
}

void TuneProgress::Stage(const std::string& stage, const std::string& algorithm, long budget_end) {
  algorithm_ = algorithm;
  last_.stage = stage;
  char buf[256];
  std::snprintf(buf, sizeof buf, "tune: %s stage, %s, up to evaluation %ld", stage.c_str(), algorithm.c_str(),
                budget_end);
  Message(buf);
}

void TuneProgress::Evaluation(const TuneProgressPoint& p) {
  last_ = p;
  if (bar_) {
    Draw(p.done >= p.budget);
    return;
  }
  const long step = std::max<long>(1, p.budget / 20);
  if (p.done % step != 0 && p.done != p.budget) return;
  std::string best = "best ";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", p.best_objective);
  best += buf;
  if (p.best_index >= 0) best += " (evaluation " + std::to_string(p.best_index) + ")";
  std::fprintf(out_, "tune: %ld/%ld evaluations, %s, %.1f s, eta %.0f s\n", p.done, p.budget, best.c_str(),
               p.elapsed_seconds, p.eta_seconds);
  std::fflush(out_);
}

void TuneProgress::Draw(bool force) {
  const auto now = std::chrono::steady_clock::now();
  if (!force && drawn_ && now - last_draw_ < kRedrawInterval) return;
  last_draw_ = now;
  const TuneProgressPoint& p = last_;
  const double fraction = p.budget > 0 ? std::clamp(static_cast<double>(p.done) / p.budget, 0.0, 1.0) : 0.0;
  const int filled = static_cast<int>(std::lround(fraction * kBarWidth));
  std::string line = "tune [" + std::string(filled, '#') + std::string(kBarWidth - filled, '.') + "] ";
  char buf[256];
  std::snprintf(buf, sizeof buf, "%ld/%ld %3.0f%%", p.done, p.budget, fraction * 100.0);
  line += buf;
  line += "  " + Seconds(p.elapsed_seconds) + "  eta " + Seconds(p.done >= p.budget ? 0.0 : p.eta_seconds);
  if (p.best_index >= 0) {
    std::snprintf(buf, sizeof buf, "  best %.6g", p.best_objective);
    line += buf;
  }
  if (!p.stage.empty()) line += "  " + p.stage + (algorithm_.empty() ? "" : " " + algorithm_);
  // A line longer than the terminal would wrap, and "\r" would then redraw
  // only its last row; the stage goes first, the count and the ETA last.
  const size_t columns = static_cast<size_t>(std::max(20, TerminalColumns(out_) - 1));
  if (line.size() > columns) line.resize(columns);
  std::fprintf(out_, "\r%s\033[K", line.c_str());
  std::fflush(out_);
  drawn_ = true;
}

void TuneProgress::Finish(const std::string& stop_reason) {
  if (bar_ && drawn_) {
    Draw(true);
    std::fputc('\n', out_);
    drawn_ = false;
  }
  if (!stop_reason.empty()) {
    std::fprintf(out_, "tune: stopped: %s (%s)\n", stop_reason.c_str(), DescribeStopReason(stop_reason).c_str());
  }
  std::fflush(out_);
}

std::string DescribeStopReason(const std::string& reason) {
  if (reason == "budget") return "the evaluation budget is spent";
  if (reason == "converged") return "the search converged before the budget";
  if (reason == "time_limit") return "the time limit was reached";
  if (reason == "cancelled") return "the job was cancelled or interrupted";
  return reason;
}

}  // namespace vt
