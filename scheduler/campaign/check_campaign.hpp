#pragma once
// The checks of a campaign that need its base case: read_campaign calls this once the
// file itself has been read, so that every mistake surfaces before anything runs.

#include "scheduler/campaign/campaign_reader.hpp"

namespace floatsweep::scheduler {

/// Throws core::InputError, located in the campaign file, when
///  - a parameter's path is malformed or does not exist in the base case (at its `path`);
///  - two parameters set the same place, or one sets a part of the other's (at the second);
///  - a value, set alone on the base case, makes it invalid for the case reader (at the
///    value; for a range or lhs bounds, the first and last value are tried);
///  - a key the base case lacks is not one the case reader knows (at the `path`);
///  - two cases have the same id (expand);
///  - an expanded case is invalid for the case reader: the first failing one, at the
///    values of the parameter whose path the error lies under, else at `parameters`, with
///    found naming the case and the case reader's complaint.
void check_campaign(const CampaignSpec& spec);

}  // namespace floatsweep::scheduler
