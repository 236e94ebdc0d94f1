#pragma once
// The recorder: every vessel's 6-DOF pose and velocity, controls, actuator state and the wave
// elevation at G, then one column group per force element of the vessel (its name: the
// element's, engine/standard_elements.h; its wrench about G in body axes), one CSV row per
// recording interval (columns: docs/engine.md, "Recording"). A new element gets its columns
// by itself.
// The file is written to a temporary file beside the target, flushed at least once per
// wall-clock second (so a crash loses little), and renamed into place by commit() — also
// after a failed run, so what was recorded survives; destroyed without commit() the
// temporary is removed (core/atomic_file.h). Numbers are written with std::to_chars (the
// shortest text that reads back to the same double), so equal states give equal bytes.
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "engine/world.h"
#include "ocean/angles.h"

namespace seaway::sim {

/// Roll, pitch and compass heading of R_WB: the one conversion, ocean/angles.h.
using ocean::Attitude;
using ocean::attitude_of;

/// The CSV header for the world's vessels (names prefix the columns: "<vessel>.x_m").
std::string recording_header(const engine::World& world);

/// The columns every vessel has, in CSV order, without the "<vessel>." prefix: kinematics,
/// controls, actuator state, η at G (what golden trajectories may compare: sim/golden.h).
std::vector<std::string> recording_columns();

/// Vessel i's columns in CSV order: recording_columns(), then "<element>_Fx_N" … "_Mz_Nm" for
/// each of its force elements in the order they are summed.
std::vector<std::string> recording_columns(const engine::World& world, int i);

/// Appends vessel i's values in the order (and units) of recording_columns(world, i).
void append_recording_values(const engine::World& world, int i, std::vector<double>& out);

class Recorder {
 public:
  Recorder(const std::filesystem::path& file, const engine::World& world);
  /// Appends one row for the world's current state (nothing when that time is already the
  /// last row); flushes when a wall-clock second has passed since the last flush and throws
  /// Error at the first failed write.
  void record(const engine::World& world);
  /// Flushes and renames into place.
  void commit();
  std::size_t rows() const { return rows_; }

 private:
  AtomicFile out_;
  std::string line_;
  std::vector<double> values_;
  std::size_t rows_ = 0;
  double last_time_ = 0.0;  ///< time of the last row (a state is recorded once)
  std::chrono::steady_clock::time_point last_flush_;
};

}  // namespace seaway::sim
