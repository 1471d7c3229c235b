#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <QAbstractTableModel>
#include <QString>

namespace eiha::widgets {

/// The experiences of a trial as table rows: id, value, mass, age and the
/// dominant action, sortable through a QSortFilterProxyModel on
/// `kSortRole` (numbers sort as numbers). GUI thread only.
class ExperienceTableModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { IdColumn = 0, ValueColumn, MassColumn, AgeColumn, DominantActionColumn, ColumnCount };
  static constexpr int kSortRole = Qt::UserRole + 1;
  static constexpr int kIdRole = Qt::UserRole + 2;

  /// One row (plain data).
  struct Row {
    int64_t id = 0;
    double value = 0.0;
    uint64_t mass = 0;
    double age_s = 0.0;      ///< seconds since the experience was created, at the time shown
    QString dominantAction;  ///< name, empty when none
  };

  explicit ExperienceTableModel(QObject* parent = nullptr);

  void setRows(std::vector<Row> rows);
  const std::vector<Row>& rows() const { return rows_; }
  /// Row index of an id, or nullopt.
  std::optional<int> rowOf(int64_t id) const;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

 private:
  std::vector<Row> rows_;
};

}  // namespace eiha::widgets
