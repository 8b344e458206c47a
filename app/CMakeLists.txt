add_executable(gazelab-cli gazelab_cli.cc)
target_link_libraries(gazelab-cli PRIVATE gazelab_core)

if(GAZELAB_BUILD_UI)
  add_executable(gazelab gazelab_main.cc)
  target_link_libraries(gazelab PRIVATE gazelab_ui)
endif()
