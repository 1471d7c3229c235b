#include "widgets/action_palette.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace eiha::widgets {

namespace {
// One colour per action (home, hide-face, no-op, right-arm-up, left-arm-up,
// right-arm-down, left-arm-down, right-arm-wave, left-arm-wave, drum-hit,
// start-drum): the two characteristic actions get the strongest colours.
constexpr std::array<QRgb, 11> kActionColours = {
    0xff9e9e9e,  // home: grey
    0xffd62728,  // hide-face: red (peek-a-boo)
    0xffc7c7c7,  // no-op: light grey
    0xff1f77b4,  // right-arm-up
    0xff17becf,  // left-arm-up
    0xff393b79,  // right-arm-down
    0xff6b6ecf,  // left-arm-down
    0xff2ca02c,  // right-arm-wave
    0xff98df8a,  // left-arm-wave
    0xffff7f0e,  // drum-hit: orange (drumming)
    0xffbcbd22,  // start-drum
};

// Viridis at 9 stops (matplotlib), interpolated linearly.
constexpr std::array<QRgb, 9> kViridis = {0xff440154, 0xff472d7b, 0xff3b528b, 0xff2c728e, 0xff21918c,
                                          0xff28ae80, 0xff5ec962, 0xffadd0be, 0xfffde725};
}  // namespace

QColor ActionPalette::actionColour(int actionIndex) {
  if (actionIndex < 0 || actionIndex >= static_cast<int>(kActionColours.size())) return QColor(0x80, 0x80, 0x80);
  return QColor::fromRgb(kActionColours[static_cast<size_t>(actionIndex)]);
}

QColor ActionPalette::behaviourColour(int behaviour) {
  if (behaviour == 0) return actionColour(1);
  if (behaviour == 1) return actionColour(9);
  return QColor(0x80, 0x80, 0x80);
}

QColor ActionPalette::valueColour(double value, double lo, double hi) {
  double t = hi > lo ? (value - lo) / (hi - lo) : 0.5;
  if (!std::isfinite(t)) t = 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double position = t * (kViridis.size() - 1);
  const size_t index = std::min(static_cast<size_t>(position), kViridis.size() - 2);
  const double f = position - static_cast<double>(index);
  const QColor a = QColor::fromRgb(kViridis[index]);
  const QColor b = QColor::fromRgb(kViridis[index + 1]);
  return QColor::fromRgbF(static_cast<float>(a.redF() + f * (b.redF() - a.redF())),
                          static_cast<float>(a.greenF() + f * (b.greenF() - a.greenF())),
                          static_cast<float>(a.blueF() + f * (b.blueF() - a.blueF())));
}

QColor ActionPalette::textColourOn(const QColor& background) {
  const double luminance = 0.299 * background.redF() + 0.587 * background.greenF() + 0.114 * background.blueF();
  return luminance > 0.55 ? QColor(Qt::black) : QColor(Qt::white);
}

}  // namespace eiha::widgets
