// SPDX-License-Identifier: MIT
#include "attcal/trial/accounting.hpp"

namespace attcal::trial {

report::EpochAccount epoch_account(const AttitudeRun& run) {
  report::EpochAccount a;
  a.gnss = run.epochs_handed_on.value_or(run.epochs.size());
  a.solved = run.solved;
  a.rejected = run.rejected_epochs;
  a.excluded_antennas = run.excluded_antennas;
  a.global_test_failed = run.global_test_failed;
  return a;
}

std::vector<report::InputAccount> position_accounts(const AttitudeRun& run) {
  std::vector<report::InputAccount> out;
  for (std::size_t i = 0; i < run.positions.size(); ++i) {
    const io::PositionLog& log = run.positions[i];
    report::InputAccount a;
    a.role = (run.baselines ? "observations " : "positions ") + run.geometry.names[i];
    a.file = log.source;
    a.lines = log.data_lines;
    a.rejected = log.rejected;
    a.rejected.merge(run.duplicate_records[i]);
    // Records read (data_lines == records + rejected, also where the records were not kept).
    a.used = log.data_lines - log.rejected.total() - run.duplicate_records[i].total();
    a.variances_floored = log.variances_floored;
    out.push_back(std::move(a));
  }
  return out;
}

}  // namespace attcal::trial
