// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Broadcast navigation data as RINEX navigation files give it: Keplerian ephemerides (GPS
/// LNAV, Galileo I/NAV and F/NAV, BeiDou D1/D2, QZSS LNAV, NavIC), GLONASS state vectors, and
/// the header's ionosphere and time-system parameters. Units are SI (seconds, metres, radians,
/// rad/s); times are GPST instants (time_systems.hpp), week-relative times as in the message.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "attcal/gnss/read_report.hpp"
#include "attcal/gnss/satellite.hpp"
#include "attcal/time/time.hpp"

namespace attcal::gnss {

/// One Keplerian broadcast ephemeris, the fields of a RINEX 3.04 navigation record of GPS,
/// Galileo, BeiDou, QZSS or NavIC (RINEX 2: GPS). The clock polynomial is referenced to toc, the
/// orbit to toe.
struct KeplerEphemeris {
  SatelliteId sat;
  Time toc;                  ///< clock reference epoch, GPST
  Time toe;                  ///< reference epoch of the ephemeris, GPST
  double toe_seconds = 0.0;  ///< toe in seconds of the system's week (BDT week for BeiDou), s
  int week = 0;              ///< the system's week of toe (GPS week for GPS, Galileo, QZSS; BDT week)
  double af0 = 0.0;          ///< clock bias, s
  double af1 = 0.0;          ///< clock drift, s/s
  double af2 = 0.0;          ///< clock drift rate, s/s^2
  double iode = 0.0;         ///< IODE (GPS, QZSS), IODnav (Galileo), AODE (BeiDou)
  double crs = 0.0, crc = 0.0;  ///< orbit radius harmonic corrections, m
  double cus = 0.0, cuc = 0.0;  ///< argument of latitude harmonic corrections, rad
  double cis = 0.0, cic = 0.0;  ///< inclination harmonic corrections, rad
  double delta_n = 0.0;      ///< mean motion difference, rad/s
  double m0 = 0.0;           ///< mean anomaly at toe, rad
  double e = 0.0;            ///< eccentricity
  double sqrt_a = 0.0;       ///< square root of the semi-major axis, m^(1/2)
  double omega0 = 0.0;       ///< longitude of the ascending node at the start of the week, rad
  double i0 = 0.0;           ///< inclination at toe, rad
  double omega = 0.0;        ///< argument of perigee, rad
  double omega_dot = 0.0;    ///< rate of right ascension, rad/s
  double idot = 0.0;         ///< rate of inclination, rad/s
  double accuracy_m = 0.0;   ///< URA (GPS, QZSS, BeiDou, NavIC) or SISA (Galileo), m
  int health = 0;            ///< SV health as RINEX writes it (Galileo: the bit field)
  /// Group delays, s. GPS, QZSS, NavIC: [0] TGD. Galileo: [0] BGD E5a/E1, [1] BGD E5b/E1.
  /// BeiDou: [0] TGD1 (B1I/B3I), [1] TGD2 (B2I/B3I).
  std::array<double, 2> group_delay_s{};
  double iodc = 0.0;         ///< IODC (GPS, QZSS), AODC (BeiDou)
  double transmission_seconds = 0.0;  ///< transmission time of the message, s of week
  /// Curve-fit interval, hours: GPS as given (0 or blank: 4 h); QZSS from its flag (0: 2 h);
  /// the window attcal uses for the other systems (constants.hpp).
  double fit_interval_h = 4.0;
  int galileo_data_sources = 0;  ///< Galileo data-source bits: 0 I/NAV E1-B, 1 F/NAV E5a-I, 2 I/NAV E5b-I, 8 and 9 clock for E5a,E1 / E5b,E1
  std::size_t line = 0;          ///< 1-based line of the record in its file

  /// BeiDou GEO satellite (the GEO PRNs are 1-5 and 59-63): its orbit is computed in a frame
  /// inclined by -5 degrees [BDS 5.2.4].
  bool beidou_geo() const {
    return sat.system == System::beidou && (sat.prn <= 5 || sat.prn >= 59);
  }
  /// A Galileo F/NAV ephemeris (data source E5a-I), else I/NAV.
  bool galileo_fnav() const { return (galileo_data_sources & 0x2) != 0; }
};

/// One GLONASS broadcast ephemeris (RINEX 3.04 and 2.11 GLONASS records): the satellite's
/// state at tb in PZ-90, with the luni-solar accelerations, and its clock
/// dt_sv(t) = -tau_n + gamma_n (t - tb) [GLO], in which RINEX stores -tau_n.
struct GlonassEphemeris {
  SatelliteId sat;
  Time toe;                    ///< tb, the reference epoch, GPST (the file gives it on UTC)
  double minus_tau_n = 0.0;    ///< SV clock bias -tau_n, s
  double gamma_n = 0.0;        ///< SV relative frequency bias +gamma_n
  double frame_time_s = 0.0;   ///< message frame time tk, s of the UTC week
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();      ///< PZ-90, m
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();    ///< PZ-90, m/s
  Eigen::Vector3d acceleration_mps2 = Eigen::Vector3d::Zero();  ///< luni-solar, PZ-90, m/s^2
  int health = 0;              ///< Bn (0 healthy)
  int frequency_number = 0;    ///< k, -7..+6 (+13 allowed by RINEX)
  double age_days = 0.0;       ///< age of operational information E, days
  std::size_t line = 0;
};

/// Klobuchar ionosphere coefficients [GPS 20.3.3.5.1.7]: alpha (s, s/semicircle, ...) and beta
/// (s, s/semicircle, ...).
struct KlobucharCoefficients {
  std::array<double, 4> alpha{};
  std::array<double, 4> beta{};
};

/// A TIME SYSTEM CORR (RINEX 3) or DELTA-UTC (RINEX 2) record: a0 + a1 (t - T) of week W.
struct TimeSystemCorrection {
  std::string type;  ///< "GPUT", "GAUT", "GAGP", "BDUT", ... (RINEX 2 DELTA-UTC: "GPUT")
  double a0 = 0.0;   ///< s
  double a1 = 0.0;   ///< s/s
  int reference_seconds = 0;
  int reference_week = 0;
};

/// Everything read from one or more navigation files.
struct NavData {
  std::vector<std::string> sources;  ///< the files, in the order read
  std::optional<KlobucharCoefficients> gps_klobuchar;   ///< GPSA/GPSB, or ION ALPHA/BETA
  std::optional<KlobucharCoefficients> qzss_klobuchar;  ///< QZSA/QZSB
  std::optional<KlobucharCoefficients> beidou_klobuchar;  ///< BDSA/BDSB
  std::optional<std::array<double, 3>> galileo_nequick;   ///< GAL ai0, ai1, ai2 (kept, not used)
  std::vector<TimeSystemCorrection> time_corrections;
  std::optional<int> leap_seconds;
  std::vector<KeplerEphemeris> kepler;
  std::vector<GlonassEphemeris> glonass;
  std::size_t sbas_records = 0;  ///< SBAS records: read and counted, not used
  std::size_t lines = 0;         ///< lines read, headers included
  ReadReport report;             ///< records skipped, with reasons and lines
  /// Labels of header records read without keeping a field, with their count.
  std::vector<std::pair<std::string, std::size_t>> other_records;
};

}  // namespace attcal::gnss
