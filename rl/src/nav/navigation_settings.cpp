// Controller names (usvrl/nav/navigation_settings.hpp).
#include "usvrl/nav/navigation_settings.hpp"

namespace usv::rl::nav {

const char* controller_name(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::kPolicy:
      return "policy";
    case ControllerKind::kPursuit:
      return "pursuit";
    case ControllerKind::kSwitching:
      return "switching";
  }
  return "?";
}

std::optional<ControllerKind> parse_controller(const std::string& name) {
  for (ControllerKind k :
       {ControllerKind::kPolicy, ControllerKind::kPursuit, ControllerKind::kSwitching}) {
    if (name == controller_name(k)) return k;
  }
  return std::nullopt;
}

}  // namespace usv::rl::nav
