// check-picture PNG WIDTH HEIGHT MIN_COLOURS: the picture is a PNG of that
// size holding more than MIN_COLOURS distinct colours (not a blank frame).

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <cstdlib>
#include <iostream>
#include <set>
#include <string>

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: check-picture PNG WIDTH HEIGHT MIN_COLOURS\n";
    return 2;
  }
  const std::string path = argv[1];
  const int width = std::atoi(argv[2]), height = std::atoi(argv[3]);
  const std::size_t minColours = static_cast<std::size_t>(std::atol(argv[4]));

  vtkNew<vtkPNGReader> reader;
  if (reader->CanReadFile(path.c_str()) == 0) {
    std::cerr << "check-picture: '" << path << "' is not a PNG file\n";
    return 1;
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] != width || dims[1] != height) {
    std::cerr << "check-picture: '" << path << "' is " << dims[0] << "x" << dims[1] << ", expected "
              << width << "x" << height << '\n';
    return 1;
  }
  const int components = image->GetNumberOfScalarComponents();
  if (image->GetScalarType() != VTK_UNSIGNED_CHAR || components < 3) {
    std::cerr << "check-picture: '" << path << "' is not 8-bit RGB\n";
    return 1;
  }
  std::set<unsigned long> colours;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const auto* p = static_cast<const unsigned char*>(image->GetScalarPointer(x, y, 0));
      colours.insert((static_cast<unsigned long>(p[0]) << 16) |
                     (static_cast<unsigned long>(p[1]) << 8) | p[2]);
    }
  std::cout << "check-picture: " << path << ": " << width << "x" << height << ", "
            << colours.size() << " colours\n";
  if (colours.size() <= minColours) {
    std::cerr << "check-picture: '" << path << "' has only " << colours.size()
              << " colours, expected more than " << minColours << '\n';
    return 1;
  }
  return 0;
}
