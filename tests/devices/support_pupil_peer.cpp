#include "tests/devices/support_pupil_peer.h"

#include <chrono>
#include <cstdio>

#include <opencv2/imgcodecs.hpp>
#include <zmq.hpp>

namespace eiha::devices::testing {

namespace {
int portOf(zmq::socket_t& socket) {
  const std::string endpoint = socket.get(zmq::sockopt::last_endpoint);
  return std::stoi(endpoint.substr(endpoint.rfind(':') + 1));
}
std::string at(int port) { return "tcp://127.0.0.1:" + (port ? std::to_string(port) : std::string("*")); }
}  // namespace

PupilPeer::PupilPeer() { bind(false); }

PupilPeer::~PupilPeer() { shutdown(); }

double PupilPeer::pupilTime() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count() + kEpochOffset_s;
}

void PupilPeer::bind(bool samePorts) {
  context_ = std::make_unique<zmq::context_t>(1);
  remote_ = std::make_unique<zmq::socket_t>(*context_, zmq::socket_type::rep);
  backboneOut_ = std::make_unique<zmq::socket_t>(*context_, zmq::socket_type::pub);
  backboneIn_ = std::make_unique<zmq::socket_t>(*context_, zmq::socket_type::sub);
  for (auto* socket : {remote_.get(), backboneOut_.get(), backboneIn_.get()}) socket->set(zmq::sockopt::linger, 0);
  remote_->bind(at(samePorts ? remotePort_ : 0));
  backboneOut_->bind(at(samePorts ? backboneOutPort_ : 0));
  backboneIn_->bind(at(samePorts ? backboneInPort_ : 0));
  backboneIn_->set(zmq::sockopt::subscribe, "");
  remotePort_ = portOf(*remote_);
  backboneOutPort_ = portOf(*backboneOut_);
  backboneInPort_ = portOf(*backboneIn_);
  stop_ = false;
  thread_ = std::thread([this] { serve(); });
}

void PupilPeer::serve() {
  while (!stop_) {
    zmq::pollitem_t items[] = {{static_cast<void*>(*remote_), 0, ZMQ_POLLIN, 0},
                               {static_cast<void*>(*backboneIn_), 0, ZMQ_POLLIN, 0}};
    zmq::poll(items, 2, std::chrono::milliseconds(20));
    if (items[0].revents & ZMQ_POLLIN) {
      std::vector<zmq::message_t> parts;
      zmq::message_t part;
      do {
        if (!remote_->recv(part)) break;
        parts.emplace_back(part.data(), part.size());
      } while (part.more());
      const std::string command = parts.empty() ? std::string() : parts.front().to_string();
      {
        std::lock_guard lock(mutex_);
        requests_.push_back(command);
      }
      std::string reply;
      if (command == "SUB_PORT") {
        reply = std::to_string(backboneOutPort_);
      } else if (command == "PUB_PORT") {
        reply = std::to_string(backboneInPort_);
      } else if (command == "t") {
        char text[64];
        std::snprintf(text, sizeof text, "%.6f", pupilTime());
        reply = text;
      } else if (command == "v") {
        reply = "3.5.1";
      } else if (command.rfind("notify.", 0) == 0) {
        reply = "Notification recevied";  // sic, as Pupil Capture spells it
      } else {
        reply = "Unknown command.";
      }
      remote_->send(zmq::buffer(reply));
    }
    if (items[1].revents & ZMQ_POLLIN) {
      std::vector<zmq::message_t> parts;
      zmq::message_t part;
      do {
        if (!backboneIn_->recv(part)) break;
        parts.emplace_back(part.data(), part.size());
      } while (part.more());
      if (parts.size() >= 2 && parts[0].to_string() == "annotation") {
        if (auto annotation = decodeAnnotation(parts[1].data(), parts[1].size())) {
          std::lock_guard lock(mutex_);
          annotations_.push_back(*annotation);
        }
      }
    }
  }
}

void PupilPeer::publish(const std::vector<std::string>& parts) {
  if (!backboneOut_) return;
  for (size_t i = 0; i < parts.size(); ++i) {
    backboneOut_->send(zmq::buffer(parts[i]), i + 1 < parts.size() ? zmq::send_flags::sndmore : zmq::send_flags::none);
  }
}

void PupilPeer::publishGaze(double normX, double normY, double confidence) {
  GazeDatum gaze{"gaze.3d.01.", normX, normY, confidence, pupilTime()};
  publish({gaze.topic, encodeGazeDatum(gaze)});
}

void PupilPeer::publishScene(const cv::Mat& bgr, int64_t index) {
  std::vector<uint8_t> jpeg;
  cv::imencode(".jpg", bgr, jpeg);
  SceneFrameDatum frame{bgr.cols, bgr.rows, index, pupilTime(), "jpeg"};
  publish({"frame.world", encodeSceneFrameDatum(frame), std::string(jpeg.begin(), jpeg.end())});
}

std::vector<AnnotationDatum> PupilPeer::annotations() const {
  std::lock_guard lock(mutex_);
  return annotations_;
}

std::vector<std::string> PupilPeer::requests() const {
  std::lock_guard lock(mutex_);
  return requests_;
}

void PupilPeer::shutdown() {
  if (!thread_.joinable()) return;
  stop_ = true;
  thread_.join();
  remote_.reset();
  backboneOut_.reset();
  backboneIn_.reset();
  context_.reset();
}

void PupilPeer::restart() {
  shutdown();
  bind(true);
}

}  // namespace eiha::devices::testing
