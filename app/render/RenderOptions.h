#pragma once
// What penumbra-render was asked for, after the command line is parsed, and
// the two kinds of failure it reports (only main() catches them).

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace penumbra::render {

/// Bad input: a missing or unreadable file, a file without the arrays the
/// contract promises, a polygon id the mesh does not have. Exit status 1.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad usage: a malformed option value. Exit status 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class View { Top, Perspective, Front };
enum class Show { Irradiance, Edges, Both };

struct IrradianceRange {
  double min = 0.0, max = 0.0;
};

struct RenderOptions {
  std::string mesh;   ///< frame_KKKK.vtp
  std::string edges;  ///< frame_KKKK_edges.vtp; empty: none
  std::string out;    ///< the PNG to write
  std::string scene;  ///< *.scene.json whose lights are outlined; empty: none
  int width = 1200, height = 900;
  View view = View::Perspective;
  Show show = Show::Both;
  /// Only these PolygonIds (of those facing the camera); empty: all.
  std::vector<long long> polygons;
  std::optional<IrradianceRange> range;  ///< colour scale; default: the shown data's
  std::optional<double> azimuth;         ///< degrees; perspective and front only
  std::optional<double> elevation;       ///< degrees; perspective and front only
};

/// "WxH" with 16 <= W, H <= 16384. Throws UsageError.
void parseSize(const std::string& text, int& width, int& height);
/// "ID,ID,A-B,...": PolygonIds and inclusive ranges of them, in the order
/// given. Throws UsageError.
std::vector<long long> parsePolygonIds(const std::string& text);
/// "MIN:MAX", finite, MIN < MAX. Throws UsageError.
IrradianceRange parseRange(const std::string& text);

}  // namespace penumbra::render
