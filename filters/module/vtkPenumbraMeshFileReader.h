/**
 * @class   vtkPenumbraMeshFileReader
 * @brief   reads a scene's mesh file with the VTK reader its extension names
 *
 * vtkPenumbraMeshFileReader is a source (no input port) producing a
 * vtkPolyData from a mesh file named by a scene (shared/scene-format.md §1):
 * `.obj` (vtkOBJReader), `.ply` (vtkPLYReader), `.stl` (vtkSTLReader) or
 * `.vtp` (vtkXMLPolyDataReader). The extension is matched case-insensitively.
 * The output is the reader's output as is: cell order (and so the scene's
 * PolygonId numbering) is the reader's.
 *
 * A missing file, an unknown extension or a reader failure is reported with
 * vtkErrorMacro, the request fails and the output stays empty;
 * GetFailureReason() then holds the reason as one line (without the file
 * name), for callers that report errors their own way. The wrapped reader's
 * own error and warning output is captured, never printed.
 *
 * @sa
 * vtkOBJReader vtkPLYReader vtkSTLReader vtkXMLPolyDataReader
 */

#ifndef vtkPenumbraMeshFileReader_h
#define vtkPenumbraMeshFileReader_h

#include "penumbraFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For FailureReason

class PENUMBRAFILTERS_EXPORT vtkPenumbraMeshFileReader : public vtkPolyDataAlgorithm
{
public:
  static vtkPenumbraMeshFileReader* New();
  vtkTypeMacro(vtkPenumbraMeshFileReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The mesh file to read. Default is nullptr (reading fails).
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /**
   * Why the last request failed, as one line without the file name; empty
   * after a successful read.
   */
  const char* GetFailureReason() const { return this->FailureReason.c_str(); }

  /**
   * Whether `fileName` ends in an extension this reader handles
   * (.obj, .ply, .stl, .vtp; any case).
   */
  static bool HasSupportedExtension(const char* fileName);

protected:
  vtkPenumbraMeshFileReader();
  ~vtkPenumbraMeshFileReader() override;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* FileName;
  std::string FailureReason;

private:
  vtkPenumbraMeshFileReader(const vtkPenumbraMeshFileReader&) = delete;
  void operator=(const vtkPenumbraMeshFileReader&) = delete;

  /// Records the reason, reports it with vtkErrorMacro, returns 0.
  int Fail(const std::string& reason);
};

#endif
