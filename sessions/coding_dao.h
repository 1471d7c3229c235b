#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/analysis/proposed_turns.h"
#include "sessions/database.h"

namespace eiha::sessions {

/// How a code of the coding scheme is coded.
enum class CodeKind {
  State,  ///< has a duration: its key starts it and the next press stops it
  Point,  ///< an instant (start_ms == end_ms), e.g. a free-text note
};

/// "state" / "point" (the text stored in coding_code.kind).
const char* codeKindName(CodeKind kind);
/// Inverse of codeKindName; throws std::invalid_argument naming the text.
CodeKind codeKindFromName(const std::string& name);

/// One entry of a study's coding scheme (ethogram).
struct Code {
  int64_t id = 0;      ///< 0 until stored
  std::string study;   ///< the study it belongs to (trial.study)
  std::string key;     ///< key sequence text as QKeySequence writes it ("P", "Shift+P"); "" = no key
  std::string name;    ///< the label coded events get, e.g. "robot peek-a-boo turn"; unique in the study
  std::string colour;  ///< "#rrggbb"
  CodeKind kind = CodeKind::State;
  int position = 0;  ///< display order in the scheme (ascending)

  bool operator==(const Code&) const = default;
};

/// The default scheme of the turn-taking experiment (names from core::coding_labels):
/// robot peek-a-boo turn (R), human peek-a-boo turn (H), robot drumming turn (D),
/// human drumming turn (B), other robot action (O) as state events, note (N) as a point event.
/// `study` is filled into every code; ids are 0.
std::vector<Code> defaultCodingScheme(const std::string& study);

/// Where a coded event came from (annotation.source).
enum class CodedEventSource {
  Manual,            ///< coded by hand in the workbench ("manual")
  ProposedAccepted,  ///< a proposed turn the coder accepted ("proposed-accepted"); editable like any event
  Imported,          ///< read from an ELAN / BORIS / CSV file ("imported")
  Proposed,          ///< a proposal stored as such, e.g. read from an "eiha-proposed" ELAN tier ("proposed")
};

/// "manual", "proposed-accepted", "imported", "proposed".
const char* codedEventSourceName(CodedEventSource source);
/// Inverse of codedEventSourceName; throws std::invalid_argument naming the text.
CodedEventSource codedEventSourceFromName(const std::string& name);

/// One coded event of a trial (a row of `annotation`). Times in ms on the
/// trial's session clock (0 = trial start); a point event has end_ms == start_ms.
struct CodedEvent {
  int64_t id = 0;  ///< 0 until stored
  int64_t trialId = 0;
  std::string coder;  ///< the coder's name
  std::string label;  ///< the code's name, e.g. "human drumming turn"
  /// Label group: the ELAN tier the event belongs to. Empty on insert = the label.
  std::string tier;
  int64_t start_ms = 0;
  int64_t end_ms = 0;
  std::string comment;  ///< free text ("note" events carry their text here)
  CodedEventSource source = CodedEventSource::Manual;
  std::string createdAt, modifiedAt;  ///< ISO 8601 UTC, set by the store

  bool isPoint() const { return end_ms == start_ms; }
};

/// An external video linked to a trial (e.g. a room camera recorded elsewhere).
struct VideoLink {
  int64_t id = 0;  ///< 0 until stored
  int64_t trialId = 0;
  std::string path;  ///< absolute, or relative to the database's folder
  /// Trial time (ms) of the video's time 0: trial_ms = video_ms + offset_ms.
  /// Negative when the video started before the trial. Set by aligning one visible event.
  int64_t offset_ms = 0;
  std::string label;  ///< what it shows, e.g. "room camera"; may be empty

  bool operator==(const VideoLink&) const = default;
};

/// The store the Code mode works on: coding schemes per study, coders, coded
/// events per trial and coder, external video links. Every call that changes
/// something is committed before it returns (synchronous=FULL), so a killed
/// process loses nothing. Errors (a duplicate code name or key, an unknown id,
/// an interval ending before it starts, a database error) throw
/// std::runtime_error with a message fit for the user. Database's thread only.
class CodingDao {
 public:
  explicit CodingDao(Database& db) : db_(db) {}

  // --- Coding scheme (ethogram), per study ---------------------------------

  /// The study's codes by position, then id ("" is the study of trials without one).
  std::vector<Code> codes(const std::string& study);
  /// codes(study), first creating defaultCodingScheme(study) if the study has no codes.
  std::vector<Code> ensureScheme(const std::string& study);
  /// Adds a code; returns its id. Throws if the name, or a non-empty key, is taken in the study,
  /// the colour is not #rrggbb, or the name is empty.
  int64_t insertCode(const Code& code);
  /// Updates key, name, colour, kind, position of code.id (study stays). Coded events
  /// keep their label text: renaming a code does not relabel events already coded.
  void updateCode(const Code& code);
  void removeCode(int64_t codeId);

  // --- Coders ---------------------------------------------------------------

  /// Every known coder's name, sorted: those added and those who coded or imported events.
  std::vector<std::string> coders();
  /// Registers a coder (no-op if known). Throws for an empty name.
  void addCoder(const std::string& name);
  /// Coders with events in the trial, sorted.
  std::vector<std::string> codersOfTrial(int64_t trialId);

  // --- Coded events -----------------------------------------------------------

  /// Stores a coded event (id ignored); returns its id. Throws for end_ms < start_ms,
  /// a negative start, an empty coder or label, or an unknown trial.
  /// `createdAt` (ISO 8601 UTC; "" = now) is stored as created_at and modified_at.
  int64_t insertEvent(const CodedEvent& event, const std::string& createdAt = "");
  /// Throws std::runtime_error (insertEvent's message) when `event` cannot be stored:
  /// end before start, a negative start, an empty coder or label.
  static void validateEvent(const CodedEvent& event);
  /// Changes times, label and comment of event.id (coder, tier and source stay;
  /// tier follows the label when it was the label). Throws for an unknown id, and
  /// when the database acts for another coder than the event's (Database::setActingCoder).
  void updateEvent(const CodedEvent& event);
  /// Deletes one event (no-op if already gone). Throws when the database acts for
  /// another coder than the event's.
  void removeEvent(int64_t eventId);
  /// One event; nullopt if there is none with that id.
  std::optional<CodedEvent> event(int64_t eventId);
  /// A trial's events by start_ms, then id; all coders, or only `coder`'s.
  std::vector<CodedEvent> events(int64_t trialId, const std::optional<std::string>& coder = std::nullopt);

  // --- Proposed turns ---------------------------------------------------------

  /// Turns proposed from the trial's logged events (core::proposeTurns), not stored:
  /// the GUI shows them on their own track and accepts one with insertEvent
  /// (source ProposedAccepted).
  std::vector<core::ProposedTurn> proposedTurns(int64_t trialId);

  // --- External videos ----------------------------------------------------------

  /// Links a video to a trial; returns the link's id. Throws for an empty path or an unknown trial.
  int64_t insertVideoLink(const VideoLink& link);
  /// Updates path, offset and label of link.id.
  void updateVideoLink(const VideoLink& link);
  void removeVideoLink(int64_t linkId);
  /// The trial's links by id.
  std::vector<VideoLink> videoLinks(int64_t trialId);
  /// The link's path made absolute against the database's folder.
  std::string absoluteVideoPath(const VideoLink& link) const;

 private:
  Database& db_;
};

}  // namespace eiha::sessions
