#include "server/http/static_files.h"

#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <sys/stat.h>

#include "engine/config_error.h"

namespace vt {
namespace {

std::optional<std::string> RealPath(const std::string& path) {
  char buffer[PATH_MAX];
  if (::realpath(path.c_str(), buffer) == nullptr) return std::nullopt;
  return std::string(buffer);
}

bool IsSafeRequestPath(const std::string& path) {
  if (path.empty() || path[0] != '/') return false;
  if (path.find('\0') != std::string::npos || path.find('\\') != std::string::npos) return false;
  std::stringstream segments(path.substr(1));
  std::string segment;
  while (std::getline(segments, segment, '/')) {
    if (segment == ".." || segment == ".") return false;
  }
  return true;
}

bool IsDirectory(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

bool IsRegularFile(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string Extension(const std::string& filename) {
  const auto slash = filename.find_last_of('/');
  const auto dot = filename.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = filename.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

/// "\"<FNV-1a 64 of the bytes>-<size>\"": changes whenever the content does.
std::string ContentEtag(const std::string& body) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : body) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, "\"%016llx-%zu\"", static_cast<unsigned long long>(h), body.size());
  return buf;
}

}  // namespace

std::string ContentTypeFor(const std::string& filename) {
  static const std::map<std::string, std::string> types = {
      {"html", "text/html; charset=utf-8"},
      {"htm", "text/html; charset=utf-8"},
      {"js", "text/javascript; charset=utf-8"},
      {"mjs", "text/javascript; charset=utf-8"},
      {"css", "text/css; charset=utf-8"},
      {"json", "application/json"},
      {"map", "application/json"},
      {"yaml", "application/yaml"},
      {"yml", "application/yaml"},
      {"txt", "text/plain; charset=utf-8"},
      {"md", "text/plain; charset=utf-8"},
      {"csv", "text/csv; charset=utf-8"},
      {"svg", "image/svg+xml"},
      {"png", "image/png"},
      {"jpg", "image/jpeg"},
      {"jpeg", "image/jpeg"},
      {"gif", "image/gif"},
      {"webp", "image/webp"},
      {"ico", "image/x-icon"},
      {"woff", "font/woff"},
      {"woff2", "font/woff2"},
      {"ttf", "font/ttf"},
      {"wasm", "application/wasm"},
  };
  auto it = types.find(Extension(filename));
  return it == types.end() ? "application/octet-stream" : it->second;
}

bool IsHashedAssetName(const std::string& filename) {
  // The part between the last '.' or '-' before the extension and the
  // extension: 8+ characters of [A-Za-z0-9_] with at least one digit, as the
  // bundlers write their content hashes.
  const auto slash = filename.find_last_of('/');
  const std::string name = slash == std::string::npos ? filename : filename.substr(slash + 1);
  const auto dot = name.find_last_of('.');
  if (dot == std::string::npos || dot == 0) return false;
  const std::string stem = name.substr(0, dot);
  const auto sep = stem.find_last_of(".-");
  if (sep == std::string::npos) return false;
  const std::string hash = stem.substr(sep + 1);
  if (hash.size() < 8) return false;
  bool digit = false;
  for (char c : hash) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
    digit = digit || std::isdigit(static_cast<unsigned char>(c));
  }
  return digit;
}

StaticFiles::StaticFiles(const std::string& dir) {
  const auto real = RealPath(dir);
  if (!real || !IsDirectory(*real)) throw ConfigError("--web", "'" + dir + "' is not a folder");
  root_ = *real;
  while (root_.size() > 1 && root_.back() == '/') root_.pop_back();
}

std::optional<StaticFile> StaticFiles::Find(const std::string& path) const {
  if (!IsSafeRequestPath(path)) return std::nullopt;
  std::string candidate = root_ + path;
  if (IsDirectory(candidate)) {
    if (candidate.back() != '/') candidate.push_back('/');
    candidate.append("index.html");
  }
  const auto real = RealPath(candidate);
  if (!real || real->compare(0, root_.size() + 1, root_ + "/") != 0 || !IsRegularFile(*real)) return std::nullopt;

  std::ifstream in(*real, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream body;
  body << in.rdbuf();
  StaticFile file;
  file.body = body.str();
  file.content_type = ContentTypeFor(*real);
  file.cache_control = IsHashedAssetName(*real) ? "public, max-age=31536000, immutable" : "no-cache";
  file.etag = ContentEtag(file.body);
  return file;
}

bool EtagMatches(const std::string& if_none_match, const std::string& etag) {
  size_t at = 0;
  while (at < if_none_match.size()) {
    size_t end = if_none_match.find(',', at);
    if (end == std::string::npos) end = if_none_match.size();
    std::string tag = if_none_match.substr(at, end - at);
    tag.erase(0, tag.find_first_not_of(" \t"));
    tag.erase(tag.find_last_not_of(" \t") + 1);
    if (tag.rfind("W/", 0) == 0) tag.erase(0, 2);  // weak comparison, as RFC 9110 asks for If-None-Match
    if (tag == "*" || tag == etag) return true;
    at = end + 1;
  }
  return false;
}

}  // namespace vt
