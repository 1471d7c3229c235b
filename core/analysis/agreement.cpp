#include "core/analysis/agreement.h"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

namespace eiha::core {

namespace {

void checkIntervals(const std::vector<LabelledInterval>& events, const char* coding) {
  for (const LabelledInterval& e : events)
    if (e.end_ms < e.start_ms)
      throw std::invalid_argument(std::string("agreement: event '") + e.label + "' of coding " + coding +
                                  " ends before it starts (" + std::to_string(e.start_ms) + " to " +
                                  std::to_string(e.end_ms) + " ms)");
}

std::set<std::string> labelsOf(const std::vector<LabelledInterval>& a, const std::vector<LabelledInterval>& b) {
  std::set<std::string> labels;
  for (const auto& e : a) labels.insert(e.label);
  for (const auto& e : b) labels.insert(e.label);
  return labels;
}

/// Per cell, the sorted labels whose interval holds the cell centre.
std::vector<std::vector<std::string>> cellLabels(const std::vector<LabelledInterval>& events, int64_t grid_ms,
                                                 int64_t cells) {
  std::vector<std::vector<std::string>> result(static_cast<size_t>(cells));
  for (const LabelledInterval& e : events) {
    // centre of cell i = i * grid + grid / 2 (in half-ms to stay exact): start <= centre < end.
    for (int64_t i = std::max<int64_t>(0, e.start_ms / grid_ms - 1); i < cells; ++i) {
      const int64_t centre2 = 2 * i * grid_ms + grid_ms;
      if (centre2 >= 2 * e.end_ms) break;
      if (centre2 >= 2 * e.start_ms) result[static_cast<size_t>(i)].push_back(e.label);
    }
  }
  for (auto& labels : result) {
    std::sort(labels.begin(), labels.end());
    labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
  }
  return result;
}

std::string categoryOf(const std::vector<std::string>& labels) {
  if (labels.empty()) return kNoLabelCategory;
  std::string text;
  for (const auto& label : labels) text += (text.empty() ? "" : " + ") + label;
  return text;
}

bool contains(const std::vector<std::string>& labels, const std::string& label) {
  return std::binary_search(labels.begin(), labels.end(), label);
}

std::optional<double> ratio(int numerator, int denominator) {
  if (denominator == 0) return std::nullopt;
  return static_cast<double>(numerator) / denominator;
}

LabelEventAgreement scores(std::string label, int eventsA, int eventsB, int matched) {
  LabelEventAgreement r;
  r.label = std::move(label);
  r.eventsA = eventsA;
  r.eventsB = eventsB;
  r.matched = matched;
  r.precision = ratio(matched, eventsB);
  r.recall = ratio(matched, eventsA);
  r.f1 = ratio(2 * matched, eventsA + eventsB);
  return r;
}

}  // namespace

KappaResult cohensKappa(const std::vector<std::vector<int64_t>>& confusion) {
  const size_t k = confusion.size();
  for (const auto& row : confusion)
    if (row.size() != k) throw std::invalid_argument("Cohen's kappa: the confusion matrix is not square");
  KappaResult r;
  std::vector<int64_t> rows(k, 0), columns(k, 0);
  int64_t diagonal = 0;
  for (size_t i = 0; i < k; ++i)
    for (size_t j = 0; j < k; ++j) {
      rows[i] += confusion[i][j];
      columns[j] += confusion[i][j];
      r.cells += confusion[i][j];
      if (i == j) diagonal += confusion[i][j];
    }
  if (r.cells == 0) return r;
  const double n = static_cast<double>(r.cells);
  r.observedAgreement = diagonal / n;
  for (size_t i = 0; i < k; ++i) r.chanceAgreement += (rows[i] / n) * (columns[i] / n);
  if (r.chanceAgreement < 1.0 - 1e-12) r.kappa = (r.observedAgreement - r.chanceAgreement) / (1.0 - r.chanceAgreement);
  return r;
}

KappaResult GridAgreement::kappaOf(const std::string& label) const {
  for (const LabelKappa& k : labels)
    if (k.label == label) return k.kappa;
  return {};
}

GridAgreement gridAgreement(const std::vector<LabelledInterval>& a, const std::vector<LabelledInterval>& b,
                            int64_t grid_ms, int64_t span_ms) {
  if (grid_ms <= 0) throw std::invalid_argument("agreement: the grid width must be > 0 ms");
  checkIntervals(a, "A");
  checkIntervals(b, "B");
  GridAgreement result;
  result.grid_ms = grid_ms;
  if (span_ms <= 0) {
    for (const auto* coding : {&a, &b})
      for (const auto& e : *coding) span_ms = std::max(span_ms, e.end_ms);
  }
  const int64_t cells = (span_ms + grid_ms - 1) / grid_ms;
  result.span_ms = cells * grid_ms;
  const auto cellsA = cellLabels(a, grid_ms, cells), cellsB = cellLabels(b, grid_ms, cells);

  std::set<std::string> combinations;
  for (const auto* coding : {&cellsA, &cellsB})
    for (const auto& labels : *coding)
      if (!labels.empty()) combinations.insert(categoryOf(labels));
  result.categories.assign(combinations.begin(), combinations.end());
  result.categories.push_back(kNoLabelCategory);
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < result.categories.size(); ++i) index[result.categories[i]] = i;
  result.confusion.assign(result.categories.size(), std::vector<int64_t>(result.categories.size(), 0));
  for (size_t c = 0; c < static_cast<size_t>(cells); ++c)
    ++result.confusion[index[categoryOf(cellsA[c])]][index[categoryOf(cellsB[c])]];
  result.overall = cohensKappa(result.confusion);

