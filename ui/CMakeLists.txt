# soilfabric_ui: Qt 6 widgets, the view widget, panels, the worker thread.
add_library(soilfabric_ui STATIC
  main_window.cpp
  main_window.hpp
  gsd_editor.cpp
  gsd_editor.hpp
  scene_panel.cpp
  scene_panel.hpp
  results_panel.cpp
  results_panel.hpp
  replay_panel.cpp
  replay_panel.hpp
  pipeline_worker.cpp
  pipeline_worker.hpp
  frame_mailbox.hpp
  vtk_view.cpp
  vtk_view.hpp
)
set_target_properties(soilfabric_ui PROPERTIES AUTOMOC ON)
target_include_directories(soilfabric_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(soilfabric_ui
  PUBLIC soilfabric_core soilfabric_render Qt6::Widgets Qt6::OpenGLWidgets Qt6::Charts
  PRIVATE soilfabric_warnings)
