#include "mesh/ReceiverMesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <set>

#include "MeshTestSupport.h"
#include "mesh/SegmentClipping.h"

namespace penumbra {
namespace {

using testing::canonicalEdges;
using testing::degreeOf;
using testing::faceArea;
using testing::rational;
using testing::receiver;
using testing::sameEdges;
using testing::source;
using testing::squareReceiver;

const std::vector<EdgeSource> kBoundary{boundarySource()};

/// testing::randomSegments grouped by their surface.
std::map<int, std::vector<SourcedSegment>> randomSegmentsBySurface(std::mt19937& rng, int count) {
  std::map<int, std::vector<SourcedSegment>> bySurface;
  for (const auto& s : testing::randomSegments(rng, count)) bySurface[s.source.surfaceId].push_back(s);
  return bySurface;
}

/// Every face's interior point is inside it, as point location sees it.
void expectFacesLocate(const ReceiverMesh& mesh) {
  for (const MeshFace& f : mesh.faces()) EXPECT_EQ(mesh.locateFace(f.interiorPoint), f.faceId);
}

TEST(ReceiverMesh, UnitSquareHasFourBoundaryEdgesAndOneFace) {
  const ReceiverMesh mesh(squareReceiver());
  EXPECT_TRUE(mesh.isValid());
  EXPECT_EQ(mesh.vertexCount(), 4u);
  EXPECT_EQ(mesh.edgeCount(), 4u);
  EXPECT_EQ(mesh.faceCount(), 1u);
  EXPECT_EQ(mesh.chart().droppedAxis(), 2);

  const auto faces = mesh.faces();
  ASSERT_EQ(faces.size(), 1u);
  EXPECT_EQ(faceArea(faces[0]), 1);
  ASSERT_EQ(faces[0].boundary.size(), 1u);
  EXPECT_GT(testing::doubledArea(faces[0].boundary[0]), 0);  // counter-clockwise
  EXPECT_EQ(faces[0].aspectId, -1);

  for (const MeshEdge& e : mesh.edges()) {
    EXPECT_EQ(e.sources, kBoundary);
    EXPECT_TRUE((e.leftFaceId == -1) != (e.rightFaceId == -1));
  }
  const int id = faces[0].faceId;
  EXPECT_EQ(mesh.locateFace(rational(1, 1, 2)), id);
  EXPECT_EQ(mesh.locateFace(rational(2, 2)), ReceiverMesh::kOutside);
  EXPECT_EQ(mesh.locateFace(rational(0, 1, 2)), ReceiverMesh::kOnEdgeOrVertex);
  EXPECT_EQ(mesh.locateFace(rational(1, 1)), ReceiverMesh::kOnEdgeOrVertex);
  expectFacesLocate(mesh);
}

TEST(ReceiverMesh, RejectsDegeneratePolygons) {
  EXPECT_THROW(ReceiverMesh(receiver({{0, 0, 0}, {1, 0, 0}, {1, 0, 0}})), std::invalid_argument);
  // A bow tie is not simple.
  ScenePolygon bowTie = squareReceiver();
  std::swap(bowTie.vertices[1], bowTie.vertices[2]);
  EXPECT_THROW(ReceiverMesh{bowTie}, std::invalid_argument);
}

TEST(ReceiverMesh, SegmentAcrossSplitsIntoTwoFacesKeepingItsSource) {
  ReceiverMesh mesh(squareReceiver());
  const int original = mesh.faces()[0].faceId;
  mesh.clearModified();
  mesh.insertSegment(rational(1, 0, 2), rational(1, 2, 2), source(7));
  EXPECT_TRUE(mesh.isValid());
  EXPECT_EQ(mesh.faceCount(), 2u);
  EXPECT_EQ(mesh.vertexCount(), 6u);
  EXPECT_EQ(mesh.edgeCount(), 7u);

  int sourced = 0;
  for (const MeshEdge& e : mesh.edges()) {
    if (e.sources == kBoundary) continue;
    ++sourced;
    EXPECT_EQ(e.sources, std::vector<EdgeSource>{source(7)});
    EXPECT_EQ(e.a, rational(1, 0, 2));
    EXPECT_EQ(e.b, rational(1, 2, 2));
    EXPECT_NE(e.leftFaceId, e.rightFaceId);
    EXPECT_GE(e.leftFaceId, 0);
    EXPECT_GE(e.rightFaceId, 0);
  }
  EXPECT_EQ(sourced, 1);
  for (const MeshFace& f : mesh.faces()) EXPECT_EQ(faceArea(f), ExactFT(1) / 2);

  // Both halves are new faces; the old id is gone.
  EXPECT_FALSE(mesh.hasFace(original));
  const auto modified = mesh.modifiedFaces();
  ASSERT_EQ(modified.size(), 2u);
  for (int id : modified) EXPECT_NE(id, original);
  EXPECT_EQ((std::set<int>{mesh.locateFace(rational(1, 2, 4)), mesh.locateFace(rational(3, 2, 4))}),
            (std::set<int>(modified.begin(), modified.end())));
  expectFacesLocate(mesh);
}

TEST(ReceiverMesh, TwoCrossingSegmentsMakeFourFacesAndADegreeFourVertex) {
  ReceiverMesh mesh(squareReceiver());
  mesh.insertSegment(rational(1, 0, 2), rational(1, 2, 2), source(1));
  mesh.insertSegment(rational(0, 1, 2), rational(2, 1, 2), source(2));
  EXPECT_TRUE(mesh.isValid());
  EXPECT_EQ(mesh.faceCount(), 4u);
  EXPECT_EQ(mesh.vertexCount(), 9u);
  EXPECT_EQ(mesh.edgeCount(), 12u);
  EXPECT_EQ(degreeOf(mesh, rational(1, 1, 2)), 4);
  for (const MeshFace& f : mesh.faces()) EXPECT_EQ(faceArea(f), ExactFT(1) / 4);
  expectFacesLocate(mesh);
}

// Three faces side by side: the middle one's neighbours are the two others,
// an end one's the middle; interior points filled in for asked faces only,
// equal to those faces() computes.
TEST(ReceiverMesh, AdjacentFacesAndInteriorPointsOfSomeFaces) {
  ReceiverMesh mesh(squareReceiver());
  mesh.insertSegment(rational(1, 0, 3), rational(1, 3, 3), source(1));
  mesh.insertSegment(rational(2, 0, 3), rational(2, 3, 3), source(2));
  ASSERT_EQ(mesh.faceCount(), 3u);
  const std::vector<MeshFace> full = mesh.faces();
  std::map<int, ExactFT> leftOf;  // face id → its smallest x
  for (const MeshFace& f : full) {
    ExactFT x = f.boundary[0][0].x();
    for (const ExactPoint2& q : f.boundary[0]) x = std::min(x, q.x());
    leftOf[f.faceId] = x;
  }
  int left = -1, middle = -1, right = -1;
  for (const auto& [id, x] : leftOf) (x == 0 ? left : x == ExactFT(1) / 3 ? middle : right) = id;
  ASSERT_TRUE(left >= 0 && middle >= 0 && right >= 0);
  EXPECT_EQ(mesh.adjacentFaces({middle}), (std::set<int>{left, right}));
  EXPECT_EQ(mesh.adjacentFaces({left}), (std::set<int>{middle}));
  EXPECT_EQ(mesh.adjacentFaces({left, middle}), (std::set<int>{right}));
  EXPECT_TRUE(mesh.adjacentFaces({left, middle, right}).empty());

  std::vector<MeshFace> some = mesh.faces(FaceDetail::BoundaryOnly);
  mesh.addInteriorPoints(some, {right});
  ASSERT_EQ(some.size(), full.size());
  for (std::size_t i = 0; i < some.size(); ++i) {
    ASSERT_EQ(some[i].faceId, full[i].faceId);
    if (some[i].faceId == right) {
      EXPECT_EQ(some[i].interiorPoint, full[i].interiorPoint);
      EXPECT_EQ(mesh.locateFace(some[i].interiorPoint), right);
    } else {
      EXPECT_EQ(some[i].interiorPoint, ExactPoint2(CGAL::ORIGIN));
    }
  }
}

TEST(ReceiverMesh, NeighbourhoodOfAPointHasTheFacesAndEdgeTypesTouchingIt) {
  // A corner whose own face does not rebuild takes a value a hair inside
  // its face on a contact edge, else agreeing values of the other faces
  // around it: what touches the point.
  ReceiverMesh mesh(squareReceiver());
  mesh.insertSegment(rational(1, 0, 2), rational(1, 2, 2), source(1, EventType::Contact));
  mesh.insertSegment(rational(0, 1, 2), rational(2, 1, 2), source(2, EventType::EvLightEdge));
  auto faceAt = [&](int nx, int ny, int d) { return mesh.locateFace(rational(nx, ny, d)); };
  auto sorted = [](std::vector<int> ids) {
    std::sort(ids.begin(), ids.end());
    return ids;
  };
  const PointNeighbourhood crossing = mesh.neighbourhood(rational(1, 1, 2));
  EXPECT_EQ(crossing.faceIds, sorted({faceAt(1, 1, 4), faceAt(3, 1, 4), faceAt(1, 3, 4), faceAt(3, 3, 4)}));
  EXPECT_EQ(crossing.edgeTypes, (std::vector<EventType>{EventType::EvLightEdge, EventType::Contact}));
  // On the contact segment below the crossing: the faces left and right of it.
  const PointNeighbourhood onEdge = mesh.neighbourhood(rational(2, 1, 4));
  EXPECT_EQ(onEdge.faceIds, sorted({faceAt(1, 1, 4), faceAt(3, 1, 4)}));
  EXPECT_EQ(onEdge.edgeTypes, std::vector<EventType>{EventType::Contact});
  const PointNeighbourhood onOutline = mesh.neighbourhood(rational(0, 1, 2));
  EXPECT_EQ(onOutline.faceIds, sorted({faceAt(1, 1, 4), faceAt(1, 3, 4)}));
  EXPECT_EQ(onOutline.edgeTypes, (std::vector<EventType>{EventType::PolygonBoundary, EventType::EvLightEdge}));
  const PointNeighbourhood corner = mesh.neighbourhood(rational(0, 0, 1));
  EXPECT_EQ(corner.faceIds, std::vector<int>{faceAt(1, 1, 4)});
  EXPECT_EQ(corner.edgeTypes, std::vector<EventType>{EventType::PolygonBoundary});
  const PointNeighbourhood inside = mesh.neighbourhood(rational(1, 1, 8));
  EXPECT_EQ(inside.faceIds, std::vector<int>{faceAt(1, 1, 4)});
  EXPECT_TRUE(inside.edgeTypes.empty());
  const PointNeighbourhood outside = mesh.neighbourhood(rational(3, 3, 2));
  EXPECT_TRUE(outside.faceIds.empty());
  EXPECT_TRUE(outside.edgeTypes.empty());
}

TEST(ReceiverMesh, InteriorPointsOfSliversThinnerThanRoundingStayInsideWhenRounded) {
  // A face's aspect is solved at its interior point rounded to doubles. In
  // a sliver between two events a ulp or two apart (objects a rounding
  // error apart) the exact interior point can round into the neighbour,
  // whose aspect the sliver then got (the fuzzer's coincident boxes moved
  // by 1e-13 m: floor values 3e-2 off). Slanted slivers 1.2 to 3 ulps high.
  const ExactFT ulp(std::ldexp(1.0, -53));  // of numbers in [0.5, 1)
  int slivers = 0;
  for (int slope = 1; slope <= 12; ++slope)
    for (const double width : {1.2, 1.5, 2.0, 3.0}) {
      ReceiverMesh mesh(squareReceiver());
      const ExactFT s = ExactFT(slope) / 37, y0 = ExactFT(1) / 3, w = ulp * ExactFT(width);
      mesh.insertSegment({0, y0}, {1, y0 + s}, source(1));
      mesh.insertSegment({0, y0 + w}, {1, y0 + s + w}, source(2));
      ASSERT_TRUE(mesh.isValid());
      for (const MeshFace& f : mesh.faces()) {
        const ExactPoint2 rounded = mesh.chart().toChart(mesh.solvePoint(f));
        EXPECT_EQ(mesh.locateFace(rounded), f.faceId) << "slope " << slope << "/37, width " << width << " ulps";
      }
      ++slivers;
    }
  EXPECT_EQ(slivers, 48);
}

TEST(ReceiverMesh, SegmentPartlyOutsideIsClipped) {
  ReceiverMesh mesh(squareReceiver());
  mesh.insertSegment(rational(2, -4, 4), rational(2, 1, 4), source(1));  // dangling
  EXPECT_TRUE(mesh.isValid());
  EXPECT_EQ(mesh.faceCount(), 1u);
  EXPECT_EQ(mesh.edgeCount(), 6u);
  bool found = false;
  for (const MeshEdge& e : mesh.edges())
    if (e.sources == std::vector<EdgeSource>{source(1)}) {
      found = true;
      EXPECT_EQ(e.a, rational(1, 0, 2));
      EXPECT_EQ(e.b, rational(2, 1, 4));
      EXPECT_EQ(e.leftFaceId, e.rightFaceId);  // an antenna inside the face
    }
  EXPECT_TRUE(found);

  // Wholly outside: nothing changes. Touching a corner only: nothing.
  mesh.insertSegment(rational(2, 0), rational(3, 1), source(2));
  mesh.insertSegment(rational(1, 1), rational(2, 2), source(3));
  EXPECT_EQ(mesh.edgeCount(), 6u);

  // A diagonal from far outside is cut at the corners.
  mesh.insertSegment(rational(-1, -1), rational(2, 2), source(4));
  EXPECT_TRUE(mesh.isValid());
  EXPECT_EQ(mesh.faceCount(), 2u);
  for (const MeshEdge& e : mesh.edges())
    if (e.sources == std::vector<EdgeSource>{source(4)}) {
      EXPECT_EQ(e.a, rational(0, 0));
      EXPECT_EQ(e.b, rational(1, 1));
    }
  expectFacesLocate(mesh);
}

TEST(ReceiverMesh, SegmentAlongTheBoundaryConsolidatesWithIt) {
  ReceiverMesh mesh(squareReceiver());
  const auto before = canonicalEdges(mesh);
  mesh.insertSegment(rational(1, 0, 4), rational(5, 0, 4), source(3));  // past the corner
  EXPECT_TRUE(mesh.isValid());
  EXPECT_EQ(mesh.faceCount(), 1u);
  EXPECT_EQ(mesh.edgeCount(), 5u);
  int both = 0;
  for (const MeshEdge& e : mesh.edges()) {
    if (e.sources.size() == 2) {
      ++both;
      EXPECT_EQ(e.sources, (std::vector<EdgeSource>{boundarySource(), source(3)}));
      EXPECT_EQ(e.a, rational(1, 0, 4));
      EXPECT_EQ(e.b, rational(1, 0));
    }
  }
  EXPECT_EQ(both, 1);
  mesh.removeSource(3);
  EXPECT_TRUE(mesh.isValid());
  EXPECT_TRUE(sameEdges(canonicalEdges(mesh), before));
}

TEST(ReceiverMesh, RemoveSourceRestoresTheStructureBeforeInsertion) {
  ReceiverMesh mesh(squareReceiver(4));
  mesh.insertSegment(rational(0, 1), rational(4, 3), source(1));
  mesh.insertSegment(rational(1, 0), rational(1, 4), source(2));
  const auto before = canonicalEdges(mesh);
  const std::size_t vertices = mesh.vertexCount(), faces = mesh.faceCount();

  // Crossing both, ending on one, overlapping one, along the outline, and a
  // second segment of the same surface continuing the first.
  mesh.insertSegment(rational(0, 3), rational(4, 0), source(5));
  mesh.insertSegment(rational(2, 0), rational(2, 3, 2), source(5));
  mesh.insertSegment(rational(1, 1), rational(1, 3), source(5));
  mesh.insertSegment(rational(4, 1), rational(4, 5), source(5));
  mesh.insertSegment(rational(1, 3), rational(2, 7, 2), source(5));
  EXPECT_TRUE(mesh.isValid());
  EXPECT_GT(mesh.faceCount(), faces);

  mesh.removeSource(5);
  EXPECT_TRUE(mesh.isValid());
  EXPECT_EQ(mesh.vertexCount(), vertices);
  EXPECT_EQ(mesh.faceCount(), faces);
  EXPECT_TRUE(sameEdges(canonicalEdges(mesh), before));
  expectFacesLocate(mesh);

  // Removing everything leaves the bare outline.
  mesh.removeSources({1, 2});
  EXPECT_TRUE(mesh.isValid());
  EXPECT_TRUE(sameEdges(canonicalEdges(mesh), canonicalEdges(ReceiverMesh(squareReceiver(4)))));
  EXPECT_THROW(mesh.removeSource(-1), std::invalid_argument);
  EXPECT_THROW(mesh.insertSegment(rational(0, 0), rational(1, 1), boundarySource()),
               std::invalid_argument);
}

TEST(ReceiverMesh, RemovingEdgesBetweenFacesLeavesNoRecordsBehind) {
  // CGAL 5.5 keeps the outer-CCB record of a face merged away by
  // remove_edge; isValid() counts the records, and the mesh deletes them.
  ReceiverMesh mesh(squareReceiver(4));
  for (int k = 0; k < 50; ++k) {
    mesh.insertSegments({{rational(0, 1), rational(4, 3), source(1)}, {rational(1, 0), rational(3, 4), source(2)}});
    mesh.insertSegment(rational(2, 0), rational(2, 4), source(3));
    ASSERT_TRUE(mesh.isValid()) << "after insertion " << k;
    mesh.removeSources({1, 2, 3});
    ASSERT_TRUE(mesh.isValid()) << "after removal " << k;
  }
  EXPECT_EQ(mesh.faceCount(), 1u);
  // Deleted as the faces merged, not found by walking the halfedges after.
  EXPECT_EQ(mesh.recordSweeps(), 0u);
}

TEST(ReceiverMesh, CollinearPiecesOfOneSurfaceAreOneEdge) {
  // Canonical form: two touching or overlapping pieces with the same
  // sources are one edge, whichever way they came in.
  ReceiverMesh a(squareReceiver(4)), b(squareReceiver(4));
  a.insertSegment(rational(1, 1), rational(2, 2), source(1));
  a.insertSegment(rational(2, 2), rational(3, 3), source(1));
  b.insertSegment(rational(3, 3), rational(1, 1), source(1));
  EXPECT_TRUE(a.isValid());
  EXPECT_TRUE(sameEdges(canonicalEdges(a), canonicalEdges(b)));
  EXPECT_EQ(a.edgeCount(), 5u);
}

TEST(ReceiverMesh, HoleFaceHasTwoLoops) {
  ReceiverMesh mesh(squareReceiver(4));
  const auto before = canonicalEdges(mesh);
  mesh.insertSegments({{rational(1, 1), rational(3, 1), source(1)},
                       {rational(3, 1), rational(3, 3), source(1)},
                       {rational(3, 3), rational(1, 3), source(2)},
                       {rational(1, 3), rational(1, 1), source(2)}});
  EXPECT_TRUE(mesh.isValid());
  ASSERT_EQ(mesh.faceCount(), 2u);
  for (const MeshFace& f : mesh.faces()) {
    if (f.boundary.size() == 2) {
      EXPECT_EQ(faceArea(f), 12);
      EXPECT_LT(testing::doubledArea(f.boundary[1]), 0);  // the hole runs clockwise
    } else {
      EXPECT_EQ(faceArea(f), 4);
    }
  }
  expectFacesLocate(mesh);
  mesh.removeSource(2);  // the square opens: one face with a dangling path
  EXPECT_TRUE(mesh.isValid());
  EXPECT_EQ(mesh.faceCount(), 1u);
  expectFacesLocate(mesh);
  mesh.removeSource(1);
  EXPECT_TRUE(sameEdges(canonicalEdges(mesh), before));
}

TEST(ReceiverMesh, BatchInsertionEqualsOneByOne) {
  std::mt19937 rng(11);
  const auto segments = testing::randomSegments(rng, 20);
  ReceiverMesh batch(squareReceiver(4)), single(squareReceiver(4));
  // Two sweeps, the second into a non-empty mesh.
  const auto half = segments.begin() + static_cast<std::ptrdiff_t>(segments.size() / 2);
  batch.insertSegments({segments.begin(), half});
  batch.insertSegments({half, segments.end()});
  for (const auto& s : segments) single.insertSegment(s.a, s.b, s.source);
  EXPECT_TRUE(batch.isValid());
  EXPECT_TRUE(single.isValid());
  EXPECT_EQ(batch.faceCount(), single.faceCount());
  EXPECT_TRUE(sameEdges(canonicalEdges(batch), canonicalEdges(single)));
  expectFacesLocate(batch);
}

TEST(ReceiverMesh, RandomInsertRemoveEqualsBuildingTheFinalSetFromScratch) {
  for (unsigned seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE(seed);
    std::mt19937 rng(seed);
    std::map<int, std::vector<SourcedSegment>> bySurface = randomSegmentsBySurface(rng, 14);

    ReceiverMesh mesh(squareReceiver(4));
    std::set<int> present;
    std::vector<int> order;
    for (const auto& [id, list] : bySurface) order.push_back(id);
    std::shuffle(order.begin(), order.end(), rng);
    for (int step = 0; step < 40; ++step) {
      const bool insert = present.size() < 3 || (rng() % 3 != 0 && present.size() < order.size());
      if (insert) {
        std::vector<int> absent;
        for (int id : order)
          if (!present.count(id)) absent.push_back(id);
        const int id = absent[rng() % absent.size()];
        if (rng() % 2)
          mesh.insertSegments(bySurface[id]);
        else
          for (const auto& s : bySurface[id]) mesh.insertSegment(s.a, s.b, s.source);
        present.insert(id);
      } else if (rng() % 4 != 0) {
        auto it = present.begin();
        std::advance(it, rng() % present.size());
        mesh.removeSource(*it);
        present.erase(it);
      } else {
        std::vector<int> gone(present.begin(), present.end());
        std::shuffle(gone.begin(), gone.end(), rng);
        gone.resize(2);
        mesh.removeSources(gone);
        for (int id : gone) present.erase(id);
      }
      ASSERT_TRUE(mesh.isValid()) << "step " << step;

      std::vector<SourcedSegment> current;
      for (int id : present)
        current.insert(current.end(), bySurface[id].begin(), bySurface[id].end());
      ReceiverMesh scratch(squareReceiver(4));
      scratch.insertSegments(current);
      ASSERT_TRUE(scratch.isValid());
      EXPECT_EQ(mesh.vertexCount(), scratch.vertexCount());
      EXPECT_EQ(mesh.edgeCount(), scratch.edgeCount());
      EXPECT_EQ(mesh.faceCount(), scratch.faceCount());
      ASSERT_TRUE(sameEdges(canonicalEdges(mesh), canonicalEdges(scratch))) << "step " << step;
    }
    expectFacesLocate(mesh);
  }
}

// What an update reads instead of the whole mesh (faces by id, their edges,
// the cached boxes) equals the whole mesh's answers filtered, after every
// edit of a random sequence: the boxes must follow every edge change.
TEST(ReceiverMesh, PartialQueriesEqualTheWholeMeshFilteredAcrossEdits) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE(seed);
    std::mt19937 rng(seed);
    std::map<int, std::vector<SourcedSegment>> bySurface = randomSegmentsBySurface(rng, 12);
    ReceiverMesh mesh(squareReceiver(4));
    std::set<int> present;
    for (int step = 0; step < 24; ++step) {
      std::vector<int> absent;
      for (const auto& [id, list] : bySurface)
        if (!present.count(id)) absent.push_back(id);
      if (!absent.empty() && (present.size() < 2 || rng() % 3 != 0)) {
        const int id = absent[rng() % absent.size()];
        mesh.insertSegments(bySurface[id]);
        present.insert(id);
      } else {
        auto it = present.begin();
        std::advance(it, rng() % present.size());
        mesh.removeSource(*it);
        present.erase(it);
      }
      ASSERT_TRUE(mesh.isValid());
      const std::vector<MeshFace> all = mesh.faces();
      std::set<int> some;
      for (const MeshFace& f : all)
        if (rng() % 2) some.insert(f.faceId);

      std::vector<MeshFace> expected;
      for (const MeshFace& f : all)
        if (some.count(f.faceId)) expected.push_back(f);
      const std::vector<MeshFace> partial = mesh.faces(some, FaceDetail::WithInteriorPoint);
      ASSERT_EQ(partial.size(), expected.size()) << "step " << step;
      for (std::size_t i = 0; i < partial.size(); ++i) {
        EXPECT_EQ(partial[i].faceId, expected[i].faceId);
        EXPECT_TRUE(partial[i].boundary == expected[i].boundary);
        EXPECT_TRUE(partial[i].interiorPoint == expected[i].interiorPoint);
      }

      std::vector<MeshEdge> edges;
      for (const MeshEdge& e : mesh.edges())
        if (some.count(e.leftFaceId) || some.count(e.rightFaceId)) edges.push_back(e);
      const std::vector<MeshEdge> partialEdges = mesh.edgesOfFaces(some);
      ASSERT_EQ(partialEdges.size(), edges.size()) << "step " << step;
      for (std::size_t i = 0; i < edges.size(); ++i) {
        EXPECT_TRUE(partialEdges[i].a == edges[i].a && partialEdges[i].b == edges[i].b);
        EXPECT_EQ(partialEdges[i].sources, edges[i].sources);
        EXPECT_EQ(partialEdges[i].leftFaceId, edges[i].leftFaceId);
        EXPECT_EQ(partialEdges[i].rightFaceId, edges[i].rightFaceId);
      }

      std::map<int, Box3> boxes;
      for (const MeshFace& f : all)
        for (const auto& loop : f.boundary)
          for (const ExactPoint2& q : loop) boxes[f.faceId].add(mesh.chart().liftApprox(q));
      std::size_t visited = 0;
      mesh.forEachFaceBounds([&](const ReceiverMesh::FaceBounds& f) {
        ++visited;
        ASSERT_TRUE(boxes.count(f.faceId));
        const Box3& box = boxes[f.faceId];
        EXPECT_TRUE(f.bounds.lo.x == box.lo.x && f.bounds.lo.y == box.lo.y && f.bounds.lo.z == box.lo.z &&
                    f.bounds.hi.x == box.hi.x && f.bounds.hi.y == box.hi.y && f.bounds.hi.z == box.hi.z)
            << "step " << step << " face " << f.faceId;
      });
      EXPECT_EQ(visited, all.size());
    }
  }
}

