#include "devices/partner_model.h"

namespace eiha::devices {

const char* gazeTargetName(GazeTarget target) {
  switch (target) {
    case GazeTarget::RobotFace:
      return "robot_face";
    case GazeTarget::RobotBody:
      return "robot_body";
    case GazeTarget::RobotHand:
      return "robot_hand";
    case GazeTarget::ToyDrum:
      return "toy_drum";
    case GazeTarget::EDrum:
      return "e_drum";
    case GazeTarget::Away:
      return "away";
    case GazeTarget::Closed:
      return "closed";
  }
  return "robot_face";
}

const char* partnerProfileName(PartnerProfile profile) {
  return profile == PartnerProfile::Naive ? "naive" : "teacher";
}

std::optional<PartnerProfile> parsePartnerProfile(std::string_view name) {
  if (name == "teacher") return PartnerProfile::Teacher;
  if (name == "naive") return PartnerProfile::Naive;
  return std::nullopt;
}

}  // namespace eiha::devices