  for (const std::string& label : labelsOf(a, b)) {
    LabelKappa lk;
    lk.label = label;
    for (size_t c = 0; c < static_cast<size_t>(cells); ++c) {
      const bool inA = contains(cellsA[c], label), inB = contains(cellsB[c], label);
      (inA ? (inB ? lk.bothPresent : lk.onlyA) : (inB ? lk.onlyB : lk.bothAbsent)) += 1;
    }
    lk.kappa = cohensKappa({{lk.bothPresent, lk.onlyA}, {lk.onlyB, lk.bothAbsent}});
    result.labels.push_back(std::move(lk));
  }
  return result;
}

std::vector<int> minimumCostAssignment(const std::vector<std::vector<double>>& cost) {
  const size_t rows = cost.size(), columns = rows ? cost[0].size() : 0;
  if (rows == 0) return {};
  for (const auto& row : cost)
    if (row.size() != columns) throw std::invalid_argument("assignment: the cost matrix is not rectangular");
  // Square n x n, padded with zero-cost dummy rows / columns. Potentials u, v;
  // p[j] = row (1-based) assigned to column j; classic O(n^3) shortest augmenting paths.
  const size_t n = std::max(rows, columns);
  auto at = [&](size_t i, size_t j) { return i < rows && j < columns ? cost[i][j] : 0.0; };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(n + 1, 0.0);
  std::vector<size_t> p(n + 1, 0), way(n + 1, 0);
  for (size_t i = 1; i <= n; ++i) {
    p[0] = i;
    size_t j0 = 0;
    std::vector<double> minv(n + 1, inf);
    std::vector<bool> used(n + 1, false);
    do {
      used[j0] = true;
      const size_t i0 = p[j0];
      double delta = inf;
      size_t j1 = 0;
      for (size_t j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double cur = at(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (size_t j = 0; j <= n; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const size_t j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> result(rows, -1);
  for (size_t j = 1; j <= n; ++j)
    if (p[j] >= 1 && p[j] - 1 < rows && j - 1 < columns) result[p[j] - 1] = static_cast<int>(j - 1);
  return result;
}

EventAgreement eventAgreement(const std::vector<LabelledInterval>& a, const std::vector<LabelledInterval>& b,
                              int64_t tolerance_ms) {
  if (tolerance_ms < 0) throw std::invalid_argument("agreement: the tolerance must be >= 0 ms");
  checkIntervals(a, "A");
  checkIntervals(b, "B");
  EventAgreement result;
  result.tolerance_ms = tolerance_ms;
  int totalA = 0, totalB = 0, totalMatched = 0;
  for (const std::string& label : labelsOf(a, b)) {
    std::vector<size_t> ia, ib;
    for (size_t i = 0; i < a.size(); ++i)
      if (a[i].label == label) ia.push_back(i);
    for (size_t j = 0; j < b.size(); ++j)
      if (b[j].label == label) ib.push_back(j);
    int matched = 0;
    if (!ia.empty() && !ib.empty()) {
      // An impossible pair costs more than every possible pair together, so the
      // minimum-cost assignment first maximises the number of possible pairs.
      const double impossible = (2.0 * static_cast<double>(tolerance_ms) + 1.0) *
                                static_cast<double>(std::max(ia.size(), ib.size()) + 1);
      std::vector<std::vector<double>> cost(ia.size(), std::vector<double>(ib.size(), impossible));
      for (size_t r = 0; r < ia.size(); ++r)
        for (size_t c = 0; c < ib.size(); ++c) {
          const int64_t ds = std::llabs(a[ia[r]].start_ms - b[ib[c]].start_ms);
          const int64_t de = std::llabs(a[ia[r]].end_ms - b[ib[c]].end_ms);
          if (ds <= tolerance_ms && de <= tolerance_ms) cost[r][c] = static_cast<double>(ds + de);
        }
      const std::vector<int> assignment = minimumCostAssignment(cost);
      for (size_t r = 0; r < ia.size(); ++r) {
        if (assignment[r] < 0 || cost[r][static_cast<size_t>(assignment[r])] >= impossible) continue;
        result.pairs.emplace_back(ia[r], ib[static_cast<size_t>(assignment[r])]);
        ++matched;
      }
    }
    result.labels.push_back(
        scores(label, static_cast<int>(ia.size()), static_cast<int>(ib.size()), matched));
    totalA += static_cast<int>(ia.size());
    totalB += static_cast<int>(ib.size());
    totalMatched += matched;
  }
  std::sort(result.pairs.begin(), result.pairs.end());
  result.overall = scores("(all)", totalA, totalB, totalMatched);
  return result;
}

std::vector<LabelledInterval> consensusEvents(const std::vector<LabelledInterval>& a,
                                              const std::vector<LabelledInterval>& b, int64_t tolerance_ms) {
  std::vector<LabelledInterval> result;
  for (const auto& [i, j] : eventAgreement(a, b, tolerance_ms).pairs) {
    const int64_t start = (a[i].start_ms + b[j].start_ms) / 2;
    const int64_t end = (a[i].end_ms + b[j].end_ms) / 2;
    result.push_back({a[i].label, start, end});
  }
  std::stable_sort(result.begin(), result.end(), [](const LabelledInterval& x, const LabelledInterval& y) {
    return x.start_ms != y.start_ms ? x.start_ms < y.start_ms : x.end_ms < y.end_ms;
  });
  return result;
}

}  // namespace eiha::core
