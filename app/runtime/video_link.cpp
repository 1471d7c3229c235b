#include "app/runtime/video_link.h"

#include <filesystem>
#include <opencv2/videoio.hpp>
#include <stdexcept>

namespace eiha::app {

sessions::VideoLink linkTrialVideo(sessions::CodingDao& store, int64_t trialId, const std::string& path,
                                   int64_t offset_ms, const std::string& label) {
  std::error_code error;
  const std::string absolute = std::filesystem::absolute(path, error).lexically_normal().string();
  if (error || !std::filesystem::is_regular_file(absolute)) throw std::runtime_error("no such file " + absolute);
  {
    cv::VideoCapture capture(absolute);
    if (!capture.isOpened()) throw std::runtime_error("cannot open the video " + absolute);
    if (capture.get(cv::CAP_PROP_FRAME_COUNT) < 1) throw std::runtime_error("no video frames in " + absolute);
  }
  sessions::VideoLink link;
  link.trialId = trialId;
  link.path = absolute;
  link.offset_ms = offset_ms;
  link.label = label;
  const std::vector<sessions::VideoLink> links = store.videoLinks(trialId);
  if (links.empty()) {
    link.id = store.insertVideoLink(link);
  } else {
    link.id = links.front().id;
    store.updateVideoLink(link);
  }
  return link;
}

}  // namespace eiha::app
