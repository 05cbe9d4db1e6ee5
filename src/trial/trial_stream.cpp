// SPDX-License-Identifier: MIT
#include "attcal/trial/trial_stream.hpp"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <deque>
#include <exception>
#include <filesystem>
#include <functional>
#include <future>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "attcal/core/error.hpp"
#include "attcal/trial/raw_gnss.hpp"
#include "attcal/io/position_stream.hpp"
#include "attcal/io/sensor_log.hpp"
#include "attcal/time/leap_seconds.hpp"
#include "attcal/trial/vessel_speed.hpp"
#include "channel.hpp"
#include "epoch_grouping.hpp"
#include "trial_steps.hpp"

namespace attcal::trial {
namespace {

constexpr std::size_t kLinesPerChunk = 2048;   // lines a reader parses before handing its records on
constexpr std::size_t kChunksQueued = 4;       // per reader
constexpr std::size_t kEpochsPerBlock = 2048;  // epochs a solver takes at a time

// A position file's times went back: the run is handed to the whole-file reading.
struct TimesGoBack {};

// StreamOptions::epochs threw: the run ends with its exception, not handed on.
struct HandOnFailed {
  std::exception_ptr error;
};

// The sensor's samples could not be spilled to, or read back from, their temporary file: the
// run ends with that error (a whole-file run would keep them in memory instead, silently).
struct SpillFailed {
  std::exception_ptr error;
};

// What a reading thread hands on: items in file order, and the log after the last of them.
template <typename Item, typename Log>
struct Chunk {
  std::vector<Item> items;
  std::uint64_t bytes = 0;  // of the file, read by the end of this chunk
  std::optional<Log> log;
};

// One input file read on a thread of its own into a channel of chunks.
template <typename Stream, typename Item, typename Log>
class Reader {
 public:
  using Open = std::function<Stream()>;

  explicit Reader(Open open) : channel_(kChunksQueued), thread_([this, open = std::move(open)] { run(open); }) {}
  ~Reader() {
    channel_.cancel();
    thread_.join();
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  // The next item, valid until the next call; nullptr at the end (log() is then set). Rethrows
  // the reader's error.
  const Item* next() {
    while (index_ >= chunk_.items.size()) {
      if (chunk_.log) return nullptr;
      if (!channel_.take(chunk_)) return nullptr;  // cancelled
      index_ = 0;
      items_taken_ += chunk_.items.size();
    }
    return &chunk_.items[index_++];
  }
  // How many items a file of `file_bytes` bytes holds, from those read so far (0 before any).
  std::size_t estimate_items(std::uint64_t file_bytes) const {
    if (chunk_.bytes == 0) return 0;
    return static_cast<std::size_t>(static_cast<double>(items_taken_) * static_cast<double>(file_bytes) /
                                    static_cast<double>(chunk_.bytes));
  }
  // After next() returned nullptr.
  Log& log() { return *chunk_.log; }
  std::uint64_t bytes_read() const { return bytes_.load(std::memory_order_relaxed); }

 private:
  void run(const Open& open) {
    try {
      Stream stream = open();
      while (true) {
        Chunk<Item, Log> c;
        c.items.reserve(kLinesPerChunk);
        const bool more = stream.read(c.items, kLinesPerChunk);
        c.bytes = stream.bytes_consumed();
        bytes_.store(c.bytes, std::memory_order_relaxed);
        if (!more) c.log = stream.finish();
        const bool last = c.log.has_value();
        if (!channel_.put(std::move(c)) || last) break;
      }
      channel_.close();
    } catch (...) {
      channel_.fail(std::current_exception());
    }
  }

  detail::Channel<Chunk<Item, Log>> channel_;
  Chunk<Item, Log> chunk_;
  std::size_t index_ = 0;
  std::size_t items_taken_ = 0;
  std::atomic<std::uint64_t> bytes_{0};
  std::thread thread_;
};

// The sensor log read, with its samples' span on their own scale.
struct SensorRead {
  io::SensorLog log;
  RecordSpan samples;
};

// The sensor's samples with their stamps taken to GPST, like the GNSS epochs.
class SensorOnGpst {
 public:
  explicit SensorOnGpst(io::SensorStream stream) : stream_(std::move(stream)) {}
  bool read(std::vector<attitude::AttitudeSample>& out, std::size_t lines) {
    const std::size_t first = out.size();
    const bool more = stream_.read(out, lines);
    for (std::size_t i = first; i < out.size(); ++i) {
      span_.add(out[i].time);
      out[i].time = to_gpst(out[i].time);
    }
    return more;
  }
  SensorRead finish() { return {stream_.finish(), span_}; }
  std::uint64_t bytes_consumed() const { return stream_.bytes_consumed(); }

