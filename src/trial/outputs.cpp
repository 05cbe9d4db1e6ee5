// SPDX-License-Identifier: MIT
#include "attcal/trial/outputs.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>

#include "attcal/core/error.hpp"
#include "attcal/report/attitude_csv.hpp"
#include "attcal/trial/accounting.hpp"

namespace attcal::trial {

void write_output_file(const std::string& dir, const std::string& name, const std::string& text) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir, 0, "cannot create output folder: " + ec.message());
  const std::string path = (std::filesystem::path(dir) / name).string();
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!f || std::fwrite(text.data(), 1, text.size(), f.get()) != text.size()) {
    throw InputError(path, 0, "cannot write");
  }
}

void write_attitude_outputs(const AttitudeRun& run, const std::string& dir) {
  write_output_file(dir, "attitude.csv", report::attitude_csv(run.epochs));
  nlohmann::json summary;
  summary["epochs"] = report::epochs_json(epoch_account(run));
  summary["position_lines"] = nlohmann::json::array();
  for (const report::InputAccount& a : position_accounts(run)) summary["position_lines"].push_back(report::input_json(a));
  write_output_file(dir, "summary.json", summary.dump(2) + "\n");
}

}  // namespace attcal::trial
