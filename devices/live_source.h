#pragma once

#include <atomic>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include <QObject>
#include <QString>

#include "devices/frame_source.h"
#include "devices/session_clock.h"

class QThread;

namespace eiha::devices {

/// Facade base of a live device (camera, eye tracker, drum): a FrameSource
/// whose worker runs in its own named QThread and pushes values, events and
/// state changes into this object's thread-safe store.
///
/// The store holds the latest value of each variable; sample() copies them
/// into the frame (NaN while the device is not live) and drains the pending
/// events, adding `device_lost` / `device_back` on state changes.
///
/// Thread affinity: the facade object lives on the thread that created it;
/// start(), stop() and reconnect() are called from that thread (or the device
/// manager's). publish*() and setState() are called from the worker thread and
/// are thread safe. sample() and state() are thread safe and non-blocking.
class LiveSource : public QObject, public FrameSource {
  Q_OBJECT

 public:
  /// `name` is the FrameSource name ("camera", "eye-tracker", "drum"), `variables` the layout names it feeds.
  LiveSource(std::string name, std::vector<std::string> variables, QObject* parent = nullptr);
  ~LiveSource() override;

  std::string name() const override { return name_; }
  std::vector<std::string> variables() const override { return variables_; }
  void sample(int64_t t_ms, const eiha::core::SensorLayout& layout, eiha::core::SensorimotorFrame& frame,
              std::vector<eiha::core::TrialEvent>& events) override;
  DeviceState state() const override { return state_.load(); }

  /// Starts the worker thread and connects; timestamps are on `clock`.
  void start(SessionClock clock);
  /// Stops the worker and joins its thread; state becomes Stopped. Idempotent.
  void stop();
  /// Asks the worker to drop its connection and connect again (state Reconnecting).
  /// Called by the device manager while the device is lost.
  void reconnect();

  /// The session clock given at start().
  SessionClock clock() const;
  /// Human-readable reason of the last state change ("no frame for 2000 ms", ...).
  std::string lastReason() const;
  /// The state and the reason given with it, read together (never a state with another change's reason).
  struct Status {
    DeviceState state = DeviceState::Stopped;
    std::string reason;
  };
  Status status() const;

  // --- called from the worker thread (thread safe) ---
  /// Sets the latest value of `variable` (one of variables()).
  void publishValue(const std::string& variable, double value);
  /// Marks `variable` as 1 for the next sample() only (a beat since the last
  /// frame); afterwards it reads its published value again (normally 0).
  void publishPulse(const std::string& variable);
  /// Queues an event for the next sample().
  void publishEvent(eiha::core::TrialEvent event);
  /// Records a state change and its reason as one update (see status()); Lost/Live
  /// transitions queue device_lost/device_back events.
  void setState(DeviceState state, const std::string& reason = {});

 signals:
  /// Emitted (from the worker thread; queued to receivers elsewhere) on every state change.
  void stateChanged(QString source, eiha::devices::DeviceState state, QString reason);

 protected:
  /// Creates the worker object (not yet moved). Called by start() on the facade's thread.
  virtual QObject* createWorker() = 0;
  /// Invokes the worker's open/connect slot (queued). Called after the thread started.
  virtual void startWorker(QObject* worker) = 0;
  /// Invokes the worker's reconnect slot (queued).
  virtual void reconnectWorker(QObject* worker) = 0;
  /// Called on the worker thread just before the thread quits: close devices.
  virtual void stopWorker(QObject* worker) = 0;
  /// The worker, or nullptr before start()/after stop().
  QObject* worker() const { return worker_; }

 private:
  const std::string name_;                    // immutable
  const std::vector<std::string> variables_;  // immutable
  std::atomic<DeviceState> state_{DeviceState::Stopped};  // written under mutex_ with lastReason_
  mutable std::mutex mutex_;                     // guards the members below
  std::map<std::string, double> latest_;         // latest value per variable
  std::vector<eiha::core::TrialEvent> pending_;  // events since the last sample()
  std::set<std::string> pulsed_;                 // variables pulsed since the last sample()
  std::string lastReason_;
  bool lostAnnounced_ = false;
  SessionClock clock_;
  QThread* thread_ = nullptr;  // facade thread only
  QObject* worker_ = nullptr;  // lives in thread_
};

}  // namespace eiha::devices

Q_DECLARE_METATYPE(eiha::devices::DeviceState)
