#include "app/workbench/trial_setup_panel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <stdexcept>

#include "app/runtime/parameters_json.h"
#include "app/runtime/trial_recording.h"
#include "app/workbench/workbench_settings.h"

namespace eiha::app {

namespace {
constexpr int kValueColumn = 1;

QComboBox* sourceCombo(QWidget* parent, const QStringList& choices, const QString& current) {
  auto* combo = new QComboBox(parent);
  combo->setEditable(true);
  combo->addItems(choices);
  combo->setCurrentText(current);
  return combo;
}

// A dotted parameter name as validate() spells it: "stm.mem_length_s", "frame_rate_hz".
QString dotted(const QString& group, const QString& key) { return group.isEmpty() ? key : group + '.' + key; }
}  // namespace

TrialSetupPanel::TrialSetupPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("trialSetupPanel"));
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout();
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  layout->addLayout(form);

  study_ = new QLineEdit(WorkbenchSettings::value(WorkbenchSettings::Study).toString(), this);
  study_->setObjectName(QStringLiteral("studyEdit"));
  participant_ = new QLineEdit(WorkbenchSettings::value(WorkbenchSettings::Participant).toString(), this);
  participant_->setObjectName(QStringLiteral("participantEdit"));
  participant_->setToolTip(tr("Pseudonym only: never a real name"));
  condition_ = new QComboBox(this);
  condition_->setObjectName(QStringLiteral("conditionCombo"));
  condition_->addItem(tr("STM (4 s memory)"), QStringLiteral("stm"));
  condition_->addItem(tr("truncated STM (1 s)"), QStringLiteral("truncated"));
  condition_->addItem(tr("no STM"), QStringLiteral("none"));
  seed_ = new QLineEdit(WorkbenchSettings::value(WorkbenchSettings::Seed).toString(), this);
  seed_->setObjectName(QStringLiteral("seedEdit"));
  QString database = WorkbenchSettings::value(WorkbenchSettings::DatabasePath).toString();
  if (database.isEmpty()) database = QString::fromStdString(defaultDatabasePath());
  database_ = new QLineEdit(database, this);
  database_->setObjectName(QStringLiteral("databaseEdit"));
  robotCamera_ = sourceCombo(this, {QStringLiteral("simulated"), QStringLiteral("camera:0")},
                             WorkbenchSettings::value(WorkbenchSettings::RobotCameraSource).toString());
  eyeTracker_ = sourceCombo(this, {QStringLiteral("simulated"), QStringLiteral("pupil:127.0.0.1:50020")},
                            WorkbenchSettings::value(WorkbenchSettings::EyeTrackerSource).toString());
  drum_ = sourceCombo(this, {QStringLiteral("simulated"), QStringLiteral("midi:0"), QStringLiteral("audio:default")},
                      WorkbenchSettings::value(WorkbenchSettings::DrumSource).toString());
  form->addRow(tr("Study"), study_);
  form->addRow(tr("Participant"), participant_);
  form->addRow(tr("Condition"), condition_);
  form->addRow(tr("Seed"), seed_);
  form->addRow(tr("Robot camera"), robotCamera_);
  form->addRow(tr("Eye tracker"), eyeTracker_);
  form->addRow(tr("Drum"), drum_);
  form->addRow(tr("Database"), database_);

  parameters_ = new QTreeWidget(this);
  parameters_->setObjectName(QStringLiteral("parameterTree"));
  parameters_->setColumnCount(2);
  parameters_->setHeaderLabels({tr("Engine parameter"), tr("Value")});
  parameters_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  parameters_->setEditTriggers(QAbstractItemView::AllEditTriggers);
  parameters_->setAlternatingRowColors(true);
  layout->addWidget(parameters_, 1);

  problemLabel_ = new QLabel(this);
  problemLabel_->setObjectName(QStringLiteral("problemLabel"));
  problemLabel_->setWordWrap(true);
  problemLabel_->setStyleSheet(QStringLiteral("QLabel { color: #b00020; font-weight: bold; }"));
  layout->addWidget(problemLabel_);

  // Parameters: the saved edits, or the saved condition's preset.
  const QString savedCondition = WorkbenchSettings::value(WorkbenchSettings::Condition).toString();
  const int conditionIndex = condition_->findData(savedCondition);
  condition_->setCurrentIndex(conditionIndex < 0 ? 0 : conditionIndex);
  eiha::core::EngineParameters initial = *eiha::core::EngineParameters::preset(condition().toStdString());
  const QString savedJson = WorkbenchSettings::value(WorkbenchSettings::ParametersJson).toString();
  if (!savedJson.isEmpty()) {
    try {
      initial = parametersFromJson(QJsonDocument::fromJson(savedJson.toUtf8()).object(), initial);
    } catch (const std::exception&) {
      // A saved set that no longer parses falls back to the preset.
    }
  }
  loadParameters(initial);

  connect(condition_, &QComboBox::currentIndexChanged, this, [this] { setCondition(condition()); });
  connect(parameters_, &QTreeWidget::itemChanged, this, [this] {
    if (!loading_) revalidate();
  });
  for (QLineEdit* edit : {study_, participant_, seed_, database_})
    connect(edit, &QLineEdit::textChanged, this, &TrialSetupPanel::revalidate);
  revalidate();
}

