// SPDX-License-Identifier: MIT
#pragma once
// The shape every antenna-position reader has (RTKLIB .pos, NMEA GGA+GST, CSV): fed a file's
// lines in order, handing its records out as it completes them. A whole text (parse_*) and a
// file read block by block (PositionStream) go through the same reader.

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "attcal/io/position_record.hpp"

namespace attcal::io::detail {

class PositionLineReader {
 public:
  virtual ~PositionLineReader() = default;

  /// One line of the file, without its line end; `number` is 1-based.
  virtual void line(std::string_view text, std::size_t number) = 0;
  /// Moves the records completed so far to the end of `out`.
  virtual void take_records(std::vector<PositionRecord>& out) = 0;
  /// After the last line: the checks that need the whole file (InputError as the reader's
  /// parse_* function throws them), and the log with the records not yet taken.
  virtual PositionLog end() = 0;
};

std::unique_ptr<PositionLineReader> make_rtklib_pos_reader(const std::string& source, const PositionReadOptions& options);
std::unique_ptr<PositionLineReader> make_nmea_positions_reader(const std::string& source,
                                                               const PositionReadOptions& options);
std::unique_ptr<PositionLineReader> make_position_csv_reader(const std::string& source, const PositionReadOptions& options);

}  // namespace attcal::io::detail
