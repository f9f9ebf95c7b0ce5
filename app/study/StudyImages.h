#pragma once
// One frame's irradiance on one polygon for a few methods side by side, with
// their error maps below: a PNG per panel (PenumbraFalseColour's Turbo ramp)
// and one picture joining them (vtkImageAppend). Headless: no render window.

#include <string>
#include <vector>

#include "study/AccuracyStudy.h"

namespace penumbra::charts {

struct StudyImageFiles {
  std::vector<std::string> panels;  ///< file names, in the image's label order, irradiance then errors
  std::string combined;             ///< the joined picture's file name
  double errorRange = 0.0;          ///< error maps span 0 .. this (relative to the scene maximum)
};

/// Writes into `folder`: frame_KKKK_<i>_irradiance.png (0 .. the exact
/// panel's maximum), frame_KKKK_<i>_error.png for each method after the
/// exact one (|method - exact| / sceneMaximum over 0 .. errorRange) and
/// frame_KKKK_methods.png (irradiance above, errors below; the exact
/// column's error cell left grey). Throws std::runtime_error naming a file.
StudyImageFiles writeStudyImages(const std::string& folder, const study::StudyImage& image,
                                 double sceneMaximum, double errorRange = 0.05);

}  // namespace penumbra::charts
