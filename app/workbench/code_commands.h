#pragma once

#include <optional>

#include <QUndoCommand>

#include "sessions/coding_dao.h"

namespace eiha::app {

class CodeSession;

/// One undoable change of a coded event: added (no `before`), deleted (no
/// `after`) or edited (both). Redo and undo write to the database at once.
class CodedEventCommand : public QUndoCommand {
 public:
  /// `handle` names an existing event (edit, delete); 0 for an addition.
  CodedEventCommand(CodeSession& session, const QString& text, int64_t handle,
                    std::optional<sessions::CodedEvent> before, std::optional<sessions::CodedEvent> after);
  void redo() override;
  void undo() override;
  /// The event's handle (for an addition: valid after the first redo).
  int64_t handle() const { return handle_; }

 private:
  void apply(const std::optional<sessions::CodedEvent>& from, const std::optional<sessions::CodedEvent>& to);
  CodeSession& session_;
  int64_t handle_;
  std::optional<sessions::CodedEvent> before_, after_;
};

}  // namespace eiha::app
