// Histogram pictures of a campaign: one PNG per family × generator (libpng), for each
// subject the cumulative share of rays whose t is within x ulp of exact's (the histogram
// summed from the left) as a step curve — fast red, robust orange,
// certified green, a plug-in blue — on the UlpHistogram's log-linear axis, with ticks at
// 0, 1, 16, 2^8, 2^16, 2^32, 2^48 and 2^64 ulp and grid lines at 10%, 20%, … of the rays.
#pragma once

#include <filesystem>
#include <vector>

#include "raycert/fuzz/campaign.h"

namespace raycert::fuzz {

// Writes DIR/<family>-<generator>.png for every family × generator with a hit on both
// sides; returns the files written. Throws InputError naming a file it cannot write.
std::vector<std::filesystem::path> write_histogram_pngs(const Results& r, const std::filesystem::path& dir);

}  // namespace raycert::fuzz
