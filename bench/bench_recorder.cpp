// Recorder throughput: a 10-minute trial (6000 frames of the paper's 107
// variables at 10 Hz, 6 neighbours per step, experience changes, 1200 events)
// written through sessions::Recorder into a fresh SQLite file, from the first
// step to the committed end of the trial. The real-time factor is 600 s divided
// by the measured time (target: >= 100). A second benchmark writes the same
// rows with one bare prepared INSERT per table in one transaction, the floor the
// recorder's queue, thread and DAOs add to.

#include <benchmark/benchmark.h>

#include <QSqlQuery>
#include <QTemporaryDir>
#include <QVariant>
#include <chrono>

#include "sessions/database.h"
#include "sessions/recorder.h"
#include "sessions/sql_util.h"
#include "tests/sessions/support_synthetic.h"

namespace {

constexpr int64_t kSteps = 6000;  // 10 minutes at 10 Hz
constexpr double kTrialSeconds = kSteps / 10.0;

std::vector<eiha::core::AgentSnapshot> makeTrial() {
  const auto layout = eiha::core::SensorLayout::paperDefault();
  std::vector<eiha::core::AgentSnapshot> snapshots;
  snapshots.reserve(kSteps);
  for (int64_t step = 0; step < kSteps; ++step) {
    auto s = eiha::testing::syntheticSnapshot(layout, step);
    while (step >= 64 && s.neighbours.size() < 6) {
      auto extra = s.neighbours.back();
      extra.id -= 1;
      extra.distance += 0.25;
      s.neighbours.push_back(extra);
    }
    snapshots.push_back(std::move(s));
  }
  return snapshots;
}

const std::vector<eiha::core::AgentSnapshot>& trial() {
  static const auto snapshots = makeTrial();
  return snapshots;
}

void BM_RecorderTenMinuteTrial(benchmark::State& state) {
  const auto& snapshots = trial();
  const auto layout = eiha::core::SensorLayout::paperDefault();
  int64_t neighbours = 0;
  for (const auto& s : snapshots) neighbours += static_cast<int64_t>(s.neighbours.size());
  double seconds = 0;
  for (auto _ : state) {
    QTemporaryDir dir;
    eiha::sessions::Recorder recorder(dir.filePath("bench.sqlite").toStdString());
    const auto start = std::chrono::steady_clock::now();
    recorder.startTrial({"bench", "P00", "stm", "{}", 1, "{}", ""}, layout);
    for (const auto& s : snapshots) {
      recorder.step(s);
      if (s.step % 5 == 0) recorder.event({s.t_ms, "beat", 0.5, R"({"source":"midi"})"});
    }
    recorder.endTrial({"complete", "{}", kSteps * 100});
    if (!recorder.flush()) state.SkipWithError("recording failed");
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    seconds += elapsed;
    state.SetIterationTime(elapsed);
  }
  state.counters["frames"] = kSteps;
  state.counters["neighbours"] = static_cast<double>(neighbours);
  state.counters["events"] = kSteps / 5.0;
  state.counters["x_real_time"] = kTrialSeconds / (seconds / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_RecorderTenMinuteTrial)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_BareInsertsSameRows(benchmark::State& state) {
  const auto& snapshots = trial();
  double seconds = 0;
  for (auto _ : state) {
    QTemporaryDir dir;
    eiha::sessions::Database db;
    db.openOrThrow(dir.filePath("bench.sqlite").toStdString());
    const auto start = std::chrono::steady_clock::now();
    {
      eiha::sessions::WriteTransaction transaction(db.connection());
      eiha::sessions::execOrThrow(db.connection(),
                                  "INSERT INTO trial(id, started_at) VALUES (1, '2026-01-01T00:00:00.000Z')");
      QSqlQuery frame(db.connection()), neighbour(db.connection()), event(db.connection());
      frame.prepare(
          "INSERT INTO frame(trial_id, step, t_ms, raw, quantised, action, reward, attention, hide_score, "
          "drum_score) VALUES (1, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
      neighbour.prepare(
          "INSERT INTO neighbour(trial_id, step, rank, experience_id, distance, value, mass) "
          "VALUES (1, ?, ?, ?, ?, ?, ?)");
      event.prepare("INSERT INTO event(trial_id, t_ms, kind, value, detail) VALUES (1, ?, 'beat', 0.5, '{}')");
      std::vector<float> raw(107);
      for (const auto& s : snapshots) {
        for (size_t v = 0; v < raw.size(); ++v) raw[v] = static_cast<float>(s.raw[v]);
        frame.bindValue(0, qlonglong(s.step));
        frame.bindValue(1, qlonglong(s.t_ms));
        frame.bindValue(2, QByteArray(reinterpret_cast<const char*>(raw.data()), 107 * 4));
        frame.bindValue(3, QByteArray(reinterpret_cast<const char*>(s.quantised.data()), 107));
        frame.bindValue(4, "home");
        frame.bindValue(5, s.reward);
        frame.bindValue(6, s.attention);
        frame.bindValue(7, s.hideScore);
        frame.bindValue(8, s.drumScore);
        frame.exec();
        int rank = 0;
        for (const auto& n : s.neighbours) {
          neighbour.bindValue(0, qlonglong(s.step));
          neighbour.bindValue(1, rank++);
          neighbour.bindValue(2, qlonglong(n.id));
          neighbour.bindValue(3, n.distance);
          neighbour.bindValue(4, n.value);
          neighbour.bindValue(5, qlonglong(n.mass));
          neighbour.exec();
        }
        if (s.step % 5 == 0) {
          event.bindValue(0, qlonglong(s.t_ms));
          event.exec();
        }
      }
      transaction.commit();
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    seconds += elapsed;
    state.SetIterationTime(elapsed);
  }
  state.counters["x_real_time"] = kTrialSeconds / (seconds / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_BareInsertsSameRows)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
