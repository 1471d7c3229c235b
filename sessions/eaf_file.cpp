#include "sessions/eaf_file.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QUrl>
#include <QXmlStreamReader>
#include <QXmlStreamWriter>
#include <cstring>
#include <map>
#include <optional>
#include <stdexcept>
#include <tuple>

#include "sessions/annotation_dao.h"
#include "sessions/event_dao.h"
#include "sessions/frame_dao.h"
#include "sessions/media_dao.h"
#include "sessions/sql_util.h"
#include "sessions/trial_dao.h"

namespace eiha::sessions {
namespace {

constexpr const char* kProposedSuffix = " [proposed]";

struct EafInterval {
  int64_t start_ms, end_ms;
  std::string label;
};

struct EafTier {
  std::string id, type, annotator;
  std::vector<EafInterval> intervals;
};

}  // namespace

int64_t EafFile::exportTrial(int64_t trialId, const std::string& path) {
  const TrialRow trial = TrialDao(db_.connection()).get(trialId);
  const std::vector<FrameRow> frames = FrameDao(db_.connection()).frames(trialId);
  const std::vector<EventRow> events = EventDao(db_.connection()).events(trialId);
  const std::vector<MediaRow> media = MediaDao(db_.connection()).media(trialId);
  const std::vector<AnnotationRow> annotations = AnnotationDao(db_.connection()).annotations(trialId);
  const int64_t step_ms = 100;
  int64_t pointDuration_ms = step_ms;
  for (const MediaRow& m : media)
    if (m.nominalFps && *m.nominalFps > 0) pointDuration_ms = std::max<int64_t>(1, int64_t(1000.0 / *m.nominalFps));
  int64_t trialEnd_ms = frames.empty() ? 0 : frames.back().t_ms + step_ms;
  for (const EventRow& e : events) trialEnd_ms = std::max(trialEnd_ms, e.t_ms);

  std::vector<EafTier> tiers;
  EafTier actions{"robot actions", kLogType, "", {}};
  for (size_t i = 0; i < frames.size();) {
    size_t j = i;
    while (j < frames.size() && frames[j].action == frames[i].action) ++j;
    const int64_t end = j < frames.size() ? frames[j].t_ms : frames[j - 1].t_ms + step_ms;
    actions.intervals.push_back({frames[i].t_ms, std::max(end, frames[i].t_ms + 1), frames[i].action});
    i = j;
  }
  tiers.push_back(std::move(actions));
  EafTier hidden{"partner face hidden", kLogType, "", {}};
  std::optional<int64_t> lostAt;
  EafTier beats{"beats", kLogType, "", {}};
  for (const EventRow& e : events) {
    if (e.kind == "face_lost" && !lostAt) lostAt = e.t_ms;
    if (e.kind == "face_found" && lostAt) {
      hidden.intervals.push_back({*lostAt, std::max(e.t_ms, *lostAt + 1), "face hidden"});
      lostAt.reset();
    }
    if (e.kind == "beat") beats.intervals.push_back({e.t_ms, e.t_ms + pointDuration_ms, "beat"});
  }
  if (lostAt) hidden.intervals.push_back({*lostAt, std::max(trialEnd_ms, *lostAt + 1), "face hidden"});
  tiers.push_back(std::move(hidden));
  tiers.push_back(std::move(beats));
  std::map<std::tuple<std::string, std::string, bool>, size_t> coderTiers;
  int64_t annotationCount = 0;
  for (const AnnotationRow& a : annotations) {
    const bool proposed = a.source == "proposed";
    auto key = std::make_tuple(a.tier, a.coder, proposed);
    auto found = coderTiers.find(key);
    if (found == coderTiers.end()) {
      std::string id = a.tier + (a.coder.empty() ? "" : "@" + a.coder) + (proposed ? kProposedSuffix : "");
      tiers.push_back({id, proposed ? kProposedType : kDefaultType, a.coder, {}});
      found = coderTiers.emplace(key, tiers.size() - 1).first;
    }
    // ELAN refuses zero-length annotations: give them one millisecond.
    tiers[found->second].intervals.push_back({a.start_ms, std::max(a.end_ms, a.start_ms + 1), a.label});
    ++annotationCount;
  }

  QSaveFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::WriteOnly))
    throw std::runtime_error("cannot write " + path + ": " + file.errorString().toStdString());
  QXmlStreamWriter xml(&file);
  xml.setAutoFormatting(true);
  xml.writeStartDocument("1.0");
  xml.writeStartElement("ANNOTATION_DOCUMENT");
  xml.writeAttribute("AUTHOR", "EIHA Workbench");
  xml.writeAttribute(
      "DATE",
      QDateTime::currentDateTime().toOffsetFromUtc(QDateTime::currentDateTime().offsetFromUtc()).toString(Qt::ISODate));
  xml.writeAttribute("FORMAT", "3.0");
  xml.writeAttribute("VERSION", "3.0");
  xml.writeAttribute("xmlns:xsi", "http://www.w3.org/2001/XMLSchema-instance");
  xml.writeAttribute("xsi:noNamespaceSchemaLocation", "http://www.mpi.nl/tools/elan/EAFv3.0.xsd");
  xml.writeStartElement("HEADER");
  xml.writeAttribute("MEDIA_FILE", "");
  xml.writeAttribute("TIME_UNITS", "milliseconds");
  const QString databaseFolder = QFileInfo(db_.connection().databaseName()).absolutePath();
  const QDir eafFolder = QFileInfo(QString::fromStdString(path)).absoluteDir();
  for (const MediaRow& m : media) {
    if (m.kind == "audio") continue;
    const QString absolute = QDir(databaseFolder).absoluteFilePath(QString::fromStdString(m.path));
    xml.writeStartElement("MEDIA_DESCRIPTOR");
    xml.writeAttribute("MEDIA_URL", QUrl::fromLocalFile(absolute).toString());
    xml.writeAttribute("MIME_TYPE", "video/*");
    xml.writeAttribute("RELATIVE_MEDIA_URL", "./" + eafFolder.relativeFilePath(absolute));
    xml.writeEndElement();
  }
  auto property = [&](const QString& name, const QString& value) {
    xml.writeStartElement("PROPERTY");
    xml.writeAttribute("NAME", name);
    xml.writeCharacters(value);
    xml.writeEndElement();
  };
  int64_t totalAnnotations = 0;
  for (const EafTier& tier : tiers) totalAnnotations += static_cast<int64_t>(tier.intervals.size());
  property("URN", QString("urn:eiha:trial:%1").arg(trialId));
  property("lastUsedAnnotationId", QString::number(totalAnnotations));
  property("eiha:trial_id", QString::number(trialId));
  property("eiha:study", qs(trial.study));
  property("eiha:participant", qs(trial.participant));
  property("eiha:condition", qs(trial.condition));
  xml.writeEndElement();  // HEADER

  xml.writeStartElement("TIME_ORDER");
  int64_t slot = 0;
  for (const EafTier& tier : tiers)
    for (const EafInterval& interval : tier.intervals)
      for (int64_t t : {interval.start_ms, interval.end_ms}) {
        xml.writeStartElement("TIME_SLOT");
        xml.writeAttribute("TIME_SLOT_ID", QString("ts%1").arg(++slot));
        xml.writeAttribute("TIME_VALUE", QString::number(std::max<int64_t>(0, t)));
        xml.writeEndElement();
      }
  xml.writeEndElement();

  slot = 0;
  int64_t annotationId = 0;
  for (const EafTier& tier : tiers) {
    xml.writeStartElement("TIER");
    xml.writeAttribute("LINGUISTIC_TYPE_REF", qs(tier.type));
    if (!tier.annotator.empty()) xml.writeAttribute("ANNOTATOR", qs(tier.annotator));
    xml.writeAttribute("TIER_ID", qs(tier.id));
    for (const EafInterval& interval : tier.intervals) {
      xml.writeStartElement("ANNOTATION");
      xml.writeStartElement("ALIGNABLE_ANNOTATION");
      xml.writeAttribute("ANNOTATION_ID", QString("a%1").arg(++annotationId));
      xml.writeAttribute("TIME_SLOT_REF1", QString("ts%1").arg(++slot));
      xml.writeAttribute("TIME_SLOT_REF2", QString("ts%1").arg(++slot));
      xml.writeTextElement("ANNOTATION_VALUE", qs(interval.label));
      xml.writeEndElement();
      xml.writeEndElement();
    }
    xml.writeEndElement();
  }
  for (const char* type : {kDefaultType, kLogType, kProposedType}) {
    xml.writeStartElement("LINGUISTIC_TYPE");
    xml.writeAttribute("GRAPHIC_REFERENCES", "false");
    xml.writeAttribute("LINGUISTIC_TYPE_ID", type);
    xml.writeAttribute("TIME_ALIGNABLE", "true");
    xml.writeEndElement();
  }
  const std::pair<const char*, const char*> constraints[] = {
      {"Time_Subdivision",
       "Time subdivision of parent annotation's time interval, no time gaps allowed within this interval"},
      {"Symbolic_Subdivision",
       "Symbolic subdivision of a parent annotation. Annotations refering to the same parent are ordered"},
      {"Symbolic_Association", "1-1 association with a parent annotation"},
      {"Included_In", "Time alignable annotations within the parent annotation's time interval, gaps are allowed"}};
  for (const auto& [stereotype, description] : constraints) {
    xml.writeStartElement("CONSTRAINT");
    xml.writeAttribute("DESCRIPTION", description);
    xml.writeAttribute("STEREOTYPE", stereotype);
    xml.writeEndElement();
  }
  xml.writeEndElement();  // ANNOTATION_DOCUMENT
  xml.writeEndDocument();
  if (xml.hasError() || !file.commit())
    throw std::runtime_error("cannot write " + path + ": " + file.errorString().toStdString());
  return annotationCount;
}

