// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Every physical and system constant of the gnss module, with its unit and normative source.
/// Each system's broadcast orbit must be evaluated with that system's own constants: they differ
/// in the last digits, which is metres at orbit height.
///
/// Sources:
///   [GPS]  IS-GPS-200N, Navstar GPS Space Segment/Navigation User Segment Interfaces (2022).
///   [GAL]  European GNSS (Galileo) Open Service Signal-In-Space ICD, Issue 2.0 (2021),
///          section 5.1 (GST, ephemeris and clock user algorithms).
///   [BDS]  BeiDou Navigation Satellite System Signal In Space ICD, Open Service Signal B1I,
///          Version 3.0 (2019), sections 4 (BDT, CGCS2000) and 5.2.4 (user algorithms).
///   [QZS]  IS-QZSS-PNT-005, Quasi-Zenith Satellite System Interface Specification (2022):
///          the L1 C/A ephemeris is GPS's, with GPS's constants.
///   [GLO]  GLONASS Interface Control Document, Navigational radiosignal in bands L1, L2,
///          Edition 5.1 (2008), sections 3.3 (time, PZ-90) and A.3.1.2 (orbit re-calculation).
///   [RNX]  RINEX, The Receiver Independent Exchange Format, Version 3.04 (IGS/RTCM, 2018).
///
/// Validity windows about the time of ephemeris are attcal's choice where the ICD gives no
/// number; each says so.