void TrialSetupPanel::loadParameters(const eiha::core::EngineParameters& parameters) {
  loading_ = true;
  parameters_->clear();
  items_.clear();
  types_.clear();
  const QJsonObject json = parametersToJson(parameters);
  auto addLeaf = [&](QTreeWidgetItem* parent, const QString& group, const QString& key, const QJsonValue& value) {
    auto* item = parent ? new QTreeWidgetItem(parent) : new QTreeWidgetItem(parameters_);
    item->setText(0, key);
    const QString name = dotted(group, key);
    item->setData(0, Qt::UserRole, name);
    item->setToolTip(0, name);
    types_[name] = value.type();
    if (value.isBool()) {
      item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
      item->setCheckState(kValueColumn, value.toBool() ? Qt::Checked : Qt::Unchecked);
    } else {
      item->setFlags(item->flags() | Qt::ItemIsEditable);
      item->setText(kValueColumn, value.isDouble() ? QString::number(value.toDouble(), 'g', 12) : value.toString());
    }
    items_[name] = item;
  };
  for (auto it = json.begin(); it != json.end(); ++it) {
    if (it.value().isObject()) {
      auto* group = new QTreeWidgetItem(parameters_, {it.key()});
      group->setFlags(Qt::ItemIsEnabled);
      const QJsonObject members = it.value().toObject();
      for (auto m = members.begin(); m != members.end(); ++m) addLeaf(group, it.key(), m.key(), m.value());
      group->setExpanded(true);
    } else {
      addLeaf(nullptr, QString(), it.key(), it.value());
    }
  }
  loading_ = false;
  revalidate();
}

QJsonObject TrialSetupPanel::editorsToJson(QStringList& problems) const {
  QJsonObject json;
  std::map<QString, QJsonObject> groups;
  for (const auto& [name, item] : items_) {
    const QJsonValue::Type type = types_.at(name);
    QJsonValue value;
    if (type == QJsonValue::Bool) {
      value = item->checkState(kValueColumn) == Qt::Checked;
    } else if (type == QJsonValue::Double) {
      bool ok = false;
      const double number = item->text(kValueColumn).trimmed().toDouble(&ok);
      if (!ok) {
        problems << tr("%1 must be a number (got \"%2\")").arg(name, item->text(kValueColumn));
        continue;
      }
      value = number;
    } else {
      value = item->text(kValueColumn).trimmed();
    }
    const int dot = name.indexOf('.');
    if (dot < 0)
      json[name] = value;
    else
      groups[name.left(dot)][name.mid(dot + 1)] = value;
  }
  for (const auto& [group, members] : groups) json[group] = members;
  return json;
}

eiha::core::EngineParameters TrialSetupPanel::parametersFromEditors(QStringList& problems) const {
  const QJsonObject json = editorsToJson(problems);
  eiha::core::EngineParameters parameters = *eiha::core::EngineParameters::preset(condition().toStdString());
  try {
    parameters = parametersFromJson(json, parameters);
  } catch (const std::exception& error) {
    problems << QString::fromStdString(error.what());
    return parameters;
  }
  for (const std::string& problem : parameters.validate()) problems << QString::fromStdString(problem);
  return parameters;
}

void TrialSetupPanel::revalidate() {
  if (loading_) return;
  const bool wasValid = problems_.isEmpty();
  QStringList problems;
  parametersFromEditors(problems);
  if (study_->text().trimmed().isEmpty()) problems << tr("study must not be empty");
  if (participant_->text().trimmed().isEmpty()) problems << tr("participant pseudonym must not be empty");
  bool seedOk = false;
  seed_->text().trimmed().toULongLong(&seedOk);
  if (!seedOk) problems << tr("seed must be a whole number 0..18446744073709551615 (got \"%1\")").arg(seed_->text());
  if (database_->text().trimmed().isEmpty()) problems << tr("database path must not be empty");
  problems_ = problems;

  // Mark the offending parameter rows.
  for (const auto& [name, item] : items_) {
    bool bad = false;
    for (const QString& problem : problems_)
      if (problem.startsWith(name + ' ') || problem.contains(QStringLiteral("parameter ") + name + ' ')) bad = true;
    item->setBackground(kValueColumn, bad ? QColor(0xff, 0xd0, 0xd0) : QBrush());
  }
  problemLabel_->setText(problems_.join('\n'));
  problemLabel_->setVisible(!problems_.isEmpty());
  if (wasValid != problems_.isEmpty()) emit validityChanged(problems_.isEmpty());
}