TEST(ReceiverMesh, SameEditsGiveTheSameEdgeOrder) {
  // Output files should not depend on where the allocator put things.
  const auto build = [] {
    std::mt19937 rng(21);
    const auto segments = testing::randomSegments(rng, 12);
    auto mesh = std::make_unique<ReceiverMesh>(squareReceiver(4));
    for (const auto& s : segments) mesh->insertSegment(s.a, s.b, s.source);
    mesh->removeSources({1, 4, 7});
    return mesh;
  };
  const auto first = build();
  std::vector<int> spacer(1000, 1);  // different addresses for the second
  const auto second = build();
  const auto x = first->edges(), y = second->edges();
  EXPECT_TRUE(testing::sameEdges(x, y));
  ASSERT_EQ(x.size(), y.size());
  const auto fx = first->faces(FaceDetail::BoundaryOnly), fy = second->faces(FaceDetail::BoundaryOnly);
  ASSERT_EQ(fx.size(), fy.size());
  for (std::size_t i = 0; i < fx.size(); ++i) {
    EXPECT_EQ(fx[i].faceId, fy[i].faceId);
    EXPECT_EQ(fx[i].boundary, fy[i].boundary);
  }
}

TEST(ReceiverMesh, NonConvexLShapedReceiver) {
  // L: the notch x > 1, y > 1 is outside; (1, 1) is the reflex vertex.
  ReceiverMesh mesh(receiver({{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}}));
  EXPECT_EQ(mesh.faceCount(), 1u);
  EXPECT_EQ(faceArea(mesh.faces()[0]), 3);

  mesh.insertSegment(rational(3, 3, 2), rational(6, 6, 2), source(1));  // in the notch only
  EXPECT_EQ(mesh.edgeCount(), 6u);
  mesh.insertSegment(rational(-1, 3, 2), rational(6, 3, 2), source(2));  // x in [0, 1] only
  EXPECT_EQ(mesh.faceCount(), 2u);
  for (const MeshEdge& e : mesh.edges())
    if (e.sources == std::vector<EdgeSource>{source(2)}) {
      EXPECT_EQ(e.a, rational(0, 3, 2));
      EXPECT_EQ(e.b, rational(2, 3, 2));
    }
  // Through the reflex vertex, inside on both sides: split there, not cut.
  mesh.insertSegment(rational(1, 3, 2), rational(3, 1, 2), source(3));
  EXPECT_TRUE(mesh.isValid());
  EXPECT_EQ(degreeOf(mesh, rational(1, 1)), 4);
  // Crossing the notch: two pieces.
  mesh.insertSegment(rational(2, 7, 4), rational(7, 2, 4), source(4));
  EXPECT_TRUE(mesh.isValid());
  int pieces = 0;
  for (const MeshEdge& e : mesh.edges())
    for (const EdgeSource& s : e.sources) pieces += s == source(4);
  EXPECT_GE(pieces, 2);

  ExactFT total = 0;
  for (const MeshFace& f : mesh.faces()) total += faceArea(f);
  EXPECT_EQ(total, 3);
  expectFacesLocate(mesh);
  EXPECT_EQ(mesh.locateFace(rational(3, 3, 2)), ReceiverMesh::kOutside);

  mesh.removeSources({1, 2, 3, 4});
  EXPECT_TRUE(mesh.isValid());
  EXPECT_EQ(mesh.edgeCount(), 6u);
  EXPECT_EQ(mesh.faceCount(), 1u);
}

