// penumbra-batch run on a tiny scene (a light, a floor, a floating box; two
// frames), its files read back as the contract's readers would: the arrays
// and their types, face ids, winding, exact irradiance at every point
// against the reference path, edge types, stats.json; refinement meets its
// tolerance at random points; refusals write nothing.

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <set>

#include <nlohmann/json.hpp>

#include "BatchTestSupport.h"
#include "PenumbraSceneIO.h"
#include "irradiance/ReferenceIrradiance.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"

namespace penumbra::test {
namespace {

const std::string kTinyScene = std::string(PENUMBRA_TEST_DATA_DIR) + "/scenes/tiny-box.scene.json";

vtkSmartPointer<vtkPolyData> readPolyData(const fs::path& path) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.string().c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> out = reader->GetOutput();
  return out;
}

nlohmann::json readStats(const fs::path& dir) { return nlohmann::json::parse(readText(dir / "stats.json")); }

Vec3 pointOf(vtkPolyData* data, vtkIdType id) {
  double p[3];
  data->GetPoint(id, p);
  return {p[0], p[1], p[2]};
}

/// Runs of the tiny scene, one per tolerance, made on first use and shared
/// by the tests of this process.
class RunTinyScene : public ::testing::Test {
 protected:
  struct Run {
    BatchResult result;
    fs::path out;
  };

  static const Scene& scene() {
    static const Scene scene = loadSceneWithVTKMeshes(kTinyScene).scene;
    return scene;
  }

  static const Run& run(const std::string& tolerance) {
    static std::map<std::string, Run> runs;
    auto it = runs.find(tolerance);
    if (it == runs.end()) {
      const fs::path dir = workFolder("run-tiny-" + tolerance);
      Run r{runBatch({"run", kTinyScene, "--out", "out", "--mode", "full", "--tolerance", tolerance}, dir), dir / "out"};
      it = runs.emplace(tolerance, std::move(r)).first;
    }
    EXPECT_EQ(it->second.result.status, 0) << it->second.result.err;
    return it->second;
  }
  static const fs::path& out(const std::string& tolerance) { return run(tolerance).out; }
};

TEST_F(RunTinyScene, WritesEveryFileAndNothingElse) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(out("0.01"))) names.insert(entry.path().filename().string());
  EXPECT_EQ(names, (std::set<std::string>{"frame_0000.vtp", "frame_0000_edges.vtp", "frame_0001.vtp",
                                          "frame_0001_edges.vtp", "stats.json"}));
  EXPECT_EQ(run("0.01").result.out, "");
  EXPECT_EQ(run("0.01").result.err.find("warning"), std::string::npos) << run("0.01").result.err;
  EXPECT_NE(run("0.01").result.err.find("run: frame 1 (full): "), std::string::npos) << run("0.01").result.err;
}

TEST_F(RunTinyScene, StatsHaveTheContractMembers) {
  const nlohmann::json stats = readStats(out("0.01"));
  ASSERT_TRUE(stats["frames"].is_array());
  ASSERT_EQ(stats["frames"].size(), 2u);
  for (int k = 0; k < 2; ++k) {
    const nlohmann::json& f = stats["frames"][static_cast<std::size_t>(k)];
    EXPECT_EQ(f["frame"], k);
    EXPECT_EQ(f["mode"], "full");
    ASSERT_TRUE(f["seconds"].is_number());
    EXPECT_GT(f["seconds"].get<double>(), 0.0);
    EXPECT_EQ(f["polygons"], 7);
    for (const char* member : {"discontinuity_surfaces", "mesh_vertices", "mesh_faces", "mesh_edges", "triangles",
                               "surfaces_cast", "contact_edges", "peak_rss_bytes"})
      ASSERT_TRUE(f[member].is_number_integer()) << member;
    EXPECT_GT(f["discontinuity_surfaces"].get<int>(), 0);
    EXPECT_GT(f["mesh_faces"].get<int>(), 7);
    EXPECT_GT(f["peak_rss_bytes"].get<long long>(), 1 << 20);
    EXPECT_EQ(f["contact_edges"], 0) << "nothing touches in the tiny scene";
    int visible = 0;
    for (const char* type : {"EV (light vertex)", "EV (light edge)", "EV (non-emitter)", "EEE (light edge)",
                             "EEE (occluders)", "contact (D0)"}) {
      ASSERT_TRUE(f["surfaces_by_type"][type].is_number_integer()) << type;
      visible += f["surfaces_by_type"][type].get<int>();
    }
    EXPECT_EQ(visible, f["discontinuity_surfaces"].get<int>());
    for (const char* phase : {"enumerate_and_cast", "insert", "backprojection", "refinement"})
      EXPECT_TRUE(f["phase_seconds"][phase].is_number()) << phase;
    EXPECT_EQ(f["grid_resolution"], nlohmann::json::array({15, 15, 15}));
    EXPECT_EQ(f["tolerance"], 0.01);
    EXPECT_EQ(f["refinement"]["faces_over_tolerance"], 0);
  }
}

