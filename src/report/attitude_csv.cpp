// SPDX-License-Identifier: MIT
#include "attcal/report/attitude_csv.hpp"

#include <fmt/compile.h>
#include <fmt/format.h>

#include <iterator>
#include <memory>
#include <utility>

#include "attcal/core/angle.hpp"
#include "text_pieces.hpp"

namespace attcal::report {

struct AttitudeCsvWriter::Buffer {
  fmt::memory_buffer text;
  IsoTimeFormatter time{3};
};

AttitudeCsvWriter::AttitudeCsvWriter(TextSink write) : write_(std::move(write)), out_(std::make_unique<Buffer>()) {
  out_->text.reserve(kTextPieceBytes + 1024);
  fmt::format_to(std::back_inserter(out_->text),
                 "time_gpst,heading_deg,pitch_deg,roll_deg,sd_heading_arcsec,sd_pitch_arcsec,sd_roll_arcsec,"
                 "sigma0,antennas,status\n");
}

AttitudeCsvWriter::~AttitudeCsvWriter() = default;

void AttitudeCsvWriter::add(const attitude::EpochAttitude& e) {
  fmt::memory_buffer& out = out_->text;
  const std::string_view t = out_->time(e.time);
  if (!e.solved) {
    fmt::format_to(std::back_inserter(out), FMT_COMPILE("{},,,,,,,,{},{}\n"), t, e.antennas, e.status);
  } else {
    const Eigen::Vector3d sd = e.sd_rad();
    const double cells[7] = {wrap_360_deg(rad_to_deg(e.attitude.heading_rad)), rad_to_deg(e.attitude.pitch_rad),
                             rad_to_deg(e.attitude.roll_rad), rad_to_arcsec(sd[0]), rad_to_arcsec(sd[1]),
                             rad_to_arcsec(sd[2]), e.sigma0};
    constexpr int kDecimals[7] = {7, 7, 7, 2, 2, 2, 3};
    out.append(t.data(), t.data() + t.size());
    for (int c = 0; c < 7; ++c) {
      out.push_back(',');
      detail::append_fixed(out, cells[c], kDecimals[c]);
    }
    fmt::format_to(std::back_inserter(out), FMT_COMPILE(",{},{}"), e.antennas, e.status);
    if (!e.excluded_antenna.empty()) fmt::format_to(std::back_inserter(out), FMT_COMPILE(" ({} excluded)"), e.excluded_antenna);
    out.push_back('\n');
  }
  detail::hand_on(out, write_);
}

void AttitudeCsvWriter::finish() { detail::hand_on(out_->text, write_, true); }

void write_attitude_csv(std::span<const attitude::EpochAttitude> epochs, const TextSink& write) {
  AttitudeCsvWriter csv(write);
  for (const attitude::EpochAttitude& e : epochs) csv.add(e);
  csv.finish();
}

std::string attitude_csv(std::span<const attitude::EpochAttitude> epochs) {
  return detail::collect([&](const TextSink& write) { write_attitude_csv(epochs, write); });
}

}  // namespace attcal::report
