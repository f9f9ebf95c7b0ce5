#include "vtkPenumbraShadowState.h"

#include "vtkPenumbraSceneHandle.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseKey.h"
#include "vtkObjectFactory.h"

#include <array>
#include <chrono>
#include <limits>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "meshing/Refinement.h"
#include "meshing/ShadowSolution.h"
#include "meshing/UpdateReport.h"
#include "scene/Scene.h"

vtkStandardNewMacro(vtkPenumbraShadowState);

namespace
{
std::string OptionsKey(const penumbra::MesherOptions& o)
{
  std::ostringstream key;
  key << o.sceneAnalysis << o.boundariesOnly << o.keepForEditing << o.keepHiddenSurfaces
      << (o.backprojection == penumbra::BackprojectionMethod::Seed) << " lights";
  for (int l : o.lights)
  {
    key << ' ' << l;
  }
  key << " receivers";
  for (int r : o.receivers)
  {
    key << ' ' << r;
  }
  return key.str();
}
}
vtkInformationKeyMacro(vtkPenumbraShadowState, SHADOW_STATE, ObjectBase);

struct vtkPenumbraShadowState::Internals
{
  std::shared_ptr<const penumbra::Scene> Scene; // the solution refers to it
  std::unique_ptr<penumbra::ShadowSolution> Solution;
  std::array<int, 3> SolutionGrid{ 0, 0, 0 };
  std::string SolutionOptions; // the options of the solution, as OptionsKey() writes them
  penumbra::UpdateReport LastReport;
  // Lit triangles per refinement tolerance, each following the solution:
  // after an incremental update only the polygons it changed are lit again.
  struct Lighting
  {
    penumbra::LightingCache Cache;
    penumbra::RefinedLighting Result;
    long long Generation = -1; // of the solution the result belongs to
  };
  std::map<double, Lighting> LightingByTolerance;
  long long Generation = 0;      // counts changes of the solution
  std::function<bool(double)> Progress; // the running Advance()'s callback, if any
  bool LastChangeIncremental = false;
};

vtkPenumbraShadowState::vtkPenumbraShadowState()
  : Internal(new Internals)
{
  this->GridResolution[0] = this->GridResolution[1] = this->GridResolution[2] = 15;
  this->Internal->LastReport.reason = "no solution yet";
}

vtkPenumbraShadowState::~vtkPenumbraShadowState()
{
  this->SetLightSubset(nullptr);
  this->SetReceiverSubset(nullptr);
}

namespace
{
/// "0, 3,7" → {0, 3, 7}; null or empty → {} (all). Non-numbers are an error.
std::vector<int> parseIndexList(const char* text, const char* what)
{
  std::vector<int> out;
  std::string item;
  std::istringstream in(text ? text : "");
  while (std::getline(in, item, ','))
  {
    const auto first = item.find_first_not_of(" \t");
    if (first == std::string::npos)
    {
      continue;
    }
    std::size_t used = 0;
    int value = -1;
    try
    {
      value = std::stoi(item.substr(first), &used);
    }
    catch (const std::exception&)
    {
      used = 0;
    }
    if (used == 0 || value < 0)
    {
      throw std::invalid_argument(std::string(what) + ": '" + item + "' is not an index >= 0");
    }
    out.push_back(value);
  }
  return out;
}
}

penumbra::MesherOptions vtkPenumbraShadowState::RequestedOptions() const
{
  penumbra::MesherOptions options;
  options.gridResolution = { this->GridResolution[0], this->GridResolution[1], this->GridResolution[2] };
  options.sceneAnalysis = this->SceneAnalysis;
  options.boundariesOnly = this->BoundariesOnly;
  options.keepForEditing = this->KeepIncrementalStructures;
  options.keepHiddenSurfaces = this->IncrementalUpdates;
  options.backprojection = this->SeedBackprojections ? penumbra::BackprojectionMethod::Seed
                                                     : penumbra::BackprojectionMethod::Propagate;
  options.lights = parseIndexList(this->LightSubset, "LightSubset");
  options.receivers = parseIndexList(this->ReceiverSubset, "ReceiverSubset");
  return options;
}

