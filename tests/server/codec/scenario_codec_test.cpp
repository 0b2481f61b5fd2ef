// Scenario <-> JSON: every field both ways for every built-in and for random
// scenarios, the complete/patch rule, derived names, and errors by full path.
#include <gtest/gtest.h>

#include <random>

#include "engine/config_error.h"
#include "engine/vessels.h"
#include "server/codec/scenario_codec.h"
#include "server/codec/scenario_fields.h"
#include "server/codec/scenario_schema.h"

namespace vt {
namespace {

const ScenarioCatalog kBuiltins;  // the built-in scenarios alone

std::string FieldOf(const json& j, const std::string& field = "scenario") {
  try {
    ScenarioFromJson(j, kBuiltins, field);
  } catch (const ConfigError& e) {
    return e.field();
  }
  return "(accepted)";
}

TEST(ScenarioCodec, EveryBuiltinRoundTrips) {
  for (const std::string& name : ScenarioNames()) {
    const Scenario s = FindScenario(name);
    const json j = ScenarioToJson(s);
    const Scenario back = ScenarioFromJson(j, kBuiltins);
    EXPECT_EQ(ScenarioToJson(back), j) << name;
    EXPECT_EQ(back.name, name);
    EXPECT_FALSE(j.contains("base")) << "a built-in is written complete";
  }
}

TEST(ScenarioCodec, WritesTheNewFields) {
  const json supply = ScenarioToJson(FindScenario("supply-waypoints"));
  EXPECT_EQ(supply["reference"]["waypoints"].size(), 4u);
  EXPECT_EQ(supply["reference"]["waypoints"][1]["y"], 150.0);
  EXPECT_TRUE(supply["vessel"].contains("m23"));
  EXPECT_TRUE(supply["vessel"].contains("d22q"));
  EXPECT_TRUE(supply["disturbance"].contains("gauss_markov"));
  EXPECT_TRUE(supply["disturbance"]["waves"].contains("hs"));
  EXPECT_TRUE(supply["disturbance"]["current"].contains("direction"));
  EXPECT_FALSE(supply["reference"].contains("radius")) << "only the kind's fields";
  const json table = ScenarioToJson(FindScenario("cybership2-table"));
  EXPECT_EQ(table["reference"]["table"].size(), 7u);
  EXPECT_EQ(table["reference"]["table"][2]["psi"], 0.8);
}

double Uniform(std::mt19937_64& rng, double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(rng); }

Vec3 RandomVec(std::mt19937_64& rng, double lo, double hi) {
  return Vec3(Uniform(rng, lo, hi), Uniform(rng, lo, hi), Uniform(rng, lo, hi));
}

VesselParams RandomVessel(std::mt19937_64& rng) {
  VesselParams v;
  v.name = "v" + std::to_string(rng() % 1000);
  for (const VesselCoefficient& c : VesselCoefficients()) v.*c.field = Uniform(rng, 0.1, 50.0);
  v.m23 = Uniform(rng, -1.0, 1.0);
  v.m32 = Uniform(rng, -1.0, 1.0);
  return v;
}

Scenario RandomScenario(std::mt19937_64& rng, int i) {
  using K = ReferenceSpec::Kind;
  Scenario s = fields::BlankScenario();
  s.name = "random-" + std::to_string(i);
  s.description = "random scenario " + std::to_string(i);
  s.vessel = RandomVessel(rng);
  if (rng() % 2) s.controller_vessel = RandomVessel(rng);
  const K kind = fields::ReferenceKinds()[rng() % fields::ReferenceKinds().size()];
  ReferenceSpec& r = s.reference = fields::BlankReference(kind);
  for (const fields::Field<ReferenceSpec>& f : fields::ReferenceFields()) {
    if ((f.kinds & fields::Bit(kind)) == 0) continue;
    if (f.number) r.*f.number = Uniform(rng, std::max(f.min, -50.0) + 0.01, std::min(f.max, 50.0));
    if (f.integer) r.*f.integer = 1 + static_cast<int>(rng() % 9);
  }
  if (kind == K::kWaypoints) {
    for (int k = 0; k < 5; ++k) r.waypoints.push_back({Uniform(rng, 1, 100) + k * 100.0, Uniform(rng, -100, 100)});
  }
  if (kind == K::kTable) {
    for (int k = 0; k < 6; ++k) r.table.push_back({k * 10.0 + Uniform(rng, 0, 5), Uniform(rng, -9, 9), Uniform(rng, -9, 9), Uniform(rng, -3, 3)});
  }
  if (kind == K::kLemniscate && r.rate == 0.0) r.rate = 0.1;
  for (AxisSignal& a : s.disturbance.axes) {
    a.constant = Uniform(rng, -5, 5);
    for (int k = 0; k < static_cast<int>(rng() % 4); ++k) {
      a.harmonics.push_back({Uniform(rng, 0, 2), Uniform(rng, -1, 1), Uniform(rng, -1, 1)});
    }
  }
  s.disturbance.gauss_markov = {RandomVec(rng, 0, 3), RandomVec(rng, 1, 500), rng() % 1'000'000'007};
  s.disturbance.waves = {Uniform(rng, 0, 4), Uniform(rng, 3, 15), Uniform(rng, 1, 7), 1 + static_cast<int>(rng() % 50),
                         RandomVec(rng, -10, 10), rng() % 1000};
  s.disturbance.current = {Uniform(rng, 0, 1), Uniform(rng, -3, 3)};
  s.theta = RandomVec(rng, -5, 5);
  s.eta0 = RandomVec(rng, -5, 5);
  s.nu0 = RandomVec(rng, -1, 1);
  s.tau_max = RandomVec(rng, 1, 100);
  s.tau_min = RandomVec(rng, -100, -1);
  s.h = Uniform(rng, 0.001, 0.1);
  s.T = s.h * 1000.0;
  s.settle_time = Uniform(rng, 0, 100);
  return s;
}

TEST(ScenarioCodec, RandomScenariosRoundTripExactly) {
  std::mt19937_64 rng(14);
  for (int i = 0; i < 300; ++i) {
    const Scenario s = RandomScenario(rng, i);
    const json j = ScenarioToJson(s);
    Scenario back;
    ASSERT_NO_THROW(back = ScenarioFromJson(json::parse(j.dump()), kBuiltins)) << j.dump();
    EXPECT_EQ(ScenarioToJson(back), j);
    // Spot checks on the structs themselves, beyond the writer.
    EXPECT_EQ(back.vessel.m23, s.vessel.m23);
    EXPECT_EQ(back.controller_vessel.has_value(), s.controller_vessel.has_value());
    if (s.controller_vessel) EXPECT_EQ(back.controller_vessel->d33q, s.controller_vessel->d33q);
    EXPECT_EQ(back.disturbance.gauss_markov.seed, s.disturbance.gauss_markov.seed);
    EXPECT_EQ(back.disturbance.waves.gain, s.disturbance.waves.gain);
    EXPECT_EQ(back.reference.waypoints.size(), s.reference.waypoints.size());
    EXPECT_EQ(back.reference.table.size(), s.reference.table.size());
    EXPECT_EQ(back.h, s.h);
  }
}

TEST(ScenarioCodec, ACompleteScenarioNeedsItsRequiredFields) {
  json full = ScenarioToJson(FindScenario("calm"));
  full["name"] = "mine";
  ASSERT_EQ(FieldOf(full), "(accepted)");
  for (const char* key : {"name", "vessel", "reference", "tau_max", "tau_min", "T", "h"}) {
    json j = full;
    j.erase(key);
    EXPECT_EQ(FieldOf(j), std::string("scenario.") + key);
  }
  json j = full;
  j["vessel"].erase("m11");
  EXPECT_EQ(FieldOf(j), "scenario.vessel.m11");
  j = full;
  j["reference"].erase("rate");
  EXPECT_EQ(FieldOf(j), "scenario.reference.rate");
  // No silent CyberShip II: optional fields of a complete vessel default to 0.
  j = full;
  j["vessel"].erase("d23");
  EXPECT_EQ(ScenarioFromJson(j, kBuiltins).vessel.d23, 0.0);
  // Optional top-level fields take the documented defaults, not paper-case1's.
  j = full;
  j.erase("theta");
  j.erase("disturbance");
  const Scenario s = ScenarioFromJson(j, kBuiltins);
  EXPECT_EQ(s.theta, Vec3::Zero());
  EXPECT_EQ(s.disturbance.axes[0].harmonics.size(), 0u);
}

TEST(ScenarioCodec, APatchOverridesItsBaseAndIsNamedAfterIt) {
  const Scenario same = ScenarioFromJson({{"base", "calm"}, {"T", 10.0}}, kBuiltins);
  EXPECT_EQ(same.name, "calm") << "T, h and settle_time do not make another scenario";
  const Scenario changed = ScenarioFromJson({{"base", "calm"}, {"theta", {1.0, 1.0, 1.0}}}, kBuiltins);
  EXPECT_EQ(changed.name.substr(0, 5), "calm~");
  EXPECT_EQ(changed.name.size(), 13u);
  const json out = ScenarioToJson(changed);
  EXPECT_EQ(out["modified"], true);
  EXPECT_EQ(out["derived_from"], "calm");
  EXPECT_EQ(ScenarioFromJson(out, kBuiltins).name, changed.name) << "a written derived scenario reads back as itself";
  const Scenario named = ScenarioFromJson({{"base", "calm"}, {"name", "calm-heavy"}, {"theta", {1.0, 1.0, 1.0}}}, kBuiltins);
  EXPECT_EQ(named.name, "calm-heavy");
  // A patch's partial vessel keeps the base's other coefficients.
  const Scenario heavy = ScenarioFromJson({{"base", "calm"}, {"vessel", {{"m11", 40.0}}}}, kBuiltins);
  EXPECT_EQ(heavy.vessel.m11, 40.0);
  EXPECT_EQ(heavy.vessel.d23, FindScenario("calm").vessel.d23);
  // The same change gives the same name.
  EXPECT_EQ(ScenarioFromJson({{"base", "calm"}, {"vessel", {{"m11", 40.0}}}}, kBuiltins).name, heavy.name);
  EXPECT_NE(heavy.name, changed.name);
}

TEST(ScenarioCodec, AnOverrideObjectRenamesToo) {
  Scenario s = FindScenario("calm");
  ApplyScenarioOverrides(s, {{"h", 0.02}}, "overrides");
  EXPECT_EQ(s.name, "calm");
  ApplyScenarioOverrides(s, {{"disturbance", {{"gauss_markov", {{"sigma", {1.0, 1.0, 0.1}}}}}}}, "overrides");
  EXPECT_EQ(ScenarioRootName(s.name), "calm");
  EXPECT_NE(s.name, "calm");
  EXPECT_EQ(s.disturbance.gauss_markov.time_constant, Vec3::Constant(100.0));
}

TEST(ScenarioCodec, ControllerVesselStartsFromThePlant) {
  const Scenario s = ScenarioFromJson({{"base", "calm"}, {"controller_vessel", {{"m11", 25.8 * 1.2}}}}, kBuiltins);
  ASSERT_TRUE(s.controller_vessel);
  EXPECT_DOUBLE_EQ(s.controller_vessel->m11, 25.8 * 1.2);
  EXPECT_EQ(s.controller_vessel->m22, s.vessel.m22);
  EXPECT_NE(s.name, "calm");
  EXPECT_FALSE(ScenarioFromJson({{"base", s.name.empty() ? "calm" : "calm"}, {"controller_vessel", nullptr}}, kBuiltins).controller_vessel);
  EXPECT_EQ(ScenarioFromJson({{"base", "calm"}, {"vessel", "otter"}}, kBuiltins).vessel.m11, FindVessel("otter").params.m11);
}

TEST(ScenarioCodec, AnotherReferenceKindIsANewReference) {
  EXPECT_EQ(FieldOf({{"base", "calm"}, {"reference", {{"kind", "waypoints"}, {"speed", 0.1}}}}),
            "scenario.reference.waypoints");
  const Scenario s = ScenarioFromJson(
      {{"base", "calm"}, {"reference", {{"kind", "line"}, {"speed", 0.1}}}}, kBuiltins);
  EXPECT_EQ(s.reference.kind, ReferenceSpec::Kind::kLine);
  EXPECT_EQ(FieldOf({{"base", "calm"}, {"reference", {{"speed", 0.1}}}}), "scenario.reference.speed")
      << "speed is not a field of the base's circle";
}

TEST(ScenarioCodec, ErrorsNameTheFullPath) {
  const json way = ScenarioToJson(FindScenario("supply-waypoints"));
  json j = way;
  j["reference"]["waypoints"][3]["x"] = "far";
  EXPECT_EQ(FieldOf(j), "scenario.reference.waypoints[3].x");
  j = way;
  j["vessel"]["m11"] = -1.0;
  EXPECT_EQ(FieldOf(j), "scenario.vessel.m11");
  j = way;
  j["vessel"]["m23"] = 1e12;  // in its bounds, but M is no longer positive definite
  j["vessel"]["m32"] = 1e12;
  EXPECT_EQ(FieldOf(j), "scenario.vessel.m23");
  j = way;
  j["disturbance"]["gauss_markov"]["seed"] = 1.5;
  EXPECT_EQ(FieldOf(j), "scenario.disturbance.gauss_markov.seed");
  j = way;
  j["reference"]["waypoints"][1] = j["reference"]["waypoints"][0];
  EXPECT_EQ(FieldOf(j), "scenario.reference.waypoints[1]");
  EXPECT_EQ(FieldOf({{"base", "nope"}}), "scenario.base");
  EXPECT_EQ(FieldOf("nope", "scenarios[2]"), "scenarios[2]");
  EXPECT_EQ(FieldOf({{"base", "calm"}, {"vessel", {{"m111", 1.0}}}}), "scenario.vessel.m111");
  EXPECT_EQ(FieldOf({{"base", "calm"}, {"T", 0.0}}), "scenario.T");
  j = ScenarioToJson(FindScenario("calm"));
  j["theta"] = {1.0, 1.0, 1.0};
  EXPECT_EQ(FieldOf(j), "scenario.name") << "a built-in's name with other content";
}

TEST(ScenarioCodec, StoredNamesResolveThroughTheCatalogPassedIn) {
  EXPECT_EQ(FieldOf("mine"), "scenario");
  Scenario stored = FindScenario("calm");
  stored.name = "mine";
  stored.theta = Vec3::Constant(2.0);
  int asked = 0;
  const ScenarioCatalog catalog([&](const std::string& n) -> std::optional<Scenario> {
    ++asked;
    if (n == "mine") return stored;
    return std::nullopt;
  });
  EXPECT_EQ(ScenarioFromJson("mine", catalog).theta, stored.theta);
  EXPECT_EQ(ScenarioFromJson("calm", catalog).theta, Vec3::Zero()) << "built-ins first";
  EXPECT_EQ(asked, 1) << "a built-in's name never reaches the stored scenarios";
  const Scenario patched = ScenarioFromJson({{"base", "mine"}, {"vessel", {{"m11", 30.0}}}}, catalog);
  EXPECT_EQ(ScenarioRootName(patched.name), "mine");
  EXPECT_EQ(FieldOf("mine"), "scenario") << "a catalog of the built-ins alone does not know it";
  try {
    ScenarioFromJson("other", catalog, "scenarios[1]");
    ADD_FAILURE() << "an unknown name is an error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "scenarios[1]");
    EXPECT_NE(e.message().find("or a stored one"), std::string::npos) << e.message();
  }
}

TEST(ScenarioSchema, StatesTheTablesBoundsAndUnits) {
  const auto schema = ScenarioJsonSchema();
  EXPECT_EQ(schema["$schema"], "https://json-schema.org/draft/2020-12/schema");
  const auto& m11 = schema["$defs"]["vessel"]["properties"]["m11"];
  EXPECT_EQ(m11["x-unit"], "kg");
  EXPECT_EQ(m11["exclusiveMinimum"], 0.0);
  EXPECT_EQ(schema["$defs"]["reference"]["oneOf"].size(), fields::ReferenceKinds().size());
  EXPECT_EQ(schema["properties"]["h"]["maximum"], 1.0);
  EXPECT_EQ(schema["$defs"]["gauss_markov"]["required"], nlohmann::ordered_json::array({"sigma"}));
}

}  // namespace
}  // namespace vt
