#include "app/workbench/trial_setup_panel.h"

#include <QComboBox>
#include <QFile>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <stdexcept>

#include <unistd.h>

#include "app/runtime/parameters_json.h"
#include "app/runtime/trial_recording.h"
#include "app/workbench/robot_choice_widget.h"
#include "app/workbench/workbench_settings.h"
#include "devices/pupil_address.h"
#include "sessions/store_location.h"

namespace eiha::app {

namespace {
constexpr int kValueColumn = 1;

bool isWholeNumber(const QString& text) {
  bool ok = false;
  text.toUInt(&ok);
  return ok;
}

// A dotted parameter name as validate() spells it: "stm.mem_length_s", "frame_rate_hz".
QString dotted(const QString& group, const QString& key) { return group.isEmpty() ? key : group + '.' + key; }
}  // namespace

QString checkRobotCameraAddress(const QString& address) {
  const QString a = address.trimmed();
  if (a.isEmpty()) return QObject::tr("robot camera: give a camera index (0), a video file or a stream URL");
  if (isWholeNumber(a) || a.contains(QLatin1String("://"))) return {};
  if (!QFileInfo(a).isFile()) return QObject::tr("robot camera: no such video file \"%1\"").arg(a);
  return {};
}

QString checkEyeTrackerAddress(const QString& address) {
  const QString a = address.trimmed();
  const QString scheme = QStringLiteral("pupil://");
  if (a.isEmpty())
    return QObject::tr("eye tracker: give pupil://HOST[:PORT] or a Pupil Player gaze_positions.csv[,SCENE_VIDEO]");
  if (a.startsWith(scheme)) {
    try {
      eiha::devices::parsePupilAddress(a.toStdString());  // the command line's parser
    } catch (const std::invalid_argument& error) {
      return QObject::tr("eye tracker: %1").arg(QString::fromStdString(error.what()));
    }
    return {};
  }
  if (a.contains(QLatin1String("://")))
    return QObject::tr("eye tracker: \"%1\" is not pupil://HOST[:PORT] nor a gaze CSV file").arg(a);
  const int comma = a.indexOf(',');
  const QString csv = a.left(comma);
  if (!QFileInfo(csv).isFile()) return QObject::tr("eye tracker: no such gaze CSV file \"%1\"").arg(csv);
  if (comma >= 0) {
    const QString video = a.mid(comma + 1);
    if (!QFileInfo(video).isFile()) return QObject::tr("eye tracker: no such scene video \"%1\"").arg(video);
  }
  return {};
}

QString checkDrumAddress(const QString& address) {
  const QString a = address.trimmed();
  const int colon = a.indexOf(':');
  const QString kind = a.left(colon);
  if (colon < 0 || (kind != QLatin1String("midi") && kind != QLatin1String("audio") && kind != QLatin1String("file")))
    return QObject::tr("drum: \"%1\" must be midi:PORT_NAME, audio:DEVICE or file:PATH").arg(a);
  if (kind == QLatin1String("file")) {
    const QString path = a.mid(colon + 1);
    if (path.isEmpty()) return QObject::tr("drum: file: needs the path of an audio file");
    if (!QFileInfo(path).isFile()) return QObject::tr("drum: no such audio file \"%1\"").arg(path);
  }
  return {};
}

QString checkDatabasePath(const QString& path) {
  const QString p = path.trimmed();
  if (p.isEmpty()) return QObject::tr("database path must not be empty");
  if (sessions::StoreLocation::looksLikeUrl(p.toStdString())) {
    try {
      sessions::StoreLocation::parse(p.toStdString());
    } catch (const std::invalid_argument& error) {
      return QObject::tr("database: %1").arg(QString::fromUtf8(error.what()));
    }
    return {};  // whether the server answers shows when the trial starts
  }
  const QFileInfo file(p);
  const QFileInfo folder(file.absolutePath());
  if (!folder.exists()) return QObject::tr("database: folder \"%1\" does not exist").arg(folder.filePath());
  if (!folder.isDir()) return QObject::tr("database: \"%1\" is not a folder").arg(folder.filePath());
  if (::access(QFile::encodeName(folder.filePath()).constData(), W_OK | X_OK) != 0)
    return QObject::tr("database: cannot write in folder \"%1\"").arg(folder.filePath());
  if (file.exists() && !file.isFile()) return QObject::tr("database: \"%1\" is not a file").arg(p);
  if (file.exists() && ::access(QFile::encodeName(p).constData(), R_OK | W_OK) != 0)
    return QObject::tr("database: cannot write to \"%1\"").arg(p);
  return {};
}

DeviceSourceChoice TrialSetupPanel::SourceRow::choice() const {
  return {kind->currentData().toBool(), address->text().trimmed()};
}

void TrialSetupPanel::SourceRow::set(const DeviceSourceChoice& choice) {
  address->setText(choice.address);
  address->setCursorPosition(0);  // the start of a long address reads best
  kind->setCurrentIndex(choice.real ? 1 : 0);
  address->setEnabled(choice.real && kind->isEnabled());
}

TrialSetupPanel::SourceRow TrialSetupPanel::makeSourceRow(const QString& name, const QString& sourceSetting,
                                                          const QString& addressSetting, const QString& placeholder,
                                                          const QString& tip) {
  SourceRow row;
  row.kind = new QComboBox(this);
  row.kind->setObjectName(name + QStringLiteral("SourceCombo"));
  row.kind->addItem(tr("simulated"), false);
  row.kind->addItem(tr("real"), true);
  row.address = new QLineEdit(addressSetting, this);
  row.address->setObjectName(name + QStringLiteral("AddressEdit"));
  row.address->setPlaceholderText(placeholder);
  row.address->setCursorPosition(0);
  row.address->setToolTip(tip);
  row.kind->setToolTip(tip);
  row.kind->setCurrentIndex(sourceSetting == QLatin1String("real") ? 1 : 0);
  row.address->setEnabled(row.kind->currentIndex() == 1);
  connect(row.kind, &QComboBox::currentIndexChanged, this, [this, address = row.address](int index) {
    address->setEnabled(index == 1);
    revalidate();
  });
  connect(row.address, &QLineEdit::textChanged, this, &TrialSetupPanel::revalidate);
  return row;
}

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
  {
    const std::map<std::string, std::pair<QString, QString>> labels{
        {"stm", {tr("STM (4 s memory)"), tr("The paper's STM condition")}},
        {"truncated", {tr("truncated STM (1 s)"), tr("The paper's truncated STM condition")}},
        {"none", {tr("no STM"), tr("The paper's condition without short-term memory")}},
        {"original-stm", {tr("STM (original)"),
                          tr("Everything as the original implementation ran: 5 bins, action and reward as "
                             "variables, its reward (habituating face), STM at resolution 20")}},
        {"original-truncated", {tr("truncated STM (original)"),
                                tr("The truncated condition with everything as the original implementation ran")}},
        {"original-none", {tr("no STM (original)"),
                           tr("No short-term memory, everything else as the original implementation ran")}},
    };
    for (const std::string& name : eiha::core::EngineParameters::presetNames()) {
      const auto label = labels.find(name);
      const QString preset = QString::fromStdString(name);
      condition_->addItem(label == labels.end() ? preset : label->second.first, preset);
      if (label != labels.end()) condition_->setItemData(condition_->count() - 1, label->second.second, Qt::ToolTipRole);
    }
  }
  partner_ = new QComboBox(this);
  partner_->setObjectName(QStringLiteral("partnerCombo"));
  partner_->addItem(tr("Teacher (trained)"),
                    QString::fromLatin1(eiha::devices::partnerProfileName(eiha::devices::PartnerProfile::Teacher)));
  partner_->addItem(tr("Naive"),
                    QString::fromLatin1(eiha::devices::partnerProfileName(eiha::devices::PartnerProfile::Naive)));
  partner_->setToolTip(tr("The simulated human partner: the paper's trained teacher, who shapes the robot's "
                          "turns, or a naive, untrained partner who mostly watches the robot's face"));
  const int partnerIndex = partner_->findData(WorkbenchSettings::value(WorkbenchSettings::Partner).toString());
  partner_->setCurrentIndex(partnerIndex < 0 ? 0 : partnerIndex);
  robotTiming_ = new QComboBox(this);
  robotTiming_->setObjectName(QStringLiteral("robotTimingCombo"));
  robotTiming_->addItem(tr("iCub"), QStringLiteral("icub"));
  robotTiming_->addItem(tr("Fast"), QStringLiteral("fast"));
  robotTiming_->setToolTip(tr("How long the simulated robot's actions take: iCub = the original robot's "
                              "durations (several seconds per action), Fast = about 2-3x quicker moves"));
  const int timingIndex = robotTiming_->findData(WorkbenchSettings::value(WorkbenchSettings::RobotProfile).toString());
  robotTiming_->setCurrentIndex(timingIndex < 0 ? 0 : timingIndex);
  seed_ = new QLineEdit(WorkbenchSettings::value(WorkbenchSettings::Seed).toString(), this);
  seed_->setObjectName(QStringLiteral("seedEdit"));
  QString database = WorkbenchSettings::value(WorkbenchSettings::DatabasePath).toString();
  if (database.isEmpty()) database = QString::fromStdString(defaultDatabasePath());
  database_ = new QLineEdit(database, this);
  database_->setObjectName(QStringLiteral("databaseEdit"));
  robotCamera_ = makeSourceRow(QStringLiteral("robotCamera"),
                               WorkbenchSettings::value(WorkbenchSettings::RobotCameraSource).toString(),
                               WorkbenchSettings::value(WorkbenchSettings::RobotCameraAddress).toString(),
                               tr("index (0), video file or stream URL"),
                               tr("Real robot camera: a device index (0), a video file or a stream URL "
                                  "(rtsp://, http://). Face detection and the 8 x 8 image come from it."));
  eyeTracker_ = makeSourceRow(QStringLiteral("eyeTracker"),
                              WorkbenchSettings::value(WorkbenchSettings::EyeTrackerSource).toString(),
                              WorkbenchSettings::value(WorkbenchSettings::EyeTrackerAddress).toString(),
                              tr("pupil://HOST[:PORT] or gaze_positions.csv[,VIDEO]"),
                              tr("Real eye tracker: Pupil Capture's network API at pupil://HOST[:PORT] "
                                 "(port 50020 by default), or a Pupil Player gaze_positions.csv export with "
                                 "its scene video after a comma. Attention comes from it."));
  drum_ = makeSourceRow(QStringLiteral("drum"), WorkbenchSettings::value(WorkbenchSettings::DrumSource).toString(),
                        WorkbenchSettings::value(WorkbenchSettings::DrumAddress).toString(),
                        tr("midi:PORT_NAME, audio:DEVICE or file:PATH"),
                        tr("Real drum: an e-drum's MIDI port (midi:NAME, part of the name is enough), an "
                           "audio input (audio:DEVICE, audio: = the default input) or an audio file replayed "
                           "on the trial clock (file:PATH). Beats come from it."));
  form->addRow(tr("Study"), study_);
  form->addRow(tr("Participant"), participant_);
  form->addRow(tr("Condition"), condition_);
  form->addRow(tr("Partner"), partner_);
  form->addRow(tr("Robot timing"), robotTiming_);
  robot_ = new RobotChoiceWidget(this);
  connect(robot_, &RobotChoiceWidget::changed, this, &TrialSetupPanel::revalidate);
  form->addRow(tr("Robot"), robot_);
  form->addRow(tr("Seed"), seed_);
  for (const auto& [label, row] : {std::pair{tr("Robot camera"), &robotCamera_},
                                   std::pair{tr("Eye tracker"), &eyeTracker_}, std::pair{tr("Drum"), &drum_}}) {
    auto* line = new QHBoxLayout();
    line->setContentsMargins(0, 0, 0, 0);
    line->addWidget(row->kind);
    line->addWidget(row->address, 1);
    form->addRow(label, line);
  }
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
  if (const QString problem = checkDatabasePath(database_->text()); !problem.isEmpty()) problems << problem;
  const std::pair<const SourceRow*, QString (*)(const QString&)> sources[] = {
      {&robotCamera_, checkRobotCameraAddress}, {&eyeTracker_, checkEyeTrackerAddress}, {&drum_, checkDrumAddress}};
  for (const auto& [row, check] : sources) {
    if (!row->kind) continue;  // rows not built yet (constructor)
    const DeviceSourceChoice choice = row->choice();
    const QString problem = choice.real ? check(choice.address) : QString();
    if (!problem.isEmpty()) problems << problem;
    row->address->setStyleSheet(problem.isEmpty() ? QString() : QStringLiteral("QLineEdit { background: #ffd0d0; }"));
  }
  if (robot_ && !robot_->problem().isEmpty()) problems << robot_->problem();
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
  if (robotCamera_.kind && usesRealSources() != anyRealShown_) {
    anyRealShown_ = usesRealSources();
    emit realSourcesChanged(anyRealShown_);
  }
}