TEST_F(RunTinyScene, LitMeshArraysFacesWindingAndExactIrradiance) {
  const nlohmann::json stats = readStats(out("0.01"));
  for (int k = 0; k < 2; ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    const nlohmann::json& f = stats["frames"][static_cast<std::size_t>(k)];
    const fs::path path = out("0.01") / ("frame_000" + std::to_string(k) + ".vtp");
    const std::string text = readText(path);
    EXPECT_NE(text.find("type=\"Float64\" Name=\"Points\""), std::string::npos);
    EXPECT_NE(text.find("type=\"Float64\" Name=\"Irradiance\""), std::string::npos);
    EXPECT_NE(text.find("type=\"Int64\" Name=\"PolygonId\""), std::string::npos);
    EXPECT_NE(text.find("type=\"Int64\" Name=\"FaceId\""), std::string::npos);

    const auto mesh = readPolyData(path);
    ASSERT_GT(mesh->GetNumberOfPolys(), 0);
    EXPECT_EQ(mesh->GetNumberOfCells(), mesh->GetNumberOfPolys()) << "triangles only";
    EXPECT_EQ(mesh->GetNumberOfPolys(), f["triangles"].get<vtkIdType>());
    vtkDataArray* irradiance = mesh->GetPointData()->GetArray("Irradiance");
    vtkDataArray* polygonIds = mesh->GetCellData()->GetArray("PolygonId");
    vtkDataArray* faceIds = mesh->GetCellData()->GetArray("FaceId");
    ASSERT_TRUE(irradiance && polygonIds && faceIds);
    EXPECT_EQ(mesh->GetPoints()->GetDataType(), VTK_DOUBLE);
    EXPECT_EQ(irradiance->GetDataType(), VTK_DOUBLE);
    EXPECT_EQ(polygonIds->GetDataTypeSize(), 8);
    EXPECT_EQ(faceIds->GetDataTypeSize(), 8);

    const FrameGeometry frame = scene().frame(k);
    std::map<long long, long long> polygonOfFace;
    std::vector<long long> polygonOfPoint(static_cast<std::size_t>(mesh->GetNumberOfPoints()), -1);
    int wrongWinding = 0, sharedAcrossPolygons = 0, faceOnTwoPolygons = 0;
    for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c) {
      const vtkIdType* ids;
      vtkIdType n;
      mesh->GetCellPoints(c, n, ids);
      ASSERT_EQ(n, 3);
      const auto polygon = static_cast<long long>(polygonIds->GetTuple1(c));
      const auto face = static_cast<long long>(faceIds->GetTuple1(c));
      ASSERT_GE(polygon, 0);
      ASSERT_LT(polygon, static_cast<long long>(frame.polygons.size()));
      const auto [it, fresh] = polygonOfFace.emplace(face, polygon);
      if (!fresh && it->second != polygon) ++faceOnTwoPolygons;
      for (int j = 0; j < 3; ++j) {
        long long& owner = polygonOfPoint[static_cast<std::size_t>(ids[j])];
        if (owner >= 0 && owner != polygon) ++sharedAcrossPolygons;
        owner = polygon;
      }
      const Vec3 a = pointOf(mesh, ids[0]), b = pointOf(mesh, ids[1]), d = pointOf(mesh, ids[2]);
      const Vec3 normal = cross(b - a, d - a);
      if (norm(normal) > 1e-12 && dot(normal, frame.polygons[static_cast<std::size_t>(polygon)].normal) <= 0.0)
        ++wrongWinding;
    }
    EXPECT_EQ(wrongWinding, 0);
    EXPECT_EQ(sharedAcrossPolygons, 0);
    EXPECT_EQ(faceOnTwoPolygons, 0);
    // One FaceId per mesh face, numbered from 0.
    EXPECT_EQ(static_cast<long long>(polygonOfFace.size()), f["mesh_faces"].get<long long>());
    EXPECT_EQ(polygonOfFace.begin()->first, 0);
    EXPECT_EQ(polygonOfFace.rbegin()->first, f["mesh_faces"].get<long long>() - 1);

    // Exact at every point (no contact edge here, so no one-sided limits).
    const ReferenceIrradiance reference(scene(), frame);
    double maximum = 0.0;
    for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p) maximum = std::max(maximum, irradiance->GetTuple1(p));
    ASSERT_GT(maximum, 0.0);
    std::map<long long, int> wrongByPolygon;
    double worst = 0.0;
    for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p) {
      const long long polygon = polygonOfPoint[static_cast<std::size_t>(p)];
      ASSERT_GE(polygon, 0) << "a point used by no triangle";
      const double expected = reference.irradiance(pointOf(mesh, p), static_cast<int>(polygon));
      const double error = std::fabs(irradiance->GetTuple1(p) - expected);
      if (!(error <= 1e-9 * maximum)) {
        ++wrongByPolygon[polygon];
        worst = std::isnan(error) || std::isnan(worst) ? std::nan("") : std::max(worst, error);
      }
    }
    std::string wrong;
    for (const auto& [polygon, count] : wrongByPolygon)
      wrong += " polygon " + std::to_string(polygon) + ": " + std::to_string(count) + ";";
    EXPECT_TRUE(wrongByPolygon.empty()) << "points off the reference (worst " << worst << " of " << maximum
                                        << "):" << wrong;
    EXPECT_EQ(f["non_finite_vertices"], 0);
  }
}