std::optional<TrialRequest> TrialSetupPanel::request() {
  revalidate();
  if (!problems_.isEmpty()) return std::nullopt;
  QStringList problems;
  TrialRequest request;
  request.parameters = parametersFromEditors(problems);
  request.info.study = study_->text().trimmed().toStdString();
  request.info.participant = participant_->text().trimmed().toStdString();
  const auto preset = eiha::core::EngineParameters::preset(condition().toStdString());
  request.info.condition = preset && *preset == request.parameters ? condition().toStdString() : "custom";
  request.info.parametersJson =
      QJsonDocument(parametersToJson(request.parameters)).toJson(QJsonDocument::Compact).toStdString();
  request.info.seed = seed_->text().trimmed().toULongLong();
  request.robotCameraSource = robotCamera_->currentText().trimmed();
  request.eyeTrackerSource = eyeTracker_->currentText().trimmed();
  request.drumSource = drum_->currentText().trimmed();
  QJsonObject sources{{QStringLiteral("robot_camera"), request.robotCameraSource},
                      {QStringLiteral("eye_tracker"), request.eyeTrackerSource},
                      {QStringLiteral("drum"), request.drumSource}};
  request.info.sourcesJson = QJsonDocument(sources).toJson(QJsonDocument::Compact).toStdString();
  request.databasePath = database_->text().trimmed();
  return request;
}

bool TrialSetupPanel::setParameterText(const QString& name, const QString& text) {
  auto it = items_.find(name);
  if (it == items_.end()) return false;
  if (types_[name] == QJsonValue::Bool)
    it->second->setCheckState(kValueColumn, text == QLatin1String("true") ? Qt::Checked : Qt::Unchecked);
  else
    it->second->setText(kValueColumn, text);
  return true;
}

QString TrialSetupPanel::parameterText(const QString& name) const {
  auto it = items_.find(name);
  if (it == items_.end()) return {};
  if (types_.at(name) == QJsonValue::Bool)
    return it->second->checkState(kValueColumn) == Qt::Checked ? QStringLiteral("true") : QStringLiteral("false");
  return it->second->text(kValueColumn);
}

void TrialSetupPanel::setCondition(const QString& name) {
  const int index = condition_->findData(name);
  if (index < 0) return;
  if (index != condition_->currentIndex()) {
    condition_->setCurrentIndex(index);  // re-enters through the signal
    return;
  }
  loadParameters(*eiha::core::EngineParameters::preset(name.toStdString()));
}

QString TrialSetupPanel::condition() const { return condition_->currentData().toString(); }
void TrialSetupPanel::setDatabasePath(const QString& path) { database_->setText(path); }
QString TrialSetupPanel::databasePath() const { return database_->text().trimmed(); }
void TrialSetupPanel::setSeed(uint64_t seed) { seed_->setText(QString::number(seed)); }

void TrialSetupPanel::saveSettings() const {
  WorkbenchSettings::setValue(WorkbenchSettings::Study, study_->text());
  WorkbenchSettings::setValue(WorkbenchSettings::Participant, participant_->text());
  WorkbenchSettings::setValue(WorkbenchSettings::Condition, condition());
  WorkbenchSettings::setValue(WorkbenchSettings::Seed, seed_->text());
  WorkbenchSettings::setValue(WorkbenchSettings::DatabasePath, database_->text());
  WorkbenchSettings::setValue(WorkbenchSettings::RobotCameraSource, robotCamera_->currentText());
  WorkbenchSettings::setValue(WorkbenchSettings::EyeTrackerSource, eyeTracker_->currentText());
  WorkbenchSettings::setValue(WorkbenchSettings::DrumSource, drum_->currentText());
  QStringList problems;
  const QJsonObject json = editorsToJson(problems);
  WorkbenchSettings::setValue(
      WorkbenchSettings::ParametersJson,
      problems.isEmpty() ? QString::fromUtf8(QJsonDocument(json).toJson(QJsonDocument::Compact)) : QString());
}

void TrialSetupPanel::setLocked(bool locked) {
  for (QWidget* w : std::initializer_list<QWidget*>{study_, participant_, condition_, seed_, database_, robotCamera_,
                                                    eyeTracker_, drum_, parameters_})
    w->setEnabled(!locked);
}

}  // namespace eiha::app
