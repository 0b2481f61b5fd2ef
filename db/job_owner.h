#pragma once
/// Who runs a job: "host|pid|start", the process that set it running (start is
/// the process's start time in clock ticks since boot, so a reused pid is told
/// apart). Start-up recovery asks whether that process is gone before it calls
/// a job interrupted: a server restarting beside a live `vesseltune tune` on
/// the same file must not interrupt the tuner's job.
#include <cstdint>
#include <string>

namespace db {

/// This process's owner string (computed on each call, so a forked child is
/// itself and not its parent).
std::string CurrentJobOwner();

/// true when the owner is certainly not running any more: this host and its
/// pid is dead or now belongs to another process (a previous incarnation of
/// this very pid included). An owner on another host (another container on a
/// shared volume) cannot be probed: it is gone when its job has not been
/// updated for foreign_stale_ms. An empty or malformed owner is gone.
bool JobOwnerIsGone(const std::string& owner, int64_t updated_at_ms, int64_t now_ms, int64_t foreign_stale_ms);

}  // namespace db
