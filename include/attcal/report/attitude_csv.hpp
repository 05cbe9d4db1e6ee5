// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// attitude.csv (design.md): one row per GNSS epoch,
///   time_gpst,heading_deg,pitch_deg,roll_deg,sd_heading_arcsec,sd_pitch_arcsec,sd_roll_arcsec,
///   sigma0,antennas,status
/// time as YYYY-MM-DDThh:mm:ss.sss (GPST, no zone), marine angles in degrees (heading [0, 360)),
/// a-priori standard deviations in arc seconds; rejected epochs have empty numbers and the
/// reason as status.

#include <memory>
#include <span>
#include <string>

#include "attcal/attitude/epoch_attitude.hpp"
#include "attcal/report/text_sink.hpp"

namespace attcal::report {

/// The file row by row, as the epochs come (a streamed run hands them on as they are solved):
/// the header at construction, then one row per add(); the text goes to `write` in pieces of
/// about kTextPieceBytes, the last of them at finish().
class AttitudeCsvWriter {
 public:
  explicit AttitudeCsvWriter(TextSink write);
  ~AttitudeCsvWriter();
  AttitudeCsvWriter(const AttitudeCsvWriter&) = delete;
  AttitudeCsvWriter& operator=(const AttitudeCsvWriter&) = delete;

  /// The next epoch's row (epochs in time order).
  void add(const attitude::EpochAttitude& e);
  /// Hands on what is left; call once, after the last add().
  void finish();

 private:
  struct Buffer;  // the text formatted and not yet handed on
  TextSink write_;
  std::unique_ptr<Buffer> out_;
};

/// The whole file, handed to `write` in pieces of about kTextPieceBytes as it is formatted.
void write_attitude_csv(std::span<const attitude::EpochAttitude> epochs, const TextSink& write);

/// The whole file as text.
std::string attitude_csv(std::span<const attitude::EpochAttitude> epochs);

}  // namespace attcal::report
