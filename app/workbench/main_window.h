#pragma once

#include <QMainWindow>

namespace eiha::app {

/// The workbench's main window: a thin shell that assembles the mode pages and
/// dock panels. GUI thread only.
class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
};

}  // namespace eiha::app