vtkPenumbraShadowState* vtkPenumbraShadowState::GetFromData(vtkDataObject* data)
{
  if (!data || !data->GetInformation())
  {
    return nullptr;
  }
  return vtkPenumbraShadowState::SafeDownCast(data->GetInformation()->Get(SHADOW_STATE()));
}

void vtkPenumbraShadowState::AttachToData(vtkDataObject* data, vtkPenumbraShadowState* state)
{
  if (!data)
  {
    return;
  }
  if (state)
  {
    data->GetInformation()->Set(SHADOW_STATE(), state);
  }
  else
  {
    data->GetInformation()->Remove(SHADOW_STATE());
  }
}

bool vtkPenumbraShadowState::HasSolution() const
{
  return this->Internal->Solution != nullptr;
}

int vtkPenumbraShadowState::GetFrame() const
{
  return this->Internal->Solution ? this->Internal->Solution->frame().frame : -1;
}

bool vtkPenumbraShadowState::GetLastUpdateIncremental() const
{
  return this->Internal->LastReport.incremental;
}

const char* vtkPenumbraShadowState::GetLastUpdateReason() const
{
  return this->Internal->LastReport.reason.c_str();
}

double vtkPenumbraShadowState::GetLastUpdateSeconds() const
{
  return this->Internal->LastReport.secondsTotal;
}

double vtkPenumbraShadowState::Irradiance(double x, double y, double z, int polygonId) const
{
  const penumbra::ShadowSolution* solution = this->Internal->Solution.get();
  if (!solution || polygonId < 0 ||
    polygonId >= static_cast<int>(solution->frame().polygons.size()))
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return solution->irradiance(penumbra::Vec3{ x, y, z }, polygonId);
}

vtkPenumbraShadowState::AdvanceKind vtkPenumbraShadowState::Advance(
  const vtkPenumbraSceneHandle& handle, std::function<bool(double)> progress)
{
  Internals& in = *this->Internal;
  const std::array<int, 3> grid{ this->GridResolution[0], this->GridResolution[1],
    this->GridResolution[2] };
  const penumbra::FrameGeometry& next = *handle.GetFrameGeometry();

  const bool sameScene = in.Solution && in.Scene == handle.GetScene();
  const penumbra::MesherOptions requested = this->RequestedOptions();
  const std::string optionsKey = OptionsKey(requested);
  const bool sameGrid = in.SolutionGrid == grid && in.SolutionOptions == optionsKey;
  if (sameScene && sameGrid)
  {
    if (in.Solution->frame().frame == next.frame)
    {
      this->LastAdvance = NOTHING;
      return NOTHING;
    }
    try
    {
      in.LastReport = in.Solution->update(next);
    }
    catch (...)
    {
      this->Reset();
      throw;
    }
    ++this->NumberOfUpdates;
    ++in.Generation;
    in.LastChangeIncremental = in.LastReport.incremental;
    this->LastAdvance = UPDATED;
    this->Modified();
    return UPDATED;
  }

  std::string reason = !in.Solution ? "first frame"
    : !sameScene                    ? "another scene"
    : in.SolutionGrid != grid       ? "grid resolution changed"
                                    : "meshing options changed";
  this->Reset();
  const auto start = std::chrono::steady_clock::now();
  penumbra::MesherOptions options = requested;
  // The solution keeps its options: route them through the state, which
  // forgets the caller's callback when this call ends.
  in.Progress = std::move(progress);
  options.progress = [&in](double done) { return !in.Progress || in.Progress(done); };
  struct Forget
  {
    Internals& in;
    ~Forget() { in.Progress = nullptr; }
  } forget{ in };
  in.Scene = handle.GetScene();
  try
  {
    in.Solution = std::make_unique<penumbra::ShadowSolution>(*in.Scene, next, options);
  }
  catch (...)
  {
    this->Reset();
    throw;
  }
  in.SolutionGrid = grid;
  in.SolutionOptions = optionsKey;
  in.LastReport = penumbra::UpdateReport{};
  in.LastReport.incremental = false;
  in.LastReport.reason = "full build: " + reason;
  in.LastReport.secondsTotal =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ++this->NumberOfFullBuilds;
  ++in.Generation;
  in.LastChangeIncremental = false;
  this->LastAdvance = FULL;
  this->Modified();
  return FULL;
}

