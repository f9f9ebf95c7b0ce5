# penumbra: the Qt5 desktop app over the filter pipeline (Penumbra::Filters).
# A thin layer: the pipeline in ShadowPipeline, the 3D view in SceneView (VTK
# only), the window and its docks in MainWindow (Qt), the test scripts in
# ScriptRunner. Rendering needs an X display (run under xvfb-run without one).
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Concurrent)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore
  CommonDataModel
  FiltersCore
  FiltersExtraction    # vtkExtractSelection
  FiltersGeneral       # vtkContourTriangulator
  FiltersSources
  GUISupportQt         # QVTKOpenGLNativeWidget
  IOImage
  InteractionStyle
  RenderingAnnotation  # vtkScalarBarActor
  RenderingCore
  RenderingFreeType
  RenderingLabel       # vtkLabeledDataMapper
  RenderingOpenGL2)

set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTOUIC ON)

add_executable(penumbra
  main.cpp
  AccuracyPanel.cpp
  AccuracyPanel.h
  MainWindow.cpp
  MainWindow.h
  ScriptRunner.cpp
  ScriptRunner.h
  SceneView.cpp
  SceneView.h
  ShadowPipeline.cpp
  ShadowPipeline.h
  SolutionQueries.cpp
  SolutionQueries.h
  ViewsPanel.ui)
target_link_libraries(penumbra PRIVATE penumbra_allocator
  Penumbra::Filters
  Penumbra::algorithms
  penumbra_study_charts
  Qt5::Widgets
  Qt5::Concurrent
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::FiltersCore
  VTK::FiltersExtraction
  VTK::FiltersGeneral
  VTK::FiltersSources
  VTK::GUISupportQt
  VTK::IOImage
  VTK::InteractionStyle
  VTK::RenderingAnnotation
  VTK::RenderingCore
  VTK::RenderingFreeType
  VTK::RenderingLabel
  VTK::RenderingOpenGL2)
# algorithms/ names variables `emit`: no Qt keywords (Q_SIGNALS, Q_SLOTS, Q_EMIT).
target_compile_definitions(penumbra PRIVATE QT_NO_KEYWORDS
  PENUMBRA_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/data/office-145.scene.json")
# VTK's and Qt's macros are not -Wpedantic clean.
target_compile_options(penumbra PRIVATE -Wall -Wextra)
find_package(VTK 9.1 REQUIRED COMPONENTS RenderingContextOpenGL2)
vtk_module_autoinit(TARGETS penumbra MODULES
  VTK::RenderingContextOpenGL2 VTK::InteractionStyle VTK::RenderingCore VTK::RenderingFreeType VTK::RenderingOpenGL2)
