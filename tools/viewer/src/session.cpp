// The session loop shared by the teleop and the viewer (usvviewer/session.hpp).
#include "usvviewer/session.hpp"

#include "usvviewer/key_script.hpp"

#include "usv/error.hpp"

#include <SDL.h>
#include <algorithm>
#include <cstdio>
#include <utility>

namespace usv::viewer {
namespace {

// A script event is due at the first action whose start is not before it (to a microsecond,
// so "0.3" is due at the action of 3 x 0.1 s).
constexpr double kTimeSlack = 1e-6;

std::vector<KeyEvent> load_script(const std::string& path) {
  if (path.empty()) return {};
  std::vector<KeyEvent> events = read_key_script(path);
  const bool quits = std::any_of(events.begin(), events.end(), [](const KeyEvent& e) {
    return e.down && (e.key == Key::kQ || e.key == Key::kEscape);
  });
  if (!quits) {
    throw InputError(path + ": the script never quits: end it with a `<time> q down` line");
  }
  return events;
}

}  // namespace

Session::Session(const SessionOptions& options, double action_period)
    : options_(options),
      period_(action_period),
      script_(load_script(options.script)),
      window_(options.title, kImageWidth, kImageHeight),
      pacer_(options.real_time, options.speed) {}

void Session::on_key(Key key, bool down) {
  keys_.apply(key, down);
  if (!down) return;
  switch (key) {
    case Key::kSpace:
      paused_ = !paused_;
      if (!paused_) pacer_.restart();
      break;
    case Key::kPeriod:
      step_once_ = true;
      break;
    case Key::kPlus:
    case Key::kMinus:
      if (options_.speed_keys) {
        const double speed = key == Key::kPlus ? pacer_.speed() * 2 : pacer_.speed() / 2;
        pacer_.set_speed(std::clamp(speed, 1.0 / 16, 64.0), sim_time_);
      }
      break;
    case Key::kR:
      restart_ = true;
      break;
    case Key::kN:
      next_ = true;
      break;
    case Key::kQ:
    case Key::kEscape:
      quit_ = true;
      break;
    default:
      break;
  }
}

bool Session::wait_for_action() {
  const auto handle = [this](Key key, bool down) { on_key(key, down); };
  for (;;) {
    // the script's due events enter the window's queue, where keyboard events wait too
    while (next_event_ < script_.size() &&
           (script_[next_event_].sim_time <= sim_time_ + kTimeSlack || paused_)) {
      window_.inject(script_[next_event_].key, script_[next_event_].down);
      ++next_event_;
      if (paused_) break;  // paused: one event per frame
    }
    // a script drives the keys alone; a focus change must not release them
    if (!window_.poll(handle, !script_.empty())) quit_ = true;
    if (quit_) return false;
    if (!paused_) return true;
    if (step_once_) {
      step_once_ = false;
      return true;
    }
    // paused: keep the window alive
    window_.show(image_);
    SDL_Delay(30);
  }
}

bool Session::take_restart() { return std::exchange(restart_, false); }
bool Session::take_next() { return std::exchange(next_, false); }

void Session::end_action() {
  sim_time_ += period_;
  keys_.end_action();
}

void Session::present(Frame& frame) {
  frame.sim_time = sim_time_;
  frame.title = options_.title;
  if (paused_) frame.status.push_back("PAUSED (space resumes, . steps)");
  if (options_.speed_keys || pacer_.speed() != 1) {
    char line[64];
    std::snprintf(line, sizeof line, "speed x%g", pacer_.speed());
    frame.status.push_back(options_.real_time ? line : "as fast as possible (--fast)");
  }
  render_frame(frame, image_);
  pacer_.wait_until(sim_time_);
  window_.show(image_);
  if (!options_.screenshot.empty() && !screenshot_taken_ && options_.screenshot_at >= 0 &&
      sim_time_ + kTimeSlack >= options_.screenshot_at) {
    save_png(image_, options_.screenshot);
    screenshot_taken_ = true;
  }
}

void Session::finish() {
  if (options_.screenshot.empty() || screenshot_taken_ || image_.pixels.empty()) return;
  save_png(image_, options_.screenshot);
  screenshot_taken_ = true;
}

}  // namespace usv::viewer
