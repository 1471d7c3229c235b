#include "devices/frame_assembler.h"

namespace eiha::devices {

FrameAssembler::FrameAssembler(eiha::core::SensorLayout layout, std::vector<FrameSource*> sources)
    : layout_(std::move(layout)), sources_(std::move(sources)) {}

eiha::core::SensorimotorFrame FrameAssembler::assemble(int64_t t_ms, std::vector<eiha::core::TrialEvent>& events) {
  eiha::core::SensorimotorFrame frame;
  frame.t_ms = t_ms;
  frame.values.assign(layout_.size(), eiha::core::SensorimotorFrame::missing());
  for (FrameSource* source : sources_) source->sample(t_ms, layout_, frame, events);
  return frame;
}

}  // namespace eiha::devices