 private:
  io::SensorStream stream_;
  RecordSpan span_;
};

using PositionReader = Reader<io::PositionStream, io::PositionRecord, io::PositionLog>;
using SensorReader = Reader<SensorOnGpst, attitude::AttitudeSample, SensorRead>;

// A block of assembled epochs, solved by a worker.
struct EpochBlock {
  std::size_t antennas = 0;
  std::vector<Time> time;
  std::vector<io::PositionRecord> records;  // antennas per epoch; filled[] says which are there
  std::vector<unsigned char> filled;
  std::vector<attitude::EpochAttitude> epochs;  // the solutions
  std::vector<Eigen::MatrixXd> sensitivity;    // per epoch, J where solved and wanted
  std::vector<Eigen::Vector2d> antenna1_lat_lon_deg;  // per epoch, where solved and the track is wanted
  std::promise<void> solved;
};

// With a sensor to compare: the survey sensitivity and antenna 1's track (for report.html).
struct SolveSettings {
  AntennaGeometry geometry;
  SolveOptions solve;
  bool with_sensor = false;
};

void solve_block(EpochBlock& b, const SolveSettings& s) {
  const std::size_t n = b.time.size();
  b.epochs.reserve(n);
  b.sensitivity.resize(n);
  GnssEpoch g;
  g.antenna.resize(b.antennas);
  if (s.with_sensor) b.antenna1_lat_lon_deg.resize(n);
  FinalAdjustment adjusted;
  for (std::size_t i = 0; i < n; ++i) {
    g.time = b.time[i];
    for (std::size_t a = 0; a < b.antennas; ++a) {
      g.antenna[a] = b.filled[i * b.antennas + a] ? &b.records[i * b.antennas + a] : nullptr;
    }
    attitude::EpochAttitude& e = b.epochs.emplace_back(solve_epoch(g, s.geometry, s.solve, s.with_sensor ? &adjusted : nullptr));
    if (!s.with_sensor || !e.solved) continue;
    b.sensitivity[i] = detail::epoch_survey_sensitivity(std::move(adjusted.survey_sensitivity), adjusted.antennas, b.antennas);
    b.antenna1_lat_lon_deg[i] = detail::track_point(adjusted.antenna1);
  }
}

// Workers solving the blocks handed to them; each block's promise says when it is done.
class SolverPool {
 public:
  SolverPool(unsigned threads, const SolveSettings& settings) : settings_(settings), jobs_(2 * threads) {
    for (unsigned t = 0; t < threads; ++t) {
      workers_.emplace_back([this] {
        std::shared_ptr<EpochBlock> b;
        while (jobs_.take(b)) {
          try {
            solve_block(*b, settings_);
            b->solved.set_value();
          } catch (...) {
            b->solved.set_exception(std::current_exception());
          }
        }
      });
    }
  }
  ~SolverPool() {
    jobs_.cancel();
    for (std::thread& w : workers_) w.join();
  }
  SolverPool(const SolverPool&) = delete;
  SolverPool& operator=(const SolverPool&) = delete;

