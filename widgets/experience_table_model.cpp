#include "widgets/experience_table_model.h"

namespace eiha::widgets {

ExperienceTableModel::ExperienceTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void ExperienceTableModel::setRows(std::vector<Row> rows) {
  beginResetModel();
  rows_ = std::move(rows);
  endResetModel();
}

std::optional<int> ExperienceTableModel::rowOf(int64_t id) const {
  for (size_t i = 0; i < rows_.size(); ++i)
    if (rows_[i].id == id) return static_cast<int>(i);
  return std::nullopt;
}

int ExperienceTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int ExperienceTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant ExperienceTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= static_cast<int>(rows_.size())) return {};
  const Row& row = rows_[static_cast<size_t>(index.row())];
  if (role == kIdRole) return QVariant::fromValue<qlonglong>(row.id);
  if (role == kSortRole) {
    switch (index.column()) {
      case IdColumn:
        return QVariant::fromValue<qlonglong>(row.id);
      case ValueColumn:
        return row.value;
      case MassColumn:
        return QVariant::fromValue<qulonglong>(row.mass);
      case AgeColumn:
        return row.age_s;
      case DominantActionColumn:
        return row.dominantAction;
      default:
        return {};
    }
  }
  if (role == Qt::DisplayRole) {
    switch (index.column()) {
      case IdColumn:
        return QVariant::fromValue<qlonglong>(row.id);
      case ValueColumn:
        return QString::number(row.value, 'f', 3);
      case MassColumn:
        return QVariant::fromValue<qulonglong>(row.mass);
      case AgeColumn:
        return QString::number(row.age_s, 'f', 1);
      case DominantActionColumn:
        return row.dominantAction.isEmpty() ? tr("(none)") : row.dominantAction;
      default:
        return {};
    }
  }
  if (role == Qt::TextAlignmentRole && index.column() != DominantActionColumn)
    return QVariant(Qt::AlignRight | Qt::AlignVCenter);
  return {};
}

QVariant ExperienceTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
    return QAbstractTableModel::headerData(section, orientation, role);
  switch (section) {
    case IdColumn:
      return tr("id");
    case ValueColumn:
      return tr("value");
    case MassColumn:
      return tr("mass");
    case AgeColumn:
      return tr("age (s)");
    case DominantActionColumn:
      return tr("dominant action");
    default:
      return {};
  }
}

}  // namespace eiha::widgets
