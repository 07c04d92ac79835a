// TriggerAudit: the triggers' outcomes and the words both sides' answers are written in.
#include "fsnav/reactive_base/trigger_audit.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iterator>

#include "fsnav/common/geometry.hpp"

namespace fsnav::reactive_base {

std::string heading_words(double world_heading, double yaw) {
  // Relative to the robot, in whole turns of 30°: both the base and the model choose among those.
  const double degrees = wrap_angle(world_heading - yaw) * 180.0 / M_PI;
  long turns = std::lround(degrees / 30.0);
  if (turns == -6) turns = 6;
  return fmt::format("heading {:+d}", static_cast<int>(turns * 30));
}

void describe_command(TriggerOutcome& outcome, const DeliberatorCommand& command,
                      const std::vector<Frontier>& frontiers, double yaw) {
  switch (command.kind) {
    case CommandKind::PersistentTarget: {
      for (const Frontier& f : frontiers) {
        if (std::abs(f.waypoint.x() - command.target_x) < 1e-6 && std::abs(f.waypoint.y() - command.target_y) < 1e-6) {
          outcome.model_choice = fmt::format("frontier {}", f.id);
          outcome.model_value = f.value;
          return;
        }
      }
      outcome.model_choice = fmt::format("target ({:.2f}, {:.2f})", command.target_x, command.target_y);
      return;
    }
    case CommandKind::EscapeMacro:
      outcome.model_choice = command.macro.empty() ? heading_words(command.heading_rad, yaw) : "macro";
      return;
    case CommandKind::DisableRegion: outcome.model_choice = "disable region"; return;
    case CommandKind::ChangeFloor: outcome.model_choice = fmt::format("floor {}", command.target_floor); return;
    case CommandKind::None: return;
  }
}

TriggerOutcome& TriggerAudit::add(TriggerOutcome outcome) {
  outcomes_.push_back(std::move(outcome));
  return outcomes_.back();
}

TriggerOutcome* TriggerAudit::unresolved(long step, std::optional<TriggerKind> kind) {
  auto first = outcomes_.end();
  while (first != outcomes_.begin() && std::prev(first)->step == step) --first;
  for (auto it = first; it != outcomes_.end(); ++it) {
    if (it->resolution == TriggerResolution::Unanswered && (!kind || it->kind == *kind)) return &*it;
  }
  return nullptr;
}

}  // namespace fsnav::reactive_base