  void submit(std::shared_ptr<EpochBlock> b) { jobs_.put(std::move(b)); }

 private:
  SolveSettings settings_;
  detail::Channel<std::shared_ptr<EpochBlock>> jobs_;
  std::vector<std::thread> workers_;
};

std::uint64_t file_size_or_zero(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t n = std::filesystem::file_size(path, ec);
  return ec ? 0 : static_cast<std::uint64_t>(n);
}

// One streamed run: the attitude, and the comparison with the sensor when the survey has one.
class StreamedRun {
 public:
  StreamedRun(const io::Survey& survey, const StreamOptions& options, bool with_sensor)
      : survey_(survey), options_(options), with_sensor_(with_sensor && survey.sensor.has_value()) {}

  TrialRun run() {
    const unsigned threads =
        options_.solver_threads > 0 ? options_.solver_threads : std::max(1u, std::thread::hardware_concurrency());
    SolveSettings settings{antenna_geometry(survey_), solve_options(survey_), with_sensor_};
    attitude_.geometry = settings.geometry;
    min_quality_ = settings.solve.min_quality;
    if (with_sensor_) {
      if (options_.spill_samples) spill_samples();
      aligner_.emplace(detail::align_options(*survey_.sensor));
      comparison_.emplace(*survey_.sensor);
      latency_s_ = survey_.sensor->latency_s;
      attitude_.streamed.emplace();
      attitude_.streamed->spans.resize(survey_.antennas.size());
    }

    const io::PositionReadOptions read = position_read_options(survey_.gnss);
    std::vector<std::unique_ptr<PositionReader>> antennas;
    antenna1_bytes_ = survey_.antennas.empty() ? 0 : file_size_or_zero(survey_.antennas.front().positions);
    if (with_sensor_) sensor_bytes_ = file_size_or_zero(survey_.sensor->file);
    for (const io::SurveyAntenna& a : survey_.antennas) {
      bytes_total_ += file_size_or_zero(a.positions);
      const std::string path = a.positions;
      const io::GnssFormat format = survey_.gnss.format;
      antennas.push_back(std::make_unique<PositionReader>([path, format, read] {
        return io::PositionStream(path, format, read);
      }));
    }
    bytes_total_ += sensor_bytes_;
    antennas_ = &antennas;
    SolverPool pool(threads, settings);
    pool_ = &pool;

    merge_positions(antennas);
    while (!in_flight_.empty()) consume_front();
    for (std::size_t a = 0; a < antennas.size(); ++a) attitude_.positions.push_back(std::move(antennas[a]->log()));
    attitude_.duplicate_records = std::move(grouping_->duplicates());

    if (options_.epochs) attitude_.epochs_handed_on = epochs_;
    TrialRun out;
    if (!with_sensor_) {
      report_progress();
      out.attitude = std::move(attitude_);
      return out;
    }
    if (!sensor_) start_sensor();  // no epoch at all
    if (pending_sample_ != nullptr) push_sample(*pending_sample_);
    while (const attitude::AttitudeSample* s = sensor_->next()) push_sample(*s);
    report_progress();
    calibration::Alignment alignment = aligner_->finish();
    settle(alignment);
    comparison_->finish_into(out);
    comparison_.reset();
    out.attitude = std::move(attitude_);
    out.sensor = std::move(sensor_->log().log);
    out.sensor_samples = sensor_->log().samples;
    sensor_.reset();

    out.solved = std::move(solved_);
    std::vector<double> solved_speed;
    {
      const std::vector<double> speed = speed_->finish();
      speed_.reset();
      solved_speed.reserve(out.solved.size());
      for (const std::size_t number : out.solved.number) solved_speed.push_back(speed[number - 1]);
    }
    const calibration::SurveyPropagation propagation{{}, out.attitude.geometry.survey_sigma_m, std::move(mean_)};
    try {
      // Its inputs read, the run's one source of an InputError is the spilled samples.
      detail::complete_comparison(out, std::move(samples_), alignment, &propagation, std::move(solved_speed),
                                  *survey_.sensor, survey_.soundings, options_.compared);
    } catch (const InputError&) {
      throw SpillFailed{std::current_exception()};
    }
    return out;
  }

