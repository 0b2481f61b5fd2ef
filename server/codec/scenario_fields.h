#pragma once
/// The one table of scenario fields: for every JSON field of a scenario object
/// its key, type, unit, default, bounds, whether a complete object must give it,
/// and (for references) which kinds have it. The parser (scenario_codec.cpp)
/// and the JSON Schema (scenario_schema.cpp) are both generated from it, so
/// the bounds the server enforces and the bounds the schema states are the
/// same numbers. Cross-field rules (a positive-definite mass matrix, strictly
/// increasing table times, ...) stay in the engine's Validate* functions.
#include <cstdint>
#include <string>
#include <vector>

#include "engine/disturbance.h"
#include "engine/reference.h"
#include "engine/scenario.h"
#include "engine/vessel.h"

namespace vt::fields {

enum class Type { kNumber, kInteger, kVec3 };

/// One numeric field of a struct T (a double, an int, a seed or a Vec3 member).
template <class T>
struct Field {
  const char* key;
  Type type;
  const char* unit;         ///< the x-unit keyword; "" for none
  const char* title;
  const char* description;
  double default_value;     ///< all three elements for a Vec3
  double min, max;
  bool exclusive_min{false};
  bool required{false};     ///< a complete object (no base) must give it
  double T::*number{nullptr};
  Vec3 T::*vec{nullptr};
  int T::*integer{nullptr};
  std::uint64_t T::*seed{nullptr};
  /// Reference kinds having this field (bit per ReferenceSpec::Kind); all by default.
  unsigned kinds{~0u};
  /// Reference kinds needing it in a complete reference.
  unsigned required_kinds{0};
};

inline constexpr unsigned Bit(ReferenceSpec::Kind k) { return 1u << static_cast<unsigned>(k); }
/// Every reference kind, in display order.
const std::vector<ReferenceSpec::Kind>& ReferenceKinds();

/// The largest JSON integer every client reads exactly (2^53 - 1): the seeds' upper bound.
inline constexpr double kMaxSeed = 9007199254740991.0;
/// Most waypoints / table rows / harmonics one scenario may hold.
inline constexpr size_t kMaxPoints = 100000;
inline constexpr size_t kMaxHarmonics = 64;
inline constexpr size_t kMaxNameLength = 200;
inline constexpr size_t kMaxDescriptionLength = 2000;

const std::vector<Field<VesselParams>>& VesselFields();
const std::vector<Field<ReferenceSpec>>& ReferenceFields();
const std::vector<Field<Waypoint>>& WaypointFields();
const std::vector<Field<ReferenceRow>>& TableRowFields();
const std::vector<Field<Harmonic>>& HarmonicFields();
const std::vector<Field<AxisSignal>>& AxisFields();
const std::vector<Field<GaussMarkovSpec>>& GaussMarkovFields();
const std::vector<Field<WaveSpec>>& WaveFields();
const std::vector<Field<CurrentSpec>>& CurrentFields();
/// The numeric top-level fields (theta, eta0, nu0, tau_max, tau_min, T, h, settle_time).
const std::vector<Field<Scenario>>& ScenarioNumberFields();

/// The field of `table` named `key` that a reference of `kind` has, or null.
template <class T>
const Field<T>* FindField(const std::vector<Field<T>>& table, const std::string& key, unsigned kind_bit = ~0u) {
  for (const Field<T>& f : table) {
    if (key == f.key && (f.kinds & kind_bit) != 0) return &f;
  }
  return nullptr;
}

/// A complete scenario's starting point: every optional field at its table
/// default (not the engine's CyberShip II defaults), required ones zero.
Scenario BlankScenario();
ReferenceSpec BlankReference(ReferenceSpec::Kind kind);
VesselParams BlankVessel();
GaussMarkovSpec BlankGaussMarkov();
WaveSpec BlankWaves();
CurrentSpec BlankCurrent();

}  // namespace vt::fields
