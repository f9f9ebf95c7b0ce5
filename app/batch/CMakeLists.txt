# penumbra-batch: the contract's command line (shared/scene-format.md §2).
add_executable(penumbra-batch
  main.cpp
  AtomicOutput.cpp
  BatchCommon.cpp
  BatchPipeline.cpp
  ProbeCommand.cpp
  RunCommand.cpp
  SensorGridCommand.cpp)
target_link_libraries(penumbra-batch PRIVATE
  Penumbra::Filters
  Penumbra::algorithms
  CLI11::CLI11
  nlohmann_json::nlohmann_json)
target_compile_options(penumbra-batch PRIVATE ${PENUMBRA_WARNINGS})
# Debian's VTK: modules with object factories need their auto-init.
vtk_module_autoinit(TARGETS penumbra-batch MODULES Penumbra::Filters)
