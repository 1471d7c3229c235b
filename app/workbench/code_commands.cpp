#include "app/workbench/code_commands.h"

#include "app/workbench/code_session.h"

namespace eiha::app {

CodedEventCommand::CodedEventCommand(CodeSession& session, const QString& text, int64_t handle,
                                     std::optional<sessions::CodedEvent> before,
                                     std::optional<sessions::CodedEvent> after)
    : QUndoCommand(text), session_(session), handle_(handle), before_(std::move(before)), after_(std::move(after)) {}

void CodedEventCommand::apply(const std::optional<sessions::CodedEvent>& from,
                              const std::optional<sessions::CodedEvent>& to) {
  if (from && to) {
    session_.update(handle_, *to);
  } else if (to) {
    if (handle_ == 0)
      handle_ = session_.insert(*to);
    else
      session_.reinsert(handle_, *to);
  } else if (from) {
    session_.remove(handle_);
  }
}

void CodedEventCommand::redo() { apply(before_, after_); }

void CodedEventCommand::undo() { apply(after_, before_); }

}  // namespace eiha::app
