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
#include "sessions/annotation_import.h"
#include "sessions/event_dao.h"
#include "sessions/frame_dao.h"
#include "sessions/media_dao.h"
#include "sessions/sql_util.h"
#include "sessions/trial_dao.h"
#include "sessions/trial_tracks.h"

namespace eiha::sessions {
namespace {

constexpr const char* kProposedSuffix = " [proposed]";
constexpr const char* kCommentsSuffix = " comments";

struct EafInterval {
  int64_t start_ms, end_ms;
  std::string label;
  std::string comment;  ///< written on the tier's "comments" child tier
};

struct EafTier {
  std::string id, type, annotator;
  std::vector<EafInterval> intervals;
};

}  // namespace

ExportResult EafFile::exportTrial(int64_t trialId, const std::string& path, const ExportOptions& options) {
  const TrialRow trial = TrialDao(db_.connection()).get(trialId);
  const std::vector<FrameRow> frames = FrameDao(db_.connection()).frames(trialId);
  const std::vector<EventRow> events = EventDao(db_.connection()).events(trialId);
  const std::vector<TrialVideo> videos = trialVideos(db_, trialId);
  const std::vector<AnnotationRow> annotations = AnnotationDao(db_.connection()).annotations(trialId);
  ExportResult result;
  int64_t pointDuration_ms = 100;  // one 10 Hz step, or one frame of the first video with a known rate
  for (const TrialVideo& v : videos)
    if (v.fps && *v.fps > 0) {
      pointDuration_ms = std::max<int64_t>(1, int64_t(1000.0 / *v.fps));
      break;
    }
  const int64_t trialEnd_ms = recordEnd_ms(frames, events);

  std::vector<EafTier> tiers;
  EafTier actions{"robot actions", kLogType, "", {}};
  for (const TrackInterval& run : actionRuns(frames))
    actions.intervals.push_back({run.start_ms, run.end_ms, run.label});
  tiers.push_back(std::move(actions));
  EafTier hidden{"partner face hidden", kLogType, "", {}};
  for (const TrackInterval& h : faceHiddenIntervals(events, trialEnd_ms))
    hidden.intervals.push_back({h.start_ms, h.end_ms, h.label});
  tiers.push_back(std::move(hidden));
  EafTier beats{"beats", kLogType, "", {}};
  for (const EventRow& e : events)
    if (e.kind == "beat") beats.intervals.push_back({e.t_ms, e.t_ms + pointDuration_ms, "beat"});
  tiers.push_back(std::move(beats));
  const size_t firstCoderTier = tiers.size();
  std::map<std::tuple<std::string, std::string, bool>, size_t> coderTiers;
  for (const AnnotationRow& a : annotations) {
    const bool proposed = a.source == "proposed";
    auto key = std::make_tuple(a.tier, a.coder, proposed);
    auto found = coderTiers.find(key);
    if (found == coderTiers.end()) {
      std::string id = a.tier + (a.coder.empty() ? "" : "@" + a.coder) + (proposed ? kProposedSuffix : "");
      tiers.push_back({id, proposed ? kProposedType : kPointType, a.coder, {}});
      found = coderTiers.emplace(key, tiers.size() - 1).first;
    }
    EafTier& tier = tiers[found->second];
    // A tier of instants only (point events) is written as one-frame annotations
    // (ELAN refuses zero-length ones) of type "eiha-point" and read back as instants.
    if (a.end_ms > a.start_ms && tier.type == kPointType) tier.type = kDefaultType;
    tier.intervals.push_back({a.start_ms, a.end_ms, a.label, a.comment});
    ++result.written;
  }
  for (size_t t = firstCoderTier; t < tiers.size(); ++t)
    for (EafInterval& interval : tiers[t].intervals)
      interval.end_ms =
          std::max(interval.end_ms, interval.start_ms + (tiers[t].type == kPointType ? pointDuration_ms : int64_t(1)));
  if (options.progress) options.progress(0, result.written);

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
  const QDir eafFolder = QFileInfo(QString::fromStdString(path)).absoluteDir();
  for (const TrialVideo& v : videos) {
    const QString absolute = qs(placeMedia(v, path, options, result));
    xml.writeStartElement("MEDIA_DESCRIPTOR");
    xml.writeAttribute("MEDIA_URL", QUrl::fromLocalFile(absolute).toString());
    xml.writeAttribute("MIME_TYPE", "video/*");
    const QString relative = eafFolder.relativeFilePath(absolute);
    xml.writeAttribute("RELATIVE_MEDIA_URL", relative.startsWith("../") ? relative : "./" + relative);
    // TIME_ORIGIN: the media time (ms) at annotation time 0 (= trial start). With
    // trial_ms = video_ms + offset_ms, trial time 0 is video time -offset_ms: a
    // video that started before the trial (offset < 0) has TIME_ORIGIN -offset.
    if (v.offset_ms < 0) xml.writeAttribute("TIME_ORIGIN", QString::number(-v.offset_ms));
    if (v.offset_ms > 0) {
      const std::string late = std::to_string(v.offset_ms);
      result.warnings.push_back(
          absolute.toStdString() + " starts " + late + " ms after the trial, which ELAN cannot express (its TIME_ORIGIN, " +
          "the media time at annotation time 0, would be negative): in ELAN this video plays " + late +
          " ms early against the annotations. To code against it in ELAN, shift all annotations by -" + late +
          " ms there (annotations before the video starts cannot be shown against it), and import the file back " +
          "with a shift of " + late + " ms (eiha import --shift-ms " + late + ") so its times return to the trial clock");
    }
    xml.writeEndElement();
  }
  auto property = [&](const QString& name, const QString& value) {
    xml.writeStartElement("PROPERTY");
    xml.writeAttribute("NAME", name);
    xml.writeCharacters(value);
    xml.writeEndElement();
  };
  int64_t totalAnnotations = 0;
  for (const EafTier& tier : tiers)
    for (const EafInterval& interval : tier.intervals) totalAnnotations += interval.comment.empty() ? 1 : 2;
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
    // Comments: a child tier of symbolic associations (ELAN has no comment on an annotation).
    const int64_t lastOfTier = annotationId;
    const int64_t firstOfTier = lastOfTier - static_cast<int64_t>(tier.intervals.size()) + 1;
    bool commented = false;
    for (const EafInterval& interval : tier.intervals) commented = commented || !interval.comment.empty();
    if (!commented) continue;
    xml.writeStartElement("TIER");
    xml.writeAttribute("LINGUISTIC_TYPE_REF", kCommentType);
    if (!tier.annotator.empty()) xml.writeAttribute("ANNOTATOR", qs(tier.annotator));
    xml.writeAttribute("PARENT_REF", qs(tier.id));
    xml.writeAttribute("TIER_ID", qs(tier.id + kCommentsSuffix));
    for (size_t k = 0; k < tier.intervals.size(); ++k) {
      if (tier.intervals[k].comment.empty()) continue;
      xml.writeStartElement("ANNOTATION");
      xml.writeStartElement("REF_ANNOTATION");
      xml.writeAttribute("ANNOTATION_ID", QString("a%1").arg(++annotationId));
      xml.writeAttribute("ANNOTATION_REF", QString("a%1").arg(firstOfTier + static_cast<int64_t>(k)));
      xml.writeTextElement("ANNOTATION_VALUE", qs(tier.intervals[k].comment));
      xml.writeEndElement();
      xml.writeEndElement();
    }
    xml.writeEndElement();
  }
  for (const char* type : {kDefaultType, kLogType, kProposedType, kPointType}) {
    xml.writeStartElement("LINGUISTIC_TYPE");
    xml.writeAttribute("GRAPHIC_REFERENCES", "false");
    xml.writeAttribute("LINGUISTIC_TYPE_ID", type);
    xml.writeAttribute("TIME_ALIGNABLE", "true");
    xml.writeEndElement();
  }
  xml.writeStartElement("LINGUISTIC_TYPE");
  xml.writeAttribute("CONSTRAINTS", "Symbolic_Association");
  xml.writeAttribute("GRAPHIC_REFERENCES", "false");
  xml.writeAttribute("LINGUISTIC_TYPE_ID", kCommentType);
  xml.writeAttribute("TIME_ALIGNABLE", "false");
  xml.writeEndElement();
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
  if (options.progress) options.progress(result.written, result.written);
  return result;
}

