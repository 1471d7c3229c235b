#include "devices/sim/sim_robot_camera.h"

#include <QFile>
#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "devices/sim/sim_geometry.h"

namespace eiha::devices {

namespace {
constexpr double kFocalAt320_px = 340.0;
constexpr double kDeg = M_PI / 180.0;
// Head crop of messi5.jpg around the face the Haar cascade finds at (226, 94, 38 x 38).
const cv::Rect kFaceCrop(212, 72, 62, 70);
constexpr double kFaceWidthInCrop_px = 38.0;
const cv::Scalar kSkin(150, 175, 220);
const cv::Scalar kRobotCover(205, 205, 210);

double distanceToSegment(cv::Point2d p, cv::Point2d a, cv::Point2d b) {
  const cv::Point2d ab = b - a, ap = p - a;
  const double len2 = ab.dot(ab);
  const double t = len2 > 0 ? std::clamp(ap.dot(ab) / len2, 0.0, 1.0) : 0.0;
  const cv::Point2d q = a + t * ab;
  return std::hypot(p.x - q.x, p.y - q.y);
}

struct Blob {  // a forearm (thick segment) or a hand (disc) in pixels
  cv::Point2d a, b;
  double radius;
};
}  // namespace

SimRobotCamera::SimRobotCamera() {
  QFile file(QStringLiteral(":/eiha/media/messi5.jpg"));
  if (!file.open(QIODevice::ReadOnly))
    throw std::runtime_error("simulation: cannot open :/eiha/media/messi5.jpg (resources not linked?)");
  const QByteArray bytes = file.readAll();
  const cv::Mat encoded(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data()));
  const cv::Mat photo = cv::imdecode(encoded, cv::IMREAD_COLOR);
  if (photo.empty() || photo.cols < kFaceCrop.br().x || photo.rows < kFaceCrop.br().y)
    throw std::runtime_error("simulation: :/eiha/media/messi5.jpg could not be decoded");
  face_ = photo(kFaceCrop).clone();
}

