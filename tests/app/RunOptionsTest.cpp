// penumbra-batch run's options that ask for less (issue 9) on the tiny scene:
// stats.json reports the scene analysis; --receivers keeps the asked-for
// receivers' values and zeroes the others; --boundaries-only writes only
// boundary event types; --no-scene-analysis writes the same frames; bad
// subsets are refused.


#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>

#include <nlohmann/json.hpp>

#include "BatchTestSupport.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"

namespace penumbra::test {
namespace {

const std::string kTiny = std::string(PENUMBRA_TEST_DATA_DIR) + "/scenes/tiny-box.scene.json";

vtkSmartPointer<vtkPolyData> readPolyData(const fs::path& path) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.string().c_str());
  reader->Update();
  return reader->GetOutput();
}

std::string contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

/// The largest irradiance on each PolygonId of a written frame.
std::map<long long, double> maximumPerPolygon(vtkPolyData* mesh) {
  std::map<long long, double> out;
  vtkDataArray* ids = mesh->GetCellData()->GetArray("PolygonId");
  vtkDataArray* values = mesh->GetPointData()->GetArray("Irradiance");
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c) {
    const long long id = static_cast<long long>(ids->GetTuple1(c));
    double& m = out[id];
    vtkIdType n = 0;
    const vtkIdType* points = nullptr;
    mesh->GetCellPoints(c, n, points);
    for (vtkIdType k = 0; k < n; ++k) m = std::max(m, values->GetTuple1(points[k]));
  }
  return out;
}