const penumbra::RefinedLighting& vtkPenumbraShadowState::Lighting(const penumbra::RefinementOptions& options)
{
  Internals& in = *this->Internal;
  if (!in.Solution)
  {
    throw std::logic_error("vtkPenumbraShadowState::Lighting: no solution");
  }
  Internals::Lighting& lighting = in.LightingByTolerance[options.tolerance];
  if (lighting.Generation == in.Generation)
  {
    return lighting.Result;
  }
  // Incremental only when the cache saw the solution just before this change.
  const bool follows = lighting.Generation == in.Generation - 1 && in.LastChangeIncremental;
  try
  {
    lighting.Result = lighting.Cache.update(
      *in.Solution, options, follows ? &in.Solution->lastUpdate().relitReceivers : nullptr);
  }
  catch (...)
  {
    in.LightingByTolerance.erase(options.tolerance); // half done (cancelled): start afresh next time
    throw;
  }
  lighting.Generation = in.Generation;
  return lighting.Result;
}

int vtkPenumbraShadowState::GetLastLightingRelit(double tolerance) const
{
  const auto it = this->Internal->LightingByTolerance.find(tolerance);
  return it == this->Internal->LightingByTolerance.end() ? 0 : it->second.Cache.lastRelit();
}

int vtkPenumbraShadowState::GetLastLightingFacesRelit(double tolerance) const
{
  const auto it = this->Internal->LightingByTolerance.find(tolerance);
  return it == this->Internal->LightingByTolerance.end() ? 0 : it->second.Cache.lastRelitFaces();
}

void vtkPenumbraShadowState::Reset()
{
  this->Internal->Solution.reset();
  this->Internal->Scene.reset();
  this->Internal->SolutionGrid = { 0, 0, 0 };
  this->Internal->SolutionOptions.clear();
}

const penumbra::ShadowSolution* vtkPenumbraShadowState::GetSolution() const
{
  return this->Internal->Solution.get();
}

const penumbra::UpdateReport& vtkPenumbraShadowState::GetLastReport() const
{
  return this->Internal->LastReport;
}

void vtkPenumbraShadowState::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GridResolution: " << this->GridResolution[0] << " " << this->GridResolution[1]
     << " " << this->GridResolution[2] << "\n";
  os << indent << "SceneAnalysis: " << this->SceneAnalysis << "\n";
  os << indent << "BoundariesOnly: " << this->BoundariesOnly << "\n";
  os << indent << "KeepIncrementalStructures: " << this->KeepIncrementalStructures << "\n";
  os << indent << "IncrementalUpdates: " << this->IncrementalUpdates << "\n";
  os << indent << "SeedBackprojections: " << this->SeedBackprojections << "\n";
  os << indent << "Frame: " << this->GetFrame() << "\n";
  os << indent << "NumberOfFullBuilds: " << this->NumberOfFullBuilds << "\n";
  os << indent << "NumberOfUpdates: " << this->NumberOfUpdates << "\n";
  os << indent << "LastUpdateIncremental: " << this->GetLastUpdateIncremental() << "\n";
  os << indent << "LastUpdateReason: " << this->GetLastUpdateReason() << "\n";
  os << indent << "LastUpdateSeconds: " << this->GetLastUpdateSeconds() << "\n";
}