namespace attcal::gnss::constants {

// ---- Shared -------------------------------------------------------------------------------
/// Speed of light in vacuum, m/s, exact (SI definition of the metre; the value of [GPS]).
inline constexpr double kSpeedOfLight = 299'792'458.0;

// ---- GPS (and QZSS, whose L1 C/A orbit model is GPS's [QZS]) --------------------------------
/// WGS 84 Earth's gravitational constant for GPS, m^3/s^2 [GPS 20.3.3.4.3, Table 20-IV].
inline constexpr double kGpsMu = 3.986005e14;
/// WGS 84 Earth's rotation rate, rad/s [GPS 20.3.3.4.3, Table 20-IV].
inline constexpr double kGpsOmegaEarth = 7.2921151467e-5;
/// Relativistic clock constant F = -2 sqrt(mu) / c^2, s/m^(1/2) [GPS 20.3.3.3.3.1].
inline constexpr double kGpsRelativityF = -4.442807633e-10;
/// Curve-fit interval of a GPS ephemeris whose fit-interval flag is 0, hours [GPS 20.3.3.4.3.1].
inline constexpr double kGpsDefaultFitHours = 4.0;
/// Curve-fit interval of a QZSS ephemeris whose fit-interval flag is 0, hours [QZS].
inline constexpr double kQzssDefaultFitHours = 2.0;

// ---- Galileo ---------------------------------------------------------------------------------
/// Geocentric gravitational constant, m^3/s^2 [GAL 5.1.1].
inline constexpr double kGalileoMu = 3.986004418e14;
/// Mean angular velocity of the Earth, rad/s [GAL 5.1.1].
inline constexpr double kGalileoOmegaEarth = 7.2921151467e-5;
/// Relativistic clock constant -2 sqrt(mu) / c^2, s/m^(1/2) [GAL 5.1.4].
inline constexpr double kGalileoRelativityF = -4.442807309e-10;
/// Window about t0e in which attcal uses a Galileo ephemeris, hours (attcal's choice: batches
/// are refreshed every 10 minutes and stay accurate for a few hours).
inline constexpr double kGalileoFitHours = 4.0;

// ---- BeiDou ----------------------------------------------------------------------------------
/// Geocentric gravitational constant (CGCS2000), m^3/s^2 [BDS 5.2.4].
inline constexpr double kBeidouMu = 3.986004418e14;
/// Earth's rotation rate (CGCS2000), rad/s [BDS 5.2.4].
inline constexpr double kBeidouOmegaEarth = 7.2921150e-5;
/// Relativistic clock constant -2 sqrt(mu) / c^2, s/m^(1/2) [BDS 5.2.4].
inline constexpr double kBeidouRelativityF = -4.442807309e-10;
/// Inclination of the frame in which GEO orbits are computed: -5 degrees [BDS 5.2.4,
/// the GEO user algorithm], radians.
inline constexpr double kBeidouGeoTiltRad = -5.0 * 3.1415926535898 / 180.0;
/// Window about toe in which attcal uses a BeiDou ephemeris, hours (attcal's choice; the
/// ephemeris is refreshed every hour).
inline constexpr double kBeidouFitHours = 4.0;
/// BDT - GPST, s: BDT began at 2006-01-01T00:00:00 UTC, when GPST - UTC was 14 s [BDS 4].
inline constexpr double kBdtMinusGpstSeconds = -14.0;
/// GPS week number of BDT week 0 (2006-01-01) [BDS 4].
inline constexpr int kBdtWeekZeroInGpsWeeks = 1356;

// ---- GLONASS (PZ-90) -------------------------------------------------------------------------
/// Earth's gravitational constant (PZ-90), m^3/s^2 [GLO A.3.1.2].
inline constexpr double kGlonassMu = 398'600.4418e9;
/// Semi-major axis of the PZ-90 ellipsoid, m [GLO A.3.1.2].
inline constexpr double kGlonassEarthRadius = 6'378'136.0;
/// Second zonal harmonic of the geopotential J2^0 [GLO A.3.1.2].
inline constexpr double kGlonassJ2 = 1'082'625.75e-9;
/// Earth's rotation rate, rad/s [GLO A.3.1.2].
inline constexpr double kGlonassOmegaEarth = 7.292115e-5;
/// GLONASS time - UTC(SU), s [GLO 3.3]. RINEX writes GLONASS epochs on UTC [RNX].
inline constexpr double kGlonassTimeMinusUtcSeconds = 3.0 * 3600.0;
/// Window about tb in which attcal uses a GLONASS ephemeris, minutes: tb is every 30 min
/// [GLO], so an ephemeris serves the 15 min each side of it.
inline constexpr double kGlonassFitMinutes = 30.0;
/// Integration step of the GLONASS equations of motion, s (RK4, [GLO A.3.1.2]); its truncation
/// error over 15 min is below a millimetre (tests/gnss/orbit_reference_test.cpp).
inline constexpr double kGlonassStepSeconds = 60.0;
/// FDMA carriers of frequency number k: f = f0 + k df, Hz [GLO 3.3].
inline constexpr double kGlonassG1Base = 1602.0e6;
inline constexpr double kGlonassG1Step = 0.5625e6;
inline constexpr double kGlonassG2Base = 1246.0e6;
inline constexpr double kGlonassG2Step = 0.4375e6;

// ---- Carrier frequencies, Hz [RNX section 5.1, Table 5] ----------------------------------------
inline constexpr double kFreqL1 = 1575.42e6;   ///< GPS L1, Galileo E1, QZSS L1, BeiDou B1C
inline constexpr double kFreqL2 = 1227.60e6;   ///< GPS L2, QZSS L2
inline constexpr double kFreqL5 = 1176.45e6;   ///< GPS L5, Galileo E5a, QZSS L5, BeiDou B2a, NavIC L5
inline constexpr double kFreqE5b = 1207.14e6;  ///< Galileo E5b, BeiDou B2I and B2b
inline constexpr double kFreqE5 = 1191.795e6;  ///< Galileo E5 (AltBOC), BeiDou B2a+b
inline constexpr double kFreqE6 = 1278.75e6;   ///< Galileo E6, QZSS L6
inline constexpr double kFreqB1I = 1561.098e6; ///< BeiDou B1I
inline constexpr double kFreqB3I = 1268.52e6;  ///< BeiDou B3I
inline constexpr double kFreqG1a = 1600.995e6; ///< GLONASS G1a (CDMA)
inline constexpr double kFreqG2a = 1248.06e6;  ///< GLONASS G2a (CDMA)
inline constexpr double kFreqG3 = 1202.025e6;  ///< GLONASS G3 (CDMA)
inline constexpr double kFreqS = 2492.028e6;   ///< NavIC S

// ---- PZ-90.11 -> ITRF2008 (WGS 84 (G1762) agrees with ITRF2008 at the centimetre) -----------------
/// Seven-parameter transformation, coordinate-frame rotation convention, epoch 2010.0
/// (EPSG 7960, from the parameters the GLONASS operator published with PZ-90.11):
/// X_itrf = T + (1 + ds) R X_pz90 with R = [1 rz -ry; -rz 1 rx; ry -rx 1]. Metres and radians.
inline constexpr double kPz90TxM = -0.003;
inline constexpr double kPz90TyM = -0.001;
inline constexpr double kPz90TzM = 0.000;
inline constexpr double kMasToRad = 3.1415926535897932 / (180.0 * 3600.0 * 1000.0);
inline constexpr double kPz90RxRad = 0.019 * kMasToRad;
inline constexpr double kPz90RyRad = -0.042 * kMasToRad;
inline constexpr double kPz90RzRad = 0.002 * kMasToRad;
inline constexpr double kPz90Scale = 0.0;

}  // namespace attcal::gnss::constants
