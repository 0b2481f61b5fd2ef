// The service itself: health, metrics, the API description and the
// dashboard's static files.
#include <sys/statvfs.h>
#include <unistd.h>

#include <chrono>

#include "server/http/errors.h"
#include "server/http/openapi_embed.h"
#include "server/http/request.h"
#include "server/http/routes/routes.h"
#include "server/store/run_storage.h"

namespace vt {

namespace {

std::string DatabaseDiskState(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  struct statvfs fs {};
  if (statvfs(dir.c_str(), &fs) != 0) return "unavailable";
  // SQLite writes its journal beside the file: the folder must be writable too.
  if ((fs.f_flag & ST_RDONLY) != 0 || access(path.c_str(), W_OK) != 0 || access(dir.c_str(), W_OK) != 0) {
    return "read-only";
  }
  if (static_cast<unsigned long long>(fs.f_bavail) * fs.f_frsize < (1ull << 20)) return "full";
  return "ok";
}

}  // namespace

void HandleHealth(ApiContext& ctx, const Request&, Response& res) {
  // PRAGMA user_version proves the connection and the file answer; a full
  // quick_check would read the whole file on every container health probe.
  // "db" says what a client can act on, never the file's path: ok, read-only,
  // full (under 1 MiB left beside it), unavailable (the details are logged) or
  // corrupt (the start's quick_check or a request found the file damaged:
  // restore a backup, docs/deploy.md).
  json body = {{"status", "ok"}, {"version", EngineVersion()}, {"api_version", ApiVersion()}, {"db", DatabaseDiskState(ctx.options.db_path)}};
  try {
    body["schema_version"] = ctx.db.Get().schema_version();
  } catch (const std::exception& e) {
    body["db"] = "unavailable";
  }
  if (ctx.db_corrupt) body["db"] = "corrupt";
  if (body["db"] != "ok") body["status"] = "degraded";
  body["uptime_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - ctx.started).count();
  body["stopping"] = ctx.stopping.load();
  SendJson(res, body, body["status"] == "ok" ? 200 : 503);
}

void HandleMetrics(ApiContext& ctx, const Request&, Response& res) {
  res.set_content(ctx.metrics.RenderPrometheus(), "text/plain; version=0.0.4; charset=utf-8");
}

void HandleOpenApi(ApiContext&, const Request&, Response& res) {
  res.set_content(OpenApiYaml(), "application/yaml");
}

void HandleStatic(ApiContext& ctx, const Request& req, Response& res) {
  if (req.path == "/api" || req.path.rfind("/api/", 0) == 0) {
    throw ApiError(ErrorCode::kNotFound, "no route for " + req.method + " " + req.path);
  }
  if (ctx.web == nullptr) throw ApiError(ErrorCode::kNotFound, "no dashboard is served (start with --web DIR)");
  auto file = ctx.web->Find(req.path);
  if (!file) throw ApiError(ErrorCode::kNotFound, "no file " + req.path);
  res.set_header("Cache-Control", file->cache_control);
  res.set_header("ETag", file->etag);
  res.set_header("X-Content-Type-Options", "nosniff");
  if (EtagMatches(req.get_header_value("If-None-Match"), file->etag)) {
    res.status = 304;  // the browser's copy is current: no body
    return;
  }
  res.set_content(std::move(file->body), file->content_type);
}

}  // namespace vt