TEST_F(RunTinyScene, EdgesHaveTypesAndLights) {
  const nlohmann::json stats = readStats(out("0.01"));
  for (int k = 0; k < 2; ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    const fs::path path = out("0.01") / ("frame_000" + std::to_string(k) + "_edges.vtp");
    const std::string text = readText(path);
    EXPECT_NE(text.find("type=\"Int32\" Name=\"EventType\""), std::string::npos);
    EXPECT_NE(text.find("type=\"Int32\" Name=\"LightId\""), std::string::npos);
    const auto edges = readPolyData(path);
    EXPECT_EQ(edges->GetNumberOfLines(), stats["frames"][static_cast<std::size_t>(k)]["mesh_edges"].get<vtkIdType>());
    EXPECT_EQ(edges->GetNumberOfCells(), edges->GetNumberOfLines());
    EXPECT_EQ(edges->GetPoints()->GetDataType(), VTK_DOUBLE);
    vtkDataArray* types = edges->GetCellData()->GetArray("EventType");
    vtkDataArray* lights = edges->GetCellData()->GetArray("LightId");
    ASSERT_TRUE(types && lights);
    EXPECT_EQ(types->GetDataType(), VTK_INT);
    EXPECT_EQ(lights->GetDataType(), VTK_INT);
    std::map<int, int> perType;
    for (vtkIdType c = 0; c < edges->GetNumberOfCells(); ++c) {
      const int type = static_cast<int>(types->GetTuple1(c));
      const int light = static_cast<int>(lights->GetTuple1(c));
      ASSERT_GE(type, 0);
      ASSERT_LE(type, 6);
      if (type == 0)
        EXPECT_EQ(light, -1);
      else
        EXPECT_EQ(light, 0) << "one light";
      ++perType[type];
    }
    EXPECT_GE(perType[0], 7 * 4) << "every polygon's outline";
    EXPECT_GT(perType[1], 0);
    EXPECT_GT(perType[2], 0);
    EXPECT_EQ(perType[6], 0);
  }
}

