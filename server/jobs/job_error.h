#pragma once
/// What a job operation refuses, by kind; the HTTP routes map each kind to a
/// status and the CLI prints the message.
#include <stdexcept>
#include <string>

namespace vt {

class JobError : public std::runtime_error {
 public:
  enum class Kind {
    kNotFound,     ///< no job with that id
    kConflict,     ///< the job is not in a state that allows this
    kUnavailable,  ///< the pool's queue is full or it is stopping
  };
  JobError(Kind kind, const std::string& message, std::string field = "")
      : std::runtime_error(message), kind_(kind), field_(std::move(field)) {}
  Kind kind() const { return kind_; }
  const std::string& field() const { return field_; }

 private:
  Kind kind_;
  std::string field_;
};

}  // namespace vt
