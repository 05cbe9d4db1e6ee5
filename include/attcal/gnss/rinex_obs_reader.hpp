// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// RINEX observation files, versions 2.10/2.11 and 3.00-3.05, read epoch by epoch: a file is
/// streamed once, in chunks, and never held whole; a text already in memory reads the same way.
///
/// Format [RNX 3.04 sections 5 and A.3; RNX 2.11 sections 5, 7 and Table A1-A3]:
/// - Header: labelled records (label in columns 61-80) up to END OF HEADER; fields attcal keeps
///   are in ObsHeader, any other label is listed in ObsHeader::other_records.
/// - RINEX 3 epoch: "> yyyy mm dd hh mm ss.sssssss  f nnn      clock-offset", then one record
///   per satellite: "Snn" and 16 columns per observation type of its system (F14.3, LLI, SSI).
/// - RINEX 2 epoch: " yy mm dd hh mm ss.sssssss  f nnnSnnSnn..." with 12 satellites per line
///   (continued from column 33), the clock offset in columns 69-80, then per satellite
///   ceil(types / 5) lines of 5 observations (F14.3, LLI, SSI) in the header's type order.
/// - Epoch flags (EpochFlag): 0 and 1 carry observations (1: power failure since the previous
///   epoch); 2..5 are events followed by nnn header records (the header is updated by them: new
///   site, new types, ...; they are kept verbatim in ObsEpoch::header_records, and the time may
///   be blank); 6 carries cycle-slip records in the observation layout.
///
/// Bad input. A header that cannot be interpreted (not an observation file, version other than
/// 2 or 3, no observation types, no END OF HEADER, malformed type lists) is an InputError naming
/// file and line. In the data, a malformed record is skipped, counted and described in the
/// ReadReport (never fatal):
///   "malformed epoch line"          (the epoch's records are skipped up to the next epoch line)
///   "missing satellite records"     (fewer satellite records than the epoch line announces)
///   "malformed satellite record"    (bad satellite number, a system without types)
///   "malformed observation"         (a value, LLI or SSI that is not a number; the satellite's
///                                    record is skipped, the epoch kept)
///   "line outside an epoch"         (a data line where an epoch line is due)
///   "blank line"
///   "truncated last epoch"          (the file ends inside an epoch, or its last line has no
///                                    line end and may be cut: the epoch is dropped)
///   "malformed header record in data" (an event's header record that cannot be read)

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "attcal/gnss/observation.hpp"
#include "attcal/gnss/read_report.hpp"

namespace attcal::gnss {

/// What has been read so far.
struct ObsReadStats {
  std::size_t lines = 0;               ///< lines read, header included
  std::size_t observation_epochs = 0;  ///< epochs with flag 0 or 1 delivered
  std::size_t power_failure_epochs = 0;  ///< of which flag 1
  std::size_t event_epochs = 0;        ///< flags 2..5 delivered
  std::size_t cycle_slip_epochs = 0;   ///< flag 6 delivered
  std::size_t satellite_records = 0;   ///< satellite records delivered (flags 0, 1, 6)
  bool truncated_last_epoch = false;
  ReadReport report;
};

namespace detail {
class ObsReaderImpl;
}

class RinexObsReader {
 public:
  /// Opens a file and reads its header. Throws InputError when it cannot be read or the header
  /// cannot be interpreted.
  static RinexObsReader open(const std::string& path);
  /// Reads from a text in memory (which must outlive the reader); `source` names it in
  /// messages. Reads the header; throws as open().
  RinexObsReader(std::string_view text, const std::string& source);
  RinexObsReader(RinexObsReader&&) noexcept;
  RinexObsReader& operator=(RinexObsReader&&) noexcept;
  ~RinexObsReader();

  const ObsHeader& header() const;
  const std::string& source() const;
  /// The next epoch record (any flag) into `epoch` (its buffers are reused); false at the end
  /// of the data.
  bool next(ObsEpoch& epoch);
  const ObsReadStats& stats() const;
  /// Bytes of the text read so far (header and records), for a progress display.
  std::uint64_t bytes_read() const;

 private:
  explicit RinexObsReader(std::unique_ptr<detail::ObsReaderImpl> impl);
  std::unique_ptr<detail::ObsReaderImpl> impl_;
};

}  // namespace attcal::gnss
