# penumbra_algorithms: the geometry and lighting core. No VTK, no Qt: the
# check below fails the configure step if a source includes either.
file(GLOB_RECURSE PENUMBRA_ALGORITHM_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)

foreach(source IN LISTS PENUMBRA_ALGORITHM_SOURCES)
  file(STRINGS ${source} forbidden REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"](vtk|Q[A-Z]|qt)")
  if(forbidden)
    message(FATAL_ERROR "algorithms/ must not depend on VTK or Qt: ${source}: ${forbidden}")
  endif()
endforeach()

add_library(penumbra_algorithms STATIC ${PENUMBRA_ALGORITHM_SOURCES})
add_library(Penumbra::algorithms ALIAS penumbra_algorithms)
target_include_directories(penumbra_algorithms PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(penumbra_algorithms PRIVATE ${PENUMBRA_WARNINGS})
target_link_libraries(penumbra_algorithms
  PUBLIC CGAL::CGAL nlohmann_json::nlohmann_json OpenMeshCore
  PRIVATE embree Threads::Threads)
set_target_properties(penumbra_algorithms PROPERTIES POSITION_INDEPENDENT_CODE ON)
