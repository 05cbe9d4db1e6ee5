// SPDX-License-Identifier: MIT
#include "attcal/io/position_stream.hpp"

#include <optional>
#include <stdexcept>

#include "attcal/io/text_file.hpp"
#include "position_line_reader.hpp"

namespace attcal::io {

struct PositionStream::Impl {
  FileLines lines;
  std::unique_ptr<detail::PositionLineReader> reader;
  std::optional<PositionLog> log;  // once the file has ended
};

namespace {

std::unique_ptr<detail::PositionLineReader> make_reader(const std::string& path, GnssFormat format,
                                                        const PositionReadOptions& options) {
  switch (format) {
    case GnssFormat::rtklib_pos: return detail::make_rtklib_pos_reader(path, options);
    case GnssFormat::nmea: return detail::make_nmea_positions_reader(path, options);
    case GnssFormat::csv: return detail::make_position_csv_reader(path, options);
    case GnssFormat::rinex: break;
  }
  throw std::logic_error("position stream: " + path + " is RINEX observations, not positions (trial/raw_gnss.hpp)");
}

}  // namespace

PositionStream::PositionStream(const std::string& path, GnssFormat format, const PositionReadOptions& options) {
  FileLines lines(path);  // "cannot open" before any complaint about the options, as read_* do
  impl_ = std::make_unique<Impl>(Impl{std::move(lines), make_reader(path, format, options), std::nullopt});
}

PositionStream::~PositionStream() = default;
PositionStream::PositionStream(PositionStream&&) noexcept = default;
PositionStream& PositionStream::operator=(PositionStream&&) noexcept = default;

bool PositionStream::read(std::vector<PositionRecord>& out, std::size_t lines) {
  if (impl_->log) return false;
  const std::size_t before = out.size();
  std::string_view line;
  for (std::size_t i = 0; i < lines; ++i) {
    if (!impl_->lines.next(line)) {
      impl_->log = impl_->reader->end();
      out.insert(out.end(), std::make_move_iterator(impl_->log->records.begin()),
                 std::make_move_iterator(impl_->log->records.end()));
      impl_->log->records.clear();
      return out.size() > before;
    }
    impl_->reader->line(line, impl_->lines.number());
  }
  impl_->reader->take_records(out);
  return true;
}

std::uint64_t PositionStream::bytes_consumed() const { return impl_->lines.bytes_consumed(); }

PositionLog PositionStream::finish() {
  if (!impl_->log) {
    std::vector<PositionRecord> rest;
    while (read(rest)) rest.clear();
  }
  return std::move(*impl_->log);
}

}  // namespace attcal::io