bool TrialSetupPanel::usesRealSources() const {
  if (robot_ && robot_->real()) return true;
  for (const SourceRow* row : {&robotCamera_, &eyeTracker_, &drum_})
    if (row->kind && row->choice().real) return true;
  return false;
}

void TrialSetupPanel::setRobotCameraSource(const DeviceSourceChoice& choice) { robotCamera_.set(choice); }
void TrialSetupPanel::setEyeTrackerSource(const DeviceSourceChoice& choice) { eyeTracker_.set(choice); }
void TrialSetupPanel::setDrumSource(const DeviceSourceChoice& choice) { drum_.set(choice); }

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
  const auto sourceText = [](const DeviceSourceChoice& c) { return c.real ? c.address : QStringLiteral("simulated"); };
  const DeviceSourceChoice camera = robotCamera_.choice();
  const DeviceSourceChoice eyeTracker = eyeTracker_.choice();
  const DeviceSourceChoice drum = drum_.choice();
  request.robotCameraSource = sourceText(camera);
  request.eyeTrackerSource = sourceText(eyeTracker);
  request.drumSource = sourceText(drum);
  if (camera.real) request.devices.camera = camera.address.toStdString();
  if (eyeTracker.real) {
    if (eyeTracker.address.startsWith(QLatin1String("pupil://")))
      request.devices.eyeTracker = eyeTracker.address.toStdString();
    else
      request.devices.gazeCsv = eyeTracker.address.toStdString();
  }
  if (drum.real) request.devices.drum = drum.address.toStdString();
  robot_->addTo(request.devices, camera.real);
  QJsonObject sources{{QStringLiteral("robot_camera"), request.robotCameraSource},
                      {QStringLiteral("eye_tracker"), request.eyeTrackerSource},
                      {QStringLiteral("drum"), request.drumSource},
                      {QStringLiteral("robot"), robot_->sourceText()}};
  request.partner = partner();
  request.robotProfile = robotProfile().toStdString();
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

