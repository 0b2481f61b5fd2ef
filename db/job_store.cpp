// Tuning jobs and their evaluations.
#include <algorithm>
#include <cmath>

#include "cursor.h"
#include "database.h"
#include "disk_reserve.h"
#include "job_owner.h"

namespace db {
namespace {

constexpr const char* kStatusNames[] = {"queued", "running", "done", "failed", "cancelled", "interrupted"};

constexpr const char* kJobColumns =
    "id, label, spec_json, status, error, result_json, created_at, started_at, finished_at, updated_at, "
    "evaluations, best_objective, best_params_json, best_index, best_run_id, owner";

std::optional<int64_t> OptionalInt(const Statement& s, int col) {
  return s.IsNull(col) ? std::nullopt : std::optional<int64_t>(s.Int(col));
}

JobRow ReadJob(const Statement& s) {
  JobRow j;
  j.id = s.Int(0);
  j.label = s.Text(1);
  j.spec_json = s.Text(2);
  j.status = JobStatusFromString(s.Text(3)).value_or(JobStatus::kFailed);  // CHECK constraint keeps it valid
  j.error = s.Text(4);
  j.result_json = s.Text(5);
  j.created_at_ms = s.Int(6);
  j.started_at_ms = OptionalInt(s, 7);
  j.finished_at_ms = OptionalInt(s, 8);
  j.updated_at_ms = s.Int(9);
  j.evaluations = s.Int(10);
  if (!s.IsNull(11)) j.best_objective = s.Double(11);
  j.best_params_json = s.Text(12);
  j.best_index = OptionalInt(s, 13);
  j.best_run_id = OptionalInt(s, 14);
  j.owner = s.Text(15);
  return j;
}

EvaluationRow ReadEvaluation(const Statement& s) {
  EvaluationRow e;
  e.job_id = s.Int(0);
  e.index = s.Int(1);
  e.params_json = s.Text(2);
  e.objective = s.Double(3);
  e.metrics_json = s.Text(4);
  e.run_id = OptionalInt(s, 5);
  e.created_at_ms = s.Int(6);
  return e;
}

constexpr const char* kEvaluationColumns = "job_id, idx, params_json, objective, metrics_json, run_id, created_at";

}  // namespace

std::string_view ToString(JobStatus s) { return kStatusNames[static_cast<int>(s)]; }

std::optional<JobStatus> JobStatusFromString(std::string_view s) {
  for (int i = 0; i < 6; ++i) {
    if (s == kStatusNames[i]) return static_cast<JobStatus>(i);
  }
  return std::nullopt;
}

bool IsTerminal(JobStatus s) {
  return s == JobStatus::kDone || s == JobStatus::kFailed || s == JobStatus::kCancelled;
}

int64_t Database::CreateJob(const NewJob& job) {
  const int64_t now = job.created_at_ms.value_or(NowMs());
  Transaction tx(conn_);
  {
    auto q = conn_.Prepare(
        "INSERT INTO tuning_jobs (label, spec_json, status, created_at, updated_at, started_at, owner) "
        "VALUES (?, ?, ?, ?, ?, ?, ?)");
    q->Bind(1, job.label);
    q->Bind(2, job.spec_json);
    q->Bind(3, ToString(job.status));
    q->Bind(4, now);
    q->Bind(5, now);
    if (job.status == JobStatus::kRunning) q->Bind(6, now); else q->Bind(6, std::nullopt);
    q->Bind(7, job.status == JobStatus::kRunning ? CurrentJobOwner() : std::string());
    q->Run();
  }
  const int64_t id = conn_.LastInsertId();
  tx.Commit();
  return id;
}

std::optional<JobRow> Database::GetJob(int64_t id) {
  auto q = conn_.Prepare(std::string("SELECT ") + kJobColumns + " FROM tuning_jobs WHERE id = ?");
  q->Bind(1, id);
  if (!q->Step()) return std::nullopt;
  return ReadJob(*q);
}

Page<JobRow> Database::ListJobs(const JobQuery& query) {
  if (query.limit < 1 || query.limit > kMaxPageSize) {
    throw FieldError("limit", "must be in [1, " + std::to_string(kMaxPageSize) + "]");
  }
  const int64_t before = query.cursor.empty() ? INT64_MAX : DecodeCursor(query.cursor, "-id").id;
  std::string sql = std::string("SELECT ") + kJobColumns + " FROM tuning_jobs WHERE id < ?";
  if (query.label) sql += " AND label = ?";
  if (query.status) sql += " AND status = ?";
  sql += " ORDER BY id DESC LIMIT ?";
  Page<JobRow> page;
  bool more = false;
  {
    auto q = conn_.Prepare(sql);
    int n = 0;
    q->Bind(++n, before);
    if (query.label) q->Bind(++n, *query.label);
    if (query.status) q->Bind(++n, ToString(*query.status));
    q->Bind(++n, static_cast<int64_t>(query.limit) + 1);
    while (q->Step()) {
      if (static_cast<int>(page.items.size()) == query.limit) {
        more = true;
        break;
      }
      page.items.push_back(ReadJob(*q));
    }
  }
  if (more) page.next_cursor = EncodeCursor("-id", static_cast<double>(page.items.back().id), page.items.back().id);
  return page;
}

bool Database::SetJobStatus(int64_t job_id, JobStatus status, std::span<const JobStatus> only_from,
                            const std::string& error) {
  // A full disk: a job stopped by it must still be able to say so (and
  // become resumable), as a delete must be able to free space.
  return WithDiskReserve(path_, [&] { return SetJobStatusOnce(job_id, status, only_from, error); });
}

bool Database::SetJobStatusOnce(int64_t job_id, JobStatus status, std::span<const JobStatus> only_from,
                                const std::string& error) {
  Transaction tx(conn_);
  {
    auto q = conn_.Prepare("SELECT status FROM tuning_jobs WHERE id = ?");
    q->Bind(1, job_id);
    if (!q->Step()) return false;
    const std::optional<JobStatus> current = JobStatusFromString(q->Text(0));
    if (!only_from.empty() && std::find(only_from.begin(), only_from.end(), current) == only_from.end()) return false;
  }
  const int64_t now = NowMs();
  const bool ends = IsTerminal(status) || status == JobStatus::kInterrupted;
  {
    // started_at keeps the first start; finished_at is cleared when a job runs again (resume).
    auto q = conn_.Prepare(
        "UPDATE tuning_jobs SET status = ?1, updated_at = ?2, "
        "started_at = CASE WHEN ?1 = 'running' THEN coalesce(started_at, ?2) ELSE started_at END, "
        "finished_at = CASE WHEN ?3 THEN ?2 ELSE NULL END, "
        "error = CASE WHEN ?1 = 'running' OR ?1 = 'queued' THEN '' WHEN ?4 <> '' THEN ?4 ELSE error END, "
        "owner = CASE WHEN ?1 = 'running' THEN ?6 ELSE owner END "
        "WHERE id = ?5");
    q->Bind(1, ToString(status));
    q->Bind(2, now);
    q->Bind(3, static_cast<int64_t>(ends));
    q->Bind(4, error);
    q->Bind(5, job_id);
    q->Bind(6, CurrentJobOwner());
    q->Run();
  }
  tx.Commit();
  return true;
}

void Database::SetJobResult(int64_t job_id, const std::string& result_json) {
  auto q = conn_.Prepare("UPDATE tuning_jobs SET result_json = ?, updated_at = ? WHERE id = ?");
  q->Bind(1, result_json);
  q->Bind(2, NowMs());
  q->Bind(3, job_id);
  q->Run();
}

AppendResult Database::AppendEvaluation(int64_t job_id, const NewEvaluation& e, const NewRun* run) {
  if (!std::isfinite(e.objective)) throw FieldError("objective", "must be finite");
  if (e.index < 0) throw FieldError("index", "must be >= 0");
  Transaction tx(conn_);
  std::optional<double> best;
  int64_t count = 0;
  {
    auto q = conn_.Prepare("SELECT best_objective, evaluations FROM tuning_jobs WHERE id = ?");
    q->Bind(1, job_id);
    if (!q->Step()) throw FieldError("job_id", "tuning job " + std::to_string(job_id) + " does not exist");
    if (!q->IsNull(0)) best = q->Double(0);
    count = q->Int(1);
  }
  AppendResult result;
  result.run_id = e.run_id;
  if (run) result.run_id = InsertRunLocked(*run);
  const int64_t now = NowMs();
  {
    auto q = conn_.Prepare("INSERT INTO evaluations (" + std::string(kEvaluationColumns) +
                           ") VALUES (?, ?, ?, ?, ?, ?, ?)");
    q->Bind(1, job_id);
    q->Bind(2, e.index);
    q->Bind(3, e.params_json);
    q->Bind(4, e.objective);
    q->Bind(5, e.metrics_json);
    q->Bind(6, result.run_id);
    q->Bind(7, now);
    q->Run();
  }
  result.new_best = !best || e.objective < *best;
  result.evaluations = count + 1;
  if (result.new_best) {
    auto q = conn_.Prepare(
        "UPDATE tuning_jobs SET evaluations = evaluations + 1, updated_at = ?, best_objective = ?, "
        "best_params_json = ?, best_index = ?, best_run_id = ? WHERE id = ?");
    q->Bind(1, now);
    q->Bind(2, e.objective);
    q->Bind(3, e.params_json);
    q->Bind(4, e.index);
    q->Bind(5, result.run_id);
    q->Bind(6, job_id);
    q->Run();
  } else {
    auto q = conn_.Prepare("UPDATE tuning_jobs SET evaluations = evaluations + 1, updated_at = ? WHERE id = ?");
    q->Bind(1, now);
    q->Bind(2, job_id);
    q->Run();
  }
  tx.Commit();
  return result;
}

Page<EvaluationRow> Database::ListEvaluations(int64_t job_id, int limit, const std::string& cursor) {
  if (limit < 1 || limit > kMaxPageSize) throw FieldError("limit", "must be in [1, " + std::to_string(kMaxPageSize) + "]");
  int64_t after = -1;
  if (!cursor.empty()) {
    const Cursor c = DecodeCursor(cursor, "index");
    if (c.id != job_id) throw FieldError("cursor", "was made for another tuning job");
    after = static_cast<int64_t>(c.key);
  }
  Page<EvaluationRow> page;
  auto q = conn_.Prepare(std::string("SELECT ") + kEvaluationColumns +
                         " FROM evaluations WHERE job_id = ? AND idx > ? ORDER BY idx LIMIT ?");
  q->Bind(1, job_id);
  q->Bind(2, after);
  q->Bind(3, static_cast<int64_t>(limit) + 1);
  while (q->Step()) {
    if (static_cast<int>(page.items.size()) == limit) {
      page.next_cursor = EncodeCursor("index", static_cast<double>(page.items.back().index), job_id);
      break;
    }
    page.items.push_back(ReadEvaluation(*q));
  }
  return page;
}

std::vector<EvaluationRow> Database::AllEvaluations(int64_t job_id) {
  auto q = conn_.Prepare(std::string("SELECT ") + kEvaluationColumns +
                         " FROM evaluations WHERE job_id = ? ORDER BY idx");
  q->Bind(1, job_id);
  std::vector<EvaluationRow> all;
  while (q->Step()) all.push_back(ReadEvaluation(*q));
  return all;
}

bool Database::DeleteJob(int64_t job_id) {
  Transaction tx(conn_);
  const bool deleted = conn_.RunForId("DELETE FROM tuning_jobs WHERE id = ?", job_id) > 0;
  tx.Commit();
  return deleted;
}

std::map<std::string, int64_t> Database::CountJobsByStatus() {
  std::map<std::string, int64_t> counts;
  for (const char* name : kStatusNames) counts[name] = 0;
  auto q = conn_.Prepare("SELECT status, count(*) FROM tuning_jobs GROUP BY status");
  while (q->Step()) counts[q->Text(0)] = q->Int(1);
  return counts;
}

std::vector<int64_t> Database::RecoverInterruptedJobs(int64_t foreign_stale_ms) {
  Transaction tx(conn_);
  const int64_t now = NowMs();
  std::vector<int64_t> ids;
  {
    auto q = conn_.Prepare("SELECT id, owner, updated_at FROM tuning_jobs WHERE status = 'running' ORDER BY id");
    while (q->Step()) {
      if (JobOwnerIsGone(q->Text(1), q->Int(2), now, foreign_stale_ms)) ids.push_back(q->Int(0));
    }
  }
  for (int64_t id : ids) {
    auto q = conn_.Prepare(
        "UPDATE tuning_jobs SET status = 'interrupted', finished_at = ?, updated_at = ? WHERE id = ?");
    q->Bind(1, now);
    q->Bind(2, now);
    q->Bind(3, id);
    q->Run();
  }
  tx.Commit();
  return ids;
}

}  // namespace db
