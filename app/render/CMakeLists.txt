# penumbra-render: PNG pictures of penumbra-batch's frame files (a triangle
# mesh coloured by irradiance, its discontinuity edges by event type).
# VTK only: it reads the files, not the scene model, so it links nothing of
# Penumbra's own libraries. Rendering needs an X display (Debian's VTK has no
# EGL/OSMesa); run it under `xvfb-run -a` where there is none.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore
  CommonDataModel
  CommonTransforms
  FiltersCore
  IOImage              # vtkPNGWriter
  IOXML                # vtkXMLPolyDataReader
  RenderingAnnotation  # vtkScalarBarActor, vtkLegendBoxActor
  RenderingCore
  RenderingFreeType    # text; needed by vtk_module_autoinit
  RenderingOpenGL2)

add_executable(penumbra-render
  main.cpp
  RenderOptions.cpp
  FrameFiles.cpp
  SurfaceSelection.cpp
  CameraFraming.cpp
  MeshPicture.cpp)
target_link_libraries(penumbra-render PRIVATE penumbra_allocator
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonTransforms
  VTK::FiltersCore
  VTK::IOImage
  VTK::IOXML
  VTK::RenderingAnnotation
  VTK::RenderingCore
  VTK::RenderingFreeType
  VTK::RenderingOpenGL2
  CLI11::CLI11
  nlohmann_json::nlohmann_json)
target_compile_options(penumbra-render PRIVATE ${PENUMBRA_WARNINGS})
# Header-only pieces of the algorithms (the event styles shared with the app).
target_include_directories(penumbra-render PRIVATE ${PROJECT_SOURCE_DIR}/algorithms)
vtk_module_autoinit(TARGETS penumbra-render MODULES
  VTK::RenderingCore VTK::RenderingFreeType VTK::RenderingOpenGL2)
