#pragma once
/// The bytes of the MPI work queue's messages, written out field by field in
/// little-endian order (doubles as their IEEE-754 bit patterns), so an outcome
/// computed on another machine is bit for bit what a local thread would have
/// handed back, whatever the byte order or padding of either side.
///
///   task:   u64 id, u64 scenario, u8 keep_records, u32 n, n x (u32 length, name bytes, f64 value)
///   answer: u64 id, u8 status (0 ok, 1 error), then
///           ok:    f64 cost, the Metrics fields in declaration order (Axis3 = 3 x f64, long = i64,
///                  bool = u8), u32 channels, u64 samples, channels x (u64 n, n x f64)
///           error: u32 length, message bytes
/// Decoding checks every length against the bytes left and throws WireError
/// on anything malformed; it never reads past the buffer.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tuning/search_space.h"
#include "tuning/task_evaluator.h"

namespace vt {

class WireError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct WireTask {
  uint64_t id{0};
  uint64_t scenario{0};
  bool keep_records{false};
  ParamMap params;
};

struct WireAnswer {
  enum class Status : uint8_t { kOk = 0, kError = 1 };
  uint64_t id{0};
  Status status{Status::kOk};
  ScenarioOutcome outcome;  ///< kOk: everything but the scenario's name (the coordinator has it)
  std::string error;        ///< kError: what the task threw
};

std::vector<unsigned char> EncodeTask(const WireTask& task);
WireTask DecodeTask(const std::vector<unsigned char>& bytes);
std::vector<unsigned char> EncodeAnswer(const WireAnswer& answer);
WireAnswer DecodeAnswer(const std::vector<unsigned char>& bytes);

}  // namespace vt
