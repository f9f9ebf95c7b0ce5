#include "StudyImages.h"

#include <vtkImageAppend.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "PenumbraFalseColour.h"

namespace penumbra::charts {

namespace {

std::string panelName(int frame, std::size_t index, const char* kind) {
  char name[96];
  std::snprintf(name, sizeof name, "frame_%04d_%zu_%s.png", frame, index, kind);
  return name;
}

}  // namespace

StudyImageFiles writeStudyImages(const std::string& folder, const study::StudyImage& image,
                                 double sceneMaximum, double errorRange) {
  StudyImageFiles files;
  files.errorRange = errorRange;
  if (image.polygonId < 0 || image.values.empty()) return files;
  const std::filesystem::path dir(folder);
  const std::size_t cells = static_cast<std::size_t>(image.columns) * static_cast<std::size_t>(image.rows);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto raster = [&](const std::vector<double>& values) {
    std::vector<double> r(cells, nan);
    for (std::size_t i = 0; i < values.size(); ++i) r[static_cast<std::size_t>(image.pixelOfPoint[i])] = values[i];
    return r;
  };
  double top = 0.0;
  for (double e : image.values.front())
    if (std::isfinite(e)) top = std::max(top, e);
  if (!(top > 0.0)) top = 1.0;
  std::vector<std::string> irradianceFiles, errorFiles;
  for (std::size_t m = 0; m < image.values.size(); ++m) {
    const std::string irradiance = panelName(image.frame, m, "irradiance");
    writeFalseColourPNG((dir / irradiance).string(), image.columns, image.rows, raster(image.values[m]), 0.0, top, 240);
    irradianceFiles.push_back(irradiance);
    files.panels.push_back(irradiance);
    std::vector<double> error(image.values[m].size(), nan);
    if (m > 0)
      for (std::size_t i = 0; i < error.size(); ++i)
        error[i] = std::abs(image.values[m][i] - image.values[0][i]) / sceneMaximum;
    const std::string errorFile = panelName(image.frame, m, "error");
    writeFalseColourPNG((dir / errorFile).string(), image.columns, image.rows, raster(error), 0.0, errorRange, 240);
    errorFiles.push_back(errorFile);
    if (m > 0) files.panels.push_back(errorFile);
  }
  // Rows: vtkImageAppend along y puts its first input at the bottom.
  vtkNew<vtkImageAppend> rowsAppend;
  rowsAppend->SetAppendAxis(1);
  for (const auto* list : {&errorFiles, &irradianceFiles}) {
    vtkNew<vtkImageAppend> row;
    row->SetAppendAxis(0);
    for (const std::string& f : *list) {
      vtkNew<vtkPNGReader> reader;
      reader->SetFileName((dir / f).string().c_str());
      row->AddInputConnection(reader->GetOutputPort());
    }
    rowsAppend->AddInputConnection(row->GetOutputPort());
  }
  char combined[64];
  std::snprintf(combined, sizeof combined, "frame_%04d_methods.png", image.frame);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName((dir / combined).string().c_str());
  writer->SetInputConnection(rowsAppend->GetOutputPort());
  writer->Write();
  // The exact column's error cell (all grey) is in the joined picture only.
  std::filesystem::remove(dir / errorFiles.front());
  if (!std::filesystem::exists(dir / combined)) throw std::runtime_error((dir / combined).string() + ": writing failed");
  files.combined = combined;
  return files;
}

}  // namespace penumbra::charts