void TrialSetupPanel::setPartner(eiha::devices::PartnerProfile profile) {
  const int index = partner_->findData(QString::fromLatin1(eiha::devices::partnerProfileName(profile)));
  if (index >= 0) partner_->setCurrentIndex(index);
}

eiha::devices::PartnerProfile TrialSetupPanel::partner() const {
  return eiha::devices::parsePartnerProfile(partner_->currentData().toString().toStdString())
      .value_or(eiha::devices::PartnerProfile::Teacher);
}

void TrialSetupPanel::setRobotProfile(const QString& profile) {
  const int index = robotTiming_->findData(profile);
  if (index >= 0) robotTiming_->setCurrentIndex(index);
}

QString TrialSetupPanel::robotProfile() const { return robotTiming_->currentData().toString(); }

void TrialSetupPanel::setDatabasePath(const QString& path) { database_->setText(path); }
QString TrialSetupPanel::databasePath() const { return database_->text().trimmed(); }
void TrialSetupPanel::setSeed(uint64_t seed) { seed_->setText(QString::number(seed)); }

void TrialSetupPanel::saveSettings() const {
  robot_->saveSettings();
  WorkbenchSettings::setValue(WorkbenchSettings::Study, study_->text());
  WorkbenchSettings::setValue(WorkbenchSettings::Participant, participant_->text());
  WorkbenchSettings::setValue(WorkbenchSettings::Condition, condition());
  WorkbenchSettings::setValue(WorkbenchSettings::Partner, partner_->currentData().toString());
  WorkbenchSettings::setValue(WorkbenchSettings::RobotProfile, robotProfile());
  WorkbenchSettings::setValue(WorkbenchSettings::Seed, seed_->text());
  WorkbenchSettings::setValue(WorkbenchSettings::DatabasePath, database_->text());
  const auto kindText = [](const SourceRow& row) {
    return row.choice().real ? QStringLiteral("real") : QStringLiteral("simulated");
  };
  WorkbenchSettings::setValue(WorkbenchSettings::RobotCameraSource, kindText(robotCamera_));
  WorkbenchSettings::setValue(WorkbenchSettings::RobotCameraAddress, robotCamera_.address->text());
  WorkbenchSettings::setValue(WorkbenchSettings::EyeTrackerSource, kindText(eyeTracker_));
  WorkbenchSettings::setValue(WorkbenchSettings::EyeTrackerAddress, eyeTracker_.address->text());
  WorkbenchSettings::setValue(WorkbenchSettings::DrumSource, kindText(drum_));
  WorkbenchSettings::setValue(WorkbenchSettings::DrumAddress, drum_.address->text());
  QStringList problems;
  const QJsonObject json = editorsToJson(problems);
  WorkbenchSettings::setValue(
      WorkbenchSettings::ParametersJson,
      problems.isEmpty() ? QString::fromUtf8(QJsonDocument(json).toJson(QJsonDocument::Compact)) : QString());
}

void TrialSetupPanel::setLocked(bool locked) {
  robot_->setLocked(locked);
  for (QWidget* w : std::initializer_list<QWidget*>{study_, participant_, condition_, partner_, robotTiming_, seed_,
                                                   database_, parameters_})
    w->setEnabled(!locked);
  for (SourceRow* row : {&robotCamera_, &eyeTracker_, &drum_}) {
    row->kind->setEnabled(!locked);
    row->address->setEnabled(!locked && row->choice().real);
  }
}

}  // namespace eiha::app
