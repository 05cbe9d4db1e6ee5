// SPDX-License-Identifier: MIT
#include "attcal/gnss/rinex_obs_reader.hpp"

#include <chrono>

#include "attcal/core/error.hpp"
#include "obs_reader_impl.hpp"
#include "rinex_fields.hpp"

namespace attcal::gnss {
namespace detail {

ObsReaderImpl::ObsReaderImpl(std::unique_ptr<LineSource> lines, std::string source)
    : source_(std::move(source)), lines_(std::move(lines)), parser_(header_, source_) {
  std::string_view line;
  if (!read_line(line)) throw InputError(source_, 0, "empty file: no RINEX header");
  parser_.first_line(line, lines_->number());
  while (true) {
    if (!read_line(line)) throw InputError(source_, lines_->number(), "the file ends before END OF HEADER");
    if (parser_.line(line, lines_->number(), stats_.report, false)) break;
  }
  parser_.finish(lines_->number());
  header_.header_lines = lines_->number();
}

bool ObsReaderImpl::read_line(std::string_view& line) {
  if (!lines_->next(line)) return false;
  stats_.lines = lines_->number();
  return true;
}

bool ObsReaderImpl::read_event_records(ObsEpoch& epoch, int n) {
  std::string_view line;
  for (int i = 0; i < n; ++i) {
    if (!read_line(line)) return false;
    epoch.header_records.emplace_back(line);
    if (parser_.line(line, lines_->number(), stats_.report, true)) {
      // END OF HEADER is not expected among event records; it ends nothing here.
    }
  }
  return true;
}

bool ObsReaderImpl::read_fields(std::string_view line, std::size_t from, std::size_t count, ObsValue* out,
                                std::string& what) const {
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t at = from + 16 * k;
    if (at >= line.size()) return true;  // trailing blanks dropped by the writer
    ObsValue& v = out[k];
    double x = 0.0;
    switch (parse_fixed(column(line, at, 14), x)) {
      case Field::ok: v.value = x; break;
      case Field::blank: break;
      case Field::bad:
        what = "value '" + trimmed(column(line, at, 14)) + "' at column " + std::to_string(at + 1);
        return false;
    }
    const std::string_view lli = column(line, at + 14, 1);
    const std::string_view ssi = column(line, at + 15, 1);
    if (!lli.empty() && lli[0] != ' ') {
      if (lli[0] < '0' || lli[0] > '7') {
        what = "loss-of-lock indicator '" + std::string(lli) + "' at column " + std::to_string(at + 15);
        return false;
      }
      v.lli = static_cast<std::uint8_t>(lli[0] - '0');
    }
    if (!ssi.empty() && ssi[0] != ' ') {
      if (ssi[0] < '0' || ssi[0] > '9') {
        what = "signal strength indicator '" + std::string(ssi) + "' at column " + std::to_string(at + 16);
        return false;
      }
      v.ssi = static_cast<std::uint8_t>(ssi[0] - '0');
    }
  }
  return true;
}

void ObsReaderImpl::deliver(const ObsEpoch& epoch) {
  switch (epoch.flag) {
    case EpochFlag::ok: ++stats_.observation_epochs; break;
    case EpochFlag::power_failure:
      ++stats_.observation_epochs;
      ++stats_.power_failure_epochs;
      break;
    case EpochFlag::cycle_slip: ++stats_.cycle_slip_epochs; break;
    default: ++stats_.event_epochs; break;
  }
  stats_.satellite_records += epoch.satellites.size();
}

void ObsReaderImpl::truncated(std::size_t line) {
  stats_.truncated_last_epoch = true;
  reject(line, "truncated last epoch", "the file ends inside the epoch; it is dropped");
}

bool epoch_time(int year, int month, int day, int hour, int minute, std::int64_t second_ns, TimeSystem ts, Time& out) {
  namespace chr = std::chrono;
  if (year < 1980 || year > Time::kMaxYear || month < 1 || month > 12 || day < 1 || day > 31 || hour < 0 ||
      hour > 23 || minute < 0 || minute > 59 || second_ns < 0 || second_ns >= 61 * Time::kNsPerSecond) {
    return false;
  }
  if (!chr::year_month_day{chr::year{year} / chr::month{static_cast<unsigned>(month)} / chr::day{static_cast<unsigned>(day)}}
           .ok()) {
    return false;
  }
  CalendarTime c{year, month, day, hour, minute, 0.0};
  const Time t = gpst_from_calendar(c, ts);
  out = Time(t.ns() + second_ns, TimeScale::gpst);
  return true;
}

}  // namespace detail

RinexObsReader::RinexObsReader(std::unique_ptr<detail::ObsReaderImpl> impl) : impl_(std::move(impl)) {}

RinexObsReader RinexObsReader::open(const std::string& path) {
  return RinexObsReader(std::make_unique<detail::ObsReaderImpl>(detail::LineSource::open_file(path), path));
}

RinexObsReader::RinexObsReader(std::string_view text, const std::string& source)
    : impl_(std::make_unique<detail::ObsReaderImpl>(std::make_unique<detail::LineSource>(text), source)) {}

RinexObsReader::RinexObsReader(RinexObsReader&&) noexcept = default;
RinexObsReader& RinexObsReader::operator=(RinexObsReader&&) noexcept = default;
RinexObsReader::~RinexObsReader() = default;

const ObsHeader& RinexObsReader::header() const { return impl_->header_; }
const std::string& RinexObsReader::source() const { return impl_->source_; }
bool RinexObsReader::next(ObsEpoch& epoch) { return impl_->next(epoch); }
const ObsReadStats& RinexObsReader::stats() const { return impl_->stats_; }
std::uint64_t RinexObsReader::bytes_read() const { return impl_->bytes_read(); }

}  // namespace attcal::gnss
