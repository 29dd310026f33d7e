# soilfabric_ui: Qt 6 widgets, the view widget, panels, the worker thread.
add_library(soilfabric_ui STATIC
  main_window.cpp
  main_window.hpp
)
set_target_properties(soilfabric_ui PROPERTIES AUTOMOC ON)
target_include_directories(soilfabric_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(soilfabric_ui
  PUBLIC soilfabric_core soilfabric_render Qt6::Widgets Qt6::OpenGLWidgets
  PRIVATE soilfabric_warnings)
