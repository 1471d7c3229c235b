#include "devices/sim/teaching_partner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "devices/sim/partner_behaviour.h"

namespace eiha::devices {

using eiha::core::ActionId;
using eiha::core::ActionRepertoire;
using eiha::core::Behaviour;
using eiha::core::TrialEvent;

namespace {
constexpr double kNever = std::numeric_limits<double>::infinity();
constexpr const char* kAnswer = R"({"reason":"answer"})";

std::string gameDetail(Behaviour game) {
  return std::string(R"({"game":")") + std::string(ActionRepertoire::behaviourName(game)) + "\"}";
}
}  // namespace

TeachingPartner::TeachingPartner(TeacherParameters parameters, uint64_t seed) : parameters_(parameters), random_(seed) {
  nextGlance_s_ = nextGlanceAfter(0.0);
  turnHeadToGaze(state_, parameters_.headFollow);
}

int64_t TeachingPartner::ms(double t_s) { return static_cast<int64_t>(std::llround(t_s * 1000.0)); }

double TeachingPartner::nextGlanceAfter(double t_s) {
  if (parameters_.glanceRate_hz <= 0.0) return kNever;
  return t_s - std::log(1.0 - random_.uniform()) / parameters_.glanceRate_hz;
}

void TeachingPartner::setGaze(double t_s, GazeTarget target, std::vector<TrialEvent>& events) {
  if (state_.gaze == target) return;
  state_.gaze = target;
  events.push_back({ms(t_s), "gaze", 0.0, std::string(R"({"target":")") + gazeTargetName(target) + "\"}"});
  turnHeadToGaze(state_, parameters_.headFollow);
}

void TeachingPartner::robotActionStarted(int64_t t_ms, ActionId action) {
  advance(t_ms, queued_);
  const double t = now_s_;
  const bool neutral = action == ActionId::NoOp || action == ActionId::Home;
  if (pending_ && !neutral) {  // rule 4: the robot moved on before she answered
    pending_.reset();
    breakRun();
  }
  if (action == ActionId::NoOp) {  // a pause changes neither the turn nor, for a while, her gaze
    if (pauseSince_s_ < 0) pauseSince_s_ = t;
    return;
  }
  pauseSince_s_ = -1.0;

  // Follow the turn the robot is making, as a person watching recognises it.
  std::optional<Behaviour> game;     // the game this move belongs to (rule 1)
  std::optional<Behaviour> closing;  // the move hands a complete turn over
  const Tracker before = tracker_;
  tracker_ = Tracker::Idle;
  if (action == ActionId::HideFace) {
    game = Behaviour::Peekaboo;
    tracker_ = Tracker::Hidden;
  } else if (action == ActionId::StartDrum) {
    game = Behaviour::Drumming;
    tracker_ = Tracker::DrumStarted;
  } else if (action == ActionId::DrumHit && (before == Tracker::DrumStarted || before == Tracker::DrumHitting)) {
    hits_ = before == Tracker::DrumStarted ? 1 : hits_ + 1;
    tracker_ = Tracker::DrumHitting;
    if (hits_ <= parameters_.hitsPerTurn) game = Behaviour::Drumming;
  } else if (action == ActionId::Home && before == Tracker::Hidden) {
    game = closing = Behaviour::Peekaboo;
  } else if ((action == ActionId::Home || action == ActionId::RightArmDown) && before == Tracker::DrumHitting) {
    game = closing = Behaviour::Drumming;
  }

  // The run of answered turns (rule 5) ends with anything the coder would count as a break.
  const bool strayHome = action == ActionId::Home && before == Tracker::Idle;
  const bool newTurn = action == ActionId::HideFace || action == ActionId::StartDrum;
  const bool longTurn = action == ActionId::DrumHit && tracker_ == Tracker::DrumHitting;  // still the same turn
  if ((!game && !strayHome && !longTurn) || (newTurn && runGame_ != game)) breakRun();

  if (closing) {
    const bool answer = open(*closing) && !state_.turn && !pending_ && random_.chance(parameters_.answerProbability);
    if (answer) {
      const double delay =
          std::clamp(parameters_.reactionMedian_s * std::exp(random_.normal(0.0, parameters_.reactionLogSd)),
                     parameters_.reactionMin_s, parameters_.reactionMax_s);
      pending_ = Pending{*closing, t + delay};
    } else {
      breakRun();
    }
  }

  // Rule 1: eye contact for the characteristic action and the hand-over of an open game,
  // withheld for everything else, the preparation of a drumming turn included.
  const bool preparation = action == ActionId::StartDrum;
  wanted_ = game && open(*game) && !preparation ? GazeTarget::RobotFace : GazeTarget::RobotBody;
  gazeDue_s_ = t + parameters_.gazeReaction_s;
}

void TeachingPartner::robotActionEnded(int64_t t_ms, ActionId action) {
  advance(t_ms, queued_);
  (void)action;
}

void TeachingPartner::startAnswer(double t_s, Behaviour game, std::vector<TrialEvent>& events) {
  state_.turn = game;
  glanceEnd_s_ = -1.0;
  if (game == Behaviour::Peekaboo) {
    state_.hiding = true;
    setGaze(t_s, GazeTarget::Closed, events);
    hideEnd_s_ = t_s + clippedNormal(random_, parameters_.hideMean_s, parameters_.hideSd_s, parameters_.hideMin_s,
                                     parameters_.hideMax_s);
    events.push_back({ms(t_s), "partner_hide_start", 0.0, kAnswer});
    return;
  }
  // Drumming: she plays the pad in front of her while looking at the robot.
  state_.drumming = true;
  setGaze(t_s, GazeTarget::RobotFace, events);
  beatTimes_s_ =
      drumBeatTimes(random_, t_s, parameters_.drumBeatsMin, parameters_.drumBeatsMax, parameters_.beatIntervalMean_s,
                    parameters_.beatIntervalSd_s, parameters_.beatIntervalMin_s, parameters_.beatIntervalMax_s);
  nextBeat_ = 0;
}

void TeachingPartner::countAnswer(double t_s, Behaviour game, std::vector<TrialEvent>& events) {
  run_ = runGame_ == game ? run_ + 1 : 1;
  runGame_ = game;
  if (run_ < parameters_.establishedAfterTurns) return;
  // Rule 5: the game is established; she quits it so the robot explores again.
  retired_[static_cast<int>(game)] = true;
  events.push_back({ms(t_s), "partner_retires", 0.0, gameDetail(game)});
  breakRun();
  runGame_.reset();
}

void TeachingPartner::advance(int64_t t_ms, std::vector<TrialEvent>& events) {
  if (&events != &queued_ && !queued_.empty()) {
    events.insert(events.end(), queued_.begin(), queued_.end());
    queued_.clear();
  }
  const double target_s = std::max(now_s_, t_ms / 1000.0);
  const TeacherParameters& p = parameters_;
  for (;;) {
    enum class Item { None, Pending, Beat, HideEnd, Gaze, GlanceStart, GlanceEnd, LongPause };
    Item item = Item::None;
    double when = kNever;
    auto consider = [&](Item i, double t) {
      if (t < when) {
        when = t;
        item = i;
      }
    };
    if (pending_) consider(Item::Pending, pending_->at_s);
    if (state_.drumming && nextBeat_ < beatTimes_s_.size()) consider(Item::Beat, beatTimes_s_[nextBeat_]);
    if (state_.hiding) consider(Item::HideEnd, hideEnd_s_);
    if (gazeDue_s_ >= 0) consider(Item::Gaze, gazeDue_s_);
    if (!state_.turn && state_.gaze == GazeTarget::RobotFace && glanceEnd_s_ < 0)
      consider(Item::GlanceStart, std::max(nextGlance_s_, now_s_));
    if (glanceEnd_s_ >= 0) consider(Item::GlanceEnd, glanceEnd_s_);
    if (pauseSince_s_ >= 0 && wanted_ != GazeTarget::RobotBody)
      consider(Item::LongPause, pauseSince_s_ + p.pauseTolerance_s);
    if (item == Item::None || when > target_s) break;
    now_s_ = std::max(now_s_, when);
    const double t = now_s_;

    switch (item) {
      case Item::None:
        break;
      case Item::Pending: {
        const Pending due = *pending_;
        pending_.reset();
        startAnswer(t, due.game, events);
        countAnswer(t, due.game, events);
        break;
      }
      case Item::Beat:
        if (nextBeat_ == 0) events.push_back({ms(t), "partner_drum_start", 0.0, kAnswer});
        events.push_back({ms(t), "beat", std::clamp(random_.normal(p.beatVelocityMean, p.beatVelocitySd), 0.2, 1.0),
                          R"({"source":"partner"})"});
        lastBeat_s_ = t;
        if (++nextBeat_ == beatTimes_s_.size()) {
          events.push_back({ms(t), "partner_drum_end", 0.0, kAnswer});
          state_.drumming = false;
          state_.turn.reset();
          if (wanted_ != state_.gaze) gazeDue_s_ = t + p.gazeReaction_s;
        }
        break;
      case Item::HideEnd:
        events.push_back({ms(t), "partner_hide_end", 0.0, kAnswer});
        state_.hiding = false;
        state_.turn.reset();
        setGaze(t, GazeTarget::RobotFace, events);  // "boo": she reappears looking at the robot
        if (wanted_ != GazeTarget::RobotFace) gazeDue_s_ = t + p.gazeReaction_s;
        break;
      case Item::Gaze:
        gazeDue_s_ = -1.0;
        if (!state_.turn) {
          glanceEnd_s_ = -1.0;
          setGaze(t, wanted_, events);
        }
        break;
      case Item::GlanceStart:
        glanceEnd_s_ = t + random_.uniform(p.glanceMin_s, p.glanceMax_s);
        setGaze(t, GazeTarget::RobotBody, events);
        break;
      case Item::LongPause:
        wanted_ = GazeTarget::RobotBody;
        gazeDue_s_ = t;
        break;
      case Item::GlanceEnd:
        glanceEnd_s_ = -1.0;
        nextGlance_s_ = nextGlanceAfter(t);
        if (!state_.turn) setGaze(t, wanted_, events);
        break;
    }
  }
  now_s_ = target_s;
  state_.drumHandPhase = std::max(0.0, 1.0 - (now_s_ - lastBeat_s_) / 0.25);
}

}  // namespace eiha::devices
