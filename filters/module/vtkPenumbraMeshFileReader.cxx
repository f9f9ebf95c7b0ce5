#include "vtkPenumbraMeshFileReader.h"

#include "PenumbraVTKErrorCapture.h"

#include "vtkAlgorithm.h"
#include "vtkErrorCode.h"
#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkOBJReader.h"
#include "vtkObjectFactory.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <filesystem>
#include <system_error>

vtkStandardNewMacro(vtkPenumbraMeshFileReader);

namespace
{
std::string LowerCaseExtension(const char* fileName)
{
  std::string ext = std::filesystem::path(fileName ? fileName : "").extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

/// The VTK reader for `fileName`'s extension, nullptr when there is none.
vtkSmartPointer<vtkAlgorithm> MakeReader(const char* fileName)
{
  const std::string ext = LowerCaseExtension(fileName);
  if (ext == ".obj")
  {
    auto reader = vtkSmartPointer<vtkOBJReader>::New();
    reader->SetFileName(fileName);
    return reader;
  }
  if (ext == ".ply")
  {
    auto reader = vtkSmartPointer<vtkPLYReader>::New();
    reader->SetFileName(fileName);
    return reader;
  }
  if (ext == ".stl")
  {
    auto reader = vtkSmartPointer<vtkSTLReader>::New();
    reader->SetFileName(fileName);
    // Keep the file's vertices and cells as written (no point merging).
    reader->MergingOff();
    return reader;
  }
  if (ext == ".vtp")
  {
    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName(fileName);
    return reader;
  }
  return nullptr;
}
/// vtkSTLReader reads any non-text file as binary STL, garbage included.
/// Empty when `fileName` looks like an STL file: text (ASCII STL), or a
/// binary whose size matches its triangle count (84 + 50 n bytes).
std::string CheckSTLLayout(const char* fileName)
{
  std::ifstream in(fileName, std::ios::binary);
  char head[256];
  in.read(head, sizeof head);
  const std::streamsize got = in.gcount();
  const bool text = std::all_of(head, head + got, [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u == '\n' || u == '\r' || u == '\t' || (u >= 32 && u < 127);
  });
  if (text)
  {
    return {};
  }
  std::error_code ec;
  const auto size = std::filesystem::file_size(fileName, ec);
  if (ec || got < 84)
  {
    return "not an STL file (neither text nor a binary STL header)";
  }
  std::uint32_t triangles = 0;
  for (int i = 3; i >= 0; --i)
  {
    triangles = (triangles << 8) | static_cast<unsigned char>(head[80 + i]);
  }
  const std::uintmax_t expected = 84 + 50 * static_cast<std::uintmax_t>(triangles);
  if (size != expected)
  {
    return "not an STL file (a binary STL of " + std::to_string(triangles) + " triangles has " +
      std::to_string(expected) + " bytes, this file " + std::to_string(size) + ")";
  }
  return {};
}
} // namespace

//------------------------------------------------------------------------------
vtkPenumbraMeshFileReader::vtkPenumbraMeshFileReader()
  : FileName(nullptr)
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkPenumbraMeshFileReader::~vtkPenumbraMeshFileReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
bool vtkPenumbraMeshFileReader::HasSupportedExtension(const char* fileName)
{
  const std::string ext = LowerCaseExtension(fileName);
  return ext == ".obj" || ext == ".ply" || ext == ".stl" || ext == ".vtp";
}

//------------------------------------------------------------------------------
int vtkPenumbraMeshFileReader::Fail(const std::string& reason)
{
  this->FailureReason = reason;
  vtkErrorMacro(<< (this->FileName ? this->FileName : "(no file name)") << ": " << reason);
  return 0;
}

//------------------------------------------------------------------------------
int vtkPenumbraMeshFileReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->FailureReason.clear();

  if (!this->FileName || !*this->FileName)
  {
    return this->Fail("no file name given");
  }
  std::error_code ec;
  const std::filesystem::path path(this->FileName);
  if (!std::filesystem::exists(path, ec))
  {
    return this->Fail("no such file");
  }
  if (!std::filesystem::is_regular_file(path, ec))
  {
    return this->Fail("not a regular file");
  }
  // Declared before the reader so that it outlives every observer it adds.
  penumbra::detail::VTKErrorCapture capture;
  vtkSmartPointer<vtkAlgorithm> reader = MakeReader(this->FileName);
  if (!reader)
  {
    const std::string ext = LowerCaseExtension(this->FileName);
    return this->Fail("unsupported mesh file extension '" + ext +
      "' (expected .obj, .ply, .stl or .vtp)");
  }
  if (vtkSTLReader::SafeDownCast(reader))
  {
    const std::string problem = CheckSTLLayout(this->FileName);
    if (!problem.empty())
    {
      return this->Fail(problem);
    }
  }
  capture.watch(reader);
  capture.watch(reader->GetExecutive());
  if (auto* xmlReader = vtkXMLPolyDataReader::SafeDownCast(reader))
  {
    // The XML reader reports its parser's errors through these observers.
    xmlReader->SetReaderErrorObserver(capture.command());
    xmlReader->SetParserErrorObserver(capture.command());
  }
  reader->Update();

  const unsigned long errorCode = reader->GetErrorCode();
  if (capture.hasError() || errorCode != vtkErrorCode::NoError)
  {
    std::string reason = capture.reason();
    if (reason.empty())
    {
      reason = vtkErrorCode::GetStringFromErrorCode(errorCode);
    }
    return this->Fail(reason);
  }
  vtkPolyData* read = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!read)
  {
    return this->Fail("the VTK reader produced no polygonal data");
  }
  output->ShallowCopy(read);
  return 1;
}

//------------------------------------------------------------------------------
void vtkPenumbraMeshFileReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "FailureReason: "
     << (this->FailureReason.empty() ? "(none)" : this->FailureReason.c_str()) << "\n";
}