 private:
  // A solved epoch given to the aligner, until its alignment is final.
  struct Unsettled {
    std::size_t index;  // in the aligner and in solved_
    Eigen::MatrixXd sensitivity;
  };

  // The antennas' records merged by (time, antenna, file order) into epochs.
  void merge_positions(std::vector<std::unique_ptr<PositionReader>>& antennas) {
    const std::size_t n = antennas.size();
    grouping_.emplace(n, survey_.gnss.max_time_offset_s);
    speed_.emplace(survey_.gnss.max_time_offset_s);
    std::vector<const io::PositionRecord*> head(n, nullptr);
    std::vector<std::int64_t> last_ns(n, std::numeric_limits<std::int64_t>::min());
    for (std::size_t a = 0; a < n; ++a) head[a] = antennas[a]->next();
    const auto close = [this](std::int64_t open_ns, const std::vector<io::PositionRecord>& slots,
                              const std::vector<bool>& filled) { close_epoch(open_ns, slots, filled); };
    while (true) {
      std::size_t pick = n;
      for (std::size_t a = 0; a < n; ++a) {
        if (head[a] != nullptr && (pick == n || head[a]->time.ns() < head[pick]->time.ns())) pick = a;
      }
      if (pick == n) break;
      const io::PositionRecord& r = *head[pick];
      if (r.time.ns() < last_ns[pick]) throw TimesGoBack{};
      last_ns[pick] = r.time.ns();
      if (with_sensor_) {
        attitude_.streamed->spans[pick].add(r.time);
        if (pick == 0 && static_cast<int>(r.quality) <= static_cast<int>(min_quality_)) speed_->add_record(r);
      }
      grouping_->add(pick, r.time.ns(), r.line, r, close);
      head[pick] = antennas[pick]->next();
    }
    grouping_->finish(close);
    submit_block();
  }

  void close_epoch(std::int64_t open_ns, const std::vector<io::PositionRecord>& slots, const std::vector<bool>& filled) {
    if (!block_) {
      block_ = std::make_shared<EpochBlock>();
      block_->antennas = slots.size();
      block_->time.reserve(kEpochsPerBlock);
      block_->records.reserve(kEpochsPerBlock * slots.size());
      block_->filled.reserve(kEpochsPerBlock * slots.size());
    }
    const Time t = filled[0] ? slots[0].time : Time(open_ns, TimeScale::gpst);
    block_->time.push_back(t);
    static const io::PositionRecord kNone = [] {
      io::PositionRecord r;
      r.ecef_m.setZero();
      r.cov_ecef_m2.setZero();
      return r;
    }();
    for (std::size_t a = 0; a < slots.size(); ++a) {
      block_->records.push_back(filled[a] ? slots[a] : kNone);
      block_->filled.push_back(filled[a] ? 1 : 0);
    }
    if (with_sensor_) speed_->add_epoch(t);
    // Time-of-day sentences without a date take the day of the first GNSS epoch.
    if (with_sensor_ && !sensor_) start_sensor(t);
    if (block_->time.size() == kEpochsPerBlock) submit_block();
  }

  void submit_block() {
    if (!block_) return;
    in_flight_.push_back(block_);
    pool_->submit(std::move(block_));
    block_.reset();
    // Enough blocks ahead to keep every solver busy; the rest waits in the readers' channels.
    while (in_flight_.size() > 4) consume_front();
  }

  void start_sensor(std::optional<Time> first_epoch = std::nullopt) {
    io::SensorReadOptions o = sensor_read_options(*survey_.sensor);
    if (!o.has_date && first_epoch) o.date_reference = *first_epoch;
    const std::string path = survey_.sensor->file;
    sensor_ = std::make_unique<SensorReader>([path, o] { return SensorOnGpst(io::SensorStream(path, o)); });
  }

