#include "scene/scene_reader.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/constants.hpp"

namespace sedsph {

namespace {

std::string numberText(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

Box readBox(const Params& t, std::string_view key) {
  const Params b = t.table(key);
  Box box{b.vec2("min"), b.vec2("max")};
  b.finish();
  if (!(box.min[0] < box.max[0] && box.min[1] < box.max[1]))
    t.fail(key, "needs min < max in both x and z (zero or negative size)");
  return box;
}

Region readRegion(const Params& t) {
  Region r;
  const bool hasBox = t.has("box"), hasPolygon = t.has("polygon");
  if (hasBox == hasPolygon) t.fail("needs exactly one of 'box' or 'polygon'");
  if (hasBox) {
    r.box = readBox(t, "box");
    return r;
  }
  r.polygon = t.points("polygon");
  if (r.polygon.size() < 3) t.fail("polygon", "needs at least 3 points");
  if (auto e = selfIntersection(r.polygon, true))
    t.fail("polygon", "edges " + std::to_string((*e)[0] + 1) + " and " + std::to_string((*e)[1] + 1) +
                          " intersect: the polygon must be simple (not self-intersecting)");
  const Box b = r.bounds();
  if (!(b.min[0] < b.max[0] && b.min[1] < b.max[1])) t.fail("polygon", "has zero area");
  return r;
}

void readResolution(const Params& root, Scene& s) {
  const Params r = root.table("resolution");
  s.dr = r.positive("dr");
  s.hOverDr = r.positive("h_over_dr", constants::kPaperHOverDr);
  // h / dr within [0.75, 4]: below, the support 2h = 1.5 dr barely reaches the diagonal neighbours at
  // 1.41 dr; above, a particle has pi (2h / dr)^2 = 200 neighbours and more (the paper's 1.2: 18), so the
  // pair list and its cost grow past any use (1e6 filled the memory with all pairs).
  constexpr double kMinHOverDr = 0.75, kMaxHOverDr = 4.0;
  if (!(s.hOverDr >= kMinHOverDr && s.hOverDr <= kMaxHOverDr))
    r.fail("h_over_dr", "must lie in [0.75, 4] (the paper: 1.2); got " + numberText(s.hOverDr));
  const std::string k = r.choice("kernel", {"cubic_spline", "wendland_c2"}, "cubic_spline");
  s.kernel = parseKernelType(k);
  s.neighboursPerStep = r.choice("neighbour_search", {"per_step", "per_evaluation"}, "per_step") == "per_step";
  s.fusedPairLoops = r.choice("pair_loops", {"fused", "per_effect"}, "fused") == "fused";
  r.finish();
}

/// Range of the Tait exponent: from 1 (isothermal) past the 7 of water (paper eq 20; Monaghan 1994) to 10;
/// far stiffer exponents only make the equation of state blow up. Dimensionless.
constexpr double kTaitGammaMin = 1.0, kTaitGammaMax = 10.0;
/// Relative slack on "a whole number of dr" for the period, against the round-off of decimal input.
constexpr double kPeriodLatticeTolerance = 1e-6;

void readDomain(const Params& root, Scene& s) {
  auto d = root.optionalTable("domain");
  if (!d) return;
  if (auto px = d->optionalVec2("periodic_x")) {
    const double length = (*px)[1] - (*px)[0];
    if (!(std::isfinite((*px)[0]) && std::isfinite((*px)[1]) && length > 0.0))
      d->fail("periodic_x", "needs [x0, x1] with finite x0 < x1 (m)");
    const double cells = length / s.dr;
    if (std::abs(cells - std::round(cells)) > kPeriodLatticeTolerance * cells)
      d->fail("periodic_x", "the period " + numberText(length) + " m must be a whole number of dr = " +
                                numberText(s.dr) + " m, so that the lattice continues across the seam");
    s.periodic = {(*px)[0], std::round(cells) * s.dr};
  }
  d->finish();
}

void readPhases(const Params& root, Scene& s) {
  const Params phases = root.table("phases");
  for (auto& [name, t] : phases.tables()) {
    PhaseSpec p;
    p.name = name;
    p.rho0 = t.positive("rho0");
    const bool hasNu = t.has("nu"), hasMu = t.has("mu");
    if (hasNu && hasMu) t.fail("give either 'nu' (m^2/s) or 'mu' (Pa s), not both");
    if (!hasNu && !hasMu) t.fail("missing viscosity: give 'nu' (kinematic, m^2/s) or 'mu' (dynamic, Pa s)");
    p.nu = hasNu ? t.number("nu") : t.number("mu") / p.rho0;
    if (p.nu < 0.0) t.fail(hasNu ? "nu" : "mu", "must be >= 0");
    p.maxDensityDeviation = t.positive("max_density_deviation", constants::kMaxDensityDeviation);
    p.params = t;
    s.phases.push_back(std::move(p));
  }
  if (s.phases.empty()) phases.fail("defines no phase");
  if (s.phases.size() > 32) phases.fail("more than 32 phases");
}

void readFills(const Params& root, Scene& s) {
  const Params fills = root.table("fill");
  for (auto& [name, t] : fills.tables()) {
    FillSpec f;
    f.name = name;
    const std::string phase = t.string("phase");
    const int idx = s.phaseIndex(phase);
    if (idx < 0) t.fail("phase", "phase '" + phase + "' is not defined; phases: " + s.phaseList());
    f.phase = static_cast<std::uint8_t>(idx);
    f.region = readRegion(t);
    const bool enabled = t.boolean("enabled", true);  // a variant may switch off a fill of its base
    t.finish();
    if (enabled) s.fills.push_back(std::move(f));
  }
}

/// Walls a scene may have: each is a body with a one-byte id, 1..255 (0 marks fluid and no body).
constexpr std::size_t kMaxWalls = 255;

void readWalls(const Params& root, Scene& s) {
  auto walls = root.optionalTable("wall");
  if (!walls) return;
  for (auto& [name, t] : walls->tables()) {
    if (s.walls.size() == kMaxWalls)
      t.fail("is wall " + std::to_string(kMaxWalls + 1) + "; a scene may have at most " + std::to_string(kMaxWalls) +
             " walls (a wall's body id is one byte)");
    WallSpec w;
    w.name = name;
    const bool hasLine = t.has("polyline"), hasBox = t.has("box");
    if (hasLine == hasBox) t.fail("needs exactly one of 'polyline' (a wall surface) or 'box' (a solid block)");
    if (hasBox) {
      w.box = readBox(t, "box");
    } else {
      w.polyline = t.points("polyline");
      if (w.polyline.size() < 2) t.fail("polyline", "needs at least 2 points");
      for (std::size_t k = 0; k + 1 < w.polyline.size(); ++k)
        if (w.polyline[k] == w.polyline[k + 1]) t.fail("polyline", "repeats point " + std::to_string(k + 1));
      if (auto e = selfIntersection(w.polyline, false))
        t.fail("polyline", "segments " + std::to_string((*e)[0] + 1) + " and " + std::to_string((*e)[1] + 1) +
                               " intersect");
      w.fluidOnLeft = t.choice("fluid_side", {"left", "right"}, "left") == "left";
      w.layers = static_cast<int>(t.integer("layers", constants::kWallLayers));
      if (w.layers < 1) t.fail("layers", "must be >= 1");
    }
    t.finish();
    s.walls.push_back(std::move(w));
  }
}

void readTime(const Params& root, Scene& s) {
  const Params t = root.table("time");
  s.time.end = t.positive("end");
  s.time.scheme = t.choice("scheme", {"predictor_corrector", "one_evaluation"}, "predictor_corrector") == "one_evaluation"
                      ? TimeScheme::OneEvaluation
                      : TimeScheme::PredictorCorrector;
  s.time.cfl = t.positive("cfl", constants::kCflFactor);
  s.time.viscousFactor = t.positive("viscous_factor", constants::kViscousDtFactor);
  s.time.forceFactor = t.positive("force_factor", constants::kForceDtFactor);
  if (t.has("dt")) s.time.fixedDt = t.positive("dt");
  s.time.outputInterval = t.positive("output_interval");
  s.time.outputTimes = t.numbers("output_times");
  for (std::size_t k = 0; k < s.time.outputTimes.size(); ++k)
    if (!(s.time.outputTimes[k] > 0.0) || (k > 0 && !(s.time.outputTimes[k] > s.time.outputTimes[k - 1])))
      t.fail("output_times", "must be positive and increasing (s)");
  s.time.sortInterval = static_cast<int>(t.integer("sort_interval", 10));
  if (s.time.sortInterval < 1) t.fail("sort_interval", "must be >= 1 (steps)");
  t.finish();
}

void readOutput(const Params& root, Scene& s) {
  auto o = root.optionalTable("output");  // no fields listed: Simulation takes its defaults
  if (!o) return;
  if (o->has("fields")) s.output.fields = o->strings("fields");
  s.output.float64 = o->choice("precision", {"float32", "float64"}, "float32") == "float64";
  s.output.compressionLevel = static_cast<int>(o->integer("compression_level", 1));
  if (s.output.compressionLevel < 1 || s.output.compressionLevel > 9)
    o->fail("compression_level", "must be 1..9 (zlib level)");
  s.output.checkpointsKept = static_cast<int>(o->integer("checkpoints_kept", 2));
  if (s.output.checkpointsKept < 1) o->fail("checkpoints_kept", "must be >= 1");
  s.output.gatherBelow = o->integer("gather_below", OutputSpec::kDefaultGatherBelow);
  if (s.output.gatherBelow < 0) o->fail("gather_below", "must be >= 0 (particles; 0: always in pieces)");
  o->finish();
}

}  // namespace

int Scene::phaseIndex(const std::string& name) const {
  for (std::size_t k = 0; k < phases.size(); ++k)
    if (phases[k].name == name) return static_cast<int>(k);
  return -1;
}

std::string Scene::phaseList() const {
  std::string out;
  for (const auto& p : phases) out += (out.empty() ? "" : ", ") + p.name;
  return out;
}

const WallSpec* Scene::wall(const std::string& name) const {
  for (const auto& w : walls)
    if (w.name == name) return &w;
  return nullptr;
}

Scene sceneFromParams(const Params& root) {
  Scene s;
  s.root = root;
  s.path = root.path();
  s.caseName = std::filesystem::path(s.path).parent_path().filename().string();
  if (auto c = root.optionalTable("case")) {
    s.caseName = c->string("name", s.caseName);
    s.title = c->string("title", "");
    c->string("description", "");
    c->finish();
  }
  readResolution(root, s);
  readDomain(root, s);
  if (auto env = root.optionalTable("environment")) {
    s.gravity = env->optionalVec2("gravity").value_or(s.gravity);
    env->finish();
  }
  if (auto eos = root.optionalTable("eos")) {
    s.eos.gamma = eos->positive("gamma", constants::kTaitGamma);
    if (!(s.eos.gamma >= kTaitGammaMin && s.eos.gamma <= kTaitGammaMax))
      eos->fail("gamma", "must lie in [1, 10] (Tait exponent; 7 for water, paper eq 20)");
    if (eos->has("c0")) s.eos.c0 = eos->positive("c0");
    s.eos.soundSpeedFactor = eos->positive("sound_speed_factor", constants::kSoundSpeedFactor);
    if (eos->has("velocity_scale")) s.eos.velocityScale = eos->positive("velocity_scale");
    eos->finish();
  }
  if (auto init = root.optionalTable("initial")) {
    s.initialPressure = init->choice("pressure", {"hydrostatic", "zero"}, "hydrostatic") == "hydrostatic"
                            ? InitialPressure::Hydrostatic
                            : InitialPressure::Zero;
    init->finish();
  }
  readPhases(root, s);
  readFills(root, s);
  readWalls(root, s);
  readTime(root, s);
  readOutput(root, s);
  if (s.time.fixedDt && *s.time.fixedDt > s.time.outputInterval)
    root.table("time").fail("dt", "(" + numberText(*s.time.fixedDt) + " s) is longer than output_interval (" +
                                      numberText(s.time.outputInterval) + " s): frames are written at the output "
                                      "times, so no step can be longer");
  if (const double o = s.time.outputInterval; o > s.time.end)
    root.table("time").fail("output_interval", "(" + numberText(o) + " s) is longer than end (" +
                                                    numberText(s.time.end) + " s)");
  for (auto& [name, t] : root.table("effects").tables()) s.effects.push_back({name, t});
  s.phaseInUse.assign(s.phases.size(), false);
  for (const auto& f : s.fills) s.phaseInUse[f.phase] = true;
  for (const auto& name : root.table("effects").stringValues())
    if (const int k = s.phaseIndex(name); k >= 0) s.phaseInUse[static_cast<std::size_t>(k)] = true;
  for (const auto& p : s.phases)
    for (const auto& name : p.params.stringValues())
      if (const int k = s.phaseIndex(name); k >= 0 && name != p.name) s.phaseInUse[static_cast<std::size_t>(k)] = true;
  root.finish();
  return s;
}

Scene readScene(const std::string& path) { return sceneFromParams(Params::parseFile(path)); }

}  // namespace sedsph
