// libFuzzer target: the scene loader on arbitrary bytes. Bad input must be
// refused with a one-line InputError that starts with the file name; a scene
// it accepts must give every frame with finite, planar-projected polygons.
// Anything else (another exception, a crash, a sanitizer report) is a bug.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "scene/SceneError.h"
#include "scene/SceneLoader.h"

namespace {

const std::string kPath = "fuzz/input.scene.json";

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "penumbra_fuzz_scene_loader: %s\n", what.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // Mesh files are out of scope here (VTK's readers are fuzzed by VTK); the
  // reader refuses as a missing file does.
  const penumbra::MeshFileReader noMeshes = [](const std::string& path, std::vector<std::string>&)
      -> std::vector<std::vector<penumbra::Vec3>> { throw penumbra::SceneError(path + ": mesh file not found"); };
  penumbra::SceneLoadResult loaded;
  try {
    loaded = penumbra::parseScene(text, kPath, noMeshes);
  } catch (const penumbra::InputError& e) {
    const std::string message = e.what();
    if (message.rfind(kPath + ": ", 0) != 0) fail("refusal without the file name: " + message);
    if (message.find('\n') != std::string::npos) fail("refusal on more than one line: " + message);
    return 0;
  }
  const penumbra::Scene& scene = loaded.scene;
  if (!(scene.size > 0.0) || !std::isfinite(scene.size)) fail("accepted a scene of size " + std::to_string(scene.size));
  const int frames = std::min(scene.frameCount(), 8);
  for (int k = 0; k < frames; ++k) {
    const penumbra::FrameGeometry frame = scene.frame(k);
    if (static_cast<int>(frame.polygons.size()) != scene.polygonCount()) fail("frame polygon count");
    for (const penumbra::ScenePolygon& p : frame.polygons)
      for (const penumbra::Vec3& v : p.vertices)
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
          fail("accepted a non-finite vertex in polygon " + std::to_string(p.id));
  }
  return 0;
}