TEST(ReceiverMesh, SegmentClippingKeepsPiecesInsideTheClosedPolygon) {
  const std::vector<ExactPoint2> l{rational(0, 0), rational(2, 0), rational(2, 1),
                                   rational(1, 1), rational(1, 2), rational(0, 2)};
  // Along the notch's edge from outside: only the part on the outline.
  auto pieces = clipSegmentToPolygon(rational(1, 3), rational(1, 0), l);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0].source(), rational(1, 2));
  EXPECT_EQ(pieces[0].target(), rational(1, 0));
  // Across the notch: two pieces; through the reflex vertex only: one.
  EXPECT_EQ(clipSegmentToPolygon(rational(2, 7, 4), rational(7, 2, 4), l).size(), 2u);
  EXPECT_EQ(clipSegmentToPolygon(rational(1, 7, 4), rational(7, 1, 4), l).size(), 1u);
  EXPECT_TRUE(clipSegmentToPolygon(rational(1, 1), rational(1, 1), l).empty());
  EXPECT_TRUE(clipSegmentToPolygon(rational(3, 0), rational(3, 2), l).empty());
}

/// A square of side `side` on the plane through `origin` spanned by u, v.
ScenePolygon tiltedSquare(const Vec3& origin, const Vec3& u, const Vec3& v, double side) {
  return receiver({origin, origin + u * side, origin + (u + v) * side, origin + v * side});
}

