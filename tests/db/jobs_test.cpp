// Tuning jobs and evaluations: best so far, no double counting, status
// changes, labels, and start-up recovery.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "db/job_owner.h"
#include "test_support.h"

namespace {

using vt_test::TempDir;

db::NewEvaluation Eval(int64_t index, double objective) {
  db::NewEvaluation e;
  e.index = index;
  e.objective = objective;
  e.params_json = "{\"omega_11\":" + std::to_string(index) + "}";
  e.metrics_json = "{\"itae\":[" + std::to_string(objective) + ",0,0]}";
  return e;
}

class Jobs : public ::testing::Test {
 protected:
  TempDir dir_;
  db::Database database_{dir_.File("jobs.db")};
};

TEST_F(Jobs, AppendKeepsTheLowestObjectiveAsBestSoFar) {
  const int64_t job = database_.CreateJob(vt_test::MakeJob("l", db::JobStatus::kQueued, R"({"controller":"tlc"})"));
  const double objectives[] = {5.0, 3.0, 4.0, 3.0, 1.0, 2.0};
  const bool new_best[] = {true, true, false, false, true, false};
  for (int i = 0; i < 6; ++i) {
    const auto r = database_.AppendEvaluation(job, Eval(i, objectives[i]));
    EXPECT_EQ(r.new_best, new_best[i]) << i;
    EXPECT_EQ(r.evaluations, i + 1);
  }
  const auto j = database_.GetJob(job);
  ASSERT_TRUE(j);
  EXPECT_EQ(j->evaluations, 6);
  EXPECT_EQ(j->best_objective, 1.0);
  EXPECT_EQ(j->best_index, 4);
  EXPECT_EQ(j->best_params_json, "{\"omega_11\":4}");
  EXPECT_EQ(j->spec_json, R"({"controller":"tlc"})");
}

TEST_F(Jobs, AnIndexStoredTwiceIsRefusedAndCountedOnce) {
  const int64_t job = database_.CreateJob({});
  database_.AppendEvaluation(job, Eval(0, 2.0));
  EXPECT_THROW(database_.AppendEvaluation(job, Eval(0, 1.0)), db::Error);
  const auto j = database_.GetJob(job);
  EXPECT_EQ(j->evaluations, 1);
  EXPECT_EQ(j->best_objective, 2.0);  // the refused one did not touch the best either
  EXPECT_EQ(database_.AllEvaluations(job).size(), 1u);
}

TEST_F(Jobs, AnEvaluationWithItsRunStoresBothAtomicallyAndLinksTheBest) {
  const int64_t job = database_.CreateJob({});
  auto s = vt_test::MakeSyntheticRun(3, 3, 20);
  const auto r = database_.AppendEvaluation(job, Eval(0, 1.0), &s.run);
  ASSERT_TRUE(r.run_id);
  EXPECT_TRUE(database_.GetRun(*r.run_id));
  EXPECT_EQ(database_.GetJob(job)->best_run_id, r.run_id);
  EXPECT_EQ(database_.AllEvaluations(job)[0].run_id, r.run_id);
  // A failing evaluation (duplicate index) does not leave its run behind.
  auto again = vt_test::MakeSyntheticRun(4, 3, 20);
  EXPECT_THROW(database_.AppendEvaluation(job, Eval(0, 0.5), &again.run), db::Error);
  EXPECT_EQ(database_.CountRuns(), 1);
}

TEST_F(Jobs, EvaluationsArePaginatedByIndex) {
  const int64_t job = database_.CreateJob({});
  for (int i = 0; i < 100; ++i) database_.AppendEvaluation(job, Eval(i, 100.0 - i));
  std::vector<int64_t> seen;
  std::string cursor;
  do {
    const auto page = database_.ListEvaluations(job, 37, cursor);
    for (const auto& e : page.items) seen.push_back(e.index);
    cursor = page.next_cursor;
  } while (!cursor.empty());
  ASSERT_EQ(seen.size(), 100u);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(seen[i], i);
  const auto all = database_.AllEvaluations(job);
  ASSERT_EQ(all.size(), 100u);
  EXPECT_EQ(all[7].objective, 93.0);
  EXPECT_EQ(all[7].params_json, "{\"omega_11\":7}");
  EXPECT_EQ(all[7].job_id, job);
}

TEST_F(Jobs, StatusChangesSetTheTimestampsAndHonourTheExpectedStatus) {
  const int64_t job = database_.CreateJob({});
  auto j = database_.GetJob(job);
  EXPECT_EQ(j->status, db::JobStatus::kQueued);
  EXPECT_FALSE(j->started_at_ms);
  ASSERT_TRUE(database_.SetJobStatus(job, db::JobStatus::kRunning));
  j = database_.GetJob(job);
  EXPECT_EQ(j->status, db::JobStatus::kRunning);
  ASSERT_TRUE(j->started_at_ms);
  EXPECT_FALSE(j->finished_at_ms);

  // Cancel only from queued/running: a done job is a conflict.
  const db::JobStatus cancellable[] = {db::JobStatus::kQueued, db::JobStatus::kRunning};
  ASSERT_TRUE(database_.SetJobStatus(job, db::JobStatus::kDone));
  EXPECT_FALSE(database_.SetJobStatus(job, db::JobStatus::kCancelled, cancellable));
  j = database_.GetJob(job);
  EXPECT_EQ(j->status, db::JobStatus::kDone);
  EXPECT_TRUE(j->finished_at_ms);
  EXPECT_FALSE(database_.SetJobStatus(job + 100, db::JobStatus::kRunning));

  const int64_t failing = database_.CreateJob({});
  database_.SetJobStatus(failing, db::JobStatus::kRunning);
  database_.SetJobStatus(failing, db::JobStatus::kFailed, {}, "scenario: unknown");
  EXPECT_EQ(database_.GetJob(failing)->error, "scenario: unknown");
  database_.SetJobResult(failing, R"({"baseline":{"objective":3}})");
  EXPECT_EQ(database_.GetJob(failing)->result_json, R"({"baseline":{"objective":3}})");
}

TEST_F(Jobs, ListingByLabelFindsTheNewestFirst) {
  const int64_t a = database_.CreateJob(vt_test::MakeJob("nightly"));
  database_.CreateJob(vt_test::MakeJob("adhoc"));
  const int64_t c = database_.CreateJob(vt_test::MakeJob("nightly"));
  const auto page = database_.ListJobs(db::JobQuery::FromParams({{"label", "nightly"}, {"limit", "1"}}));
  ASSERT_EQ(page.items.size(), 1u);
  EXPECT_EQ(page.items[0].id, c);
  ASSERT_FALSE(page.next_cursor.empty());
  auto q = db::JobQuery::FromParams({{"label", "nightly"}, {"limit", "1"}});
  q.cursor = page.next_cursor;
  const auto next = database_.ListJobs(q);
  ASSERT_EQ(next.items.size(), 1u);
  EXPECT_EQ(next.items[0].id, a);
  EXPECT_TRUE(next.next_cursor.empty());
  EXPECT_EQ(database_.ListJobs(db::JobQuery::FromParams({{"status", "queued"}})).items.size(), 3u);
  EXPECT_EQ(database_.ListJobs(db::JobQuery::FromParams({{"status", "running"}})).items.size(), 0u);
}

// The job's process dies mid-run: a forked child sets it running, stores
// evaluations and is killed.
int64_t JobOfAKilledProcess(const std::string& path, int evaluations) {
  int64_t job;
  {
    db::Database d(path);
    job = d.CreateJob(vt_test::MakeJob("nightly"));
  }
  const pid_t pid = fork();
  if (pid == 0) {
    try {
      db::Database d(path);
      d.SetJobStatus(job, db::JobStatus::kRunning);
      for (int i = 0; i < evaluations; ++i) d.AppendEvaluation(job, Eval(i, 10.0 - i));
    } catch (...) {
      _exit(2);
    }
    kill(getpid(), SIGKILL);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status));
  return job;
}

