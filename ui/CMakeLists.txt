# gazelab_ui: Qt 6 widgets over the core. VTK 9.1's own Qt module is built for Qt 5, so the 3D
# view renders VTK's non-Qt modules offscreen and paints the image (views/scene_view.h).
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets)
if(NOT TARGET MPI::MPI_C)
  # Debian's VTK targets name MPI::MPI_C; nothing here uses MPI.
  add_library(MPI::MPI_C INTERFACE IMPORTED)
endif()
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel CommonMath
  CommonTransforms FiltersCore FiltersSources FiltersGeneral InteractionStyle RenderingCore RenderingFreeType
  RenderingOpenGL2 RenderingUI)

set(CMAKE_AUTOMOC ON)
add_library(gazelab_ui STATIC
  main_window.cc
  lab/lab_runner.cc
  views/image_view.cc
  views/scene_view.cc
)
target_include_directories(gazelab_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gazelab_ui PUBLIC gazelab_core Qt6::Widgets ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS gazelab_ui MODULES ${VTK_LIBRARIES})
