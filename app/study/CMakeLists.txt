# penumbra_study_charts: the accuracy study (algorithms/study) drawn with
# VTK's charts and false-colour images, for penumbra-batch study and the app.
find_package(VTK 9.1 REQUIRED COMPONENTS
  ChartsCore
  CommonCore
  CommonDataModel
  IOImage
  ImagingCore
  RenderingContext2D
  RenderingContextOpenGL2
  RenderingCore
  RenderingFreeType
  RenderingOpenGL2
  ViewsContext2D)
add_library(penumbra_study_charts STATIC StudyCharts.cpp StudyImages.cpp)
target_include_directories(penumbra_study_charts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(penumbra_study_charts
  PUBLIC Penumbra::algorithms VTK::ChartsCore VTK::CommonCore VTK::ViewsContext2D
  PRIVATE Penumbra::Filters VTK::CommonDataModel VTK::IOImage VTK::ImagingCore VTK::RenderingContext2D
          VTK::RenderingContextOpenGL2 VTK::RenderingCore VTK::RenderingFreeType VTK::RenderingOpenGL2)
target_compile_options(penumbra_study_charts PRIVATE -Wall -Wextra)
