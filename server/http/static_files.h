#pragma once
/// The dashboard's static files, served from the --web folder only:
/// - no path traversal: the (already percent-decoded) path may not hold a ".."
///   or "." segment, a backslash or a NUL, and the file's real path (symlinks
///   resolved) must lie inside the folder's real path, so %2e%2e and symlinks
///   pointing out are refused alike (404, the same as a missing file);
/// - Content-Type from the extension, and `nosniff`;
/// - Cache-Control: a year and immutable for content-hashed names
///   ("app.3f2a9c1b.js", "index-BqH3k2lf.js"), `no-cache` (revalidate) otherwise;
/// - a strong ETag from the content (64-bit FNV-1a and the size), so a
///   revalidation with If-None-Match is answered 304 without the body.
/// Files are read whole per request: the dashboard's assets are small.
#include <optional>
#include <string>

namespace vt {

struct StaticFile {
  std::string body;
  std::string content_type;
  std::string cache_control;
  std::string etag;  ///< quoted, e.g. "\"9f2c41d07a3be511-2048\""
};

/// True when an If-None-Match header value (a list of tags, or *) matches `etag`.
bool EtagMatches(const std::string& if_none_match, const std::string& etag);

class StaticFiles {
 public:
  /// Throws ConfigError("--web") when `dir` is not a readable folder.
  explicit StaticFiles(const std::string& dir);

  /// The file for a request path ("/", "/app.js", "/plots/"), or nothing when
  /// it does not exist or is not allowed.
  std::optional<StaticFile> Find(const std::string& path) const;

 private:
  std::string root_;  ///< real path, without a trailing slash
};

std::string ContentTypeFor(const std::string& filename);
/// True for names carrying a content hash before the extension.
bool IsHashedAssetName(const std::string& filename);

}  // namespace vt
