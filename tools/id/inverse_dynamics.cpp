#include "tools/id/inverse_dynamics.h"

#include <chrono>
#include <memory>
#include <optional>

#include "core/error.h"
#include "core/io/storage.h"
#include "core/io/xml.h"
#include "core/log.h"
#include "core/model/osim_reader.h"
#include "tools/external_loads.h"
#include "tools/id/body_forces.h"
#include "tools/id/coordinate_motion.h"
#include "tools/id/force_selection.h"

namespace kinesim {

namespace {

const char* const kGenForceTableName = "Inverse Dynamics Generalized Forces";
const char* const kBodyForceTableName = "Inverse Dynamics Body Forces at Specified Joints";

std::vector<std::string> makeGenForceLabels(const Model& model) {
  std::vector<std::string> labels;
  for (int c : model.getCoordinatesInTreeOrder()) {
    const CoordinateDescription& cd = model.getDescription().coordinates[c];
    labels.push_back(cd.name + (cd.motionType == MotionType::Rotational ? "_moment" : "_force"));
  }
  return labels;
}

std::string describeTool(const InverseDynamicsSettings& s) {
  return s.setupPath.empty() ? "InverseDynamicsTool '" + s.name + "'" : s.setupPath;
}

std::optional<ExternalLoads> makeExternalLoads(const InverseDynamicsSettings& s,
                                               const Model& model) {
  if (s.externalLoadsFile.empty() || s.externalLoadsFile == "Unassigned") {
    log::info("No external loads will be applied (external loads file not specified).");
    return std::nullopt;
  }
  const ExternalLoadsDescription d = readExternalLoads(s.resolvePath(s.externalLoadsFile));
  std::optional<ExternalLoads> loads;
  loads.emplace(model, d, readStorage(d.getDataFilePath()));
  log::info("External loads: " + std::to_string(loads->getNumForces()) + " force(s) from " +
            d.sourcePath + " (data " + d.getDataFilePath() + ").");
  return loads;
}

}  // namespace

InverseDynamicsResults run(const InverseDynamicsSettings& settings,
                           const ProgressCallback& progress) {
  log::info("Running tool " + settings.name + "...");
  if (settings.modelFile.empty())
    throw Error(describeTool(settings) + ": no <model_file> is given.");
  if (settings.coordinatesFile.empty() || settings.coordinatesFile == "Unassigned")
    throw Error(describeTool(settings) +
                ": no <coordinates_file> is given; name the motion (.mot or .sto) to analyse.");
  OsimReadOptions options;
  options.findMeshes = false;  // display only
  const std::unique_ptr<Model> model = loadModel(settings.resolvePath(settings.modelFile), options);
  log::info("Loaded model " + model->getName() + " from file " +
            settings.resolvePath(settings.modelFile));
  const std::string coordinatesPath = settings.resolvePath(settings.coordinatesFile);
  const Table coordinates = readStorage(coordinatesPath);
  log::info("Read coordinates " + coordinatesPath + " (" +
            std::to_string(coordinates.getNumRows()) + " rows, " +
            std::to_string(coordinates.getNumColumns()) + " columns).");
  return run(settings, *model, coordinates, progress);
}

InverseDynamicsResults run(const InverseDynamicsSettings& settings, const Model& model,
                           const Table& coordinates, const ProgressCallback& progress,
                           const InverseDynamicsSolverOptions& options) {
  const std::string context = describeTool(settings);
  const ForceSelection forces = selectForces(model, settings.forcesToExclude);
  requireSimulatedForces(model, forces, context);
  const std::optional<ExternalLoads> loads = makeExternalLoads(settings, model);
  const std::string source = settings.coordinatesFile.empty()
                                 ? std::string("coordinates")
                                 : settings.resolvePath(settings.coordinatesFile);
  const CoordinateTrajectories motion = prepareCoordinateTrajectories(
      model, coordinates, settings.lowpassCutoffFrequency, settings.timeRange, source);

  InverseDynamicsSolver solver(model, forces, loads ? &*loads : nullptr, options);
  InverseDynamicsResults results;
  results.correctedBodies = solver.getCorrectedBodies();
  for (const std::string& b : results.correctedBodies)
    log::info("Body '" + b +
              "': its inertia in the model file breaks the triangle inequality; "
              "inverse dynamics uses the file's inertia exactly (through a correction term), "
              "as OpenSim does.");
  const JointBodyForces bodyForces(model, settings.jointsToReportBodyForces);

  const int n = model.getNumCoordinates();
  const int frames = static_cast<int>(motion.times.size());
  results.generalizedForces = Table(makeGenForceLabels(model));
  results.generalizedForces.setName(kGenForceTableName);
  results.generalizedForces.setInDegrees(false);
  results.generalizedForces.reserveRows(frames);
  results.bodyForces = Table(bodyForces.getLabels());
  results.bodyForces.setName(kBodyForceTableName);
  results.bodyForces.setInDegrees(false);
  if (!bodyForces.isEmpty()) results.bodyForces.reserveRows(frames);

  // Everything the frame loop touches is allocated here.
  std::vector<double> q(n), u(n), udot(n), tau(n);
  std::vector<double> body(bodyForces.getLabels().size());
  const auto start = std::chrono::steady_clock::now();
  for (int f = 0; f < frames; ++f) {
    const double t = motion.times[f];
    motion.evaluate(t, q.data(), u.data(), udot.data());
    solver.solve(t, q.data(), u.data(), udot.data(), tau.data());
    results.generalizedForces.appendRow(t, tau.data());
    if (!bodyForces.isEmpty()) {
      bodyForces.calc(solver.getState(), solver.getResidual(), body.data());
      results.bodyForces.appendRow(t, body.data());
    }
    if (progress)
      reportProgress(progress, (f + 1.0) / frames,
                     "frame " + std::to_string(f + 1) + " of " + std::to_string(frames),
                     "Inverse dynamics");
  }
  results.solveSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  results.frames = frames;
  log::info("InverseDynamicsTool: " + std::to_string(frames) + " time frames in " +
            xml::formatNumber(std::round(results.solveSeconds * 1e6) / 1e3) + " millisecond(s).");
  return results;
}

std::vector<std::string> writeInverseDynamicsResults(const InverseDynamicsSettings& settings,
                                                     const InverseDynamicsResults& results) {
  std::vector<std::string> written;
  const std::string genPath = settings.getGenForceOutputPath();
  writeStorage(genPath, results.generalizedForces);
  log::info("Wrote " + genPath);
  written.push_back(genPath);
  if (results.bodyForces.getNumColumns() > 0) {
    const std::string bodyPath = settings.getBodyForcesOutputPath();
    writeStorage(bodyPath, results.bodyForces);
    log::info("Wrote " + bodyPath);
    written.push_back(bodyPath);
  }
  return written;
}

}  // namespace kinesim