std::vector<AnnotationRow> EafFile::parse(const std::string& path, bool includeLogTiers) {
  QFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::ReadOnly))
    throw std::runtime_error("cannot read " + path + ": " + file.errorString().toStdString());
  if (file.peek(16) == QByteArray("SQLite format 3\0", 16))
    throw std::runtime_error(path + " is an SQLite database, not an ELAN .eaf file");
  QXmlStreamReader xml(&file);
  auto fail = [&](const std::string& message) -> std::runtime_error {
    return std::runtime_error(path + ":" + std::to_string(xml.lineNumber()) + ": " + message);
  };
  std::map<std::string, std::optional<int64_t>> timeSlots;
  struct Pending {
    std::string tierId, type, annotator, id, ref1, ref2, parentRef, label;
    int64_t line;
  };
  std::vector<Pending> pending;
  std::string tierId, tierType, tierAnnotator;
  bool sawRoot = false;
  Pending* current = nullptr;
  while (!xml.atEnd()) {
    xml.readNext();
    if (xml.isStartElement()) {
      const QString name = xml.name().toString();
      const auto attr = [&](const char* a) { return xml.attributes().value(a).toString().toStdString(); };
      if (!sawRoot) {
        if (name != "ANNOTATION_DOCUMENT")
          throw fail("not an ELAN .eaf file (root element <" + name.toStdString() +
                     ">, expected <ANNOTATION_DOCUMENT>)");
        sawRoot = true;
        continue;
      }
      if (name == "TIME_SLOT") {
        const std::string id = attr("TIME_SLOT_ID");
        if (id.empty()) throw fail("<TIME_SLOT> without TIME_SLOT_ID");
        const QString value = xml.attributes().value("TIME_VALUE").toString();
        if (value.isEmpty()) {
          timeSlots[id] = std::nullopt;
        } else {
          bool ok = false;
          const qlonglong t = value.toLongLong(&ok);
          if (!ok || t < 0)
            throw fail("<TIME_SLOT " + id + ">: TIME_VALUE '" + value.toStdString() + "' is not a time in ms");
          timeSlots[id] = t;
        }
      } else if (name == "TIER") {
        tierId = attr("TIER_ID");
        if (tierId.empty()) throw fail("<TIER> without TIER_ID");
        tierType = attr("LINGUISTIC_TYPE_REF");
        tierAnnotator = attr("ANNOTATOR");
      } else if (name == "ALIGNABLE_ANNOTATION" || name == "REF_ANNOTATION") {
        if (tierId.empty()) throw fail("<" + name.toStdString() + "> outside a <TIER>");
        Pending p{tierId,
                  tierType,
                  tierAnnotator,
                  attr("ANNOTATION_ID"),
                  attr("TIME_SLOT_REF1"),
                  attr("TIME_SLOT_REF2"),
                  attr("ANNOTATION_REF"),
                  "",
                  xml.lineNumber()};
        if (p.id.empty()) throw fail("<" + name.toStdString() + "> without ANNOTATION_ID");
        if (name == "ALIGNABLE_ANNOTATION" && (p.ref1.empty() || p.ref2.empty()))
          throw fail("<ALIGNABLE_ANNOTATION " + p.id + "> without TIME_SLOT_REF1/TIME_SLOT_REF2");
        if (name == "REF_ANNOTATION" && p.parentRef.empty())
          throw fail("<REF_ANNOTATION " + p.id + "> without ANNOTATION_REF");
        pending.push_back(p);
        current = &pending.back();
      } else if (name == "ANNOTATION_VALUE") {
        if (!current) throw fail("<ANNOTATION_VALUE> outside an annotation");
        current->label = xml.readElementText().toStdString();
      }
    } else if (xml.isEndElement()) {
      const QString name = xml.name().toString();
      if (name == "TIER") tierId.clear();
      if (name == "ALIGNABLE_ANNOTATION" || name == "REF_ANNOTATION") current = nullptr;
    }
  }
  if (xml.hasError()) throw fail("malformed XML: " + xml.errorString().toStdString());
  if (!sawRoot) throw std::runtime_error(path + " is not an ELAN .eaf file (no XML root element)");

  std::map<std::string, std::pair<int64_t, int64_t>> times;
  auto slotTime = [&](const Pending& p, const std::string& ref) {
    auto it = timeSlots.find(ref);
    if (it == timeSlots.end())
      throw std::runtime_error(path + ":" + std::to_string(p.line) + ": annotation " + p.id + " refers to time slot '" +
                               ref + "' that <TIME_ORDER> does not define");
    if (!it->second)
      throw std::runtime_error(path + ":" + std::to_string(p.line) + ": annotation " + p.id + ": time slot " + ref +
                               " has no TIME_VALUE (unaligned annotations are not supported)");
    return *it->second;
  };
  for (const Pending& p : pending)
    if (p.parentRef.empty()) times[p.id] = {slotTime(p, p.ref1), slotTime(p, p.ref2)};
  // Reference annotations take their parent's interval (chains resolved in file order, up to depth 16).
  for (int depth = 0; depth < 16; ++depth)
    for (const Pending& p : pending)
      if (!p.parentRef.empty() && !times.count(p.id) && times.count(p.parentRef)) times[p.id] = times[p.parentRef];

  std::vector<AnnotationRow> rows;
  for (const Pending& p : pending) {
    if (p.type == kLogType && !includeLogTiers) continue;
    auto it = times.find(p.id);
    if (it == times.end())
      throw std::runtime_error(path + ":" + std::to_string(p.line) + ": annotation " + p.id +
                               " refers to annotation '" + p.parentRef + "' that does not exist");
    AnnotationRow a;
    a.start_ms = it->second.first;
    a.end_ms = it->second.second;
    if (a.end_ms < a.start_ms)
      throw std::runtime_error(path + ":" + std::to_string(p.line) + ": annotation " + p.id + " ends before it starts");
    a.label = p.label;
    a.coder = p.annotator;
    a.source = p.type == kProposedType ? "proposed" : "imported";
    std::string tier = p.tierId;
    if (p.type == kProposedType && tier.size() > std::strlen(kProposedSuffix) &&
        tier.compare(tier.size() - std::strlen(kProposedSuffix), std::string::npos, kProposedSuffix) == 0)
      tier.resize(tier.size() - std::strlen(kProposedSuffix));
    const std::string coderSuffix = "@" + a.coder;
    if (!a.coder.empty() && tier.size() > coderSuffix.size() &&
        tier.compare(tier.size() - coderSuffix.size(), std::string::npos, coderSuffix) == 0)
      tier.resize(tier.size() - coderSuffix.size());
    a.tier = tier;
    rows.push_back(a);
  }
  return rows;
}

int64_t EafFile::importInto(int64_t trialId, const std::string& path) {
  TrialDao(db_.connection()).get(trialId);
  std::vector<AnnotationRow> rows = parse(path);
  WriteTransaction transaction(db_.connection());
  AnnotationDao dao(db_.connection());
  for (AnnotationRow& a : rows) {
    a.trialId = trialId;
    dao.insert(a);
  }
  transaction.commit();
  return static_cast<int64_t>(rows.size());
}

}  // namespace eiha::sessions
