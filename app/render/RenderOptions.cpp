#include "RenderOptions.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace penumbra::render {
namespace {

/// The whole of `text` as a number; false when anything is left over.
bool wholeNumber(const std::string& text, double& value) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(value);
}

}  // namespace

void parseSize(const std::string& text, int& width, int& height) {
  const auto x = text.find_first_of("xX");
  double w = 0, h = 0;
  if (x == std::string::npos || !wholeNumber(text.substr(0, x), w) ||
      !wholeNumber(text.substr(x + 1), h) || w != std::floor(w) || h != std::floor(h))
    throw UsageError("--size '" + text + "': expected WxH in pixels, e.g. 1200x900");
  if (w < 16 || h < 16 || w > 16384 || h > 16384)
    throw UsageError("--size '" + text + "': each side must be 16 to 16384 pixels");
  width = static_cast<int>(w);
  height = static_cast<int>(h);
}

std::vector<long long> parsePolygonIds(const std::string& text) {
  const auto bad = [&](const std::string& item) {
    return UsageError("--polygons '" + text + "': '" + item +
                      "' is not a polygon id or a range A-B (e.g. 0,6-35)");
  };
  const auto id = [&](const std::string& item, const std::string& digits) {
    if (digits.empty() || digits.size() > 15 ||
        digits.find_first_not_of("0123456789") != std::string::npos)
      throw bad(item);
    return std::stoll(digits);
  };
  std::vector<long long> ids;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? comma : comma - start);
    const std::size_t dash = item.find('-');
    if (dash == std::string::npos) {
      ids.push_back(id(item, item));
    } else {
      const long long first = id(item, item.substr(0, dash)), last = id(item, item.substr(dash + 1));
      if (last < first || last - first > 10000000) throw bad(item);
      for (long long k = first; k <= last; ++k) ids.push_back(k);
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return ids;
}

IrradianceRange parseRange(const std::string& text) {
  // Numbers hold no ':', so the first one separates MIN from MAX.
  const auto colon = text.find(':');
  IrradianceRange range;
  if (colon == std::string::npos || !wholeNumber(text.substr(0, colon), range.min) ||
      !wholeNumber(text.substr(colon + 1), range.max))
    throw UsageError("--range '" + text + "': expected MIN:MAX, e.g. 0:150");
  if (!(range.min < range.max))
    throw UsageError("--range '" + text + "': MIN must be less than MAX");
  return range;
}

}  // namespace penumbra::render
