#pragma once
/// @file session.hpp
/// What the teleop and the viewer share: the window, the keys (from the keyboard or a key
/// script, through the same event queue), pause and single-step, the speed, the real-time pacing
/// of actions and the screenshot. A driver loops: wait_for_action(), step its env, present().

#include "usvviewer/keys.hpp"
#include "usvviewer/pacer.hpp"
#include "usvviewer/scene_renderer.hpp"
#include "usvviewer/window.hpp"

#include <string>
#include <vector>

namespace usv::viewer {

struct SessionOptions {
  std::string title;          // of the window and the panel
  std::string script;         // key script (usvviewer/key_script.hpp); empty: the keyboard only
  bool real_time = true;      // pace actions in real time; false: as fast as possible
  double speed = 1;           // simulated seconds per wall-clock second
  bool speed_keys = false;    // + and - change the speed (the viewer; the teleop is real time)
  std::string screenshot;     // PNG written at `screenshot_at`, or at the end if never reached
  double screenshot_at = -1;  // [s] simulated time; < 0: at the end
};

class Session {
 public:
  /// Opens the window and reads the script; InputError for a bad script (one without a `q` or
  /// `escape` event is refused: it would never end) or no display.
  Session(const SessionOptions& options, double action_period);

  /// Delivers input until the next action is due: the script's events whose time has come go
  /// into the window's queue, then every queued event is applied. While paused it keeps showing
  /// the last frame until resumed or single-stepped (a script's next event is then delivered
  /// at once: paused time does not count). Returns false to quit (q, escape, window closed).
  bool wait_for_action();
  /// The keys for the action about to be taken.
  const HeldKeys& keys() const { return keys_; }
  /// Whether R or N went down since the last call (each read once).
  bool take_restart();
  bool take_next();
  /// Ends the action: advances simulated time by one period and forgets its key presses.
  void end_action();
  double sim_time() const { return sim_time_; }

  /// Renders `frame` (its sim_time and the session's status lines filled in), waits for its
  /// moment in real time, shows it and takes the screenshot when due.
  void present(Frame& frame);
  /// Writes the screenshot of the last frame if it was not taken yet. Call once at the end.
  void finish();
  /// The window's video driver, for messages.
  std::string driver() const { return window_.driver(); }

 private:
  void on_key(Key key, bool down);

  SessionOptions options_;
  double period_;
  std::vector<KeyEvent> script_;  // read before the window opens: a bad script needs no display
  Window window_;
  Pacer pacer_;
  std::size_t next_event_ = 0;
  HeldKeys keys_;
  double sim_time_ = 0;
  bool paused_ = false, step_once_ = false, quit_ = false, restart_ = false, next_ = false;
  bool screenshot_taken_ = false;
  Image image_;
};

}  // namespace usv::viewer
