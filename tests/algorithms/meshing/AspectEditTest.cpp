// Drettakis–Fiume's edit of a backprojection across one event
// (meshing/AspectEdit.h), against the whole reference clipping: for every
// interior edge of every receiver that carries events of a light (one, or
// several coincident ones: a strip), and no contact,
// the aspect of the face on either side edited from the other's must be the
// clipping's, labels and value. Where the edit refuses, nothing is returned.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>
#include <string>

#include <filesystem>

#include "SceneBuilders.h"
#include "scene/SceneError.h"
#include "scene/SceneLoader.h"
#include "irradiance/ReferenceIrradiance.h"
#include "meshing/AspectEdit.h"
#include "meshing/ShadowSolution.h"

namespace penumbra {
namespace {

using test::SceneBuilder;

struct EditTally {
  std::map<EventType, int> edited, refused;
  std::map<AspectEditRefusal, int> reasons;
  int wrong = 0;
  int severalEdited = 0, severalRefused = 0;  ///< across edges holding several surfaces of the light
  int stripsWithCrossings = 0;  ///< strip edits across EEE surfaces too (an outline crossing the strip)
  int oneSidedStrips = 0;       ///< strip edits with the edge's image outside the light from the neighbour
  std::string examples;
};

std::string describePoint(const Vec3& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.9g, %.9g, %.9g)", p.x, p.y, p.z);
  return text;
}

/// Which edges to cross: by receiver and the edge's first end.
using EdgeFilter = std::function<bool(int polygonId, const Vec3& end)>;

/// Every crossing of an edge with events of a light, both ways, on frame k
/// of `scene`, where `wanted` says so.
EditTally editEveryEventEdgeWhere(const Scene& scene, int k, const EdgeFilter& wanted) {
  MesherOptions options;
  options.backprojection = BackprojectionMethod::Propagate;  // the solution only provides the mesh (propagation is the quicker)
  const ShadowSolution solution(scene, scene.frame(k), options);
  const ReferenceIrradiance reference(scene, solution.frame());
  const auto& surfaces = solution.mesher().surfaces();
  double maximum = 0;
  for (const SolvedFace& face : solution.faces())
    for (const VisibleRegion& aspect : face.aspects) maximum = std::max(maximum, aspect.irradiance);
  const AspectEditContext context(solution.frame(), solution.mesher().topology(), scene.size);
  EditTally tally;
  for (const ReceiverMesh& mesh : solution.mesher().meshes()) {
    std::map<int, Vec3> points;
    for (const MeshFace& face : mesh.faces()) points[face.faceId] = mesh.solvePoint(face);
    for (const MeshEdge& edge : mesh.edges()) {
      if (edge.leftFaceId < 0 || edge.rightFaceId < 0 || edge.leftFaceId == edge.rightFaceId) continue;
      if (!wanted(mesh.polygonId(), toVec3(mesh.chart().lift(edge.a)))) continue;
      for (int l = 0; l < static_cast<int>(scene.lights.size()); ++l) {
        std::vector<const DiscontinuitySurface*> events;
        bool contact = false;
        int surfaceId = -1;
        for (const EdgeSource& source : edge.sources) {
          if (source.surfaceId < 0) continue;
          if (source.lightId < 0) contact = true;
          if (source.lightId != l) continue;
          const DiscontinuitySurface* surface = &surfaces.at(static_cast<std::size_t>(source.surfaceId));
          if (std::find(events.begin(), events.end(), surface) != events.end()) continue;
          events.push_back(surface);
          surfaceId = source.surfaceId;
        }
        if (events.empty() || contact) continue;
        const DiscontinuitySurface& event = *events.front();
        for (const auto& [fromFace, toFace] : {std::pair{edge.leftFaceId, edge.rightFaceId},
                                               std::pair{edge.rightFaceId, edge.leftFaceId}}) {
          const Vec3 from = points.at(fromFace), to = points.at(toFace);
          const VisibleRegion before = reference.visibleRegion(from, mesh.polygonId(), l);
          const VisibleRegion after = reference.visibleRegion(to, mesh.polygonId(), l);
          const AspectEditResult edit =
              editAspectAcrossEvents(before, from, events, scene.lights[l], context, to,
                                 solution.frame().polygons[static_cast<std::size_t>(mesh.polygonId())]);
          if (!edit.aspect) {
            EXPECT_NE(edit.refusal, AspectEditRefusal::None);
            ++tally.refused[event.type];
            if (events.size() > 1) ++tally.severalRefused;
            ++tally.reasons[edit.refusal];
            continue;
          }
          ++tally.edited[event.type];
          if (events.size() > 1) ++tally.severalEdited;
          if (edit.strip && std::any_of(events.begin(), events.end(), [](const DiscontinuitySurface* s) {
                return s->type == EventType::EeeLightEdge;
              }))
            ++tally.stripsWithCrossings;
          if (edit.oneSided) ++tally.oneSidedStrips;
          const bool sameKey = edit.aspect->aspectKey() == after.aspectKey();
          const bool sameValue = std::fabs(edit.aspect->irradiance - after.irradiance) <= 1e-9 * maximum;
          if (!sameKey || !sameValue) {
            ++tally.wrong;
            if (tally.examples.size() < 3000)
              tally.examples += std::string(eventTypeName(event.type)) + " surface " + std::to_string(surfaceId) +
                                " polygon " +
                                std::to_string(mesh.polygonId()) + " face " + std::to_string(fromFace) + " " + describePoint(from) +
                                " -> " + std::to_string(toFace) + " " + describePoint(to) + ": from\n" + before.aspectKey() + "edited\n" +
                                edit.aspect->aspectKey() + "clipping\n" + after.aspectKey();
          }
        }
      }
    }
  }
  return tally;
}

/// The same on receiver `only` alone where that is not -1.
EditTally editEveryEventEdge(const Scene& scene, int k = 0, int only = -1) {
  return editEveryEventEdgeWhere(scene, k, [only](int polygonId, const Vec3&) { return only < 0 || polygonId == only; });
}

std::string describe(const EditTally& tally) {
  std::string out = "edited";
  for (const auto& [type, n] : tally.edited) out += std::string(" ") + eventTypeName(type) + " " + std::to_string(n);
  out += "; refused";
  for (const auto& [type, n] : tally.refused) out += std::string(" ") + eventTypeName(type) + " " + std::to_string(n);
  out += "; several surfaces " + std::to_string(tally.severalEdited) + " edited, " +
         std::to_string(tally.severalRefused) + " refused";
  out += "; why";
  for (const auto& [reason, n] : tally.reasons)
    out += " " + std::to_string(static_cast<int>(reason)) + ":" + std::to_string(n);
  return out;
}

int total(const std::map<EventType, int>& counts) {
  int sum = 0;
  for (const auto& [type, n] : counts) sum += n;
  return sum;
}

TEST(AspectEdit, EqualsTheClippingAcrossEveryEventOfTwoBoxesAndTwoLights) {
  EditTally tally = editEveryEventEdge(test::twoLightsTwoBoxes());
  EXPECT_EQ(tally.wrong, 0) << tally.examples;
  for (EventType type : {EventType::EvLightVertex, EventType::EvLightEdge, EventType::EeeLightEdge})
    EXPECT_GT(tally.edited[type], 20) << eventTypeName(type);
  // Refused (then clipped): edges not separating their faces' points, an
  // edge not a silhouette from a face's point, another object in the
  // changed triangle.
  EXPECT_GT(total(tally.edited) - tally.severalEdited, total(tally.refused) - tally.severalRefused)
      << describe(tally);
  // The boxes' edges parallel to the lights' edges: strip events.
  EXPECT_GT(tally.severalEdited, 50) << describe(tally);
}

// A bar parallel to the light's edges, another turned above it: where the
// upper bar's image crosses the lower bar's strip, the strip's plane holds
// EEE surfaces of the light edge, the lower bar's edge and the upper bar's
// edge; the stretch that changes ends at the crossing.
TEST(AspectEdit, EqualsTheClippingAcrossStripsEndingAtAnotherOutline) {
  SceneBuilder b;
  b.light(test::horizontalRect(-0.5, -0.5, 0.5, 0.5, 2.0, false), 100.0);
  b.object({test::horizontalRect(-2, -2, 2, 2, 0.0, true)});
  b.object(test::boxFaces({-1.0, -0.1, 0.5}, {1.0, 0.1, 0.6}));
  b.object(test::boxFaces({-0.06, -1.0, 1.0}, {0.06, 1.0, 1.05}));
  Scene scene = b.build();
  RigidScaleTransform turned;
  turned.rotationDegrees = 30;
  scene.objects[2].transform = turned;
  scene.size = scene.computeSize();
  EditTally tally = editEveryEventEdge(scene);
  EXPECT_EQ(tally.wrong, 0) << tally.examples;
  EXPECT_GT(tally.stripsWithCrossings, 0) << describe(tally);
}

// The 145-polygon office: boxes on the desk with edges parallel to the
// light's. Seen from faces on one side of a strip's plane, an edge's image
// lies wholly outside the light (no picture of the strip there), from the
// other side across the light's edge; the strip is edited from the face's
// picture alone.
TEST(AspectEdit, EqualsTheClippingAcrossStripsSeenOutsideTheLightFromOneSide) {
  const MeshFileReader noMeshes = [](const std::string& mesh, std::vector<std::string>&) -> std::vector<std::vector<Vec3>> {
    throw SceneError(mesh + ": office-145 has inline polygons only");
  };
  const Scene scene = loadScene(std::string(PENUMBRA_SOURCE_DATA_DIR) + "/office-145.scene.json", noMeshes).scene;
  EditTally tally = editEveryEventEdge(scene, 0, 0);  // the floor
  EXPECT_EQ(tally.wrong, 0) << tally.examples;
  EXPECT_GT(tally.oneSidedStrips, 0) << describe(tally);
}

// Three bars crossing at three heights: EEE of three occluder edges and
// non-emitter EV events on the floor.
// A corner of clutter-1000 (two lights), near two faults found there in
// session 26. On the floor a loop born across an EEE event is cut by an
// occluder edge the neighbour's aspect names in its other loop only.
TEST(AspectEdit, EqualsTheClippingAcrossEveryEventOfACrowdedFloor) {
  const MeshFileReader noMeshes = [](const std::string& mesh, std::vector<std::string>&) -> std::vector<std::vector<Vec3>> {
    throw SceneError(mesh + ": the hard cases have inline polygons only");
  };
  const Scene scene =
      loadScene(std::string(PENUMBRA_SOURCE_DATA_DIR) + "/hard/clutter-1000-corner.scene.json", noMeshes).scene;
  // On a chair leg's side (polygon 8, x = 2.515) a strip event of a seat edge
  // parallel to a light edge changes two stretches of the strip at once, on
  // both sides of another leg's image; one of the two edges between a pair
  // of faces there lacks the EEE surface that closes the second stretch.
  // Edited as one stretch, the second kept its vertices outside the light
  // in a loop that is still simple (one way) or stayed lit (the other way).
  auto near = [](int polygonId, const Vec3& end) {
    return (polygonId == 0 && norm(end - Vec3{4.42, 0.16, 0.0}) <= 0.06) ||
           (polygonId == 8 && norm(end - Vec3{2.515, 0.52, 0.09}) <= 0.05);
  };
  const EditTally tally = editEveryEventEdgeWhere(scene, 0, near);
  EXPECT_EQ(tally.wrong, 0) << tally.examples;
  EXPECT_GT(total(tally.edited), 200) << describe(tally);
  EXPECT_GT(tally.severalEdited, 0) << describe(tally);
  std::printf("%s\n", describe(tally).c_str());
}

TEST(AspectEdit, EqualsTheClippingAcrossEventsAmongOccluders) {
  SceneBuilder b;
  b.light(test::horizontalRect(-0.5, -0.5, 0.5, 0.5, 2.0, false), 100.0);
  b.object({test::horizontalRect(-2, -2, 2, 2, 0.0, true)});
  b.object(test::boxFaces({-1.0, -0.04, 1.2}, {1.0, 0.04, 1.25}));
  RigidScaleTransform turned;
  turned.rotationDegrees = 35;
  b.object(test::boxFaces({-0.04, -1.0, 0.8}, {0.04, 1.0, 0.85}));
  b.object(test::boxFaces({-1.0, -0.04, 0.4}, {1.0, 0.04, 0.45}));
  Scene scene = b.build();
  scene.objects[3].transform = turned;
  scene.size = scene.computeSize();
  EditTally tally = editEveryEventEdge(scene);
  EXPECT_EQ(tally.wrong, 0) << tally.examples;
  EXPECT_GT(tally.edited[EventType::EvNonEmitter], 5) << describe(tally);
  EXPECT_GT(tally.edited[EventType::EeeOccluders], 5) << describe(tally);
  EXPECT_GT(total(tally.edited), 300) << describe(tally);
}

// Every frame of the hard cases (data/hard/) where the edit went wrong
// before its guards: contacts between stacked boxes, shared edges and
// vertices, parallel edges, a label naming several features, slivers at a
// contact's end. Left out: light-below-horizon (frame 0) and
// box-top-up-to-light-plane-nudged (frame 1), where one pair of faces
// across an event differs by a second change far from the event (a light
// corner uncovered; a box 1e-5 above the floor whose image sweeps a second
// light edge): the mesh lacks an event there, which no edit can see. The
// whole-solution tests of the hard cases (HardCase.*) show what that costs
// where the propagation actually crosses those edges.
class AspectEditHard : public ::testing::TestWithParam<const char*> {};

TEST_P(AspectEditHard, EqualsTheClippingAcrossEveryEvent) {
  const MeshFileReader noMeshes = [](const std::string& mesh, std::vector<std::string>&) -> std::vector<std::vector<Vec3>> {
    throw SceneError(mesh + ": the hard cases have inline polygons only");
  };
  const Scene scene =
      loadScene(std::string(PENUMBRA_SOURCE_DATA_DIR) + "/hard/" + GetParam() + ".scene.json", noMeshes).scene;
  int edited = 0, refused = 0;
  for (int k = 0; k < scene.frameCount(); ++k) {
    const EditTally tally = editEveryEventEdge(scene, k);
    EXPECT_EQ(tally.wrong, 0) << GetParam() << " frame " << k << "\n" << tally.examples;
    edited += total(tally.edited);
    refused += total(tally.refused);
  }
  EXPECT_GT(edited, 0);
  std::printf("%s: %d edits, %d refused\n", GetParam(), edited, refused);
}

INSTANTIATE_TEST_SUITE_P(HardCases, AspectEditHard,
                         ::testing::Values("box-stack", "shared-edge-and-vertex", "parallel-in-decimals",
                                           "nearly-parallel-edges", "dynamic-through-static",
                                           "coincident-boxes-nudged", "two-boxes", "contact-on-receiver"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace penumbra
