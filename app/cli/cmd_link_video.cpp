// eiha link-video: links an external video (a room camera) to a trial, as the
// workbench's Trial > Link external video does, lists or removes the link.

#include <cstdio>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/cli/options.h"
#include "app/runtime/trial_recording.h"
#include "app/runtime/video_link.h"
#include "sessions/coding_dao.h"
#include "sessions/database.h"
#include "sessions/trial_dao.h"

namespace eiha::cli {
namespace {

const char* kUsage =
    "Usage: eiha link-video --trial ID [--db FILE] [--offset-ms MS] [--label TEXT] VIDEO\n"
    "       eiha link-video --trial ID [--db FILE] --remove\n"
    "       eiha link-video --trial ID [--db FILE]   (lists the trial's links)\n"
    "The offset is the trial time (ms) at which the video starts: trial time = video time + offset\n"
    "(negative when the video started before the trial). Linking replaces the trial's link; the\n"
    "workbench's Code mode shows it and aligns it further with Alt+Left / Alt+Right.";

int linkVideoCommand(const std::vector<std::string>& args) {
  Options options;
  options.value("db", std::string(kDatabaseHelp) + " (default ~/.local/share/eiha-workbench/sessions.sqlite)")
      .value("trial", "id of the trial (see eiha trials)")
      .value("offset-ms", "trial time (ms) of the video's time 0", "0")
      .value("label", "what the video shows, e.g. \"room camera\"", "")
      .flag("remove", "remove the trial's video links (the files stay)");
  if (!options.parse(args, kUsage)) return 0;
  if (options.positional().size() > 1) throw UsageError(std::string("give one video file\n") + kUsage);
  if (options.has("remove") && !options.positional().empty())
    throw UsageError(std::string("--remove takes no video file\n") + kUsage);
  const int64_t trial = options.getInt("trial");
  const int offset_ms = options.getInt("offset-ms");
  sessions::Database db;
  db.openOrThrow(databaseOption(options, app::defaultDatabasePath()));
  sessions::TrialDao(db.connection()).get(trial);  // names an unknown trial
  sessions::CodingDao store(db);
  if (!options.positional().empty()) {
    const sessions::VideoLink link =
        app::linkTrialVideo(store, trial, options.positional().front(), offset_ms, options.get("label"));
    std::printf("trial %lld: linked %s at offset %lld ms (link %lld)\n", static_cast<long long>(trial),
                link.path.c_str(), static_cast<long long>(link.offset_ms), static_cast<long long>(link.id));
    return 0;
  }
  const std::vector<sessions::VideoLink> links = store.videoLinks(trial);
  if (options.has("remove")) {
    for (const sessions::VideoLink& link : links) {
      store.removeVideoLink(link.id);
      std::printf("trial %lld: removed the link to %s (the file is untouched)\n", static_cast<long long>(trial),
                  link.path.c_str());
    }
    if (links.empty()) std::printf("trial %lld links no video\n", static_cast<long long>(trial));
    return 0;
  }
  std::printf("%-6s %10s  %-16s %s\n", "link", "offset_ms", "label", "path");
  for (const sessions::VideoLink& link : links)
    std::printf("%-6lld %10lld  %-16s %s\n", static_cast<long long>(link.id), static_cast<long long>(link.offset_ms),
                link.label.c_str(), store.absoluteVideoPath(link).c_str());
  if (links.empty()) std::printf("(trial %lld links no video)\n", static_cast<long long>(trial));
  return 0;
}

const CommandRegistration kRegistration{
    {"link-video", "link an external video (a room camera) to a trial at an offset, list or remove the link",
     linkVideoCommand}};

}  // namespace
}  // namespace eiha::cli
