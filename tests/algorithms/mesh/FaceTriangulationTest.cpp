#include "mesh/FaceTriangulation.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

#include "MeshTestSupport.h"

namespace penumbra {
namespace {

using testing::faceArea;
using testing::rational;
using testing::receiver;
using testing::source;
using testing::squareReceiver;

ExactFT area(const MeshTriangle& t) { return CGAL::area(t.a, t.b, t.c); }

ExactPoint2 centroid(const MeshTriangle& t) { return CGAL::centroid(t.a, t.b, t.c); }

/// Whether the mesh edge [p, q] passes through the open triangle.
bool crossesInterior(const MeshTriangle& t, const ExactPoint2& p, const ExactPoint2& q) {
  const ExactKernel::Triangle_2 triangle(t.a, t.b, t.c);
  const auto hit = CGAL::intersection(triangle, ExactSegment2(p, q));
  if (!hit) return false;
  const ExactSegment2* s = boost::get<ExactSegment2>(&*hit);
  if (!s) return false;  // a point (or a triangle: impossible for a segment)
  return triangle.bounded_side(CGAL::midpoint(s->source(), s->target())) ==
         CGAL::ON_BOUNDED_SIDE;
}

/// Per face: triangles ccw, their areas summing exactly to the face's, none
/// crossed by a mesh edge, each centroid located in the face.
void expectExactCover(const ReceiverMesh& mesh, const std::vector<MeshTriangle>& triangles) {
  std::map<int, ExactFT> covered;
  const auto edges = mesh.edges();
  for (const MeshTriangle& t : triangles) {
    EXPECT_EQ(CGAL::orientation(t.a, t.b, t.c), CGAL::LEFT_TURN);
    // (A default-constructed lazy number is not zero: start from 0.)
    covered.try_emplace(t.faceId, ExactFT(0)).first->second += area(t);
    EXPECT_EQ(mesh.locateFace(centroid(t)), t.faceId);
    for (const MeshEdge& e : edges) EXPECT_FALSE(crossesInterior(t, e.a, e.b));
  }
  const auto faces = mesh.faces();
  EXPECT_EQ(covered.size(), faces.size());
  for (const MeshFace& f : faces) {
    ASSERT_TRUE(covered.count(f.faceId)) << f.faceId;
    EXPECT_EQ(covered.at(f.faceId), faceArea(f)) << f.faceId;
  }
}

TEST(FaceTriangulation, UnitSquareIsTwoTriangles) {
  const ReceiverMesh mesh(squareReceiver());
  const auto triangles = triangulate(mesh);
  EXPECT_EQ(triangles.size(), 2u);
  expectExactCover(mesh, triangles);
}

TEST(FaceTriangulation, CrossedSquareCoversEveryFace) {
  ReceiverMesh mesh(squareReceiver());
  mesh.insertSegment(rational(1, 0, 2), rational(1, 2, 2), source(1));
  mesh.insertSegment(rational(0, 1, 3), rational(3, 2, 3), source(2));
  const auto triangles = triangulate(mesh);
  expectExactCover(mesh, triangles);
}

TEST(FaceTriangulation, NonConvexFaceWithHoleAndDanglingEdges) {
  ReceiverMesh mesh(receiver({{0, 0, 0}, {4, 0, 0}, {4, 2, 0}, {2, 2, 0}, {2, 4, 0}, {0, 4, 0}}));
  // A floating triangle (a hole), a dangling edge from the outline and a
  // floating dangling edge.
  mesh.insertSegments({{rational(1, 1, 2), rational(3, 1, 2), source(1)},
                       {rational(3, 1, 2), rational(2, 3, 2), source(1)},
                       {rational(2, 3, 2), rational(1, 1, 2), source(1)},
                       {rational(4, 1), rational(3, 1), source(2)},
                       {rational(1, 3), rational(3, 7, 2), source(3)}});
  ASSERT_TRUE(mesh.isValid());
  ASSERT_EQ(mesh.faceCount(), 2u);
  const auto triangles = triangulate(mesh);
  expectExactCover(mesh, triangles);
}

TEST(FaceTriangulation, RandomMeshesAreCoveredExactly) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    SCOPED_TRACE(seed);
    std::mt19937 rng(seed);
    ReceiverMesh mesh(receiver({{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {2, 2, 0}, {0, 4, 0}}));
    mesh.insertSegments(testing::randomSegments(rng, 8));
    ASSERT_TRUE(mesh.isValid());
    expectExactCover(mesh, triangulate(mesh));
  }
}

TEST(FaceTriangulation, SteinerPointsBecomeVertices) {
  ReceiverMesh mesh(squareReceiver(2));
  mesh.insertSegment(rational(1, 0), rational(1, 2), source(1));
  const auto faces = mesh.faces();
  ASSERT_EQ(faces.size(), 2u);
  const int left = mesh.locateFace(rational(1, 1, 2));
  const ExactPoint2 inside = rational(1, 2, 4), onEdge = rational(2, 1, 2);
  const auto plain = triangulate(mesh);
  const auto refined = triangulate(mesh, {{left, {inside, onEdge, rational(3, 1, 2)}}});
  EXPECT_GT(refined.size(), plain.size());
  expectExactCover(mesh, refined);
  bool used = false;
  for (const MeshTriangle& t : refined)
    used |= t.faceId == left && (t.a == inside || t.b == inside || t.c == inside);
  EXPECT_TRUE(used);
}

}  // namespace
}  // namespace penumbra