TEST_F(RunTinyScene, RefinementMeetsItsToleranceAtRandomPoints) {
  std::mt19937 random(12464);
  for (const char* tolerance : {"0.01", "0.002"}) {
    const double t = std::stod(tolerance);
    for (int k = 0; k < 2; ++k) {
      SCOPED_TRACE(std::string("tolerance ") + tolerance + ", frame " + std::to_string(k));
      const auto mesh = readPolyData(out(tolerance) / ("frame_000" + std::to_string(k) + ".vtp"));
      vtkDataArray* irradiance = mesh->GetPointData()->GetArray("Irradiance");
      vtkDataArray* polygonIds = mesh->GetCellData()->GetArray("PolygonId");
      ASSERT_TRUE(irradiance && polygonIds);
      double maximum = 0.0;
      for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p) maximum = std::max(maximum, irradiance->GetTuple1(p));
      const FrameGeometry frame = scene().frame(k);
      const ReferenceIrradiance reference(scene(), frame);
      // Interpolation is judged where the corners are right; wrong corners
      // are the exactness test's failure (LitMeshArraysFacesWindingAndExactIrradiance).
      std::vector<int> exactPoint(static_cast<std::size_t>(mesh->GetNumberOfPoints()), -1);  // -1 not yet known
      std::vector<vtkIdType> judged;
      for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c) {
        const vtkIdType* ids;
        vtkIdType n;
        mesh->GetCellPoints(c, n, ids);
        bool exact = true;
        for (int j = 0; j < 3 && exact; ++j) {
          int& known = exactPoint[static_cast<std::size_t>(ids[j])];
          if (known < 0) {
            const double expected = reference.irradiance(pointOf(mesh, ids[j]), static_cast<int>(polygonIds->GetTuple1(c)));
            known = std::fabs(irradiance->GetTuple1(ids[j]) - expected) <= 1e-9 * maximum ? 1 : 0;
          }
          exact = known == 1;
        }
        if (exact) judged.push_back(c);
      }
      ASSERT_GT(judged.size(), 0.9 * static_cast<double>(mesh->GetNumberOfCells()));
      std::uniform_int_distribution<std::size_t> anyTriangle(0, judged.size() - 1);
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      double worst = 0.0;
      for (int sample = 0; sample < 400; ++sample) {
        const vtkIdType c = judged[anyTriangle(random)];
        const vtkIdType* ids;
        vtkIdType n;
        mesh->GetCellPoints(c, n, ids);
        double u = unit(random), v = unit(random);
        if (u + v > 1.0) {
          u = 1.0 - u;
          v = 1.0 - v;
        }
        const double w = 1.0 - u - v;
        const Vec3 p = w * pointOf(mesh, ids[0]) + u * pointOf(mesh, ids[1]) + v * pointOf(mesh, ids[2]);
        const double interpolated =
            w * irradiance->GetTuple1(ids[0]) + u * irradiance->GetTuple1(ids[1]) + v * irradiance->GetTuple1(ids[2]);
        const double exact = reference.irradiance(p, static_cast<int>(polygonIds->GetTuple1(c)));
        worst = std::max(worst, std::fabs(interpolated - exact));
      }
      EXPECT_LE(worst, t * maximum);
    }
  }
}

