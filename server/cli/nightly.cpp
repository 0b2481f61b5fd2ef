// vesseltune nightly: the scheduler of the compose service `nightly`. Once a
// day at NIGHTLY_AT (local time, TZ) it submits a tuning spec to a server and
// follows the job to its end, like `vesseltune tune --server`. The time of the
// last run is the server's (the latest job with the label), so a restart of
// either side neither loses nor repeats a night: a missed night runs once.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <thread>

#include "server/cli/commands.h"
#include "server/cli/common.h"
#include "engine/config_error.h"
#include "server/cli/nightly_schedule.h"
#include "server/cli/remote_tuning.h"

namespace vt {
namespace {

std::vector<OptionSpec> NightlyOptions() {
  return {
      {"server", true, false, "the server's URL, e.g. http://server:8080", "", "yes"},
      {"spec", true, false, "tuning spec JSON file (the POST /api/tunings body)", "", "yes"},
      {"label", true, false, "job label", "nightly"},
      {"at", true, false, "time of day HH:MM in the TZ time zone", "$NIGHTLY_AT, else 02:00"},
      {"token", true, false, "Bearer token for the server", "$VESSELTUNE_TOKEN"},
      {"once", false, false, "run one job now, follow it to the end and exit with its status"},
      {"fail-if-worse-than", true, false, "a result above this objective is a failure (exit 4)"},
      {"json", false, false, "print each job's result as one JSON object"},
  };
}

std::string Stamp(std::time_t t) {
  char buf[32];
  std::tm tm{};
  localtime_r(&t, &tm);
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M %Z", &tm);
  return buf;
}

int Run(const Args& args) {
  if (!args.Has("server")) throw ConfigError("--server", "is required");
  if (!args.Has("spec")) throw ConfigError("--spec", "is required");
  const char* env_at = std::getenv("NIGHTLY_AT");
  const std::string at_text = args.Get("at", env_at && *env_at ? env_at : "02:00");
  const TimeOfDay at = ParseTimeOfDay(at_text, args.Has("at") ? "--at" : "NIGHTLY_AT");
  const RemoteServer server{args.Get("server"), TokenFromArgs(args)};
  const std::string label = args.Get("label", "nightly");
  const json spec = ReadJsonFile(args.Get("spec"), "--spec");
  std::optional<double> threshold;
  if (args.Has("fail-if-worse-than")) threshold = args.GetNumber("fail-if-worse-than", 0.0);

  auto run_once = [&] {
    TuneProgress progress(stderr, TuneProgress::UseBar());
    return ReportRemoteOutcome(RunRemoteTuning(server, spec, label, progress), args.Has("json"), threshold);
  };
  if (args.Has("once")) return run_once();

  std::fprintf(stderr, "nightly: %s every day at %s (%s), label %s\n", args.Get("spec").c_str(), at_text.c_str(),
               std::getenv("TZ") ? std::getenv("TZ") : "local time", label.c_str());
  const std::time_t started = std::time(nullptr);
  for (;;) {
    std::time_t wake;
    try {
      const std::time_t now = std::time(nullptr);
      const ScheduleDecision d = DecideNightly(now, at, LatestJobTime(server, label), started);
      if (d.run_now) {
        const int status = run_once();
        std::fprintf(stderr, "nightly: job finished with status %d\n", status);
        continue;  // decide again: the job just submitted is now the latest
      }
      wake = d.wake_at;
      std::fprintf(stderr, "nightly: next run at %s\n", Stamp(wake).c_str());
    } catch (const ConfigError&) {
      throw;  // a spec the server rejects will not get better by waiting
    } catch (const std::exception& e) {
      std::fprintf(stderr, "nightly: %s; trying again in 60 s\n", e.what());
      wake = std::time(nullptr) + 60;
    }
    // Sleep in short slices so clock changes and a stop are noticed.
    while (std::time(nullptr) < wake) std::this_thread::sleep_for(std::chrono::seconds(std::min<long>(30, wake - std::time(nullptr))));
  }
}

}  // namespace

Command NightlyCommand() {
  return {"nightly",
          "submit a tuning job to a server every day at a time of day",
          "nightly --server URL --spec FILE [options]",
          "Submits a tuning job to a server every day at a time of day (docs/deploy.md).\n"
          "With --once: one job now, exit status as vesseltune tune.",
          NightlyOptions(),
          {"vesseltune nightly --server http://server:8080 --spec web/tuning/tlc.json --at 02:00"},
          false,
          Run};
}

}  // namespace vt
