#pragma once
// extract-profile as a library call: curves of a run at chosen times, their envelopes, and the files
// (CSV envelope, CSV polylines, one VTP per time and a .pvd) that the executable writes.
#include <filesystem>
#include <string>
#include <vector>

#include "curve.hpp"
#include "envelope.hpp"
#include "run.hpp"

namespace sedsph::extract {

/// Default envelope spacing --dx, in units of dr: dr/2 resolves every boundary vertex (spaced about
/// dr apart) without inventing detail between them. Dimensionless.
inline constexpr double kDefaultDxOverDr = 0.5;

struct ProfileAtTime {
  double shiftedTime = 0.0;   // s, relative to the time origin
  FrameEntry frame;           // the frame used (its time is on the run's clock)
  Curve curve;
  Envelope envelope;
};

struct Profile {
  std::filesystem::path pvd;
  CurveSettings settings;
  std::string originSpec;     // as given: seconds or an event name
  double origin = 0.0;        // s on the run's clock
  std::vector<ProfileAtTime> times;
};

/// `times` in the shifted clock ("all" = every frame): "0.1, 0.2" -> {0.1, 0.2}; empty for "all".
/// Throws naming --times when an entry is not a number.
std::vector<double> parseTimes(const std::string& list);

/// `times` empty = every frame. `dx` <= 0 means kDefaultDxOverDr * dr of each frame.
Profile extractProfile(const Run& run, const CurveSettings& settings, const std::vector<double>& times,
                       const std::string& originSpec, double dx);

/// Writes OUT (envelope CSV), OUT-stem.polyline.csv, OUT-stem_NNNN.vtp and OUT-stem.pvd atomically;
/// returns the paths written.
std::vector<std::filesystem::path> writeProfile(const Profile& profile, const std::filesystem::path& out);

/// The default output of extract-profile: RUN/extract/<curve>.csv.
std::filesystem::path defaultProfileOutput(const Run& run, CurveKind kind);

}  // namespace sedsph::extract
