#include "devices/sim/simulated_partner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "devices/sim/partner_behaviour.h"

namespace eiha::devices {

using eiha::core::ActionId;
using eiha::core::Behaviour;
using eiha::core::TrialEvent;

namespace {
constexpr double kNever = std::numeric_limits<double>::infinity();

bool isDrumAction(ActionId a) { return a == ActionId::StartDrum || a == ActionId::DrumHit; }
bool isGreeting(ActionId a) {
  return a == ActionId::RightArmWave || a == ActionId::LeftArmWave || a == ActionId::RightArmUp ||
         a == ActionId::LeftArmUp;
}
std::string reasonDetail(bool offer) { return offer ? R"({"reason":"offer"})" : R"({"reason":"answer"})"; }
}  // namespace

SimulatedPartner::SimulatedPartner(SimulatedPartnerParameters parameters, uint64_t seed)
    : parameters_(parameters), random_(seed) {
  state_.preferred = random_.chance(parameters_.initialPeekabooProbability) ? Behaviour::Peekaboo : Behaviour::Drumming;
  nextGlance_s_ = -std::log(1.0 - random_.uniform()) / std::max(1e-9, parameters_.glanceRate_hz);
  queued_.push_back({0, "partner_prefers", 0.0,
                     std::string(R"({"game":")") +
                         std::string(eiha::core::ActionRepertoire::behaviourName(state_.preferred)) + "\"}"});
  turnHeadToGaze(state_, parameters_.headFollow);
}

int64_t SimulatedPartner::ms(double t_s) { return static_cast<int64_t>(std::llround(t_s * 1000.0)); }

void SimulatedPartner::setGaze(double t_s, GazeTarget target, std::vector<TrialEvent>& events) {
  if (state_.gaze == target) return;
  state_.gaze = target;
  if (target == GazeTarget::RobotFace)  // glances away are a Poisson process while the partner watches the face
    nextGlance_s_ = t_s - std::log(1.0 - random_.uniform()) / std::max(1e-9, parameters_.glanceRate_hz);
  events.push_back({ms(t_s), "gaze", 0.0, std::string(R"({"target":")") + gazeTargetName(target) + "\"}"});
  turnHeadToGaze(state_, parameters_.headFollow);
}

void SimulatedPartner::startTurn(double t_s, Behaviour game, bool offer, std::vector<TrialEvent>& events) {
  state_.turn = game;
  turnIsOffer_ = offer;
  glanceEnd_s_ = -1.0;
  if (game == Behaviour::Peekaboo) {
    state_.hiding = true;
    setGaze(t_s, GazeTarget::Closed, events);
    turnEnd_s_ = t_s + clippedNormal(random_, parameters_.hideMean_s, parameters_.hideSd_s, parameters_.hideMin_s,
                                     parameters_.hideMax_s);
    events.push_back({ms(t_s), "partner_hide_start", 0.0, reasonDetail(offer)});
  } else {
    state_.drumming = true;
    setGaze(t_s, GazeTarget::EDrum, events);
    beatTimes_s_ = drumBeatTimes(random_, t_s + parameters_.drumGazeLead_s, parameters_.drumBeatsMin,
                                 parameters_.drumBeatsMax, parameters_.beatIntervalMean_s, parameters_.beatIntervalSd_s,
                                 parameters_.beatIntervalMin_s, parameters_.beatIntervalMax_s);
    nextBeat_ = 0;
    turnEnd_s_ = beatTimes_s_.back();
  }
}

void SimulatedPartner::noteExchange(double t_s, Behaviour game, std::vector<TrialEvent>& events) {
  lastReciprocity_s_ = t_s;
  if (state_.bored) {
    state_.bored = false;
    awayUntil_s_ = -1.0;
    nextAway_s_ = -1.0;
  }
  exchangeRun_ = lastExchangeGame_ == game ? exchangeRun_ + 1 : 1;
  lastExchangeGame_ = game;
  if (game == state_.preferred && exchangeRun_ >= parameters_.switchAfterExchanges) {
    state_.preferred = game == Behaviour::Peekaboo ? Behaviour::Drumming : Behaviour::Peekaboo;
    preferenceSince_s_ = t_s;
    exchangeRun_ = 0;
    events.push_back({ms(t_s), "partner_prefers", 0.0,
                      std::string(R"({"game":")") +
                          std::string(eiha::core::ActionRepertoire::behaviourName(state_.preferred)) + "\"}"});
  }
}

void SimulatedPartner::robotTurnCompleted(double t_s, Behaviour game) {
  if (state_.turn || pending_) return;          // busy with its own turn
  if (state_.gaze == GazeTarget::Away) return;  // did not see it
  if (!random_.chance(parameters_.answerProbability)) return;
  const double delay =
      std::clamp(parameters_.reactionMedian_s * std::exp(random_.normal(0.0, parameters_.reactionLogSd)),
                 parameters_.reactionMin_s, parameters_.reactionMax_s);
  pending_ = Pending{game, t_s + delay, false};
}

void SimulatedPartner::robotActionStarted(int64_t t_ms, ActionId action) {
  advance(t_ms, queued_);
  const double t = now_s_;
  robotAction_ = action;
  const bool neutral = action == ActionId::NoOp || action == ActionId::Home;
  if (pending_ && !neutral) pending_.reset();  // the robot moved on: no answer

  // Follow the turn the robot is making (what a person watching would recognise).
  auto fromIdle = [&](ActionId a) {
    if (a == ActionId::HideFace) return Tracker::Hidden;
    if (a == ActionId::StartDrum) return Tracker::DrumStarted;
    return Tracker::Idle;
  };
  bool closing = false;
  switch (tracker_) {
    case Tracker::Idle:
      tracker_ = fromIdle(action);
      break;
    case Tracker::Hidden:
      if (action == ActionId::Home)
        closing = true;
      else if (action != ActionId::NoOp)
        tracker_ = fromIdle(action);
      break;
    case Tracker::DrumStarted:
      if (action == ActionId::DrumHit)
        tracker_ = Tracker::DrumHitting;
      else if (action != ActionId::NoOp)
        tracker_ = fromIdle(action);
      break;
    case Tracker::DrumHitting:
      if (action == ActionId::RightArmDown || action == ActionId::Home)
        closing = true;
      else if (action != ActionId::DrumHit && action != ActionId::NoOp)
        tracker_ = fromIdle(action);
      break;
  }
  const bool partOfAGame = action == ActionId::NoOp || action == ActionId::Home || action == ActionId::HideFace ||
                           isDrumAction(action) || (action == ActionId::RightArmDown && closing);
  if (!partOfAGame) exchangeRun_ = 0;
  // The closing movement (the reveal, the arm coming down) completes the robot's turn for
  // the partner: a person watching knows the turn is over and reacts to it.
  closing_ = closing;
  if (closing) {
    const eiha::core::Behaviour game = tracker_ == Tracker::Hidden ? Behaviour::Peekaboo : Behaviour::Drumming;
    tracker_ = Tracker::Idle;
    robotTurnCompleted(t, game);
  }

  // Gaze follows the robot's movement.
  if (!state_.turn) {
    if (isDrumAction(action) && state_.gaze == GazeTarget::RobotFace) {
      if (random_.chance(parameters_.watchRobotDrumProbability)) setGaze(t, GazeTarget::RobotHand, queued_);
    } else if (state_.gaze == GazeTarget::Away && isGreeting(action)) {
      if (random_.chance(parameters_.recaptureProbability)) {
        awayUntil_s_ = -1.0;
        nextAway_s_ = t + random_.uniform(parameters_.lookBackMin_s, parameters_.lookBackMax_s);
        setGaze(t, GazeTarget::RobotFace, queued_);
      }
    } else if (state_.gaze == GazeTarget::RobotHand && !isDrumAction(action) && !closing_ && action != ActionId::NoOp) {
      glanceEnd_s_ = -1.0;
      setGaze(t, GazeTarget::RobotFace, queued_);
    }
  }
}

void SimulatedPartner::robotActionEnded(int64_t t_ms, ActionId action) {
  advance(t_ms, queued_);
  const double t = now_s_;
  robotAction_.reset();
  if (closing_) {
    closing_ = false;
    if (!state_.turn && state_.gaze == GazeTarget::RobotHand) setGaze(t, GazeTarget::RobotFace, queued_);
  }
  (void)action;
}

void SimulatedPartner::advance(int64_t t_ms, std::vector<TrialEvent>& events) {
  if (&events != &queued_ && !queued_.empty()) {
    events.insert(events.end(), queued_.begin(), queued_.end());
    queued_.clear();
  }
  const double target_s = std::max(now_s_, t_ms / 1000.0);
  const SimulatedPartnerParameters& p = parameters_;
  for (;;) {
    // The earliest due item.
    enum class Item {
      None,
      Pending,
      Beat,
      TurnEnd,
      GazeBack,
      GlanceStart,
      GlanceEnd,
      Bored,
      AwayStart,
      AwayEnd,
      Offer,
      Switch
    };
    Item item = Item::None;
    double when = kNever;
    auto consider = [&](Item i, double t) {
      if (t < when) {
        when = t;
        item = i;
      }
    };
    const bool free = !state_.turn && !pending_;
    if (pending_) consider(Item::Pending, pending_->at_s);
    if (state_.drumming && nextBeat_ < beatTimes_s_.size())
      consider(Item::Beat, beatTimes_s_[nextBeat_]);
    else if (state_.turn)
      consider(Item::TurnEnd, turnEnd_s_);
    if (gazeBack_s_ >= 0) consider(Item::GazeBack, gazeBack_s_);
    if (free && state_.gaze == GazeTarget::RobotFace && glanceEnd_s_ < 0)
      consider(Item::GlanceStart, std::max(nextGlance_s_, now_s_));
    if (glanceEnd_s_ >= 0) consider(Item::GlanceEnd, glanceEnd_s_);
    if (!state_.bored && free) consider(Item::Bored, lastReciprocity_s_ + p.boredAfter_s);
    if (state_.bored && free && awayUntil_s_ < 0 && nextAway_s_ >= 0)
      consider(Item::AwayStart, std::max(nextAway_s_, now_s_));
    if (awayUntil_s_ >= 0) consider(Item::AwayEnd, awayUntil_s_);
    if (free && state_.gaze != GazeTarget::Away)
      consider(Item::Offer, std::max(now_s_, std::max(lastReciprocity_s_, lastOffer_s_) + p.offerAfter_s));
    consider(Item::Switch, preferenceSince_s_ + p.switchAfter_s);
    if (item == Item::None || when > target_s) break;
    now_s_ = std::max(now_s_, when);
    const double t = now_s_;

    switch (item) {
      case Item::None:
        break;
      case Item::Pending: {
        const Pending due = *pending_;
        pending_.reset();
        if (state_.gaze == GazeTarget::Away) break;
        startTurn(t, due.game, due.offer, events);
        noteExchange(t, due.game, events);
        break;
      }
      case Item::Beat: {
        if (nextBeat_ == 0) events.push_back({ms(t), "partner_drum_start", 0.0, reasonDetail(turnIsOffer_)});
        const double velocity = std::clamp(random_.normal(p.beatVelocityMean, p.beatVelocitySd), 0.2, 1.0);
        events.push_back({ms(t), "beat", velocity, R"({"source":"partner"})"});
        lastBeat_s_ = t;
        ++nextBeat_;
        if (nextBeat_ == beatTimes_s_.size()) {
          events.push_back({ms(t), "partner_drum_end", 0.0, reasonDetail(turnIsOffer_)});
          state_.drumming = false;
          state_.turn.reset();
          gazeBack_s_ = t + p.lookBackAfterDrum_s;
        }
        break;
      }
      case Item::TurnEnd:
        events.push_back({ms(t), "partner_hide_end", 0.0, reasonDetail(turnIsOffer_)});
        state_.hiding = false;
        state_.turn.reset();
        setGaze(t, GazeTarget::RobotFace, events);
        break;
      case Item::GazeBack:
        gazeBack_s_ = -1.0;
        if (!state_.turn) setGaze(t, GazeTarget::RobotFace, events);
        break;
      case Item::GlanceStart:
        glanceEnd_s_ = t + random_.uniform(p.glanceMin_s, p.glanceMax_s);
        setGaze(t, GazeTarget::ToyDrum, events);
        break;
      case Item::GlanceEnd:
        glanceEnd_s_ = -1.0;
        nextGlance_s_ = t - std::log(1.0 - random_.uniform()) / std::max(1e-9, p.glanceRate_hz);
        if (!state_.turn && state_.gaze == GazeTarget::ToyDrum) setGaze(t, GazeTarget::RobotFace, events);
        break;
      case Item::Bored:
        state_.bored = true;
        nextAway_s_ = t;
        break;
      case Item::AwayStart:
        nextAway_s_ = -1.0;
        glanceEnd_s_ = -1.0;
        awayUntil_s_ = t + random_.uniform(p.lookAwayMin_s, p.lookAwayMax_s);
        setGaze(t, GazeTarget::Away, events);
        break;
      case Item::AwayEnd:
        awayUntil_s_ = -1.0;
        if (state_.bored) nextAway_s_ = t + random_.uniform(p.lookBackMin_s, p.lookBackMax_s);
        if (!state_.turn) setGaze(t, GazeTarget::RobotFace, events);
        break;
      case Item::Offer:
        lastOffer_s_ = t;
        startTurn(t, state_.preferred, true, events);
        break;
      case Item::Switch:
        state_.preferred = state_.preferred == Behaviour::Peekaboo ? Behaviour::Drumming : Behaviour::Peekaboo;
        preferenceSince_s_ = t;
        exchangeRun_ = 0;
        events.push_back({ms(t), "partner_prefers", 0.0,
                          std::string(R"({"game":")") +
                              std::string(eiha::core::ActionRepertoire::behaviourName(state_.preferred)) + "\"}"});
        break;
    }
  }
  now_s_ = target_s;
  state_.drumHandPhase = std::max(0.0, 1.0 - (now_s_ - lastBeat_s_) / 0.25);
}

}  // namespace eiha::devices
