// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// An antenna-position file read incrementally: the readers of read_rtklib_pos,
/// read_nmea_positions and read_position_csv, fed the file block by block (FileLines), handing
/// out their records as they complete them. Memory is one block of the file and the records not
/// yet taken, except for NMEA: its fixes are dated from ZDA sentences anywhere in the file, so
/// they are all handed out at its end. Records, accounting and errors are exactly those of the
/// whole-file reader.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "attcal/io/position_record.hpp"
#include "attcal/io/survey.hpp"

namespace attcal::io {

class PositionStream {
 public:
  /// Opens `path`. Throws InputError when it cannot be opened or the options are invalid.
  PositionStream(const std::string& path, GnssFormat format, const PositionReadOptions& options);
  ~PositionStream();
  PositionStream(PositionStream&&) noexcept;
  PositionStream& operator=(PositionStream&&) noexcept;

  /// Reads up to `lines` more lines and appends the records completed so far to `out`, in file
  /// order. Returns false once the file has ended and every record has been handed out. Throws
  /// InputError where the whole-file reader would (at the end of a file without a column-label
  /// line, ...).
  bool read(std::vector<PositionRecord>& out, std::size_t lines = 4096);

  /// After read() returned false: the file's log without its records (they were handed out:
  /// data_lines - rejected.total() of them).
  PositionLog finish();

  /// Bytes of the file read so far.
  std::uint64_t bytes_consumed() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace attcal::io
