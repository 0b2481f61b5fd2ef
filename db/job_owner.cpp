#include "job_owner.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <sstream>

namespace db {
namespace {

std::string HostName() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

// Field 22 of /proc/PID/stat (after the parenthesised command, which may hold spaces).
std::string ProcessStartTime(long pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto close = stat.rfind(')');
  if (close == std::string::npos) return "";
  std::istringstream rest(stat.substr(close + 2));
  std::string field;
  for (int i = 3; i <= 22 && rest >> field; ++i) {
    if (i == 22) return field;
  }
  return "";
}

}  // namespace

std::string CurrentJobOwner() {
  return HostName() + "|" + std::to_string(getpid()) + "|" + ProcessStartTime(getpid());
}

bool JobOwnerIsGone(const std::string& owner, int64_t updated_at_ms, int64_t now_ms, int64_t foreign_stale_ms) {
  const auto a = owner.find('|');
  const auto b = a == std::string::npos ? a : owner.find('|', a + 1);
  if (b == std::string::npos) return true;
  if (owner.substr(0, a) != HostName()) return now_ms - updated_at_ms > foreign_stale_ms;
  long pid = 0;
  try {
    pid = std::stol(owner.substr(a + 1, b - a - 1));
  } catch (const std::exception&) {
    return true;
  }
  if (pid <= 0) return true;
  if (kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) return true;
  return ProcessStartTime(pid) != owner.substr(b + 1);
}

}  // namespace db