RobotCameraFrame SimRobotCamera::render(const std::vector<double>& joints_deg, const PartnerState& partner, int width,
                                        int height, uint64_t noiseSeed, double noiseSd) {
  const double scale = width / 320.0;
  const double focal = kFocalAt320_px * scale;
  if (backgroundSize_ != cv::Size(width, height)) {
    background_.create(height, width, CV_8UC3);
    for (int y = 0; y < height; ++y) {
      const double s = static_cast<double>(y) / height;
      background_.row(y).setTo(cv::Scalar(175 - 25 * s, 172 - 25 * s, 165 - 20 * s));
    }
    // The table top from the partner's side to below the robot's eyes.
    auto table = projectRobotCamera({0.0, SimStage::kTableHeight_m, 1.0}, focal, width, height);
    const int tableTop = table ? std::clamp(static_cast<int>(table->v), 0, height) : height;
    background_.rowRange(tableTop, height).setTo(cv::Scalar(60, 95, 135));
    backgroundSize_ = cv::Size(width, height);
  }
  RobotCameraFrame out;
  out.bgr = background_.clone();
  cv::Mat& img = out.bgr;

  // The partner's torso and the e-drum.
  if (auto torso = projectRobotCamera(SimStage::kPartnerFaceCentre + Vec3{0.0, -0.30, 0.05}, focal, width, height)) {
    const double w = focal * 0.22 / 1.0;
    cv::ellipse(img, cv::Point(cvRound(torso->u), cvRound(torso->v)), cv::Size(cvRound(w), cvRound(w * 1.1)), 0, 0, 360,
                cv::Scalar(110, 55, 35), cv::FILLED, cv::LINE_AA);
  }
  if (auto drum = projectRobotCamera(SimStage::kEDrum, focal, width, height)) {
    const double r = focal * 0.12 / (SimStage::kEDrum.z - SimStage::kRobotLeftEye.z);
    cv::ellipse(img, cv::Point(cvRound(drum->u), cvRound(drum->v)), cv::Size(cvRound(r), cvRound(r * 0.35)), 0, 0, 360,
                cv::Scalar(45, 45, 50), cv::FILLED, cv::LINE_AA);
  }

  // The partner's face, warped by the head pose.
  const double depth = SimStage::kPartnerFaceCentre.z - SimStage::kRobotLeftEye.z;
  const double yaw = partner.headYaw_deg * kDeg, pitch = partner.headPitch_deg * kDeg;
  const Vec3 faceCentre = SimStage::kPartnerFaceCentre + Vec3{0.06 * std::sin(yaw), -0.06 * std::sin(pitch), 0.0};
  cv::Rect faceRect;
  if (auto c = projectRobotCamera(faceCentre, focal, width, height)) {
    const double fullW = focal * SimStage::kPartnerFaceWidth_m / depth * (kFaceCrop.width / kFaceWidthInCrop_px) * 0.8;
    const double fullH = fullW * kFaceCrop.height / kFaceCrop.width;
    const int w = std::max(2, cvRound(fullW * std::max(0.25, std::cos(yaw))));
    const int h = std::max(2, cvRound(fullH * std::max(0.25, std::cos(pitch))));
    // Show more of the side / top of the head as it turns: shift the source window.
    const int dx = cvRound(std::sin(yaw) * 0.35 * kFaceCrop.width),
              dy = cvRound(-std::sin(pitch) * 0.3 * kFaceCrop.height);
    cv::Mat source;
    cv::Mat shifted = cv::Mat(face_.size(), face_.type(), cv::Scalar(40, 40, 40));
    const cv::Rect from =
        cv::Rect(std::max(0, dx), std::max(0, dy), face_.cols - std::abs(dx), face_.rows - std::abs(dy)) &
        cv::Rect(0, 0, face_.cols, face_.rows);
    if (from.width > 0 && from.height > 0)
      face_(from).copyTo(shifted(cv::Rect(std::max(0, -dx), std::max(0, -dy), from.width, from.height)));
    cv::resize(shifted, source, cv::Size(w, h), 0, 0, cv::INTER_AREA);
    faceRect = cv::Rect(cvRound(c->u - w / 2.0), cvRound(c->v - h / 2.0), w, h);
    const cv::Rect visible = faceRect & cv::Rect(0, 0, width, height);
    if (visible.area() > 0) {
      cv::Mat mask(h, w, CV_8UC1, cv::Scalar(0));
      cv::ellipse(mask, cv::Point(w / 2, h / 2), cv::Size(w / 2, h / 2), 0, 0, 360, cv::Scalar(255), cv::FILLED);
      const cv::Rect local(visible.x - faceRect.x, visible.y - faceRect.y, visible.width, visible.height);
      source(local).copyTo(img(visible), mask(local));
      out.faceBox = faceRect;
    }
  }

  // Hands: the partner's over the face while hiding, on the e-drum while drumming;
  // the robot's forearms when they are in front of its eyes.
  std::vector<Blob> partnerHands, robotHands;
  if (partner.hiding && out.faceBox) {
    const double r = faceRect.width * 0.36;
    partnerHands.push_back({{faceRect.x + faceRect.width * 0.3, faceRect.y + faceRect.height * 0.45},
                            {faceRect.x + faceRect.width * 0.3, faceRect.y + faceRect.height * 0.75},
                            r});
    partnerHands.push_back({{faceRect.x + faceRect.width * 0.7, faceRect.y + faceRect.height * 0.45},
                            {faceRect.x + faceRect.width * 0.7, faceRect.y + faceRect.height * 0.75},
                            r});
  }
  if (partner.drumming) {
    if (auto d = projectRobotCamera(SimStage::kEDrum + Vec3{0.0, 0.03 + 0.08 * (1.0 - partner.drumHandPhase), 0.0},
                                    focal, width, height))
      partnerHands.push_back({{d->u, d->v}, {d->u, d->v}, focal * 0.04 / depth});
  }
  for (bool left : {true, false}) {
    const ArmPoints arm = robotArm(joints_deg, left);
    const double zHand = arm.hand.z - SimStage::kRobotLeftEye.z;
    if (zHand < 0.03) continue;
    const auto hand = projectRobotCamera(arm.hand, focal, width, height);
    Vec3 elbow = arm.elbow;
    if (elbow.z - SimStage::kRobotLeftEye.z < 0.03) {  // clip the forearm at the camera plane
      const double t = (SimStage::kRobotLeftEye.z + 0.03 - arm.hand.z) / (elbow.z - arm.hand.z);
      elbow = arm.hand + t * (elbow - arm.hand);
    }
    const auto e = projectRobotCamera(elbow, focal, width, height);
    if (!hand || !e) continue;
    const double r = focal * 0.045 / zHand;
    if (hand->u < -r || hand->u > width + r || hand->v < -r || hand->v > height + r) {
      if (e->u < 0 || e->u > width || e->v < 0 || e->v > height) continue;
    }
    robotHands.push_back({{e->u, e->v}, {hand->u, hand->v}, r});
  }
  auto draw = [&](const std::vector<Blob>& blobs, const cv::Scalar& colour) {
    for (const Blob& b : blobs) {
      const cv::Point pa(cvRound(b.a.x), cvRound(b.a.y)), pb(cvRound(b.b.x), cvRound(b.b.y));
      cv::line(img, pa, pb, colour, std::max(1, cvRound(1.6 * b.radius)), cv::LINE_AA);
      cv::circle(img, pb, std::max(1, cvRound(b.radius)), colour, cv::FILLED, cv::LINE_AA);
    }
  };
  draw(partnerHands, kSkin);
  draw(robotHands, kRobotCover);

  // Fraction of the face covered, from a 6 x 6 grid of points inside its ellipse.
  if (out.faceBox) {
    int inside = 0, covered = 0;
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        const double nx = (i + 0.5) / 6.0 * 2 - 1, ny = (j + 0.5) / 6.0 * 2 - 1;
        if (nx * nx + ny * ny > 1.0) continue;
        ++inside;
        const cv::Point2d p(faceRect.x + (nx + 1) / 2 * faceRect.width, faceRect.y + (ny + 1) / 2 * faceRect.height);
        bool hit = p.x < 0 || p.y < 0 || p.x >= width || p.y >= height;
        for (const auto* blobs : {&partnerHands, &robotHands})
          for (const Blob& b : *blobs)
            if (distanceToSegment(p, b.a, b.b) <= b.radius) hit = true;
        covered += hit;
      }
    }
    out.faceOcclusion = inside > 0 ? static_cast<double>(covered) / inside : 0.0;
  }

  if (noiseSd > 0) {
    cv::Mat noise(img.size(), CV_16SC3);
    cv::RNG rng(noiseSeed | 1);
    rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(noiseSd));
    cv::Mat sum;
    img.convertTo(sum, CV_16SC3);
    sum += noise;
    sum.convertTo(img, CV_8UC3);
  }
  return out;
}

}  // namespace eiha::devices
