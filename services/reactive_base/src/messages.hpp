#pragma once
// Conversions between the IDL samples and the reactive library's plain types.
#include "fsnav/common/topics.hpp"
#include "fsnav/reactive_base/types.hpp"

namespace fsnav::reactive_base {

EpisodeContext to_context(const fsnav_msg_EpisodeSpec& spec);
// The spans of the result point into `obs`, which must outlive it.
StepInput to_input(const fsnav_msg_Observation& obs, const fsnav_msg_PerceptionFrame& frame);
RgbEncoding to_rgb_encoding(fsnav_msg_ImageEncoding encoding);
DeliberatorCommand to_command(const fsnav_msg_Command& command);
// A reply's verdict and the model's confidence in it.
GateAnswer to_answer(const fsnav_msg_GateReply& reply);

void fill_action(fsnav_msg_Action& out, const std::string& episode_id, long step, const Decision& d);
void fill_trace(fsnav_msg_StepTrace& out, const std::string& episode_id, const StepTraceOut& t);
void fill_trigger(fsnav_msg_Trigger& out, const std::string& episode_id, const TriggerEvent& e);
void fill_keyframe(fsnav_msg_Keyframe& out, const std::string& episode_id, const KeyframeWrite& k);
void fill_semantic(fsnav_msg_SemanticObservation& out, const std::string& episode_id, const SemanticWrite& s);
void fill_gate_request(fsnav_msg_GateRequest& out, const std::string& episode_id, long step,
                       const GateCandidate& c);

}  // namespace fsnav::reactive_base