TEST(ReceiverMesh, TiltedReceiversUseAChartDroppingXOrY) {
  struct Case {
    Vec3 u, v;
    int axis;
  };
  const Case cases[] = {{{0.2, 1, 0.1}, {-0.3, 0.1, 1}, 0}, {{1, 0.2, 0.1}, {0.1, -0.3, 1}, 1}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.axis);
    ReceiverMesh mesh(tiltedSquare({130.5, -47.25, 12.0}, c.u, c.v, 3.0));
    EXPECT_EQ(mesh.chart().droppedAxis(), c.axis);
    EXPECT_TRUE(mesh.isValid());
    EXPECT_EQ(mesh.faceCount(), 1u);
    EXPECT_EQ(mesh.edgeCount(), 4u);

    const auto& o = mesh.outline();
    const ExactPoint2 m01 = CGAL::midpoint(o[0], o[1]), m23 = CGAL::midpoint(o[2], o[3]);
    const ExactPoint2 m12 = CGAL::midpoint(o[1], o[2]), m30 = CGAL::midpoint(o[3], o[0]);
    mesh.insertSegment(m01, m23, source(1));
    mesh.insertSegment(m12, m30, source(2));
    EXPECT_TRUE(mesh.isValid());
    EXPECT_EQ(mesh.faceCount(), 4u);
    for (const MeshFace& f : mesh.faces())
      EXPECT_GT(testing::doubledArea(f.boundary[0]), 0);  // counter-clockwise in the chart
    for (const ExactPoint2& p : mesh.vertices())
      EXPECT_EQ(mesh.chart().plane()(mesh.chart().lift(p)), 0);  // on the exact plane
    expectFacesLocate(mesh);
  }
}

