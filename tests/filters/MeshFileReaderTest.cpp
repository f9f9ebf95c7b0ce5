// vtkPenumbraMeshFileReader: the VTK reader chosen by extension, cells as the
// file has them, failures through vtkErrorMacro and GetFailureReason().

#include "vtkPenumbraMeshFileReader.h"

#include <gtest/gtest.h>

#include <string>

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

namespace {

const std::string kMeshes = std::string(PENUMBRA_TEST_DATA_DIR) + "/meshes/";

struct Counts {
  vtkIdType verts, lines, polys, strips;
};

Counts read(const std::string& name) {
  vtkNew<vtkPenumbraMeshFileReader> reader;
  reader->SetFileName((kMeshes + name).c_str());
  reader->Update();
  EXPECT_STREQ(reader->GetFailureReason(), "") << name;
  vtkPolyData* out = reader->GetOutput();
  return {out->GetNumberOfVerts(), out->GetNumberOfLines(), out->GetNumberOfPolys(),
          out->GetNumberOfStrips()};
}

TEST(MeshFileReader, ReadsEachFormatWithItsCells) {
  const Counts obj = read("faces-lines-points.obj");
  EXPECT_EQ(obj.polys, 3);
  EXPECT_EQ(obj.lines, 1);
  EXPECT_EQ(obj.verts, 1);
  EXPECT_EQ(read("quad-triangle.ply").polys, 2);
  EXPECT_EQ(read("two-facets.stl").polys, 2);
  const Counts vtp = read("polys-verts-lines.vtp");
  EXPECT_EQ(vtp.polys, 2);
  EXPECT_EQ(vtp.verts, 1);
  EXPECT_EQ(vtp.lines, 1);
}

TEST(MeshFileReader, ExtensionIsCaseInsensitive) {
  EXPECT_TRUE(vtkPenumbraMeshFileReader::HasSupportedExtension("a/b/C.OBJ"));
  EXPECT_TRUE(vtkPenumbraMeshFileReader::HasSupportedExtension("x.Vtp"));
  EXPECT_FALSE(vtkPenumbraMeshFileReader::HasSupportedExtension("x.vtk"));
  EXPECT_FALSE(vtkPenumbraMeshFileReader::HasSupportedExtension("obj"));
  EXPECT_EQ(read("square.OBJ").polys, 1);
}

/// Reads `name` expecting failure; returns the reason. The error events are
/// observed so that nothing reaches the terminal, and counted.
std::string failureOf(const std::string& path, int* errorEvents = nullptr) {
  vtkNew<vtkPenumbraMeshFileReader> reader;
  int count = 0;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&count);
  onError->SetCallback([](vtkObject*, unsigned long, void* data, void*) { ++*static_cast<int*>(data); });
  reader->AddObserver(vtkCommand::ErrorEvent, onError);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, onError);
  reader->SetFileName(path.c_str());
  ::testing::internal::CaptureStderr();
  reader->Update();
  const std::string printed = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(printed, "") << "VTK printed for " << path;
  EXPECT_EQ(reader->GetOutput()->GetNumberOfCells(), 0);
  if (errorEvents) *errorEvents = count;
  return reader->GetFailureReason();
}

TEST(MeshFileReader, FailuresAreReportedNotPrinted) {
  int events = 0;
  EXPECT_EQ(failureOf(kMeshes + "does-not-exist.obj", &events), "no such file");
  EXPECT_GE(events, 1);
  EXPECT_NE(failureOf(kMeshes + "README.md").find("unsupported mesh file extension '.md'"),
            std::string::npos);
  EXPECT_NE(failureOf(kMeshes + "garbage.ply"), "");
  EXPECT_NE(failureOf(kMeshes + "garbage.vtp"), "");
  EXPECT_EQ(failureOf(kMeshes), "not a regular file");
  EXPECT_NE(failureOf(kMeshes + "truncated-binary.stl").find("a binary STL of 3 triangles has 234 bytes"),
            std::string::npos);
}

TEST(MeshFileReader, BinarySTLEvenWithASolidHeader) {
  EXPECT_EQ(read("one-facet-binary.stl").polys, 1);
}

TEST(MeshFileReader, PrintSelfNamesTheFile) {
  vtkNew<vtkPenumbraMeshFileReader> reader;
  reader->SetFileName("mesh.obj");
  std::ostringstream os;
  reader->Print(os);
  EXPECT_NE(os.str().find("FileName: mesh.obj"), std::string::npos);
}

}  // namespace
