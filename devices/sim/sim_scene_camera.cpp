#include "devices/sim/sim_scene_camera.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace eiha::devices {

namespace {
cv::Point px(const std::optional<Pixel>& p) {
  return p ? cv::Point(cvRound(p->u), cvRound(p->v)) : cv::Point(-1000, -1000);
}
}  // namespace

Vec3 SimSceneCamera::gazePoint(GazeTarget target) {
  switch (target) {
    case GazeTarget::RobotFace:
    case GazeTarget::Closed:
      return SimStage::kRobotHeadCentre;
    case GazeTarget::RobotBody:
      return SimStage::kRobotChest;
    case GazeTarget::RobotHand:
      return SimStage::kToyDrum + Vec3{0.0, 0.12, 0.0};
    case GazeTarget::ToyDrum:
      return SimStage::kToyDrum;
    case GazeTarget::EDrum:
      return SimStage::kEDrum;
    case GazeTarget::Away:
      return SimStage::kAwayPoint;
  }
  return SimStage::kRobotHeadCentre;
}

SceneGeometry SimSceneCamera::geometry(const PartnerState& partner, cv::Point2d gazeOffset_deg, bool gazeValid) {
  SceneGeometry g;
  const double yaw = partner.headYaw_deg, pitch = partner.headPitch_deg;
  const Vec3 c = SimStage::kRobotHeadCentre;
  const auto tl = projectSceneCamera(c + Vec3{SimStage::kRobotHeadWidth_m / 2, SimStage::kRobotHeadHeight_m / 2, 0},
                                     yaw, pitch, kFocal_px, kWidth, kHeight);
  const auto br = projectSceneCamera(c + Vec3{-SimStage::kRobotHeadWidth_m / 2, -SimStage::kRobotHeadHeight_m / 2, 0},
                                     yaw, pitch, kFocal_px, kWidth, kHeight);
  if (tl && br) {
    const cv::Rect box(cv::Point(cvRound(std::min(tl->u, br->u)), cvRound(std::min(tl->v, br->v))),
                       cv::Point(cvRound(std::max(tl->u, br->u)), cvRound(std::max(tl->v, br->v))));
    if ((box & cv::Rect(0, 0, kWidth, kHeight)).area() > 0) g.robotFaceBox = box;
  }
  if (gazeValid && partner.gaze != GazeTarget::Closed) {
    // The eyes point at the target; the tracker reports it with an angular error.
    if (auto p = projectSceneCamera(gazePoint(partner.gaze), yaw, pitch, kFocal_px, kWidth, kHeight)) {
      g.gaze = cv::Point2d(p->u + kFocal_px * std::tan(gazeOffset_deg.x * M_PI / 180.0),
                           p->v + kFocal_px * std::tan(gazeOffset_deg.y * M_PI / 180.0));
    }
  }
  return g;
}

cv::Mat SimSceneCamera::render(const std::vector<double>& joints_deg, const PartnerState& partner,
                               const SceneGeometry& geometry) {
  cv::Mat img(kHeight, kWidth, CV_8UC3, cv::Scalar(190, 200, 205));
  const double yaw = partner.headYaw_deg, pitch = partner.headPitch_deg;
  auto project = [&](Vec3 p) { return projectSceneCamera(p, yaw, pitch, kFocal_px, kWidth, kHeight); };
  // Table top (a quadrilateral between the two drums' depth).
  const double th = SimStage::kTableHeight_m;
  std::vector<cv::Point> table;
  for (Vec3 corner : {Vec3{0.5, th, 0.1}, Vec3{-0.5, th, 0.1}, Vec3{-0.6, th, 0.85}, Vec3{0.6, th, 0.85}})
    if (auto p = project(corner)) table.push_back(px(p));
  // Robot torso, head, arms.
  const auto shoulderL = project({SimStage::kShoulderHalfWidth_m, 0.0, 0.0});
  const auto shoulderR = project({-SimStage::kShoulderHalfWidth_m, 0.0, 0.0});
  const auto hip = project({0.0, -0.30, 0.0});
  if (shoulderL && shoulderR && hip) {
    std::vector<cv::Point> torso = {px(shoulderL), px(shoulderR), cv::Point(px(shoulderR).x + 10, px(hip).y),
                                    cv::Point(px(shoulderL).x - 10, px(hip).y)};
    cv::fillConvexPoly(img, torso, cv::Scalar(225, 225, 228), cv::LINE_AA);
  }
  if (table.size() == 4) cv::fillConvexPoly(img, table, cv::Scalar(70, 105, 150), cv::LINE_AA);
  if (auto d = project(SimStage::kToyDrum))
    cv::ellipse(img, px(d), cv::Size(cvRound(kFocal_px * 0.08 / 0.75), cvRound(kFocal_px * 0.03 / 0.75)), 0, 0, 360,
                cv::Scalar(40, 40, 190), cv::FILLED, cv::LINE_AA);
  if (auto d = project(SimStage::kEDrum))
    cv::ellipse(img, px(d), cv::Size(cvRound(kFocal_px * 0.12 / 0.3), cvRound(kFocal_px * 0.05 / 0.3)), 0, 0, 360,
                cv::Scalar(45, 45, 50), cv::FILLED, cv::LINE_AA);
  if (auto h = project(SimStage::kRobotHeadCentre)) {
    const int rw = cvRound(kFocal_px * SimStage::kRobotHeadWidth_m / 2 / 1.0),
              rh = cvRound(kFocal_px * SimStage::kRobotHeadHeight_m / 2 / 1.0);
    cv::ellipse(img, px(h), cv::Size(rw, rh), 0, 0, 360, cv::Scalar(235, 235, 238), cv::FILLED, cv::LINE_AA);
    for (int side : {-1, 1})
      cv::circle(img, px(h) + cv::Point(side * rw / 2, -rh / 6), std::max(2, rw / 6), cv::Scalar(30, 30, 30),
                 cv::FILLED, cv::LINE_AA);
    cv::ellipse(img, px(h) + cv::Point(0, rh / 2), cv::Size(rw / 3, rh / 8), 0, 0, 180, cv::Scalar(60, 60, 200), 2,
                cv::LINE_AA);
  }
  for (bool left : {true, false}) {
    const ArmPoints arm = robotArm(joints_deg, left);
    const auto s = project(arm.shoulder), e = project(arm.elbow), hnd = project(arm.hand);
    if (s && e) cv::line(img, px(s), px(e), cv::Scalar(200, 200, 205), 18, cv::LINE_AA);
    if (e && hnd) cv::line(img, px(e), px(hnd), cv::Scalar(185, 185, 190), 15, cv::LINE_AA);
    if (hnd) cv::circle(img, px(hnd), 10, cv::Scalar(120, 120, 125), cv::FILLED, cv::LINE_AA);
  }
  if (geometry.robotFaceBox) cv::rectangle(img, *geometry.robotFaceBox, cv::Scalar(40, 180, 40), 2, cv::LINE_AA);
  if (geometry.gaze) {
    const cv::Point g(cvRound(geometry.gaze->x), cvRound(geometry.gaze->y));
    cv::circle(img, g, 9, cv::Scalar(0, 0, 255), 2, cv::LINE_AA);
    cv::circle(img, g, 2, cv::Scalar(0, 0, 255), cv::FILLED, cv::LINE_AA);
  }
  return img;
}

}  // namespace eiha::devices