TEST_F(Jobs, RecoveryMarksAJobOfADeadProcessInterruptedWithEvaluationsIntact) {
  const int64_t running = JobOfAKilledProcess(dir_.File("jobs.db"), 5);
  const int64_t queued = database_.CreateJob({});
  const int64_t done = database_.CreateJob({});
  database_.SetJobStatus(done, db::JobStatus::kDone);
  ASSERT_EQ(database_.GetJob(running)->status, db::JobStatus::kRunning);

  std::vector<int64_t> recovered;
  {
    db::Database reopened(dir_.File("jobs.db"));  // as a restarted server would
    recovered = reopened.RecoverInterruptedJobs();
  }
  EXPECT_EQ(recovered, std::vector<int64_t>{running});
  const auto j = database_.GetJob(running);
  EXPECT_EQ(j->status, db::JobStatus::kInterrupted);
  EXPECT_TRUE(j->finished_at_ms);
  EXPECT_EQ(j->evaluations, 5);
  EXPECT_EQ(j->best_objective, 6.0);
  EXPECT_EQ(database_.AllEvaluations(running).size(), 5u);
  EXPECT_EQ(database_.GetJob(queued)->status, db::JobStatus::kQueued);
  EXPECT_EQ(database_.GetJob(done)->status, db::JobStatus::kDone);

  // Resume: interrupted -> running clears finished_at and keeps the first start.
  const db::JobStatus resumable[] = {db::JobStatus::kInterrupted};
  const auto started = j->started_at_ms;
  ASSERT_TRUE(database_.SetJobStatus(running, db::JobStatus::kRunning, resumable));
  EXPECT_FALSE(database_.GetJob(running)->finished_at_ms);
  EXPECT_EQ(database_.GetJob(running)->started_at_ms, started);
  EXPECT_EQ(database_.GetJob(running)->owner, db::CurrentJobOwner());
  database_.AppendEvaluation(running, Eval(5, 1.0));
  EXPECT_EQ(database_.GetJob(running)->evaluations, 6);

  const auto counts = database_.CountJobsByStatus();
  EXPECT_EQ(counts.size(), 6u);
  EXPECT_EQ(counts.at("running"), 1);
  EXPECT_EQ(counts.at("queued"), 1);
  EXPECT_EQ(counts.at("done"), 1);
  EXPECT_EQ(counts.at("failed"), 0);
}

