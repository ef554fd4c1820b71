// compare with both --techniques and --lamp-techniques: the frame measured whole. The main light's
// errors do not depend on the lamps' technique nor theirs on its (each light's visibility is its
// own), so every pairing's figures come from the two runs: the light's mismatch over its
// receivers, the lamps' over their (pixel, lamp) pairs, and the frame's over all of them.
#pragma once

#include "report/compare_report.hpp"
#include "report/lamp_report.hpp"

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace shadowfit {

struct FramePairing {
  std::string light, lamps;          // the entries as given
  std::int64_t lightReceivers = 0;   // over the run's frames
  std::int64_t lampPairs = 0;        // (pixel, lamp) receivers over the run's frames
  double lightMismatch = 0.0, lampsMismatch = 0.0;
  double frameMismatch = 0.0;        // errors of both over the light's receivers and the lamps' pairs
};

// Every light technique with every lamp technique, in the order given (light major).
std::vector<FramePairing> pairFrames(const CompareResults& light, const LampCompareResults& lamps);
void printFrameTable(std::FILE* out, const std::vector<FramePairing>& pairings, const std::string& light);
// {"light": "sun", "frames": N, "pairings": [{"light", "lamps", "light_receivers", "lamp_pairs",
// "light_mismatch", "lamps_mismatch", "frame_mismatch"}]}, rates as fractions.
void writeFrameJson(const std::string& path, const std::vector<FramePairing>& pairings, const std::string& light, std::size_t frames);

}  // namespace shadowfit
