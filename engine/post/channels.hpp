#pragma once
// The statistics and spectrum of every scalar channel of a run's datasets.

#include <vector>

#include "engine/core/results.hpp"

namespace floatsweep::engine::post {

/// One summary per column of every dataset marked `summarise`, sampled every dt_s. A
/// multi-column dataset `bodies/fpso/motion` gives channels `bodies/fpso/surge` ...; a single
/// column keeps the dataset's path.
std::vector<core::ChannelSummary> summarise_channels(const std::vector<core::Dataset>& datasets,
                                                     double dt_s);

}  // namespace floatsweep::engine::post