TEST(ReceiverMesh, FarFromTheOriginStillExact) {
  std::mt19937 rng(5);
  const auto segments = testing::randomSegments(rng, 10);
  ReceiverMesh near(squareReceiver(4)), far(squareReceiver(4, 1e6));
  near.insertSegments(segments);
  std::vector<SourcedSegment> shifted = segments;
  const ExactKernel::Vector_2 offset(ExactFT(1e6), 0);
  for (auto& s : shifted) {
    s.a = s.a + offset;
    s.b = s.b + offset;
  }
  far.insertSegments(shifted);
  EXPECT_TRUE(far.isValid());
  EXPECT_EQ(near.vertexCount(), far.vertexCount());
  EXPECT_EQ(near.edgeCount(), far.edgeCount());
  EXPECT_EQ(near.faceCount(), far.faceCount());
  expectFacesLocate(far);
}

TEST(ReceiverMesh, BatchInsertionLeavesUntouchedFacesAlone) {
  ReceiverMesh mesh(squareReceiver(4));
  mesh.insertSegment(rational(2, 0), rational(2, 4), source(1));
  const int left = mesh.locateFace(rational(1, 1));
  mesh.setAspectId(left, 9);
  mesh.clearModified();
  // Enough segments for a sweep, all inside the right half.
  std::vector<SourcedSegment> right;
  for (int k = 0; k < 6; ++k)
    right.push_back({rational(5, 1 + k, 2), rational(7, 2 + k, 2), source(10 + k)});
  mesh.insertSegments(right);
  EXPECT_TRUE(mesh.isValid());
  EXPECT_TRUE(mesh.hasFace(left));
  EXPECT_EQ(mesh.aspectId(left), 9);
  EXPECT_EQ(mesh.locateFace(rational(1, 1)), left);
  const auto modified = mesh.modifiedFaces();
  EXPECT_FALSE(std::binary_search(modified.begin(), modified.end(), left));
  EXPECT_EQ(modified.size(), mesh.faceCount() - 1);
}