TEST(RunOptions, StatsReportTheSceneAnalysis) {
  const fs::path dir = workFolder("run-analysis");
  const BatchResult r = runBatch({"run", kTiny, "--out", "out", "--tolerance", "0"}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json stats = nlohmann::json::parse(contents(dir / "out" / "stats.json"));
  for (const nlohmann::json& frame : stats["frames"]) {
    const nlohmann::json& a = frame["scene_analysis"];
    EXPECT_EQ(a["enabled"], true);
    EXPECT_EQ(a["incremental_structures"], true);  // the box is dynamic
    ASSERT_EQ(a["per_light"].size(), 1u);
    const nlohmann::json& light = a["per_light"][0];
    // The light hangs over the box and overhangs it: the box's bottom faces
    // away, its top and sides see the light over nothing, the floor is
    // shadowed. Turned (frame 1), a side's rounded plane may leave a shared
    // corner a hair in front of it: the analysis then keeps that side's work.
    EXPECT_EQ(light["receivers_unseen"], 1);
    if (frame["frame"] == 0) EXPECT_EQ(light["receivers_unoccluded"], 5);
    EXPECT_GE(light["receivers_unoccluded"].get<int>(), 1);
    EXPECT_EQ(light["receivers_unoccluded"].get<int>() + light["receivers_shadowed"].get<int>(), 6);
    EXPECT_GT(a["exact_tests"]["non_emitter_pairs_considered"].get<int>(), 0);
  }
}

TEST(RunOptions, ReceiverSubsetKeepsItsValuesAndZeroesTheRest) {
  const fs::path all = workFolder("run-all"), some = workFolder("run-floor");
  ASSERT_EQ(runBatch({"run", kTiny, "--out", "out", "--tolerance", "0", "--frames", "0:0"}, all).status, 0);
  const BatchResult r = runBatch({"run", kTiny, "--out", "out", "--tolerance", "0", "--frames", "0:0", "--receivers", "0"}, some);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto whole = maximumPerPolygon(readPolyData(all / "out" / "frame_0000.vtp"));
  const auto part = maximumPerPolygon(readPolyData(some / "out" / "frame_0000.vtp"));
  ASSERT_EQ(whole.size(), part.size());
  EXPECT_DOUBLE_EQ(part.at(0), whole.at(0));
  EXPECT_GT(part.at(0), 0.0);
  for (const auto& [id, value] : part)
    if (id != 0) EXPECT_EQ(value, 0.0) << "polygon " << id;
  const nlohmann::json stats = nlohmann::json::parse(contents(some / "out" / "stats.json"));
  EXPECT_EQ(stats["frames"][0]["scene_analysis"]["receivers_asked"], 1);
}

TEST(RunOptions, BoundariesOnlyWritesBoundaryEventsOnly) {
  const fs::path dir = workFolder("run-preview");
  const BatchResult r = runBatch({"run", kTiny, "--out", "out", "--tolerance", "0", "--boundaries-only"}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  vtkSmartPointer<vtkPolyData> edges = readPolyData(dir / "out" / "frame_0000_edges.vtp");
  vtkDataArray* types = edges->GetCellData()->GetArray("EventType");
  ASSERT_NE(types, nullptr);
  ASSERT_GT(edges->GetNumberOfCells(), 0);
  for (vtkIdType c = 0; c < edges->GetNumberOfCells(); ++c) {
    const int t = static_cast<int>(types->GetTuple1(c));
    EXPECT_TRUE(t == 0 || t == 1 || t == 2 || t == 6) << t;
  }
}

struct WrittenEdge {
  Vec3 a, b;
  int type = 0, light = -1;
};

std::vector<WrittenEdge> writtenEdges(vtkPolyData* data) {
  std::vector<WrittenEdge> out;
  vtkDataArray* types = data->GetCellData()->GetArray("EventType");
  vtkDataArray* lights = data->GetCellData()->GetArray("LightId");
  for (vtkIdType c = 0; c < data->GetNumberOfCells(); ++c) {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    data->GetCellPoints(c, n, ids);
    double p[3], q[3];
    data->GetPoint(ids[0], p);
    data->GetPoint(ids[n - 1], q);
    out.push_back({{p[0], p[1], p[2]}, {q[0], q[1], q[2]},
                   static_cast<int>(types->GetTuple1(c)), static_cast<int>(lights->GetTuple1(c))});
  }
  return out;
}

// The same edges (types, lights, ends) and the same irradiance. Not byte for
// byte: the coordinates written are doubles of lazy exact numbers, whose last
// bit can depend on what else was computed (seen: 1 ulp on a turned box).
TEST(RunOptions, WithoutSceneAnalysisTheFramesAreTheSame) {
  const fs::path a = workFolder("run-skips"), b = workFolder("run-no-skips");
  ASSERT_EQ(runBatch({"run", kTiny, "--out", "out", "--tolerance", "0"}, a).status, 0);
  ASSERT_EQ(runBatch({"run", kTiny, "--out", "out", "--tolerance", "0", "--no-scene-analysis"}, b).status, 0);
  const double close = 1e-12;
  for (const char* k : {"0000", "0001"}) {
    const std::string frame = std::string("frame_") + k;
    const auto ea = writtenEdges(readPolyData(a / "out" / (frame + "_edges.vtp")));
    const auto eb = writtenEdges(readPolyData(b / "out" / (frame + "_edges.vtp")));
    ASSERT_EQ(ea.size(), eb.size()) << frame;
    for (const WrittenEdge& e : ea) {
      const bool found = std::any_of(eb.begin(), eb.end(), [&](const WrittenEdge& f) {
        const bool same = norm(e.a - f.a) < close && norm(e.b - f.b) < close;
        const bool flipped = norm(e.a - f.b) < close && norm(e.b - f.a) < close;
        return e.type == f.type && e.light == f.light && (same || flipped);
      });
      EXPECT_TRUE(found) << frame << ": an edge of type " << e.type << " only with the skips";
    }
    vtkSmartPointer<vtkPolyData> ma = readPolyData(a / "out" / (frame + ".vtp"));
    vtkSmartPointer<vtkPolyData> mb = readPolyData(b / "out" / (frame + ".vtp"));
    ASSERT_EQ(ma->GetNumberOfPoints(), mb->GetNumberOfPoints()) << frame;
    vtkDataArray* ia = ma->GetPointData()->GetArray("Irradiance");
    vtkDataArray* ib = mb->GetPointData()->GetArray("Irradiance");
    for (vtkIdType i = 0; i < ma->GetNumberOfPoints(); ++i)
      ASSERT_NEAR(ia->GetTuple1(i), ib->GetTuple1(i), 1e-9 * 100) << frame << " point " << i;
  }
}

// --mode full builds every frame from scratch, so it keeps none of what only
// an update reads; frame 0 is the same file as the incremental run's, whose
// frame 0 keeps them (the box is dynamic).
TEST(RunOptions, FullModeBuildsNoIncrementalStructures) {
  const fs::path a = workFolder("run-incremental-structures"), b = workFolder("run-full-no-structures");
  ASSERT_EQ(runBatch({"run", kTiny, "--out", "out", "--tolerance", "0", "--frames", "0:1"}, a).status, 0);
  ASSERT_EQ(runBatch({"run", kTiny, "--out", "out", "--tolerance", "0", "--frames", "0:1", "--mode", "full"}, b)
                .status,
            0);
  const nlohmann::json sa = nlohmann::json::parse(contents(a / "out" / "stats.json"));
  const nlohmann::json sb = nlohmann::json::parse(contents(b / "out" / "stats.json"));
  ASSERT_EQ(sa["frames"].size(), 2u);
  ASSERT_EQ(sb["frames"].size(), 2u);
  EXPECT_EQ(sa["frames"][0]["scene_analysis"]["incremental_structures"], true);
  EXPECT_GT(sa["frames"][0]["scene_analysis"]["voxel_surface_list_bytes"].get<long long>(), 0);
  for (const nlohmann::json& frame : sb["frames"]) {
    EXPECT_EQ(frame["mode"], "full");
    EXPECT_EQ(frame["scene_analysis"]["incremental_structures"], false);
    EXPECT_EQ(frame["scene_analysis"]["intersection_list_bytes"], 0);
    EXPECT_EQ(frame["scene_analysis"]["voxel_surface_list_bytes"], 0);
    EXPECT_EQ(frame["hidden_surfaces_kept"], 0);
  }
  EXPECT_EQ(sa["frames"][0]["discontinuity_surfaces"], sb["frames"][0]["discontinuity_surfaces"]);
  EXPECT_EQ(contents(a / "out" / "frame_0000.vtp"), contents(b / "out" / "frame_0000.vtp"));
  EXPECT_EQ(contents(a / "out" / "frame_0000_edges.vtp"), contents(b / "out" / "frame_0000_edges.vtp"));
}

TEST(RunOptions, BadSubsetsAreRefused) {
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{"--lights", "1"}, {"--receivers", "7"}, {"--receivers", "x"}}) {
    const fs::path dir = workFolder("run-bad-subset");
    std::vector<std::string> command = {"run", kTiny, "--out", "out"};
    command.insert(command.end(), args.begin(), args.end());
    const BatchResult r = runBatch(command, dir);
    EXPECT_NE(r.status, 0) << args[0] << " " << args[1];
    EXPECT_TRUE(fs::is_empty(dir)) << args[0] << " " << args[1];
  }
}

}  // namespace
}  // namespace penumbra::test
