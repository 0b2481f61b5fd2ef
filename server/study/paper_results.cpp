#include "server/study/paper_results.h"

namespace vt {

const PaperEntry* PaperCase::Find(const std::string& controller) const {
  for (const PaperEntry& e : entries) {
    if (e.controller == controller) return &e;
  }
  return nullptr;
}

const std::vector<std::string>& StudyControllers() {
  static const std::vector<std::string> names = {"tlc", "backstepping", "adsmc", "pid"};
  return names;
}

const std::vector<PaperCase>& PaperCases() {
  static const std::vector<PaperCase> cases = {
      {"paper-case1",
       "Table 3",
       {{"tlc", {2.991, 2.643, 0.102}, {0, 0, 0}},
        {"backstepping", {44.77, 53.32, 2.427}, {6.68, 4.96, 4.2}},
        {"adsmc", {44.6, 76.49, 4.369}, {6.7, 3.46, 2.33}},
        {"pid", {59.92, 81.02, 3.574}, {4.99, 3.26, 2.85}}}},
      {"paper-case2",
       "Table 4",
       {{"tlc", {3.428, 7.493, 1.141}, {0, 0, 0}},
        {"backstepping", {451.4, 533.6, 24.62}, {0.76, 1.40, 4.63}},
        {"adsmc", {88.36, 162, 16.87}, {3.88, 4.63, 6.76}},
        {"pid", {600.4, 812.6, 34.93}, {0.57, 0.92, 3.27}}}},
  };
  return cases;
}

}  // namespace vt
