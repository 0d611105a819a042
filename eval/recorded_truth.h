// Truth of recorded frames, hand-drawn in the image rather than simulated: per frame a list of
// persons with the image box of their pixels that have a reading, their median depth, and
// whether the image cuts them (the truth.json of ../shared/data/real_depth_dev). Read into a
// DetectionsFile so the evaluator scores it like any other truth: frame k of the list is frame
// number k (what `vkpeople detect --input truth.json` numbers it), a truncated person has
// visible 0 (which the evaluator makes don't care), and the centre holds the median depth as z.
#pragma once
#include <string>

#include <vkpeople/detections.hpp>

namespace vkp {

// Whether the JSON text is in this format (a "frames" array whose entries have "persons").
bool is_recorded_truth(const std::string& json_text);

// Throws Error (ErrorCode::Io) naming the file and the key at fault.
DetectionsFile parse_recorded_truth(const std::string& json_text, const std::string& name_for_errors);

}  // namespace vkp