std::vector<AnnotationRow> EafFile::parse(const std::string& path, bool includeLogTiers) {
  QFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::ReadOnly)) throw ImportError(path, 0, "cannot read: " + file.errorString().toStdString());
  if (file.peek(16) == QByteArray("SQLite format 3\0", 16))
    throw ImportError(path, 0, "this is an SQLite database, not an ELAN .eaf file");
  QXmlStreamReader xml(&file);
  auto fail = [&](const std::string& message) { return ImportError(path, int(xml.lineNumber()), message); };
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
  if (!sawRoot) throw ImportError(path, 0, "not an ELAN .eaf file (no XML root element)");

  std::map<std::string, std::pair<int64_t, int64_t>> times;
  auto slotTime = [&](const Pending& p, const std::string& ref) {
    auto it = timeSlots.find(ref);
    if (it == timeSlots.end())
      throw ImportError(path, int(p.line),
                        "annotation " + p.id + " refers to time slot '" + ref + "' that <TIME_ORDER> does not define");
    if (!it->second)
      throw ImportError(
          path, int(p.line),
          "annotation " + p.id + ": time slot " + ref + " has no TIME_VALUE (unaligned annotations are not supported)");
    return *it->second;
  };
  for (const Pending& p : pending)
    if (p.parentRef.empty()) times[p.id] = {slotTime(p, p.ref1), slotTime(p, p.ref2)};
  // Reference annotations take their parent's interval (chains resolved in file order, up to depth 16).
  for (int depth = 0; depth < 16; ++depth)
    for (const Pending& p : pending)
      if (!p.parentRef.empty() && !times.count(p.id) && times.count(p.parentRef)) times[p.id] = times[p.parentRef];

  std::vector<AnnotationRow> rows;
  std::map<std::string, size_t> rowOf;  // annotation id -> index into rows
  for (const Pending& p : pending) {
    if (p.type == kLogType && !includeLogTiers) continue;
    if (p.type == kCommentType) {
      auto parent = rowOf.find(p.parentRef);
      if (parent == rowOf.end())
        throw ImportError(path, int(p.line),
                          "comment " + p.id + " refers to annotation '" + p.parentRef + "' that is not before it");
      rows[parent->second].comment = p.label;
      continue;
    }
    auto it = times.find(p.id);
    if (it == times.end())
      throw ImportError(path, int(p.line),
                        "annotation " + p.id + " refers to annotation '" + p.parentRef + "' that does not exist");
    AnnotationRow a;
    a.start_ms = it->second.first;
    a.end_ms = p.type == kPointType ? a.start_ms : it->second.second;
    if (a.end_ms < a.start_ms) throw ImportError(path, int(p.line), "annotation " + p.id + " ends before it starts");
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
    rowOf[p.id] = rows.size();
    rows.push_back(a);
  }
  return rows;
}

ImportResult EafFile::importInto(int64_t trialId, const std::string& path, const ImportOptions& options) {
  TrialDao(db_.connection()).get(trialId);
  return storeImportedAnnotations(db_, trialId, "eaf", path, parse(path), options);
}

}  // namespace eiha::sessions
