#include "sessions/coding_dao.h"

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSqlError>
#include <QSqlQuery>
#include <algorithm>
#include <stdexcept>

#include "core/analysis/coded_turns.h"
#include "sessions/annotation_dao.h"
#include "sessions/event_dao.h"
#include "sessions/sql_util.h"
#include "sessions/trial_dao.h"

namespace eiha::sessions {
namespace {

/// A UNIQUE violation as a message naming what is taken.
[[noreturn]] void throwCodeError(const QSqlQuery& q, const Code& code, const char* what) {
  const SqlDialect& dialect = SqlDialect::of(q);
  const QSqlError error = q.lastError();
  const QString text = error.text();
  if (dialect.isUniqueViolation(error, "coding_code", "name"))
    throw std::runtime_error("the study '" + code.study + "' already has a code named '" + code.name + "'");
  if (dialect.isUniqueViolation(error, "coding_code", nullptr))
    throw std::runtime_error("the key '" + code.key + "' is already bound to another code of the study '" + code.study +
                             "'");
  throw std::runtime_error(std::string(what) + ": " + text.toStdString());
}

void validate(const Code& code) {
  if (code.name.empty()) throw std::runtime_error("a code needs a name");
  static const QRegularExpression colour("^#[0-9a-fA-F]{6}$");
  if (!colour.match(qs(code.colour)).hasMatch())
    throw std::runtime_error("the colour of code '" + code.name + "' must be #rrggbb, not '" + code.colour + "'");
}

void validate(const CodedEvent& e) {
  if (e.coder.empty()) throw std::runtime_error("a coded event needs a coder");
  if (e.label.empty()) throw std::runtime_error("a coded event needs a label");
  if (e.start_ms < 0) throw std::runtime_error("coded event '" + e.label + "' starts before the trial");
  if (e.end_ms < e.start_ms)
    throw std::runtime_error("coded event '" + e.label + "' ends (" + std::to_string(e.end_ms) +
                             " ms) before it starts (" + std::to_string(e.start_ms) + " ms)");
}

CodedEvent toEvent(const AnnotationRow& a) {
  CodedEvent e;
  e.id = a.id;
  e.trialId = a.trialId;
  e.coder = a.coder;
  e.label = a.label;
  e.tier = a.tier;
  e.start_ms = a.start_ms;
  e.end_ms = a.end_ms;
  e.comment = a.comment;
  e.source = codedEventSourceFromName(a.source);
  e.createdAt = a.createdAt;
  e.modifiedAt = a.modifiedAt;
  return e;
}

Code codeFrom(const QSqlQuery& q) {
  Code c;
  c.id = q.value(0).toLongLong();
  c.study = q.value(1).toString().toStdString();
  c.key = q.value(2).toString().toStdString();
  c.name = q.value(3).toString().toStdString();
  c.colour = q.value(4).toString().toStdString();
  c.kind = codeKindFromName(q.value(5).toString().toStdString());
  c.position = q.value(6).toInt();
  return c;
}

/// Binds the columns a code's insert and update share, in the order key, name, colour, kind, position.
void bindCode(QSqlQuery& q, const Code& code) {
  q.addBindValue(qs(code.key));
  q.addBindValue(qs(code.name));
  q.addBindValue(qs(code.colour));
  q.addBindValue(codeKindName(code.kind));
  q.addBindValue(code.position);
}

/// Binds path, offset_ms, label of a video link.
void bindVideoLink(QSqlQuery& q, const VideoLink& link) {
  if (link.path.empty()) throw std::runtime_error("a linked video needs a file path");
  q.addBindValue(qs(link.path));
  q.addBindValue(qlonglong(link.offset_ms));
  q.addBindValue(qs(link.label));
}

/// DELETE FROM `table` WHERE id = `id`.
void deleteById(Database& db, const char* table, int64_t id, const char* what) {
  QSqlQuery q(db.connection());
  q.prepare(QString("DELETE FROM %1 WHERE id = ?").arg(table));
  q.addBindValue(qlonglong(id));
  execOrThrow(q, what);
}

/// Throws when `db` acts for a coder other than the one who coded `stored`.
void requireOwner(const Database& db, const AnnotationRow& stored) {
  const std::string& acting = db.actingCoder();
  if (!acting.empty() && stored.coder != acting)
    throw std::runtime_error("coded event " + std::to_string(stored.id) + " belongs to coder '" + stored.coder +
                             "'; '" + acting + "' cannot change or delete it");
}

void requireTrial(Database& db, int64_t trialId) {
  QSqlQuery q(db.connection());
  q.prepare("SELECT 1 FROM trial WHERE id = ?");
  q.addBindValue(qlonglong(trialId));
  execOrThrow(q, "looking up a trial");
  if (!q.next()) throw std::runtime_error("no trial " + std::to_string(trialId) + " in " + db.path());
}

}  // namespace

const char* codeKindName(CodeKind kind) { return kind == CodeKind::Point ? "point" : "state"; }

CodeKind codeKindFromName(const std::string& name) {
  if (name == "state") return CodeKind::State;
  if (name == "point") return CodeKind::Point;
  throw std::invalid_argument("unknown code kind '" + name + "' (state or point)");
}

const char* codedEventSourceName(CodedEventSource source) {
  switch (source) {
    case CodedEventSource::Manual:
      return "manual";
    case CodedEventSource::ProposedAccepted:
      return "proposed-accepted";
    case CodedEventSource::Imported:
      return "imported";
    case CodedEventSource::Proposed:
      return "proposed";
  }
  return "manual";
}

CodedEventSource codedEventSourceFromName(const std::string& name) {
  for (CodedEventSource s : {CodedEventSource::Manual, CodedEventSource::ProposedAccepted, CodedEventSource::Imported,
                             CodedEventSource::Proposed})
    if (name == codedEventSourceName(s)) return s;
  throw std::invalid_argument("unknown coded event source '" + name + "'");
}

std::vector<Code> defaultCodingScheme(const std::string& study) {
  namespace labels = core::coding_labels;
  const struct {
    std::string_view name;
    const char* key;
    const char* colour;
    CodeKind kind;
  } entries[] = {
      {labels::kRobotPeekaboo, "R", "#1f77b4", CodeKind::State},
      {labels::kHumanPeekaboo, "H", "#9ecae1", CodeKind::State},
      {labels::kRobotDrumming, "D", "#d62728", CodeKind::State},
      {labels::kHumanDrumming, "B", "#fc9272", CodeKind::State},
      {labels::kOtherRobotAction, "O", "#7f7f7f", CodeKind::State},
      {labels::kNote, "N", "#bcbd22", CodeKind::Point},
  };
  std::vector<Code> scheme;
  int position = 0;
  for (const auto& e : entries) scheme.push_back({0, study, e.key, std::string(e.name), e.colour, e.kind, position++});
  return scheme;
}

std::vector<Code> CodingDao::codes(const std::string& study) {
  QSqlQuery q(db_.connection());
  q.prepare(
      "SELECT id, study, key, name, colour, kind, position FROM coding_code WHERE study = ? ORDER BY position, id");
  q.addBindValue(qs(study));
  execOrThrow(q, "reading the coding scheme");
  std::vector<Code> result;
  while (q.next()) result.push_back(codeFrom(q));
  return result;
}

std::vector<Code> CodingDao::ensureScheme(const std::string& study) {
  WriteTransaction transaction(db_.connection());
  if (codes(study).empty())
    for (const Code& code : defaultCodingScheme(study)) insertCode(code);
  transaction.commit();
  return codes(study);
}

int64_t CodingDao::insertCode(const Code& code) {
  validate(code);
  QSqlQuery q(db_.connection());
  q.prepare("INSERT INTO coding_code(key, name, colour, kind, position, study) VALUES (?, ?, ?, ?, ?, ?)");
  bindCode(q, code);
  q.addBindValue(qs(code.study));
  if (!q.exec()) throwCodeError(q, code, "adding a code");
  return q.lastInsertId().toLongLong();
}

void CodingDao::updateCode(const Code& code) {
  validate(code);
  Code named = code;  // for the messages: the study the stored code belongs to
  QSqlQuery study(db_.connection());
  study.prepare("SELECT study FROM coding_code WHERE id = ?");
  study.addBindValue(qlonglong(code.id));
  execOrThrow(study, "reading a code");
  if (!study.next()) throw std::runtime_error("no code " + std::to_string(code.id));
  named.study = study.value(0).toString().toStdString();
  QSqlQuery q(db_.connection());
  q.prepare("UPDATE coding_code SET key = ?, name = ?, colour = ?, kind = ?, position = ? WHERE id = ?");
  bindCode(q, code);
  q.addBindValue(qlonglong(code.id));
  if (!q.exec()) throwCodeError(q, named, "changing a code");
}

void CodingDao::removeCode(int64_t codeId) { deleteById(db_, "coding_code", codeId, "removing a code"); }

std::vector<std::string> CodingDao::coders() {
  QSqlQuery q(db_.connection());
  q.prepare("SELECT name FROM coder");
  execOrThrow(q, "reading the coders");
  std::vector<std::string> names = AnnotationDao(db_.connection()).coders(std::nullopt);
  while (q.next()) names.push_back(q.value(0).toString().toStdString());
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

void CodingDao::addCoder(const std::string& name) {
  if (name.empty()) throw std::runtime_error("a coder needs a name");
  QSqlQuery q(db_.connection());
  q.prepare("INSERT INTO coder(name, created_at) VALUES (?, ?) ON CONFLICT DO NOTHING");
  q.addBindValue(qs(name));
  q.addBindValue(qs(nowIso()));
  execOrThrow(q, "adding a coder");
}

std::vector<std::string> CodingDao::codersOfTrial(int64_t trialId) {
  return AnnotationDao(db_.connection()).coders(trialId);
}

int64_t CodingDao::insertEvent(const CodedEvent& event, const std::string& createdAt) {
  validate(event);
  requireTrial(db_, event.trialId);
  AnnotationRow a;
  a.trialId = event.trialId;
  a.coder = event.coder;
  a.tier = event.tier.empty() ? event.label : event.tier;
  a.label = event.label;
  a.start_ms = event.start_ms;
  a.end_ms = event.end_ms;
  a.comment = event.comment;
  a.source = codedEventSourceName(event.source);
  a.createdAt = createdAt;
  a.modifiedAt = createdAt;
  return AnnotationDao(db_.connection()).insert(a);
}

void CodingDao::validateEvent(const CodedEvent& event) { validate(event); }

void CodingDao::updateEvent(const CodedEvent& event) {
  AnnotationDao dao(db_.connection());
  std::optional<AnnotationRow> stored = dao.annotation(event.id);
  if (!stored) throw std::runtime_error("no coded event " + std::to_string(event.id) + " (deleted meanwhile?)");
  requireOwner(db_, *stored);
  CodedEvent checked = event;
  checked.coder = stored->coder;
  validate(checked);
  if (stored->tier == stored->label) stored->tier = event.label;
  stored->label = event.label;
  stored->start_ms = event.start_ms;
  stored->end_ms = event.end_ms;
  stored->comment = event.comment;
  dao.update(*stored);
}

void CodingDao::removeEvent(int64_t eventId) {
  AnnotationDao dao(db_.connection());
  const std::optional<AnnotationRow> stored = dao.annotation(eventId);
  if (!stored) return;
  requireOwner(db_, *stored);
  dao.remove(eventId);
}

std::optional<CodedEvent> CodingDao::event(int64_t eventId) {
  auto row = AnnotationDao(db_.connection()).annotation(eventId);
  if (!row) return std::nullopt;
  return toEvent(*row);
}

std::vector<CodedEvent> CodingDao::events(int64_t trialId, const std::optional<std::string>& coder) {
  std::vector<CodedEvent> result;
  for (const AnnotationRow& a : AnnotationDao(db_.connection()).annotationsByTime(trialId, coder))
    result.push_back(toEvent(a));
  return result;
}

std::vector<core::ProposedTurn> CodingDao::proposedTurns(int64_t trialId) {
  std::vector<core::TrialEvent> events;
  for (const EventRow& e : EventDao(db_.connection()).events(trialId))
    events.push_back({e.t_ms, e.kind, e.value, e.detailJson});
  try {
    return core::proposeTurnsFromEvents(events);
  } catch (const std::invalid_argument& error) {
    throw std::runtime_error("trial " + std::to_string(trialId) + ": " + error.what());
  }
}

int64_t CodingDao::insertVideoLink(const VideoLink& link) {
  QSqlQuery q(db_.connection());
  q.prepare("INSERT INTO video_link(path, offset_ms, label, trial_id) VALUES (?, ?, ?, ?)");
  bindVideoLink(q, link);
  requireTrial(db_, link.trialId);
  q.addBindValue(qlonglong(link.trialId));
  execOrThrow(q, "linking a video");
  return q.lastInsertId().toLongLong();
}

void CodingDao::updateVideoLink(const VideoLink& link) {
  QSqlQuery q(db_.connection());
  q.prepare("UPDATE video_link SET path = ?, offset_ms = ?, label = ? WHERE id = ?");
  bindVideoLink(q, link);
  q.addBindValue(qlonglong(link.id));
  execOrThrow(q, "changing a linked video");
  if (q.numRowsAffected() != 1) throw std::runtime_error("no linked video " + std::to_string(link.id));
}

void CodingDao::removeVideoLink(int64_t linkId) { deleteById(db_, "video_link", linkId, "removing a linked video"); }

std::vector<VideoLink> CodingDao::videoLinks(int64_t trialId) {
  QSqlQuery q(db_.connection());
  q.prepare("SELECT id, trial_id, path, offset_ms, label FROM video_link WHERE trial_id = ? ORDER BY id");
  q.addBindValue(qlonglong(trialId));
  execOrThrow(q, "reading linked videos");
  std::vector<VideoLink> links;
  while (q.next())
    links.push_back({q.value(0).toLongLong(), q.value(1).toLongLong(), q.value(2).toString().toStdString(),
                     q.value(3).toLongLong(), q.value(4).toString().toStdString()});
  return links;
}

std::string CodingDao::absoluteVideoPath(const VideoLink& link) const {
  const QString folder = qs(db_.folder());  // "" on PostgreSQL, whose paths are absolute
  return QDir::cleanPath(QDir(folder).absoluteFilePath(qs(link.path))).toStdString();
}

}  // namespace eiha::sessions
