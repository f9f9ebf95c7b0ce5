// writeFalseColourPNG: headless PNG of a value grid, read back with VTK.

#include "PenumbraFalseColour.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

namespace penumbra {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("penumbra-filters-tests-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

std::array<int, 3> pixel(vtkImageData* image, int x, int y) {
  auto* rgb = static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
  return {rgb[0], rgb[1], rgb[2]};
}

std::array<int, 3> expected(double t) {
  const auto c = falseColourRamp(t);
  return {static_cast<int>(std::lround(c[0] * 255)), static_cast<int>(std::lround(c[1] * 255)),
          static_cast<int>(std::lround(c[2] * 255))};
}

void expectNear(const std::array<int, 3>& got, const std::array<int, 3>& want) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], 3) << "channel " << i;
}

TEST(FalseColour, RampRunsFromDarkBlueToDarkRed) {
  const auto lo = falseColourRamp(0.0), hi = falseColourRamp(1.0), mid = falseColourRamp(0.5);
  EXPECT_LT(lo[0] + lo[1] + lo[2], 0.5);  // near black: no light
  const auto blue = falseColourRamp(0.1);
  EXPECT_GT(blue[2], blue[0]);            // then blue
  EXPECT_GT(hi[0], 4 * hi[2]);            // red at the top
  EXPECT_GT(mid[1], 0.8);    // bright green-yellow in the middle
  EXPECT_EQ(falseColourRamp(-3.0), lo);
  EXPECT_EQ(falseColourRamp(7.0), hi);
}

TEST(FalseColour, WritesScaledCellsWithNaNAsGrey) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // 3 x 2 cells, row 0 at the bottom of the picture.
  const std::vector<double> values = {0.0, 5.0, 10.0,  //
                                      nan, 20.0, 10.0};
  const auto path = scratch("grid.png");
  writeFalseColourPNG(path.string(), 3, 2, values, 0.0, 20.0);

  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.string().c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  // 400 px at least on the long side: 134 px per cell.
  EXPECT_EQ(dims[0], 3 * 134);
  EXPECT_EQ(dims[1], 2 * 134);
  ASSERT_EQ(image->GetNumberOfScalarComponents(), 3);
  const int s = 134;
  expectNear(pixel(image, 0, 0), expected(0.0));
  expectNear(pixel(image, s + 5, 5), expected(0.25));
  expectNear(pixel(image, 2 * s + s - 1, s - 1), expected(0.5));
  expectNear(pixel(image, s + 1, s + 1), expected(1.0));
  EXPECT_EQ(pixel(image, 3, s + 3), (std::array<int, 3>{217, 217, 217}));
  std::filesystem::remove_all(path.parent_path());
}

TEST(FalseColour, FlatFieldAndErrors) {
  const auto path = scratch("flat.png");
  EXPECT_NO_THROW(writeFalseColourPNG(path.string(), 2, 2, {1, 1, 1, 1}, 1.0, 1.0, 1));
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_THROW(writeFalseColourPNG(path.string(), 2, 2, {1, 1, 1}, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(writeFalseColourPNG(path.string(), 1, 1, {1}, 2.0, 1.0), std::invalid_argument);
  ::testing::internal::CaptureStderr();
  EXPECT_THROW(writeFalseColourPNG((path.parent_path() / "no/such/dir/x.png").string(), 1, 1, {1},
                                   0.0, 1.0),
               std::runtime_error);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  std::filesystem::remove_all(path.parent_path());
}

}  // namespace
}  // namespace penumbra
