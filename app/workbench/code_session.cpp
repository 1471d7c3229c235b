#include "app/workbench/code_session.h"

#include "sessions/database.h"

namespace eiha::app {

CodeSession::CodeSession(const std::string& databasePath, int64_t trialId, QObject* parent)
    : QObject(parent), trialId_(trialId), database_(std::make_unique<sessions::Database>()) {
  sessions::StoreOptions options;
  options.recoverInterrupted = false;
  database_->openOrThrow(databasePath, options);
  store_ = std::make_unique<sessions::CodingDao>(*database_);
}

CodeSession::~CodeSession() = default;

int64_t CodeSession::rowOf(int64_t handle) const {
  const auto it = rowOfHandle_.find(handle);
  return it == rowOfHandle_.end() ? handle : it->second;
}

int64_t CodeSession::handleOf(int64_t row) const {
  const auto it = handleOfRow_.find(row);
  return it == handleOfRow_.end() ? row : it->second;
}

std::vector<sessions::CodedEvent> CodeSession::events() const {
  std::vector<sessions::CodedEvent> events = store_->events(trialId_);
  for (sessions::CodedEvent& e : events) e.id = handleOf(e.id);
  return events;
}

int64_t CodeSession::insert(const sessions::CodedEvent& event) {
  sessions::CodedEvent stored = event;
  stored.trialId = trialId_;
  const int64_t id = store_->insertEvent(stored);
  emit changed();
  return id;
}

void CodeSession::reinsert(int64_t handle, const sessions::CodedEvent& event) {
  sessions::CodedEvent stored = event;
  stored.trialId = trialId_;
  const int64_t row = store_->insertEvent(stored);
  handleOfRow_.erase(rowOf(handle));
  if (row != handle) {
    rowOfHandle_[handle] = row;
    handleOfRow_[row] = handle;
  } else {
    rowOfHandle_.erase(handle);
  }
  emit changed();
}

void CodeSession::update(int64_t handle, const sessions::CodedEvent& event) {
  sessions::CodedEvent stored = event;
  stored.id = rowOf(handle);
  stored.trialId = trialId_;
  store_->updateEvent(stored);
  emit changed();
}

void CodeSession::remove(int64_t handle) {
  store_->removeEvent(rowOf(handle));
  emit changed();
}

std::optional<sessions::CodedEvent> CodeSession::event(int64_t handle) const {
  auto e = store_->event(rowOf(handle));
  if (e) e->id = handle;
  return e;
}

}  // namespace eiha::app
