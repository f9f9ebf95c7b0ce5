// penumbra-batch check SCENE --out DIR [--frame K] [--samples N] [--seed S]
// [--receivers ID,...]: the frame's solution checked against the exact
// reference (meshing/MeshChecks.h). Faces of the discontinuity mesh that
// hold two aspects (a missing event between them) and faces whose
// propagated backprojection differs from the whole clipping; writes
// faces_with_two_aspects.csv, backprojection_differences.csv, summary.json.

#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "AtomicOutput.h"
#include "BatchCommands.h"
#include "BatchCommon.h"
#include "events/EeeCasting.h"
#include "meshing/MeshChecks.h"
#include "meshing/ShadowSolution.h"
#include "scene/SceneError.h"

namespace penumbra::batch {

namespace {

std::string number(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

std::string point(const Vec3& p) { return number(p.x) + "," + number(p.y) + "," + number(p.z); }

}  // namespace

int runCheck(const CheckOptions& options) {
  if (options.samples < 2) throw InputError("--samples must be at least 2 (points compared per face)");
  const Scene scene = loadSceneReportingWarnings(options.scene);
  checkFrame(scene, options.frame);
  const FrameGeometry frame = scene.frame(options.frame);
  std::vector<int> receivers = options.receivers;
  for (int id : receivers)
    if (id < 0 || id >= static_cast<int>(frame.polygons.size()))
      throw InputError(options.scene + ": --receivers: no polygon " + std::to_string(id) + " (the scene has " +
                       std::to_string(frame.polygons.size()) + ")");
  if (receivers.empty())
    for (int id = 0; id < static_cast<int>(frame.polygons.size()); ++id) receivers.push_back(id);
  AtomicDirectory out(options.out);  // before the long work: a bad folder fails at once

  const auto start = std::chrono::steady_clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  MesherOptions mesherOptions;
  mesherOptions.keepHiddenSurfaces = false;  // one frame, never updated
  const ShadowSolution solution(scene, frame, mesherOptions);
  const double solveSeconds = seconds();
  if (options.progress) std::cerr << "check: frame " << options.frame << " solved in " << solveSeconds << " s\n";

  const ReferenceIrradiance reference(scene, frame);
  const double chordBand = kEeeChordTolerance * scene.size;
  const int lights = static_cast<int>(scene.lights.size());
  CompletenessCheck completeness;
  std::size_t done = 0;
  for (int id : receivers) {
    const CompletenessCheck one = checkMeshCompleteness(solution.mesher().mesh(id), reference, lights, options.samples,
                                                        static_cast<unsigned>(options.seed), nullptr, chordBand);
    completeness.faces += one.faces;
    completeness.narrowFaces += one.narrowFaces;
    completeness.bandSamples += one.bandSamples;
    completeness.inconsistent.insert(completeness.inconsistent.end(), one.inconsistent.begin(), one.inconsistent.end());
    if (options.progress && (++done % 64 == 0 || done == receivers.size()))
      std::cerr << "check: completeness, " << done << " of " << receivers.size() << " polygons\n";
  }
  const double completenessSeconds = seconds() - solveSeconds;
  const PropagationCheck propagation = checkAgainstWholeClipping(scene, solution, &receivers, chordBand);
  const double propagationSeconds = seconds() - solveSeconds - completenessSeconds;

  {
    AtomicFile csv(out.file("faces_with_two_aspects.csv"));
    csv.stream() << "polygon_id,face_id,x0,y0,z0,x1,y1,z1\n";
    for (const FaceWithTwoAspects& f : completeness.inconsistent)
      csv.stream() << f.polygonId << ',' << f.faceId << ',' << point(f.first) << ',' << point(f.other) << '\n';
    csv.commit();
  }
  {
    AtomicFile csv(out.file("backprojection_differences.csv"));
    csv.stream() << "polygon_id,face_id,light,x,y,z,propagated,whole_clipping,aspect_differs,near_chord\n";
    for (const AspectDifference& d : propagation.differences)
      csv.stream() << d.polygonId << ',' << d.faceId << ',' << d.light << ',' << point(d.point) << ','
                   << number(d.propagated) << ',' << number(d.clipped) << ',' << (d.keyDiffers ? 1 : 0) << ','
                   << (d.nearChord ? 1 : 0) << '\n';
    csv.commit();
  }
  nlohmann::ordered_json summary;
  summary["scene"] = options.scene;
  summary["frame"] = options.frame;
  summary["receivers"] = receivers.size();
  summary["completeness"] = {{"samples_per_face", options.samples},
                             {"seed", options.seed},
                             {"chord_band_m", chordBand},
                             {"faces", completeness.faces},
                             {"narrow_faces_not_probed", completeness.narrowFaces},
                             {"samples_in_chord_band", completeness.bandSamples},
                             {"faces_with_two_aspects", completeness.inconsistent.size()},
                             {"seconds", completenessSeconds}};
  summary["backprojections"] = {{"aspects", propagation.aspects},
                                {"aspect_differences", propagation.keyDifferences},
                                {"value_differences", propagation.valueDifferences},
                                {"differences_within_chord_band", propagation.nearChord},
                                {"seconds", propagationSeconds}};
  nlohmann::ordered_json examples = nlohmann::ordered_json::array();
  for (const FaceWithTwoAspects& f : completeness.inconsistent) {
    if (examples.size() >= 20) break;
    examples.push_back({{"polygon_id", f.polygonId}, {"face_id", f.faceId}, {"aspect_at_first", f.firstAspect},
                        {"aspect_at_other", f.otherAspect}});
  }
  summary["two_aspect_examples"] = examples;
  summary["solve_seconds"] = solveSeconds;
  {
    AtomicFile json(out.file("summary.json"));
    json.stream() << summary.dump(2) << '\n';
    json.commit();
  }
  out.commit();
  std::cout << "check: " << completeness.inconsistent.size() << " of " << completeness.faces
            << " faces hold two aspects; " << propagation.keyDifferences << " of " << propagation.aspects
            << " backprojections differ from the whole clipping in aspect, " << propagation.valueDifferences
            << " in value (" << propagation.nearChord << " of the differences within the chord band)\n";
  return 0;
}

}  // namespace penumbra::batch
