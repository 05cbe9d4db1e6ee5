// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The accounting of an attitude run, in the form summary.json renders.

#include <vector>

#include "attcal/report/summary.hpp"
#include "attcal/trial/attitude_run.hpp"

namespace attcal::trial {

/// gnss == solved + rejected.total().
report::EpochAccount epoch_account(const AttitudeRun& run);

/// One account per antenna position file: lines == used + rejected.total(), where used records
/// are those that entered an epoch (a duplicate inside an epoch is counted as rejected).
std::vector<report::InputAccount> position_accounts(const AttitudeRun& run);

}  // namespace attcal::trial
