#include "sampling/MonteCarloIrradiance.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/PolygonTriangulation.h"
#include "scene/PolygonPlane.h"

namespace penumbra {

namespace {

/// splitmix64 (Steele, Lea, Flood 2014): a small, fast, well-mixed stream.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t state_;
};

std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  SplitMix64 g(seed ^ (a * 0xD1B54A32D192ED03ull) ^ (b * 0xABC98388FB8FAC03ull));
  return g.next();
}

/// Occlusion context: Embree hands it to the filter as the ray's context.
struct OcclusionContext {
  RTCIntersectContext base;  // first member: the filter sees &base
  const int* triangleToPolygon;
  const std::uint8_t* passThrough;  // per polygon: never blocks this light
  int receiverId;
};

void occlusionFilter(const RTCFilterFunctionNArguments* args) {
  const auto* ctx = reinterpret_cast<const OcclusionContext*>(args->context);
  for (unsigned int i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const unsigned int prim = RTCHitN_primID(args->hit, args->N, i);
    const int polygon = ctx->triangleToPolygon[prim];
    if (polygon == ctx->receiverId || ctx->passThrough[polygon]) args->valid[i] = 0;
  }
}

struct LightSampler {
  std::vector<std::array<Vec3, 3>> triangles;  // fan of the convex light
  std::vector<double> areas;
  double area = 0.0;
  Vec3 normal;  // unit, emitting side
  double radiance = 0.0;
  std::vector<std::uint8_t> passThrough;  // per polygon: lies in the light's plane
};

}  // namespace

struct MonteCarloIrradiance::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::string deviceError;
  std::vector<int> triangleToPolygon;
  std::vector<Vec3> receiverNormals;
  std::vector<LightSampler> lights;
  double sceneSize = 0.0;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  static void onDeviceError(void* userPtr, RTCError, const char* message) {
    auto* self = static_cast<Impl*>(userPtr);
    if (self->deviceError.empty()) self->deviceError = message ? message : "unknown error";
  }

  void throwIfDeviceFailed(const char* what) const {
    if (!deviceError.empty())
      throw std::runtime_error(std::string("Embree: ") + what + ": " + deviceError);
  }
};

MonteCarloIrradiance::MonteCarloIrradiance(const Scene& scene, const FrameGeometry& frame)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;

  // Scene size: the scene's when set, else this frame's bounds with lights.
  s.sceneSize = scene.size;
  if (!(s.sceneSize > 0.0)) {
    Box3 box;
    for (const ScenePolygon& poly : frame.polygons)
      for (const Vec3& v : poly.vertices) box.add(v);
    for (const Light& light : scene.lights)
      for (const Vec3& v : light.polygon) box.add(v);
    s.sceneSize = box.diagonal();
  }

  const std::size_t polygonCount = frame.polygons.size();
  s.receiverNormals.reserve(polygonCount);
  for (const ScenePolygon& poly : frame.polygons) s.receiverNormals.push_back(poly.normal);

  // Lights: fan triangles, areas, unit normal, the polygons in their plane.
  const double planeTolerance = 1e-9 * s.sceneSize;
  for (const Light& light : scene.lights) {
    LightSampler sampler;
    sampler.radiance = light.radiance;
    const PolygonPlane plane = polygonPlane(light.polygon);
    if (light.polygon.size() < 3 || !(plane.area > 0.0))
      throw std::invalid_argument("MonteCarloIrradiance: light '" + light.name +
                                  "' is degenerate");
    sampler.normal = plane.normal;
    for (std::size_t i = 1; i + 1 < light.polygon.size(); ++i) {
      const Vec3& a = light.polygon[0];
      const Vec3& b = light.polygon[i];
      const Vec3& c = light.polygon[i + 1];
      const double area = 0.5 * norm(cross(b - a, c - a));
      if (!(area > 0.0)) continue;
      sampler.triangles.push_back({a, b, c});
      sampler.areas.push_back(area);
      sampler.area += area;
    }
    const Vec3 centre = plane.centroid;
    sampler.passThrough.assign(polygonCount, 0);
    for (std::size_t k = 0; k < polygonCount; ++k) {
      const auto& vertices = frame.polygons[k].vertices;
      const bool inPlane = std::all_of(vertices.begin(), vertices.end(), [&](const Vec3& v) {
        return std::abs(dot(v - centre, sampler.normal)) <= planeTolerance;
      });
      sampler.passThrough[k] = inPlane ? 1 : 0;
    }
    s.lights.push_back(std::move(sampler));
  }

  // Embree: one triangle mesh of every polygon, primID -> PolygonId.
  std::vector<float> vertices;
  std::vector<unsigned int> indices;
  for (std::size_t k = 0; k < polygonCount; ++k) {
    const ScenePolygon& poly = frame.polygons[k];
    const auto base = static_cast<unsigned int>(vertices.size() / 3);
    for (const Vec3& v : poly.vertices) {
      vertices.push_back(static_cast<float>(v.x));
      vertices.push_back(static_cast<float>(v.y));
      vertices.push_back(static_cast<float>(v.z));
    }
    for (const auto& t : triangulatePolygon(poly.vertices, poly.normal)) {
      for (int corner : t) indices.push_back(base + static_cast<unsigned int>(corner));
      s.triangleToPolygon.push_back(static_cast<int>(k));
    }
  }

  s.device = rtcNewDevice("verbose=0");
  if (!s.device)
    throw std::runtime_error("Embree: cannot create a device (error " +
                             std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")");
  rtcSetDeviceErrorFunction(s.device, &Impl::onDeviceError, &s);
  s.scene = rtcNewScene(s.device);
  rtcSetSceneFlags(s.scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(s.scene, RTC_BUILD_QUALITY_HIGH);
  if (!indices.empty()) {
    RTCGeometry geometry = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
        vertices.size() / 3));
    auto* ib = static_cast<unsigned int*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned int),
        indices.size() / 3));
    s.throwIfDeviceFailed("allocating geometry buffers");
    std::copy(vertices.begin(), vertices.end(), vb);
    std::copy(indices.begin(), indices.end(), ib);
    rtcSetGeometryOccludedFilterFunction(geometry, &occlusionFilter);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(s.scene, geometry);
    rtcReleaseGeometry(geometry);
  }
  rtcCommitScene(s.scene);
  s.throwIfDeviceFailed("building the scene");
}

