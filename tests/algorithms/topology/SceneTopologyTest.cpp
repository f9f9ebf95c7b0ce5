// SceneTopology: welding within an object only, the polygon → vertex/edge
// maps, the non-manifold fallback, silhouettes decided exactly, pose updates
// and the per-frame build time.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <set>

#include "SceneBuilders.h"
#include "topology/SceneTopology.h"

namespace penumbra {
namespace {

using test::boxFaces;
using test::SceneBuilder;

// Every polygon corner maps to a vertex at its position, every polygon edge
// to an edge joining its two corners that lists the polygon; the incidence
// lists agree with each other.
void expectConsistent(const SceneTopology& topology, const FrameGeometry& frame) {
  for (const ScenePolygon& polygon : frame.polygons) {
    const int n = static_cast<int>(polygon.vertices.size());
    ASSERT_EQ(topology.polygonSize(polygon.id), n);
    for (int i = 0; i < n; ++i) {
      const int v = topology.polygonVertex(polygon.id, i);
      const int w = topology.polygonVertex(polygon.id, (i + 1) % n);
      ASSERT_GE(v, 0);
      ASSERT_LT(v, topology.vertexCount());
      EXPECT_EQ(topology.vertices()[v].position, polygon.vertices[i]);
      EXPECT_EQ(topology.vertices()[v].object, polygon.objectIndex);
      const int e = topology.polygonEdge(polygon.id, i);
      ASSERT_GE(e, 0);
      ASSERT_LT(e, topology.edgeCount());
      const TopologyEdge& edge = topology.edges()[e];
      EXPECT_EQ(std::minmax(edge.v0, edge.v1), std::minmax(v, w));
      EXPECT_EQ(edge.object, polygon.objectIndex);
      EXPECT_NE(std::find(edge.polygons.begin(), edge.polygons.end(), polygon.id), edge.polygons.end());
      const auto& vertexPolygons = topology.vertices()[v].polygons;
      EXPECT_NE(std::find(vertexPolygons.begin(), vertexPolygons.end(), polygon.id), vertexPolygons.end());
    }
  }
  for (int e = 0; e < topology.edgeCount(); ++e) {
    const TopologyEdge& edge = topology.edges()[e];
    EXPECT_GE(edge.polygons.size(), 1u);
    EXPECT_LE(edge.polygons.size(), 2u);
    EXPECT_TRUE(std::is_sorted(edge.polygons.begin(), edge.polygons.end()));
    for (int v : {edge.v0, edge.v1}) {
      const auto& incident = topology.vertices()[v].edges;
      EXPECT_NE(std::find(incident.begin(), incident.end(), e), incident.end());
    }
  }
}

Scene unitCube() { return SceneBuilder().object(boxFaces({0, 0, 0}, {1, 1, 1})).build(); }

std::set<int> silhouettes(const SceneTopology& topology, const Vec3& eye) {
  std::set<int> result;
  for (int e = 0; e < topology.edgeCount(); ++e)
    if (topology.isSilhouette(e, eye)) result.insert(e);
  return result;
}

TEST(Topology, BoxOfSixQuadsWeldsToEightVerticesAndTwelveInteriorEdges) {
  const Scene scene = unitCube();
  const FrameGeometry frame = scene.frame(0);
  const SceneTopology topology(scene, frame);
  EXPECT_EQ(topology.vertexCount(), 8);
  EXPECT_EQ(topology.edgeCount(), 12);
  for (const TopologyEdge& edge : topology.edges()) EXPECT_EQ(edge.polygons.size(), 2u);
  for (const TopologyVertex& vertex : topology.vertices()) {
    EXPECT_EQ(vertex.polygons.size(), 3u);
    EXPECT_EQ(vertex.edges.size(), 3u);
  }
  for (int p = 0; p < 6; ++p) EXPECT_TRUE(topology.polygonWelded(p));
  EXPECT_EQ(topology.objectPolygons(0), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(topology.objectMesh(0).n_faces(), 6u);
  expectConsistent(topology, frame);
}

TEST(Topology, TouchingBoxesOfDifferentObjectsDoNotWeld) {
  const Scene scene = SceneBuilder()
                          .object(boxFaces({0, 0, 0}, {1, 1, 1}))
                          .object(boxFaces({1, 0, 0}, {2, 1, 1}))
                          .build();
  const FrameGeometry frame = scene.frame(0);
  const SceneTopology topology(scene, frame);
  EXPECT_EQ(topology.vertexCount(), 16);
  EXPECT_EQ(topology.edgeCount(), 24);
  EXPECT_EQ(topology.objectFirstVertex(1), 8);
  EXPECT_EQ(topology.objectFirstEdge(1), 12);
  for (int v = 0; v < 16; ++v) EXPECT_EQ(topology.vertices()[v].object, v < 8 ? 0 : 1);
  for (const TopologyEdge& edge : topology.edges()) EXPECT_EQ(edge.polygons.size(), 2u);
  expectConsistent(topology, frame);
}

TEST(Topology, SingleQuadHasFourBoundaryEdges) {
  const Scene scene = SceneBuilder().object({{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}}).build();
  const FrameGeometry frame = scene.frame(0);
  const SceneTopology topology(scene, frame);
  EXPECT_EQ(topology.vertexCount(), 4);
  ASSERT_EQ(topology.edgeCount(), 4);
  for (int e = 0; e < 4; ++e) {
    EXPECT_EQ(topology.edges()[e].polygons, std::vector<int>{0});
    EXPECT_TRUE(topology.isSilhouette(e, {0.5, 0.5, 3}));  // boundary edges always are
  }
  expectConsistent(topology, frame);
}

TEST(Topology, ThreeQuadsOnOneEdgeFallBackWithoutLosingAnEdge) {
  // A fin: three quads hinged on the edge (0,0,0)-(1,0,0).
  const Scene scene = SceneBuilder()
                          .object({{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}},
                                   {{1, 0, 0}, {0, 0, 0}, {0, 0, 1}, {1, 0, 1}},
                                   {{0, 0, 0}, {1, 0, 0}, {1, -1, 1}, {0, -1, 1}}})
                          .build();
  const FrameGeometry frame = scene.frame(0);
  const SceneTopology topology(scene, frame);
  EXPECT_TRUE(topology.polygonWelded(0));
  EXPECT_TRUE(topology.polygonWelded(1));
  EXPECT_FALSE(topology.polygonWelded(2));
  expectConsistent(topology, frame);
  // The hinge is shared by the first two; the third has its own copy.
  EXPECT_EQ(topology.polygonEdge(0, 0), topology.polygonEdge(1, 0));
  EXPECT_NE(topology.polygonEdge(2, 0), topology.polygonEdge(0, 0));
  EXPECT_EQ(topology.edges()[topology.polygonEdge(2, 0)].polygons, std::vector<int>{2});
}

TEST(Topology, OrientationClashAndRepeatedVertexFallBack) {
  // Quads 0 and 1 share an edge traversed the same way (inconsistent
  // winding); polygon 2 repeats a vertex (zero-length edge).
  const Scene scene = SceneBuilder()
                          .object({{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}},
                                   {{0, 0, 0}, {1, 0, 0}, {1, -1, 0}, {0, -1, 0}},
                                   {{3, 0, 0}, {4, 0, 0}, {4, 0, 0}, {4, 1, 0}}})
                          .build();
  const FrameGeometry frame = scene.frame(0);
  const SceneTopology topology(scene, frame);
  EXPECT_TRUE(topology.polygonWelded(0));
  EXPECT_FALSE(topology.polygonWelded(1));
  EXPECT_FALSE(topology.polygonWelded(2));
  expectConsistent(topology, frame);
}

TEST(Topology, BoxesInContactWithinOneObjectStayConsistent) {
  // Within one object contact welds: a shared face (four faces on each of
  // its edges), a shared edge, a shared corner (a non-manifold vertex).
  for (const Vec3& offset : {Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(1, 1, 1)}) {
    std::vector<std::vector<Vec3>> polygons = boxFaces({0, 0, 0}, {1, 1, 1});
    for (auto& face : boxFaces(offset, offset + Vec3(1, 1, 1))) polygons.push_back(face);
    const Scene scene = SceneBuilder().object(polygons).build();
    const FrameGeometry frame = scene.frame(0);
    const SceneTopology topology(scene, frame);
    expectConsistent(topology, frame);
    for (int p = 0; p < 6; ++p) EXPECT_TRUE(topology.polygonWelded(p)) << offset;
    EXPECT_LE(topology.vertexCount(), 16 + 6 * 4) << offset;  // at most a copy per fallback corner
  }
}

TEST(Topology, CubeSilhouetteFromInFrontOfAFaceIsThatFacesRim) {
  const Scene scene = unitCube();
  const FrameGeometry frame = scene.frame(0);
  const SceneTopology topology(scene, frame);
  // Polygon 0 is the top face (z = 1).
  std::set<int> rim;
  for (int i = 0; i < 4; ++i) rim.insert(topology.polygonEdge(0, i));
  EXPECT_EQ(silhouettes(topology, {0.5, 0.5, 5}), rim);
  EXPECT_EQ(topology.faceOrientation(topology.polygonEdge(0, 0), 0, {0.5, 0.5, 5}), CGAL::POSITIVE);
}

TEST(Topology, CubeSilhouetteFromGeneralPositionIsAHexagon) {
  const Scene scene = unitCube();
  const SceneTopology topology(scene, scene.frame(0));
  const std::set<int> rim = silhouettes(topology, {2.3, 3.1, 4.7});
  ASSERT_EQ(rim.size(), 6u);
  // A closed loop: every vertex on it meets exactly two of its edges.
  std::vector<int> degree(topology.vertexCount(), 0);
  for (int e : rim) {
    ++degree[topology.edges()[e].v0];
    ++degree[topology.edges()[e].v1];
  }
  for (int d : degree) EXPECT_TRUE(d == 0 || d == 2);
  // (0,0,0) and (1,1,1) are the two vertices the hexagon leaves out.
  for (int v = 0; v < topology.vertexCount(); ++v) {
    const Vec3& p = topology.vertices()[v].position;
    EXPECT_EQ(degree[v] == 0, p == Vec3(0, 0, 0) || p == Vec3(1, 1, 1)) << p;
  }
}

TEST(Topology, EdgeOnFaceCountsAsNotFrontFacing) {
  const Scene scene = unitCube();
  const SceneTopology topology(scene, scene.frame(0));
  // The eye lies in the plane y = 0 of polygon 2 (front face), above the top.
  const Vec3 eye(0.5, 0, 5);
  const int topFront = topology.polygonEdge(0, 0);  // (0,0,1)-(1,0,1)
  ASSERT_EQ(topology.edges()[topFront].polygons, (std::vector<int>{0, 2}));
  EXPECT_EQ(topology.faceOrientation(topFront, 2, eye), CGAL::COPLANAR);
  EXPECT_TRUE(topology.isSilhouette(topFront, eye));
  EXPECT_TRUE(topology.isSilhouetteFromAny(topFront, {{0.5, 0.5, -5}, eye}));
  EXPECT_FALSE(topology.isSilhouetteFromAny(topFront, {{0.5, 0.5, -5}}));
}

TEST(Topology, UpdatePositionsFollowsAPoseAndKeepsIds) {
  Scene scene = SceneBuilder()
                    .object({{{-5, -5, 0}, {5, -5, 0}, {5, 5, 0}, {-5, 5, 0}}})
                    .object(boxFaces({0, 0, 1}, {1, 1, 2}))
                    .build();
  scene.objects[1].dynamic = true;
  scene.objects[1].poses.resize(2);
  scene.objects[1].poses[1].translate = {0.25, 0, 0};
  scene.objects[1].poses[1].rotationDegrees = 30;
  SceneTopology topology(scene, scene.frame(0));
  const std::vector<TopologyEdge> edgesBefore = topology.edges();
  const Vec3 floorCorner = topology.vertices()[0].position;
  const FrameGeometry next = scene.frame(1);
  EXPECT_EQ(topology.updatePositions(1, next), 0);
  expectConsistent(topology, next);
  EXPECT_EQ(topology.vertices()[0].position, floorCorner);
  ASSERT_EQ(topology.edges().size(), edgesBefore.size());
  for (std::size_t e = 0; e < edgesBefore.size(); ++e) {
    EXPECT_EQ(topology.edges()[e].v0, edgesBefore[e].v0);
    EXPECT_EQ(topology.edges()[e].polygons, edgesBefore[e].polygons);
  }
  const int v = topology.polygonVertex(1, 0);
  EXPECT_EQ(topology.objectMesh(1).point(TopologyMesh::VertexHandle(v - topology.objectFirstVertex(1)))[0],
            next.polygons[1].vertices[0].x);

  FrameGeometry broken = next;
  broken.polygons[2].vertices.pop_back();
  EXPECT_THROW(topology.updatePositions(1, broken), std::invalid_argument);
}

TEST(Topology, RefusesAFrameOfAnotherScene) {
  const Scene cube = unitCube();
  const Scene quad = SceneBuilder().object({{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}}).build();
  EXPECT_THROW(SceneTopology(cube, quad.frame(0)), std::invalid_argument);
}

TEST(Topology, BuildsFiveHundredPolygonsInAFewMilliseconds) {
  // 84 boxes (504 quads), objects of 12 boxes each, some in contact.
  SceneBuilder builder;
  for (int o = 0; o < 7; ++o) {
    std::vector<std::vector<Vec3>> polygons;
    for (int b = 0; b < 12; ++b) {
      const Vec3 lo(b * 1.0, o * 2.0, 0.1 * b);
      for (auto& face : boxFaces(lo, lo + Vec3(1, 1, 1))) polygons.push_back(face);
    }
    builder.object(polygons);
  }
  const Scene scene = builder.build();
  const FrameGeometry frame = scene.frame(0);
  ASSERT_EQ(frame.polygons.size(), 504u);
  const int runs = 20;
  const auto start = std::chrono::steady_clock::now();
  int edges = 0;
  for (int r = 0; r < runs; ++r) edges += SceneTopology(scene, frame).edgeCount();
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / runs;
  EXPECT_EQ(edges, runs * 84 * 12);  // each box keeps its own 12 edges (contact only at faces)
  RecordProperty("build_ms", std::to_string(ms));
  std::printf("[ timing ] SceneTopology, 504 polygons: %.3f ms per build\n", ms);
  EXPECT_LT(ms, 20.0);  // the aim is < 2 ms; the bound leaves room for a loaded machine
}

}  // namespace
}  // namespace penumbra
