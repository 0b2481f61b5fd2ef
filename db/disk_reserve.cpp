#include "disk_reserve.h"

#include <fcntl.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>

namespace db {
namespace {

constexpr off_t kReserveBytes = 4 << 20;

bool IsFile(const std::string& db_path) {
  return !db_path.empty() && db_path != ":memory:" && db_path.rfind("file:", 0) != 0;
}

}  // namespace

void EnsureDiskReserve(const std::string& db_path) {
  if (!IsFile(db_path)) return;
  const std::string path = db_path + "-reserve";
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && st.st_size >= kReserveBytes) return;
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0600);
  if (fd < 0) return;
  // posix_fallocate takes the blocks now (a sparse file would free nothing).
  const bool ok = ::posix_fallocate(fd, 0, kReserveBytes) == 0;
  ::close(fd);
  if (!ok) ::unlink(path.c_str());
}

bool ReleaseDiskReserve(const std::string& db_path) {
  return IsFile(db_path) && ::unlink((db_path + "-reserve").c_str()) == 0;
}

bool IsDiskFull(int sqlite_code) { return (sqlite_code & 0xff) == SQLITE_FULL; }

}  // namespace db