  // The oldest block in flight, once solved: its epochs into the run in order, the solved ones
  // to the aligner with the sensor samples before them.
  void consume_front() {
    std::shared_ptr<EpochBlock> b = std::move(in_flight_.front());
    in_flight_.pop_front();
    b->solved.get_future().get();
    if (epochs_ == 0) {
      // Room for every epoch at once (one per record of antenna 1, give or take): growing by
      // doubling would hold both copies for a moment.
      const std::size_t room = reserve_for((*antennas_)[0]->estimate_items(antenna1_bytes_));
      if (!options_.epochs) attitude_.epochs.reserve(room);
      if (with_sensor_) {
        solved_.reserve(room);
        attitude_.streamed->antenna1_lat_lon_deg.reserve(room);
        comparison_->reserve(room);
        speed_->reserve(room);
      }
    }
    for (std::size_t i = 0; i < b->epochs.size(); ++i) {
      attitude::EpochAttitude& e = b->epochs[i];
      const std::size_t number = ++epochs_;
      if (with_sensor_) attitude_.streamed->epochs.add(e.time);
      if (with_sensor_ && e.solved) {
        while (true) {
          if (!pending_sample_) pending_sample_ = sensor_->next();
          if (pending_sample_ == nullptr || !earlier(shifted(*pending_sample_), e.time)) break;
          push_sample(*pending_sample_);
          pending_sample_ = nullptr;
        }
        solved_.add(e, number);  // before its alignment can settle, which compares it
        const std::size_t index = aligner_->add_epoch(e.time);
        unsettled_.push_back({index, std::move(b->sensitivity[i])});
        settle_ready();
        attitude_.streamed->antenna1_lat_lon_deg.push_back(b->antenna1_lat_lon_deg[i]);
      }
      if (options_.epochs) {
        detail::count_epoch(attitude_, e, number);
        hand_on(e);
      } else {
        detail::add_epoch(attitude_, std::move(e));
      }
    }
    report_progress();
  }

  void hand_on(const attitude::EpochAttitude& e) {
    try {
      options_.epochs(e);
    } catch (...) {
      throw HandOnFailed{std::current_exception()};
    }
  }

  Time shifted(const attitude::AttitudeSample& s) const { return s.time.plus_seconds(-latency_s_); }

  static std::size_t reserve_for(std::size_t estimate) { return estimate + estimate / 32 + 1024; }

  // The samples to a temporary file in the system's temporary folder (TMPDIR, else /tmp).
  void spill_samples() {
    try {
      std::error_code error;
      const std::filesystem::path folder = std::filesystem::temp_directory_path(error);
      if (error) {
        throw InputError(std::getenv("TMPDIR") != nullptr ? std::getenv("TMPDIR") : "", 0,
                         "no temporary folder for the sensor's samples (TMPDIR names it): " + error.message());
      }
      samples_ = calibration::SampleStore::spilled_to(folder);
    } catch (const InputError&) {
      throw SpillFailed{std::current_exception()};
    }
  }

  void push_sample(const attitude::AttitudeSample& s) {
    if (samples_.empty()) samples_.reserve(reserve_for(sensor_->estimate_items(sensor_bytes_)));
    aligner_->push(s);
    try {
      samples_.push_back(calibration::sensor_angles(s));
    } catch (const InputError&) {
      throw SpillFailed{std::current_exception()};
    }
    settle_ready();
  }

