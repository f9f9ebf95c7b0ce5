# penumbra-batch: the contract's command line (shared/scene-format.md §2).
add_executable(penumbra-batch
  main.cpp
  AtomicOutput.cpp
  BatchCommon.cpp
  BatchPipeline.cpp
  ProbeCommand.cpp
  RunCommand.cpp
  SensorGridCommand.cpp
  StudyCommand.cpp)
target_link_libraries(penumbra-batch PRIVATE
  Penumbra::Filters
  Penumbra::algorithms
  penumbra_study_charts
  CLI11::CLI11
  nlohmann_json::nlohmann_json)
target_compile_options(penumbra-batch PRIVATE ${PENUMBRA_WARNINGS})
# Debian's VTK: modules with object factories need their auto-init.
find_package(VTK 9.1 REQUIRED COMPONENTS RenderingContextOpenGL2 RenderingFreeType RenderingOpenGL2)
vtk_module_autoinit(TARGETS penumbra-batch MODULES Penumbra::Filters
  VTK::RenderingContextOpenGL2 VTK::RenderingFreeType VTK::RenderingOpenGL2)
