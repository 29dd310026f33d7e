# soilfabric_render: the VTK scene and off-screen export; VTK only, no Qt.
add_library(soilfabric_render STATIC
  render_info.cpp
)
target_include_directories(soilfabric_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(soilfabric_render
  PUBLIC soilfabric_core ${VTK_LIBRARIES}
  PRIVATE soilfabric_warnings)
# Without the module auto-init VTK hands out abstract base classes and draws nothing.
vtk_module_autoinit(TARGETS soilfabric_render MODULES ${VTK_LIBRARIES})
