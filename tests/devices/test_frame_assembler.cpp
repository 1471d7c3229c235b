// The frame assembler: later sources override earlier ones; unfed variables are NaN.

#include <gtest/gtest.h>

#include <cmath>

#include "core/sensor_layout.h"
#include "devices/frame_assembler.h"

using namespace eiha::devices;

namespace {
/// A fixed-value source (stands for the simulation or a device).
class ConstantSource : public FrameSource {
 public:
  ConstantSource(std::string name, std::vector<std::string> variables, double value)
      : name_(std::move(name)), variables_(std::move(variables)), value_(value) {}
  std::string name() const override { return name_; }
  std::vector<std::string> variables() const override { return variables_; }
  void sample(int64_t t_ms, const eiha::core::SensorLayout& layout, eiha::core::SensorimotorFrame& frame,
              std::vector<eiha::core::TrialEvent>& events) override {
    for (const auto& variable : variables_) frame.values[layout.require(variable)] = value_;
    events.push_back({t_ms, name_, value_, ""});
  }
  DeviceState state() const override { return DeviceState::Live; }

 private:
  std::string name_;
  std::vector<std::string> variables_;
  double value_;
};
}  // namespace

TEST(FrameAssembler, LaterSourcesOverrideAndUnfedVariablesAreMissing) {
  ConstantSource simulation("simulation", {"face_detected", "beat_detected", "attention"}, 0.0);
  ConstantSource drum("drum", {"beat_detected"}, 1.0);
  ConstantSource lostEyeTracker("eye-tracker", {"attention"}, eiha::core::SensorimotorFrame::missing());
  const auto layout = eiha::core::SensorLayout::paperDefault();
  FrameAssembler assembler(layout, {&simulation, &drum, &lostEyeTracker});
  std::vector<eiha::core::TrialEvent> events;
  const auto frame = assembler.assemble(300, events);
  EXPECT_EQ(frame.t_ms, 300);
  ASSERT_EQ(frame.values.size(), 107u);
  EXPECT_EQ(frame.values[layout.require("face_detected")], 0.0);       // simulation only
  EXPECT_EQ(frame.values[layout.require("beat_detected")], 1.0);       // drum overrides
  EXPECT_TRUE(std::isnan(frame.values[layout.require("attention")]));  // lost device: missing, not simulated
  EXPECT_TRUE(std::isnan(frame.values[layout.require("head_0")]));     // nobody feeds it
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].kind, "simulation");
  EXPECT_EQ(events[2].kind, "eye-tracker");
}