TEST_F(RunTinyScene, SmallerToleranceGivesMoreTriangles) {
  const nlohmann::json coarse = readStats(out("0")), normal = readStats(out("0.01")), fine = readStats(out("0.002"));
  for (std::size_t k = 0; k < 2; ++k) {
    const auto triangles = [k](const nlohmann::json& s) { return s["frames"][k]["triangles"].get<long long>(); };
    EXPECT_LT(triangles(coarse), triangles(normal));
    EXPECT_LT(triangles(normal), triangles(fine));
    EXPECT_EQ(coarse["frames"][k]["refinement"]["steiner_points"], 0);
    EXPECT_EQ(coarse["frames"][k]["mesh_faces"], normal["frames"][k]["mesh_faces"]) << "refinement keeps the faces";
  }
}

// The default mode: frame A from scratch, later frames by the incremental
// update, which writes the same mesh and values as --mode full.
TEST(RunCommand, IncrementalModeEqualsFullMode) {
  const fs::path dirA = workFolder("run-incremental"), dirB = workFolder("run-full");
  const BatchResult a = runBatch({"run", kTinyScene, "--out", "out", "--tolerance", "0"}, dirA);
  const BatchResult b = runBatch({"run", kTinyScene, "--out", "out", "--tolerance", "0", "--mode", "full"}, dirB);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(a.err.find("warning"), std::string::npos) << a.err;
  const nlohmann::json sa = readStats(dirA / "out"), sb = readStats(dirB / "out");
  ASSERT_EQ(sa["frames"].size(), 2u);
  EXPECT_EQ(sa["frames"][0]["mode"], "full");
  EXPECT_EQ(sa["frames"][1]["mode"], "incremental");
  EXPECT_EQ(sb["frames"][1]["mode"], "full");
  const nlohmann::json& update = sa["frames"][1]["update"];
  EXPECT_EQ(update["pieces_outside_volume"], 0);
  EXPECT_GT(update["faces_reevaluated"].get<int>(), 0);
  EXPECT_GT(update["step_seconds"]["total"].get<double>(), 0.0);
  // stats.json says how many faces the output lighting lit again: at most
  // the full frame's (here the move changes every face; the algorithms
  // tests show faces kept).
  EXPECT_GT(sa["frames"][1]["faces_relit"].get<int>(), 0);
  EXPECT_LE(sa["frames"][1]["faces_relit"].get<int>(), sb["frames"][1]["faces_relit"].get<int>());
  for (const char* key : {"mesh_vertices", "mesh_faces", "mesh_edges", "triangles", "discontinuity_surfaces"})
    EXPECT_EQ(sa["frames"][1][key], sb["frames"][1][key]) << key;
  // The written frames agree byte for byte (same triangles, same values).
  for (const char* name : {"frame_0001.vtp", "frame_0001_edges.vtp"}) {
    std::ifstream fa(dirA / "out" / name, std::ios::binary), fb(dirB / "out" / name, std::ios::binary);
    const std::string ca((std::istreambuf_iterator<char>(fa)), {}), cb((std::istreambuf_iterator<char>(fb)), {});
    EXPECT_FALSE(ca.empty());
    EXPECT_EQ(ca == cb, true) << name << " differs between incremental and full mode";
  }
}

TEST(RunCommand, RefusalsWriteNothing) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"--frames", "1:0"}, {"--frames", "0:2"}, {"--frames", "a:1"}, {"--frames", "-1:0"}, {"--grid", "0"}}) {
    const fs::path dir = workFolder("run-refused");
    std::vector<std::string> command = {"run", kTinyScene, "--out", "out"};
    command.insert(command.end(), args.begin(), args.end());
    const BatchResult r = runBatch(command, dir);
    EXPECT_NE(r.status, 0) << args[0] << " " << args[1];
    EXPECT_EQ(r.err.rfind("error: ", 0) == 0 || r.err.find("\nerror: ") != std::string::npos, true) << r.err;
    EXPECT_TRUE(fs::is_empty(dir)) << args[0] << " " << args[1] << ": something was left";
  }
}

TEST(RunCommand, OutputIntoAMissingFolderIsRefused) {
  const fs::path dir = workFolder("run-missing-parent");
  const BatchResult r = runBatch({"run", kTinyScene, "--out", "no/such/out", "--tolerance", "0"}, dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("error: no/such/out"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace penumbra::test
