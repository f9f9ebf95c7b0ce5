#include "events/LineReceivers.h"

namespace penumbra {

std::vector<std::size_t> reachedHits(const std::vector<LineHit>& hits, const HidingExemption& exempt) {
  std::vector<std::size_t> reached;
  for (std::size_t j = 0; j < hits.size(); ++j) {
    bool open = true;
    for (std::size_t i = 0; i < j && open && hits[i].distance < hits[j].distance; ++i)
      open = hits[i].polygonId == hits[j].polygonId || (exempt && exempt(hits[i].polygonId, hits[j].polygonId));
    if (open) reached.push_back(j);
    // Without exemptions nothing beyond the first distance is reached.
    else if (!exempt) break;
  }
  return reached;
}

}  // namespace penumbra
