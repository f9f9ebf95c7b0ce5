# penumbra-batch: the contract's command line (shared/scene-format.md §2).
add_executable(penumbra-batch
  main.cpp
  AtomicOutput.cpp
  BatchCommon.cpp
  BatchPipeline.cpp
  CheckCommand.cpp
  ProbeCommand.cpp
  RunCommand.cpp
  SensorGridCommand.cpp
  StudyCommand.cpp)
target_link_libraries(penumbra-batch PRIVATE penumbra_allocator
  Penumbra::Filters
  Penumbra::algorithms
  penumbra_study_charts
  CLI11::CLI11
  nlohmann_json::nlohmann_json)
target_compile_options(penumbra-batch PRIVATE ${PENUMBRA_WARNINGS})
# Debian's VTK: modules with object factories need their auto-init.
# The study's charts render offscreen: the context, OpenGL, fonts and the
# interactor style the context view asks for.
find_package(VTK 9.1 REQUIRED COMPONENTS InteractionStyle RenderingContextOpenGL2 RenderingFreeType RenderingOpenGL2)
target_link_libraries(penumbra-batch PRIVATE VTK::InteractionStyle)
vtk_module_autoinit(TARGETS penumbra-batch MODULES Penumbra::Filters
  VTK::InteractionStyle VTK::RenderingContextOpenGL2 VTK::RenderingFreeType VTK::RenderingOpenGL2)