  // Tables 2 and 3 and the systematic part's mean sensitivity, epoch by epoch as the alignment
  // settles them; the aligner forgets them then.
  void settle_one(const Unsettled& u, const std::optional<calibration::AlignedSample>& aligned) {
    comparison_->add(solved_, u.index, aligned);
    const Eigen::Vector3d d = aligned ? calibration::attitude_difference(*aligned, solved_.series.attitude[u.index])
                                      : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    mean_.add(u.sensitivity, d);
  }
  void settle_ready() {
    while (!unsettled_.empty() && unsettled_.front().index < aligner_->settled()) {
      settle_one(unsettled_.front(), aligner_->at(unsettled_.front().index));
      unsettled_.pop_front();
    }
    aligner_->forget_settled();
  }
  void settle(const calibration::Alignment& alignment) {
    for (const Unsettled& u : unsettled_) settle_one(u, alignment.at_epoch[u.index - alignment.first_epoch]);
    unsettled_.clear();
  }

  void report_progress() {
    if (!options_.progress) return;
    StreamProgress p;
    p.bytes_total = bytes_total_;
    for (const std::unique_ptr<PositionReader>& a : *antennas_) p.bytes_read += a->bytes_read();
    if (sensor_) p.bytes_read += sensor_->bytes_read();
    options_.progress(p);
  }

  const io::Survey& survey_;
  const StreamOptions& options_;
  bool with_sensor_;
  io::PositionQuality min_quality_ = io::PositionQuality::fixed;
  double latency_s_ = 0.0;
  std::uint64_t bytes_total_ = 0;
  std::uint64_t antenna1_bytes_ = 0, sensor_bytes_ = 0;

  std::vector<std::unique_ptr<PositionReader>>* antennas_ = nullptr;
  SolverPool* pool_ = nullptr;
  std::optional<detail::EpochGrouping<io::PositionRecord>> grouping_;
  std::optional<VesselSpeed> speed_;
  std::shared_ptr<EpochBlock> block_;
  std::deque<std::shared_ptr<EpochBlock>> in_flight_;
  AttitudeRun attitude_;
  std::size_t epochs_ = 0;  // epochs taken from the solvers
  SolvedEpochs solved_;     // with a sensor

  std::unique_ptr<SensorReader> sensor_;
  const attitude::AttitudeSample* pending_sample_ = nullptr;
  std::optional<calibration::SensorAligner> aligner_;
  std::optional<detail::EpochComparison> comparison_;
  calibration::SampleStore samples_;  // on GPST, for the diagnostics
  std::deque<Unsettled> unsettled_;
  calibration::SensitivityMean mean_;
};

}  // namespace

gnss::ObservationProgress observation_progress(const StreamOptions& options) {
  if (!options.progress) return {};
  return [&options](std::uint64_t bytes_read, std::uint64_t bytes_total) { options.progress({bytes_read, bytes_total}); };
}

TrialRun stream_trial(const io::Survey& survey, const StreamOptions& options) {
  // Raw observations go through the carrier-phase filter epoch by epoch (raw_gnss.hpp).
  if (survey.sensor && survey.gnss.format == io::GnssFormat::rinex)
    return run_trial(survey, run_raw_attitude(survey, observation_progress(options)));
  if (!survey.sensor) return run_trial(survey);
  try {
    return StreamedRun(survey, options, true).run();
  } catch (const TimesGoBack&) {
  } catch (const InputError&) {
  } catch (const HandOnFailed& f) {
    std::rethrow_exception(f.error);
  } catch (const SpillFailed& f) {
    std::rethrow_exception(f.error);
  }
  return run_trial(survey);
}

AttitudeRun stream_attitude(const io::Survey& survey, const StreamOptions& options) {
  if (survey.gnss.format == io::GnssFormat::rinex) return run_raw_attitude(survey, observation_progress(options));
  try {
    return StreamedRun(survey, options, false).run().attitude;
  } catch (const TimesGoBack&) {
  } catch (const InputError&) {
  } catch (const HandOnFailed& f) {
    std::rethrow_exception(f.error);
  } catch (const SpillFailed& f) {
    std::rethrow_exception(f.error);
  }
  return run_attitude(survey);
}

}  // namespace attcal::trial
