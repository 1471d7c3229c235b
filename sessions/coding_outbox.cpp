#include "sessions/coding_outbox.h"

#include <QSqlQuery>
#include <QVariant>
#include <algorithm>
#include <stdexcept>

#include "sessions/database.h"
#include "sessions/logging.h"
#include "sessions/records.h"
#include "sessions/sql_util.h"

namespace eiha::sessions {

std::optional<int64_t> CodingOutbox::rowOf(int64_t handle) const {
  if (handle > 0) return handle;
  const auto it = rows_.find(handle);
  if (it == rows_.end()) return std::nullopt;
  return it->second;
}

std::optional<int64_t> CodingOutbox::findSent(const Edit& edit) {
  QSqlQuery q(db_.connection());
  q.prepare(
      "SELECT id FROM annotation WHERE trial_id = ? AND coder = ? AND label = ? AND start_ms = ? AND end_ms = ? "
      "AND created_at = ? ORDER BY id LIMIT 1");
  q.addBindValue(qlonglong(edit.event.trialId));
  q.addBindValue(qs(edit.event.coder));
  q.addBindValue(qs(edit.event.label));
  q.addBindValue(qlonglong(edit.event.start_ms));
  q.addBindValue(qlonglong(edit.event.end_ms));
  q.addBindValue(qs(edit.createdAt));
  execOrThrow(q, "looking for a coded event sent before the connection broke");
  if (!q.next()) return std::nullopt;
  return q.value(0).toLongLong();
}

bool CodingOutbox::apply(const Edit& edit) {
  CodingDao dao(db_);
  try {
    switch (edit.kind) {
      case Kind::Insert: {
        std::optional<int64_t> row = findSent(edit);
        if (!row) row = dao.insertEvent(edit.event, edit.createdAt);
        rows_[edit.handle] = *row;
        break;
      }
      case Kind::Update: {
        CodedEvent changed = edit.event;
        changed.id = *rowOf(edit.handle);
        dao.updateEvent(changed);
        break;
      }
      case Kind::Remove:
        dao.removeEvent(*rowOf(edit.handle));
        break;
    }
    return true;
  } catch (const std::exception&) {
    if (db_.isReachable()) throw;  // the database answers: the edit itself is refused
    return false;
  }
}

void CodingOutbox::keep(Edit edit) {
  qCWarning(lc_sessions) << "the study database is out of reach; a coded-event edit is kept to be resent ("
                         << queue_.size() + 1 << "kept)";
  queue_.push_back(std::move(edit));
}

int64_t CodingOutbox::insert(const CodedEvent& event) {
  CodingDao::validateEvent(event);
  Edit edit{Kind::Insert, nextProvisional_--, event, nowIso()};
  if (queue_.empty() && apply(edit)) return rows_.at(edit.handle);
  keep(edit);
  return edit.handle;
}

void CodingOutbox::update(int64_t handle, const CodedEvent& event) {
  CodedEvent checked = event;
  if (checked.coder.empty()) checked.coder = "?";  // the stored event's coder stays
  CodingDao::validateEvent(checked);
  Edit edit{Kind::Update, handle, event, ""};
  if (queue_.empty() && rowOf(handle) && apply(edit)) return;
  keep(edit);
}

void CodingOutbox::remove(int64_t handle) {
  Edit edit{Kind::Remove, handle, {}, ""};
  if (queue_.empty() && rowOf(handle) && apply(edit)) return;
  keep(edit);
}

bool CodingOutbox::resend() {
  if (queue_.empty()) return true;
  if (!db_.isReachable()) {
    std::string why;
    if (!db_.reconnect(&why)) return false;
    qCInfo(lc_sessions) << "reconnected to" << QString::fromStdString(db_.location().describe()) << "- resending"
                        << queue_.size() << "kept edits";
  }
  while (!queue_.empty()) {
    try {
      if (!apply(queue_.front())) return false;
    } catch (const std::exception& error) {
      failures_.push_back(error.what());
      qCWarning(lc_sessions) << "a kept coded-event edit was refused:" << error.what();
    }
    queue_.pop_front();
  }
  return true;
}

std::vector<CodedEvent> CodingOutbox::events(int64_t trialId) {
  std::vector<CodedEvent> events;
  try {
    if (!queue_.empty() && !db_.isReachable()) throw std::runtime_error("out of reach");
    events = CodingDao(db_).events(trialId);
    lastRead_[trialId] = events;
  } catch (const std::exception&) {
    if (db_.isReachable()) throw;
    events = lastRead_[trialId];
  }
  // Kept edits on top, in order (handles as ids; a resent insert under its row).
  for (const Edit& edit : queue_) {
    if (edit.event.trialId != trialId && edit.kind != Kind::Remove) continue;
    const int64_t id = rowOf(edit.handle).value_or(edit.handle);
    auto it = std::find_if(events.begin(), events.end(), [&](const CodedEvent& e) { return e.id == id; });
    switch (edit.kind) {
      case Kind::Insert:
        if (it == events.end()) {
          CodedEvent e = edit.event;
          e.id = id;
          if (e.tier.empty()) e.tier = e.label;
          e.createdAt = e.modifiedAt = edit.createdAt;
          events.push_back(e);
        }
        break;
      case Kind::Update:
        if (it != events.end()) {
          if (it->tier == it->label) it->tier = edit.event.label;
          it->label = edit.event.label;
          it->start_ms = edit.event.start_ms;
          it->end_ms = edit.event.end_ms;
          it->comment = edit.event.comment;
        }
        break;
      case Kind::Remove:
        if (it != events.end()) events.erase(it);
        break;
    }
  }
  std::stable_sort(events.begin(), events.end(),
                   [](const CodedEvent& a, const CodedEvent& b) { return a.start_ms < b.start_ms; });
  return events;
}

}  // namespace eiha::sessions
