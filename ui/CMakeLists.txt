# gazelab_ui: Qt 6 widgets over the core. VTK 9.1's own Qt module is built for Qt 5, so the 3D
# view renders VTK's non-Qt modules offscreen and paints the image (views/scene_view.h).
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
  workstation.cc
  lab/lab_runner.cc
  lab/head_panel.cc
  views/image_view.cc
  views/scene_view.cc
  calibration/calibration_wizard.cc
  calibration/coverage_view.cc
  calibration/live_board_detector.cc
  calibration/wizard_specs.cc
  i18n/language.cc
  experiment/sequencer_panel.cc
  tracking/gaze_calibration_page.cc
  tracking/gaze_panel.cc
  tracking/vfoa_timeline.cc
  tracking/vfoa_tracks_dialog.cc
  tracking/live_gaze_tracker.cc
)
target_include_directories(gazelab_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gazelab_ui PUBLIC gazelab_core Qt6::Widgets Qt6::Charts ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS gazelab_ui MODULES ${VTK_LIBRARIES})

# English source strings; each translations/*.ts is compiled to .qm and embedded under :/i18n.
qt_add_translations(gazelab_ui TS_FILES ${CMAKE_SOURCE_DIR}/translations/gazelab_fr.ts RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete)
