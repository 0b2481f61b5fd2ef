#pragma once
/// The errors the storage layer throws. db/ depends on SQLite only, so it has
/// its own field error; the server maps FieldError to 400/422 with its field and
/// the CLI prints it like vt::ConfigError.
#include <stdexcept>
#include <string>

namespace db {

/// An SQLite failure (I/O, corruption, constraint, busy after the timeout).
class Error : public std::runtime_error {
 public:
  Error(int code, const std::string& message) : std::runtime_error(message), code_(code) {}
  /// The SQLite result code (SQLITE_BUSY, SQLITE_CONSTRAINT, ...).
  int code() const { return code_; }

 private:
  int code_;
};

/// The file's schema (PRAGMA user_version) is newer than this build knows: the
/// file is left untouched; upgrade vesseltune instead.
class SchemaTooNewError : public Error {
 public:
  SchemaTooNewError(int found, int known);
  int found() const { return found_; }
  int known() const { return known_; }

 private:
  int found_;
  int known_;
};

/// Bad query input: an unknown filter or sort field, a malformed cursor, an
/// unknown channel, a bad limit. field() names it ("sort", "cursor", "colour").
class FieldError : public std::invalid_argument {
 public:
  FieldError(std::string field, const std::string& message)
      : std::invalid_argument(field + ": " + message), field_(std::move(field)), message_(message) {}
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }

 private:
  std::string field_;
  std::string message_;
};

}  // namespace db