TEST(ReceiverMesh, ModifiedFacesAndAspectsFollowEdits) {
  ReceiverMesh mesh(squareReceiver(4));
  const int whole = mesh.faces()[0].faceId;
  mesh.setAspectId(whole, 42);
  mesh.clearModified();
  EXPECT_TRUE(mesh.modifiedFaces().empty());

  // A dangling edge changes the face but does not split it.
  mesh.insertSegment(rational(0, 2), rational(1, 2), source(1));
  EXPECT_EQ(mesh.modifiedFaces(), std::vector<int>{whole});
  EXPECT_EQ(mesh.aspectId(whole), 42);
  mesh.clearModified();

  // A split: two fresh ids, both inheriting the aspect.
  mesh.insertSegment(rational(2, 0), rational(2, 4), source(2));
  const auto split = mesh.modifiedFaces();
  ASSERT_EQ(split.size(), 2u);
  EXPECT_FALSE(mesh.hasFace(whole));
  for (int id : split) {
    EXPECT_GT(id, whole);
    EXPECT_EQ(mesh.aspectId(id), 42);
  }
  mesh.setAspectId(split[1], 43);
  mesh.clearModified();

  // A merge: one fresh id.
  mesh.removeSource(2);
  const auto merged = mesh.modifiedFaces();
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_GT(merged[0], split[1]);
  EXPECT_TRUE(mesh.isValid());
  EXPECT_THROW(mesh.aspectId(split[0]), std::out_of_range);
}

}  // namespace
}  // namespace penumbra
