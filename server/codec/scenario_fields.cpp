#include "server/codec/scenario_fields.h"

#include <limits>

namespace vt::fields {
namespace {

using K = ReferenceSpec::Kind;
constexpr unsigned kCircle = Bit(K::kCircle), kLine = Bit(K::kLine), kPoint = Bit(K::kPoint);
constexpr unsigned kLem = Bit(K::kLemniscate), kWp = Bit(K::kWaypoints), kLawn = Bit(K::kLawnmower);
constexpr unsigned kStart = kCircle | kLine | kPoint | kLem | kWp | kLawn;  // every kind but the table
constexpr double kMaxLoad = 1e9;  // the engine's bound on any load (N or N m)

template <class T>
Field<T> Num(const char* key, double T::*m, const char* unit, const char* title, const char* doc, double def,
             double lo, double hi, bool required = false) {
  Field<T> f{key, Type::kNumber, unit, title, doc, def, lo, hi};
  f.number = m;
  f.required = required;
  return f;
}

template <class T>
Field<T> Vec(const char* key, Vec3 T::*m, const char* unit, const char* title, const char* doc, double def,
             double lo, double hi, bool required = false) {
  Field<T> f{key, Type::kVec3, unit, title, doc, def, lo, hi};
  f.vec = m;
  f.required = required;
  return f;
}

template <class T>
Field<T> Int(const char* key, int T::*m, const char* title, const char* doc, double def, double lo, double hi,
             bool required = false) {
  Field<T> f{key, Type::kInteger, "", title, doc, def, lo, hi};
  f.integer = m;
  f.required = required;
  return f;
}

template <class T>
Field<T> Seed(std::uint64_t T::*m, const char* doc) {
  Field<T> f{"seed", Type::kInteger, "", "Seed", doc, 1.0, 0.0, kMaxSeed};
  f.seed = m;
  return f;
}

/// A reference field: the kinds having it and the kinds needing it.
Field<ReferenceSpec> Ref(Field<ReferenceSpec> f, unsigned kinds, unsigned required_kinds) {
  f.kinds = kinds;
  f.required_kinds = required_kinds;
  return f;
}

}  // namespace

const std::vector<ReferenceSpec::Kind>& ReferenceKinds() {
  static const std::vector<K> kinds = {K::kCircle,    K::kLine,      K::kPoint, K::kLemniscate,
                                       K::kWaypoints, K::kLawnmower, K::kTable};
  return kinds;
}

const std::vector<Field<VesselParams>>& VesselFields() {
  // Bounds as ValidateVessel's; the six diagonal terms and the length are what
  // a vessel cannot do without, the couplings and quadratic terms default to 0.
  static const std::vector<Field<VesselParams>> table = [] {
    std::vector<Field<VesselParams>> t;
    for (const VesselCoefficient& c : VesselCoefficients()) {
      const std::string n = c.name;
      const bool mass = n == "m11" || n == "m22" || n == "m33";
      const bool quadratic = n == "d11q" || n == "d22q" || n == "d33q";
      const bool length = n == "length";
      const bool required = mass || length || n == "d11" || n == "d22" || n == "d33";
      Field<VesselParams> f = Num<VesselParams>(c.name, c.field, c.unit, c.name, c.doc, 0.0,
                                                mass ? 0.0 : (quadratic ? 0.0 : (length ? 1e-3 : -1e12)),
                                                length ? 1e4 : 1e12, required);
      f.exclusive_min = mass;
      t.push_back(f);
    }
    return t;
  }();
  return table;
}

const std::vector<Field<ReferenceSpec>>& ReferenceFields() {
  static const std::vector<Field<ReferenceSpec>> table = {
      Ref(Num<ReferenceSpec>("radius", &ReferenceSpec::radius, "m", "Radius",
                             "circle radius; lemniscate half-length a (x = a sin(w t), y = a/2 sin(2 w t))", 2.5, 0.0,
                             1e6),
          kCircle | kLem, kCircle | kLem),
      Ref(Num<ReferenceSpec>("rate", &ReferenceSpec::rate, "rad/s", "Rate",
                             "angular rate w along the circle / lemniscate (negative turns the other way; a "
                             "lemniscate needs rate != 0)",
                             0.02, -10.0, 10.0),
          kCircle | kLem, kCircle | kLem),
      Ref(Num<ReferenceSpec>("x0", &ReferenceSpec::x0, "m", "Start x", "start (or station) x in the earth frame",
                             0.0, -1e6, 1e6),
          kStart, 0),
      Ref(Num<ReferenceSpec>("y0", &ReferenceSpec::y0, "m", "Start y", "start (or station) y in the earth frame",
                             0.0, -1e6, 1e6),
          kStart, 0),
      Ref(Num<ReferenceSpec>("psi0", &ReferenceSpec::psi0, "rad", "Start heading",
                             "start heading (circle, line, lemniscate: the rotation of the path; point: the "
                             "station heading; lawnmower: the direction of the first leg)",
                             0.0, -1e3, 1e3),
          kCircle | kLine | kPoint | kLem | kLawn, 0),
      Ref(Num<ReferenceSpec>("speed", &ReferenceSpec::speed, "m/s", "Speed",
                             "speed along the line (negative: backwards)", 0.05, -1e3, 1e3),
          kLine, kLine),
      [] {
        Field<ReferenceSpec> f = Num<ReferenceSpec>("speed", &ReferenceSpec::speed, "m/s", "Speed",
                                                    "constant path speed of the schedule", 0.05, 0.0, 1e3);
        f.exclusive_min = true;
        return Ref(f, kWp | kLawn, kWp | kLawn);
      }(),
      Ref(Num<ReferenceSpec>("smoothing", &ReferenceSpec::smoothing, "s", "Smoothing",
                             "time constant of the critically damped third-order filter that makes eta_d, its "
                             "velocity and acceleration continuous",
                             5.0, 1e-3, 1e4),
          kWp | kLawn, 0),
      Ref(Num<ReferenceSpec>("leg_length", &ReferenceSpec::leg_length, "m", "Leg length", "length of each survey leg",
                             20.0, 1e-3, 1e6),
          kLawn, kLawn),
      Ref(Num<ReferenceSpec>("spacing", &ReferenceSpec::spacing, "m", "Spacing",
                             "distance between survey legs (positive: the second leg lies to the left)", 5.0, -1e6,
                             1e6),
          kLawn, kLawn),
      Ref(Int<ReferenceSpec>("legs", &ReferenceSpec::legs, "Legs", "number of survey legs", 4, 1, 1000), kLawn, kLawn),
  };
  return table;
}

const std::vector<Field<Waypoint>>& WaypointFields() {
  static const std::vector<Field<Waypoint>> table = {
      Num<Waypoint>("x", &Waypoint::x, "m", "x", "earth-frame x", 0.0, -1e6, 1e6, true),
      Num<Waypoint>("y", &Waypoint::y, "m", "y", "earth-frame y", 0.0, -1e6, 1e6, true),
  };
  return table;
}

const std::vector<Field<ReferenceRow>>& TableRowFields() {
  static const std::vector<Field<ReferenceRow>> table = {
      Num<ReferenceRow>("t", &ReferenceRow::t, "s", "t", "time; strictly increasing", 0.0, -1e9, 1e9, true),
      Num<ReferenceRow>("x", &ReferenceRow::x, "m", "x", "earth-frame x", 0.0, -1e6, 1e6, true),
      Num<ReferenceRow>("y", &ReferenceRow::y, "m", "y", "earth-frame y", 0.0, -1e6, 1e6, true),
      Num<ReferenceRow>("psi", &ReferenceRow::psi, "rad", "psi",
                        "heading; unwrapped on load so consecutive rows differ by less than pi", 0.0, -1e6, 1e6,
                        true),
  };
  return table;
}

const std::vector<Field<Harmonic>>& HarmonicFields() {
  static const std::vector<Field<Harmonic>> table = {
      Num<Harmonic>("omega", &Harmonic::omega, "rad/s", "omega", "angular frequency", 0.0, -1e4, 1e4, true),
      Num<Harmonic>("sin_amp", &Harmonic::sin_amp, "N or N m", "sin amplitude", "amplitude of sin(omega t)", 0.0,
                    -kMaxLoad, kMaxLoad),
      Num<Harmonic>("cos_amp", &Harmonic::cos_amp, "N or N m", "cos amplitude", "amplitude of cos(omega t)", 0.0,
                    -kMaxLoad, kMaxLoad),
  };
  return table;
}

const std::vector<Field<AxisSignal>>& AxisFields() {
  static const std::vector<Field<AxisSignal>> table = {
      Num<AxisSignal>("constant", &AxisSignal::constant, "N or N m", "Constant", "constant load on this axis", 0.0,
                      -kMaxLoad, kMaxLoad),
  };
  return table;
}

const std::vector<Field<GaussMarkovSpec>>& GaussMarkovFields() {
  static const std::vector<Field<GaussMarkovSpec>> table = {
      Vec<GaussMarkovSpec>("sigma", &GaussMarkovSpec::sigma, "N, N, N m", "Standard deviation",
                           "stationary standard deviation per axis (0 = off)", 0.0, 0.0, kMaxLoad, true),
      Vec<GaussMarkovSpec>("time_constant", &GaussMarkovSpec::time_constant, "s", "Correlation time",
                           "correlation time T_c per axis (x' = -x / T_c + w)", 100.0, 0.1, 1e7),
      Seed<GaussMarkovSpec>(&GaussMarkovSpec::seed, "the same seed gives the same series"),
  };
  return table;
}

const std::vector<Field<WaveSpec>>& WaveFields() {
  static const std::vector<Field<WaveSpec>> table = {
      Num<WaveSpec>("hs", &WaveSpec::hs, "m", "Significant wave height", "H_s of the JONSWAP spectrum (0 = off)", 0.0,
                    0.0, 100.0, true),
      Num<WaveSpec>("tp", &WaveSpec::tp, "s", "Peak period", "T_p of the spectrum", 8.0, 0.1, 100.0),
      Num<WaveSpec>("gamma", &WaveSpec::gamma, "", "Peak enhancement", "JONSWAP gamma (1 = Pierson-Moskowitz)", 3.3,
                    1.0, 10.0),
      Int<WaveSpec>("components", &WaveSpec::components, "Components",
                    "number of sinusoids, equally spaced over [0.5, 3] w_p", 30, 1, 1000),
      Vec<WaveSpec>("gain", &WaveSpec::gain, "N/m, N/m, N m/m", "Gain", "load per metre of wave elevation per axis",
                    0.0, -kMaxLoad, kMaxLoad),
      Seed<WaveSpec>(&WaveSpec::seed, "seeds the phases (uniform in [0, 2 pi), independent per axis)"),
  };
  return table;
}

const std::vector<Field<CurrentSpec>>& CurrentFields() {
  static const std::vector<Field<CurrentSpec>> table = {
      Num<CurrentSpec>("speed", &CurrentSpec::speed, "m/s", "Current speed", "V_c (0 = off)", 0.0, 0.0, 100.0, true),
      Num<CurrentSpec>("direction", &CurrentSpec::direction, "rad", "Current direction",
                       "beta_c: the direction it flows towards, from the x axis", 0.0, -1e3, 1e3),
  };
  return table;
}

const std::vector<Field<Scenario>>& ScenarioNumberFields() {
  static const std::vector<Field<Scenario>> table = [] {
    std::vector<Field<Scenario>> t = {
        Vec<Scenario>("theta", &Scenario::theta, "", "theta",
                      "unmodelled-dynamics gains of Xi(nu) per axis (the paper's theta)", 0.0, -100.0, 100.0),
        Vec<Scenario>("eta0", &Scenario::eta0, "m, m, rad", "Initial pose", "initial x, y, psi", 0.0, -1e6, 1e6),
        Vec<Scenario>("nu0", &Scenario::nu0, "m/s, m/s, rad/s", "Initial velocity", "initial u, v, r", 0.0, -1e3,
                      1e3),
        Vec<Scenario>("tau_max", &Scenario::tau_max, "N, N, N m", "Upper actuator limits",
                      "largest surge force, sway force, yaw moment", 10.0, 0.0, 1e12, true),
        Vec<Scenario>("tau_min", &Scenario::tau_min, "N, N, N m", "Lower actuator limits",
                      "smallest (most negative) surge force, sway force, yaw moment", -10.0, -1e12, 0.0, true),
        Num<Scenario>("T", &Scenario::T, "s", "Horizon", "simulated time; T / h steps at most 10,000,000", 300.0, 0.0,
                      1e9, true),
        Num<Scenario>("h", &Scenario::h, "s", "Step", "controller sample time = plant step", 0.01, 1e-6, 1.0, true),
        Num<Scenario>("settle_time", &Scenario::settle_time, "s", "Settle time",
                      "max |e| is taken over t >= settle_time", 60.0, 0.0, 1e9),
    };
    t[5].exclusive_min = true;  // T > 0 (and T >= h, checked with h)
    return t;
  }();
  return table;
}

namespace {

// Out of line: inlined, GCC 12 warns (-Warray-bounds) about the Vec3 store in
// instantiations for structs without a Vec3 member, where it can never run.
[[gnu::noinline]] void SetConstant(Vec3& v, double value) { v = Vec3::Constant(value); }

template <class T>
void SetDefaults(T& target, const std::vector<Field<T>>& table, unsigned kind_bit = ~0u) {
  for (const Field<T>& f : table) {
    if ((f.kinds & kind_bit) == 0) continue;
    if (f.number) target.*f.number = f.default_value;
    if (f.vec) SetConstant(target.*f.vec, f.default_value);
    if (f.integer) target.*f.integer = static_cast<int>(f.default_value);
    if (f.seed) target.*f.seed = static_cast<std::uint64_t>(f.default_value);
  }
}

}  // namespace

ReferenceSpec BlankReference(ReferenceSpec::Kind kind) {
  // Fields the kind does not have keep the engine's defaults (they are never
  // read for that kind, and never written).
  ReferenceSpec r;
  r.kind = kind;
  SetDefaults(r, ReferenceFields(), Bit(kind));
  return r;
}

VesselParams BlankVessel() {
  VesselParams v;
  v.name = "custom";
  SetDefaults(v, VesselFields());
  return v;
}

GaussMarkovSpec BlankGaussMarkov() {
  GaussMarkovSpec g;
  SetDefaults(g, GaussMarkovFields());
  return g;
}

WaveSpec BlankWaves() {
  WaveSpec w;
  SetDefaults(w, WaveFields());
  return w;
}

CurrentSpec BlankCurrent() {
  CurrentSpec c;
  SetDefaults(c, CurrentFields());
  return c;
}

Scenario BlankScenario() {
  Scenario s;
  s.vessel = BlankVessel();
  s.reference = BlankReference(ReferenceSpec::Kind::kCircle);
  s.disturbance = NoDisturbance();
  SetDefaults(s, ScenarioNumberFields());
  return s;
}

}  // namespace vt::fields
