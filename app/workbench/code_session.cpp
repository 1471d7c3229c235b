#include "app/workbench/code_session.h"

#include <algorithm>

#include "sessions/annotation_watcher.h"
#include "sessions/coding_outbox.h"
#include "sessions/database.h"

namespace eiha::app {

CodeSession::CodeSession(const std::string& databasePath, int64_t trialId, QObject* parent)
    : QObject(parent), trialId_(trialId), database_(std::make_unique<sessions::Database>()) {
  sessions::StoreOptions options;
  options.recoverInterrupted = false;
  database_->openOrThrow(databasePath, options);
  store_ = std::make_unique<sessions::CodingDao>(*database_);
  outbox_ = std::make_unique<sessions::CodingOutbox>(*database_);
  seen_ = fingerprint();
  watch();
  connect(this, &CodeSession::changed, this, [this] { seen_ = fingerprint(); });
  resendTimer_.setInterval(1000);
  connect(&resendTimer_, &QTimer::timeout, this, &CodeSession::resend);
}

CodeSession::~CodeSession() = default;

void CodeSession::watch() {
  watcher_ = std::make_unique<sessions::AnnotationWatcher>(*database_);
  connect(watcher_.get(), &sessions::AnnotationWatcher::annotationsChanged, this, [this](qint64 trial) {
    if (trial == trialId_ || trial < 0) checkForeignChanges();
  });
}

void CodeSession::setCoder(const std::string& coder) {
  try {
    database_->setActingCoder(coder);
  } catch (const std::exception&) {
    // Out of reach: the reconnection sets this coder (Database::reconnect).
  }
}

size_t CodeSession::pendingEdits() const { return outbox_->pending(); }

std::vector<std::pair<int64_t, std::string>> CodeSession::fingerprint() const {
  std::vector<std::pair<int64_t, std::string>> all;
  try {
    for (const sessions::CodedEvent& e : outbox_->events(trialId_)) all.emplace_back(e.id, e.modifiedAt);
  } catch (const std::exception&) {
    return seen_;  // out of reach: nothing new to show
  }
  std::sort(all.begin(), all.end());
  return all;
}

void CodeSession::checkForeignChanges() {
  if (outbox_->pending() > 0) return;
  auto now = fingerprint();
  if (now == seen_) return;
  seen_ = std::move(now);
  emit changedElsewhere();
}

void CodeSession::keepOrSettle() {
  if (outbox_->pending() > 0) {
    if (!resendTimer_.isActive()) resendTimer_.start();
    return;
  }
  resendTimer_.stop();
  // Provisional handles of edits kept while offline now stand for stored rows.
  for (auto& [handle, row] : rowOfHandle_) {
    if (row >= 0) continue;
    const std::optional<int64_t> stored = outbox_->rowOf(row);
    if (!stored) continue;
    handleOfRow_.erase(row);
    handleOfRow_[*stored] = handle;
    row = *stored;
  }
}

void CodeSession::resend() {
  const bool wasOffline = !database_->isReachable();
  if (!outbox_->resend()) return;
  keepOrSettle();
  if (wasOffline) watch();  // a new connection: listen again
  seen_ = fingerprint();
  emit changedElsewhere();
}

int64_t CodeSession::rowOf(int64_t handle) const {
  const auto it = rowOfHandle_.find(handle);
  return it == rowOfHandle_.end() ? handle : it->second;
}

int64_t CodeSession::handleOf(int64_t row) const {
  const auto it = handleOfRow_.find(row);
  return it == handleOfRow_.end() ? row : it->second;
}

std::vector<sessions::CodedEvent> CodeSession::events() const {
  std::vector<sessions::CodedEvent> events = outbox_->events(trialId_);
  for (sessions::CodedEvent& e : events) e.id = handleOf(e.id);
  return events;
}

int64_t CodeSession::insert(const sessions::CodedEvent& event) {
  sessions::CodedEvent stored = event;
  stored.trialId = trialId_;
  const int64_t id = outbox_->insert(stored);
  if (id < 0) {  // kept until the connection returns: the handle stays, the row comes later
    rowOfHandle_[id] = id;
    handleOfRow_[id] = id;
  }
  keepOrSettle();
  emit changed();
  return id;
}

void CodeSession::reinsert(int64_t handle, const sessions::CodedEvent& event) {
  sessions::CodedEvent stored = event;
  stored.trialId = trialId_;
  const int64_t row = outbox_->insert(stored);
  handleOfRow_.erase(rowOf(handle));
  if (row != handle) {
    rowOfHandle_[handle] = row;
    handleOfRow_[row] = handle;
  } else {
    rowOfHandle_.erase(handle);
  }
  keepOrSettle();
  emit changed();
}

void CodeSession::update(int64_t handle, const sessions::CodedEvent& event) {
  sessions::CodedEvent stored = event;
  stored.trialId = trialId_;
  outbox_->update(rowOf(handle), stored);
  keepOrSettle();
  emit changed();
}

void CodeSession::remove(int64_t handle) {
  outbox_->remove(rowOf(handle));
  keepOrSettle();
  emit changed();
}

std::optional<sessions::CodedEvent> CodeSession::event(int64_t handle) const {
  for (sessions::CodedEvent& e : events())
    if (e.id == handle) return e;
  return std::nullopt;
}

}  // namespace eiha::app
