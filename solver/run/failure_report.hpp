#pragma once
// What an unstable run leaves in RUN/failure/ beside its diagnosis (docs/output-format.md): the offenders'
// file and the sentence of the replay that names an effect; shared by the run on one rank and on several.
#include <string>

#include "engine/simulation.hpp"
#include "engine/watchdog.hpp"

namespace sedsph {

/// `path`: the watchdog's offenders and their neighbours (ghosts included on several ranks), every field in
/// float64, at time t (s). Nothing is written when there are none. Throws IoError.
void writeOffenders(const std::string& path, const Simulation& sim, const WatchdogFailure& f, double t);

/// What the replay of the failed step's first evaluation from tStart (s) found: `culprit` the first effect
/// to produce a non-finite value ("" none); `replayed` false when the particles changed after the step.
std::string replaySentence(bool replayed, const std::string& culprit, double tStart);

}  // namespace sedsph
