#pragma once
// The study of `seaway waves`: a request (the sea state and the time series, resolved from the
// flags by apps/cmd_waves.cpp) and what it computes: the wave field, its summary, the expected
// largest crest and the recorded time series with the statistics of its record. The report
// (warnings, plot, component table and summary) is apps/waves_report.h.
#include <string>
#include <vector>

#include "ocean/sea_state.h"
#include "ocean/wave_field.h"

namespace seaway::apps {

/// A point of the time series, world coordinates [m] (x east, y north, z up).
struct SeriesPoint {
  double x, y, z;
};

/// What one `seaway waves` run computes, resolved from its flags.
struct WavesRequest {
  ocean::SeaStateSpec spec;         ///< the sea state
  std::string where;                ///< its source: the file, or "command line"
  std::vector<SeriesPoint> points;  ///< the points of the time series (at least one)
  double duration_s = 600.0;        ///< series length [s] (also the crest expectation's record)
  double dt_s = 0.1;                ///< series time step [s]
  double t0_s = 0.0;                ///< series start time [s]
  bool eta = false;                 ///< write η [m] per point
  bool velocity = false;            ///< write u, v, w [m/s] per point
  bool pressure = false;            ///< write p [Pa] per point
  std::string out;                  ///< the time series CSV ("" none)
  std::string plot;                 ///< the PNG of spectrum and η(t) ("" none)
  bool json = false;                ///< the report is one JSON document on stdout
};

/// Statistics of the η record at the first point.
struct RecordStats {
  double hs_m = 0.0;    ///< 4 σ [m]
  double tz_s = 0.0;    ///< mean zero up-crossing period [s] (0: fewer than 2 up-crossings)
  double mean_m = 0.0;  ///< mean [m]
  double max_m = 0.0;   ///< highest η [m]
  double min_m = 0.0;   ///< lowest η [m]
  int upcrossings = 0;  ///< zero up-crossings about the mean
};

/// The outcome of run_waves_study.
struct WavesStudy {
  ocean::WaveField field;         ///< the wave field of the sea state
  ocean::SeaSummary summary;      ///< its summary (Hs, Tp, Tz, Tm01, m0, Σa)
  double expected_crest_m = 0.0;  ///< expected largest crest in duration_s [m] (≤ Σa)
  RecordStats record;             ///< the record at the first point (with out)
  bool short_record = false;      ///< out given and fewer than 2 up-crossings (no Tz)
};

/// Computes the summary and the expected largest crest of field and, with req.out, writes the
/// time series CSV (t [s], then η [m], u, v, w [m/s], p [Pa] per point) and the statistics of
/// its record at the first point.
WavesStudy run_waves_study(const WavesRequest& req, ocean::WaveField field);

}  // namespace seaway::apps