MonteCarloIrradiance::~MonteCarloIrradiance() = default;

MonteCarloIrradiance::Estimate MonteCarloIrradiance::estimate(const Vec3& p, int receiverId,
                                                              int raysPerLight,
                                                              std::uint64_t seed) const {
  const Impl& s = *impl_;
  if (receiverId < 0 || receiverId >= static_cast<int>(s.receiverNormals.size()))
    throw std::invalid_argument("MonteCarloIrradiance: no polygon " + std::to_string(receiverId));
  if (raysPerLight < 1)
    throw std::invalid_argument("MonteCarloIrradiance: raysPerLight must be at least 1");

  const Vec3& n = s.receiverNormals[static_cast<std::size_t>(receiverId)];
  const double maxAbs = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  const double tnear = 1e-7 * s.sceneSize + 4.0 * FLT_EPSILON * maxAbs;
  const bool anyGeometry = !s.triangleToPolygon.empty();

  Estimate result;
  double variance = 0.0;
  for (std::size_t l = 0; l < s.lights.size(); ++l) {
    const LightSampler& light = s.lights[l];
    OcclusionContext context;
    rtcInitIntersectContext(&context.base);
    context.triangleToPolygon = s.triangleToPolygon.data();
    context.passThrough = light.passThrough.data();
    context.receiverId = receiverId;

    double lightMean = 0.0;
    double lightVariance = 0.0;
    for (std::size_t t = 0; t < light.triangles.size(); ++t) {
      const auto& [a, b, c] = light.triangles[t];
      const double areaT = light.areas[t];
      const int k = std::max(
          2, static_cast<int>(std::lround(std::sqrt(raysPerLight * areaT / light.area))));
      SplitMix64 rng(mixSeed(seed, l, t));
      // Welford's running mean and sum of squared deviations of f.
      double mean = 0.0, m2 = 0.0;
      int count = 0;
      for (int i = 0; i < k; ++i) {
        for (int j = 0; j < k; ++j) {
          const double u1 = (i + rng.uniform()) / k;
          const double u2 = (j + rng.uniform()) / k;
          // Uniform square -> triangle map (area preserving).
          const double su = std::sqrt(u1);
          const Vec3 x = a * (1.0 - su) + b * (su * (1.0 - u2)) + c * (su * u2);
          const Vec3 d = x - p;
          const double r2 = dot(d, d);
          double f = 0.0;
          if (r2 > 0.0) {
            const double r = std::sqrt(r2);
            const Vec3 dir = d / r;
            const double cosP = dot(n, dir);
            const double cosX = -dot(light.normal, dir);
            if (cosP > 0.0 && cosX > 0.0) {
              bool visible = true;
              if (anyGeometry) {
                RTCRay ray;
                ray.org_x = static_cast<float>(p.x);
                ray.org_y = static_cast<float>(p.y);
                ray.org_z = static_cast<float>(p.z);
                ray.dir_x = static_cast<float>(dir.x);
                ray.dir_y = static_cast<float>(dir.y);
                ray.dir_z = static_cast<float>(dir.z);
                ray.tnear = static_cast<float>(tnear);
                ray.tfar = static_cast<float>(r * (1.0 - 1e-7));
                ray.time = 0.0f;
                ray.mask = 0xFFFFFFFFu;
                ray.id = 0;
                ray.flags = 0;
                rtcOccluded1(s.scene, &context.base, &ray);
                visible = ray.tfar >= 0.0f;  // -inf when occluded
              }
              if (visible) f = cosP * cosX / r2;
            }
          }
          ++count;
          const double delta = f - mean;
          mean += delta / count;
          m2 += delta * (f - mean);
        }
      }
      result.rays += count;
      lightMean += areaT * mean;
      // Var(A_t · mean_t) with the sample variance m2/(count-1).
      lightVariance += areaT * areaT * (m2 / (count - 1)) / count;
    }
    result.mean += light.radiance * lightMean;
    variance += light.radiance * light.radiance * lightVariance;
  }
  result.standardError = std::sqrt(variance);
  return result;
}

}  // namespace penumbra
