#pragma once
// The subcommands of penumbra-batch. Each returns the exit status on success
// paths and throws (InputError, UnsupportedError, ...) otherwise; main()
// alone catches and prints the one-line `error:` message.

#include <string>
#include <vector>

namespace penumbra::batch {

struct ProbeOptions {
  std::string scene;
  int frame = 0;
  std::string points;
  std::string out;  ///< empty: standard output
  std::string method = "mesh";  ///< "mesh" (ShadowSolution) or "reference"
};

struct RunOptions {
  std::string scene;
  std::string out;
  std::string frames;  ///< "A:B" inclusive; empty: all frames
  std::string mode = "incremental";
  double tolerance = 0.01;  ///< refinement, relative to the frame's maximum; 0: none
  int grid = 15;            ///< voxels per axis of the regular grid
  // Asking for less (issue 9); the defaults give the complete exact result.
  std::vector<int> lights;     ///< light indices; empty: all
  std::vector<int> receivers;  ///< PolygonIds; empty: all
  bool boundariesOnly = false; ///< preview: maximal umbra/penumbra boundaries only
  bool seedBackprojections = false; ///< the whole reference clipping per face, no propagation
  bool noSceneAnalysis = false; ///< cast everything (same result, slower; for comparisons)
  bool progress = false;        ///< progress lines on standard error (also whenever it is a terminal)
};

struct SensorGridOptions {
  std::string scene;
  std::string out;
  int frame = 0;
  double spacing = 0.0;       ///< <= 0: EN 12464-1 spacing per polygon
  std::vector<int> polygons;  ///< empty: floor and desk tops
};

struct StudyOptions {
  std::string scene;
  std::string out;
  std::string frames;  ///< "A:B" inclusive; empty: the first frame and the next
  int points = 1000;   ///< random probe points per frame
  int boundaryPoints = -1;  ///< near discontinuity edges; < 0: as points
  int vertexPoints = -1;    ///< mesh vertices sampled; < 0: as points
  std::vector<double> tolerances;  ///< empty: 10 %, 3 %, 1 %, 0.3 %, 0.1 %
  std::vector<double> spacings;    ///< uniform meshes, metres; empty: 0.4, 0.2, 0.1
  std::vector<int> rays;           ///< per point; empty: 16, 64, 256, 1024, 4096
  int grid = 15;
  bool fullFirstFrameOnly = false;
  bool uniformEveryFrame = false;
  unsigned long long seed = 1;
  int imagePixels = 120;
  int imagePolygon = -1;
  bool plots = true;
};

struct CheckOptions {
  std::string scene;
  std::string out;
  int frame = 0;
  int samples = 8;             ///< random points compared per face
  unsigned long long seed = 1;
  std::vector<int> receivers;  ///< PolygonIds; empty: all
  bool progress = false;
};

int runProbe(const ProbeOptions& options);
int runCheck(const CheckOptions& options);
int runRun(const RunOptions& options);
int runSensorGrid(const SensorGridOptions& options);
int runStudy(const StudyOptions& options);

}  // namespace penumbra::batch