TEST_F(Jobs, RecoveryLeavesTheJobOfALiveProcessRunning) {
  // This process runs it, as a `vesseltune tune` would while a server restarts.
  const int64_t mine = database_.CreateJob(vt_test::MakeJob("", db::JobStatus::kRunning));
  db::Database server(dir_.File("jobs.db"));
  EXPECT_TRUE(server.RecoverInterruptedJobs().empty());
  EXPECT_EQ(database_.GetJob(mine)->status, db::JobStatus::kRunning);
}

TEST_F(Jobs, RecoveryOfAnotherHostsJobWaitsUntilItIsStale) {
  const int64_t fresh = database_.CreateJob(vt_test::MakeJob("", db::JobStatus::kRunning));
  const int64_t stale = database_.CreateJob(vt_test::MakeJob("", db::JobStatus::kRunning));
  const int64_t ownerless = database_.CreateJob(vt_test::MakeJob("", db::JobStatus::kRunning));
  auto& c = database_.connection();
  const int64_t now = db::NowMs();
  c.Exec("UPDATE tuning_jobs SET owner = 'other-container|1|42', updated_at = " + std::to_string(now) +
         " WHERE id = " + std::to_string(fresh));
  c.Exec("UPDATE tuning_jobs SET owner = 'other-container|1|42', updated_at = " + std::to_string(now - 3'600'000) +
         " WHERE id = " + std::to_string(stale));
  c.Exec("UPDATE tuning_jobs SET owner = '' WHERE id = " + std::to_string(ownerless));
  EXPECT_EQ(database_.RecoverInterruptedJobs(), (std::vector<int64_t>{stale, ownerless}));
  EXPECT_EQ(database_.GetJob(fresh)->status, db::JobStatus::kRunning);
}

TEST(JobOwner, ThisProcessIsAliveAndADeadOrReusedPidIsGone) {
  const std::string me = db::CurrentJobOwner();
  EXPECT_FALSE(db::JobOwnerIsGone(me, 0, 0, 1));
  const std::string host = me.substr(0, me.find('|'));
  const std::string start = me.substr(me.rfind('|') + 1);
  EXPECT_TRUE(db::JobOwnerIsGone(host + "|" + std::to_string(getpid()) + "|1", 0, 0, 1));  // same pid, another start
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  EXPECT_TRUE(db::JobOwnerIsGone(host + "|" + std::to_string(child) + "|" + start, 0, 0, 1));
  EXPECT_TRUE(db::JobOwnerIsGone("garbage", 0, 0, 1));
}

TEST_F(Jobs, DeletingAJobDeletesItsEvaluations) {
  const int64_t job = database_.CreateJob({});
  database_.AppendEvaluation(job, Eval(0, 1.0));
  EXPECT_TRUE(database_.DeleteJob(job));
  EXPECT_FALSE(database_.GetJob(job));
  EXPECT_EQ(database_.connection().QueryInt("SELECT count(*) FROM evaluations"), 0);
}

TEST_F(Jobs, ComparisonsKeepTheirRunsInOrder) {
  std::vector<int64_t> ids;
  for (uint64_t i = 0; i < 3; ++i) {
    auto s = vt_test::MakeSyntheticRun(i, 1, 1);
    ids.push_back(database_.InsertRun(s.run));
  }
  const int64_t c1 = database_.InsertComparison("first", R"({"controllers":["pid"]})", {ids[2], ids[0]});
  const int64_t c2 = database_.InsertComparison("second", "{}", {ids[1]});
  const auto c = database_.GetComparison(c1);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->label, "first");
  EXPECT_EQ(c->spec_json, R"({"controllers":["pid"]})");
  EXPECT_EQ(c->run_ids, (std::vector<int64_t>{ids[2], ids[0]}));
  const auto page = database_.ListComparisons(1, "");
  ASSERT_EQ(page.items.size(), 1u);
  EXPECT_EQ(page.items[0].id, c2);
  EXPECT_EQ(database_.ListComparisons(1, page.next_cursor).items[0].id, c1);
  EXPECT_EQ(database_.connection().RunForId("DELETE FROM comparisons WHERE id = ?", c1), 1);
  EXPECT_FALSE(database_.GetComparison(c1));
  EXPECT_TRUE(database_.GetRun(ids[2]));  // runs outlive their comparisons
}

}  // namespace
