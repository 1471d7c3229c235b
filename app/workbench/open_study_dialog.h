#pragma once

#include <QDialog>
#include <QString>

class QLabel;
class QLineEdit;
class QPushButton;

namespace eiha::app {

/// "Open study…": a study database file (typed, or chosen with Browse…) or a
/// lab's PostgreSQL database as postgresql://user@host[:port]/dbname. OK is
/// accepted only for a valid location (sessions::StoreLocation); a malformed
/// URL shows its error in the dialog. No password field: libpq takes it from
/// ~/.pgpass or PGPASSWORD. GUI thread only.
class OpenStudyDialog : public QDialog {
  Q_OBJECT
 public:
  explicit OpenStudyDialog(const QString& current, QWidget* parent = nullptr);
  /// The location typed or chosen (trimmed).
  QString location() const;
  QLineEdit* edit() const { return edit_; }
  QLabel* problem() const { return problem_; }
  QPushButton* okButton() const { return ok_; }

  void accept() override;

 private:
  void browse();
  QLineEdit* edit_;
  QLabel* problem_;
  QPushButton* ok_;
};

}  // namespace eiha::app
