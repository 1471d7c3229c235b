#pragma once

#include <QDialog>

class QLabel;
class QLineEdit;
class QSpinBox;

namespace eiha::app {

class CodePage;

/// Trial > Link external video: the video file (typed or chosen with Browse),
/// what it shows and its offset (ms: trial time of the video's time 0), for the
/// trial open in Code mode. OK links it through CodePage::linkVideo; a file
/// that cannot be read keeps the dialog open with the reason, naming the file.
/// Prefilled with the trial's current link, if any. GUI thread only.
class LinkVideoDialog : public QDialog {
  Q_OBJECT
 public:
  explicit LinkVideoDialog(CodePage* page, QWidget* parent = nullptr);

  QLineEdit* pathEdit() const { return path_; }
  QLineEdit* labelEdit() const { return label_; }
  QSpinBox* offsetBox() const { return offset_; }
  /// Why the last OK did not link ("" when it did, or before any).
  QString problem() const;

  void accept() override;

 private:
  CodePage* page_;
  QLineEdit* path_;
  QLineEdit* label_;
  QSpinBox* offset_;
  QLabel* problem_;
};

}  // namespace eiha::app
