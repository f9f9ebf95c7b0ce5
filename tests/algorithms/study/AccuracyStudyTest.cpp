// The accuracy study on the tiny two-frame scene (a box over a floor): the
// exact methods agree with the brute-force reference to rounding, Monte
// Carlo's error shrinks like 1/sqrt(rays) or faster (it is stratified), the
// mesh's refinement and the uniform mesh get better with their parameter.

#include "study/AccuracyStudy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "scene/SceneError.h"
#include "scene/SceneLoader.h"

namespace penumbra::study {
namespace {

Scene tinyBox() {
  return loadScene(std::string(PENUMBRA_TEST_DATA_DIR) + "/scenes/tiny-box.scene.json",
                   [](const std::string&, std::vector<std::string>&) { return std::vector<std::vector<Vec3>>{}; })
      .scene;
}

const StudyRow& rowOf(const AccuracyStudyResult& r, int frame, const std::string& method, double parameter,
                      const std::string& set) {
  for (const StudyRow& row : r.rows)
    if (row.frame == frame && row.method == method && row.parameter == parameter && row.pointSet == set) return row;
  throw std::runtime_error("no row " + method + " " + std::to_string(parameter) + " " + set);
}

class AccuracyStudyOnTinyBox : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    AccuracyStudyOptions options;
    options.probePoints = 400;
    options.boundaryPoints = 400;
    options.vertexPoints = 400;
    options.tolerances = {0.1, 0.01};
    options.uniformSpacings = {0.4, 0.2};
    options.raysPerPoint = {16, 64, 256, 1024};
    options.imagePixels = 30;
    options.seed = 5;
    result_ = new AccuracyStudyResult(runAccuracyStudy(tinyBox(), options));
  }
  static void TearDownTestSuite() { delete result_; }
  static AccuracyStudyResult* result_;
};
AccuracyStudyResult* AccuracyStudyOnTinyBox::result_ = nullptr;

TEST_F(AccuracyStudyOnTinyBox, MeasuresEveryMethodOnEveryFrameAndPointSet) {
  const AccuracyStudyResult& r = *result_;
  EXPECT_GT(r.sceneMaximum, 0.0);
  ASSERT_EQ(r.frames.size(), 2u);
  EXPECT_TRUE(r.frames[1].incremental);
  for (int frame : {0, 1}) {
    for (const char* set : {"probe", "boundary", "vertices"}) {
      // The tiny mesh has fewer than 400 vertices: all of them are taken.
      const long long expected = std::string(set) == "vertices" ? std::min(400LL, r.frames[frame].meshVertices) : 400;
      EXPECT_GT(expected, 50) << set;
      EXPECT_EQ(rowOf(r, frame, "reference", 0, set).error.points, expected) << set;
      EXPECT_EQ(rowOf(r, frame, "exact-full", 0, set).error.points, expected) << set;
      EXPECT_EQ(rowOf(r, frame, "monte-carlo", 1024, set).error.points, expected) << set;
    }
    EXPECT_EQ(rowOf(r, frame, "refined", 0.01, "boundary").error.nonFinite, 0);
    EXPECT_EQ(rowOf(r, frame, "uniform", 0.2, "probe").error.nonFinite, 0);
  }
  EXPECT_GT(rowOf(r, 1, "exact-incremental", 0, "probe").secondsPerFrame, 0.0);
  EXPECT_EQ(r.image.frame, 1);
  EXPECT_EQ(r.image.polygonId, 0);  // the floor
  ASSERT_EQ(r.image.labels.size(), 4u);
  for (const auto& values : r.image.values) EXPECT_EQ(values.size(), r.image.pixelOfPoint.size());
}

TEST_F(AccuracyStudyOnTinyBox, ExactMethodsAgreeWithTheBruteForceReference) {
  for (int frame : {0, 1}) {
    for (const char* set : {"probe", "boundary", "vertices"}) {
      SCOPED_TRACE(::testing::Message() << "frame " << frame << " " << set);
      const StudyRow& full = rowOf(*result_, frame, "exact-full", 0, set);
      EXPECT_LE(full.error.max, 1e-9);
      EXPECT_EQ(full.error.nonFinite, 0);
      if (frame == 1) {
        EXPECT_LE(rowOf(*result_, frame, "exact-incremental", 0, set).error.max, 1e-9);
      }
    }
  }
}

TEST_F(AccuracyStudyOnTinyBox, MonteCarloErrorShrinksLikeOneOverSquareRootOfRaysOrFaster) {
  // Mean errors at 400 points; each 4x the rays should at least halve the
  // error (1/sqrt(N)), with 25 % slack for the noise of 400 points, and
  // stratification gives no more than N^-1 on these sets (penumbra: N^-3/4).
  for (int frame : {0, 1}) {
    for (const char* set : {"probe", "boundary", "vertices"}) {
      SCOPED_TRACE(::testing::Message() << "frame " << frame << " " << set);
      double previous = rowOf(*result_, frame, "monte-carlo", 16, set).error.mean;
      EXPECT_GT(previous, 0.0);
      for (int rays : {64, 256, 1024}) {
        const double mean = rowOf(*result_, frame, "monte-carlo", rays, set).error.mean;
        const double ratio = mean / previous;
        EXPECT_LE(ratio, 0.5 * 1.25) << rays << " rays";
        EXPECT_GE(ratio, 0.25 * 0.75) << rays << " rays";
        previous = mean;
      }
    }
  }
}

TEST_F(AccuracyStudyOnTinyBox, RefinementAndUniformMeshesImproveWithTheirParameter) {
  for (int frame : {0, 1}) {
    SCOPED_TRACE(::testing::Message() << "frame " << frame);
    const StudyRow& coarse = rowOf(*result_, frame, "refined", 0.1, "probe");
    const StudyRow& fine = rowOf(*result_, frame, "refined", 0.01, "probe");
    EXPECT_LE(fine.error.max, 0.01 * 4.0 / 3.0);  // the refinement's own bound (Refinement.h)
    EXPECT_LT(fine.error.mean, coarse.error.mean);
    EXPECT_LT(rowOf(*result_, frame, "uniform", 0.2, "boundary").error.mean,
              rowOf(*result_, frame, "uniform", 0.4, "boundary").error.mean);
  }
}

TEST(AccuracyStudy, RefusesFramesTheSceneDoesNotHave) {
  AccuracyStudyOptions options;
  options.firstFrame = 1;
  options.lastFrame = 2;
  EXPECT_THROW(runAccuracyStudy(tinyBox(), options), InputError);
}

}  // namespace
}  // namespace penumbra::study
