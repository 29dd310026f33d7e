# soilfabric_render: the VTK scene (particles, chains, walls, legends) and PNG files; VTK
# only, no Qt. Used by the GUI view and, with the off-screen part below, by the CLI.
add_library(soilfabric_render STATIC
  render_info.cpp
  render_options.cpp
  colour_maps.cpp
  scene_content.cpp
  camera_placement.cpp
  fabric_scene.cpp
  image.cpp
)
target_include_directories(soilfabric_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(soilfabric_render
  PUBLIC soilfabric_core ${VTK_LIBRARIES}
  PRIVATE soilfabric_warnings)
# Without the module auto-init VTK hands out abstract base classes and draws nothing.
vtk_module_autoinit(TARGETS soilfabric_render MODULES ${VTK_LIBRARIES})

# Headless rendering through OSMesa (no display, no X server). Only executables that never
# open a window may use it: see soilfabric_use_osmesa().
find_library(OSMESA_LIBRARY NAMES OSMesa REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
add_library(soilfabric_render_offscreen STATIC
  offscreen/offscreen_renderer.cpp
  offscreen/snapshot.cpp
  offscreen/chart_image.cpp
)
target_include_directories(soilfabric_render_offscreen PUBLIC ${OSMESA_INCLUDE_DIR})
# Charts draw through the 2D context back end, which registers itself like the 3D one.
vtk_module_autoinit(TARGETS soilfabric_render_offscreen MODULES ${VTK_LIBRARIES})
target_link_libraries(soilfabric_render_offscreen
  PUBLIC soilfabric_render ${OSMESA_LIBRARY}
  PRIVATE soilfabric_warnings)
add_library(soilfabric_glx_shims OBJECT offscreen/glx_shims.cpp)
target_include_directories(soilfabric_glx_shims PRIVATE ${OSMESA_INCLUDE_DIR})

# soilfabric_use_osmesa(TARGET): makes an executable render through OSMesa. Call it before
# any other target_link_libraries() of TARGET: OSMesa must come first among the shared
# libraries so that gl* symbols bind to it, and the executable exports the GLX stand-ins
# of glx_shims.cpp, which GLEW then finds first.
function(soilfabric_use_osmesa target)
  target_link_libraries(${target} PRIVATE ${OSMESA_LIBRARY} soilfabric_render_offscreen)
  target_sources(${target} PRIVATE $<TARGET_OBJECTS:soilfabric_glx_shims>)
  set_target_properties(${target} PROPERTIES ENABLE_EXPORTS ON)
endfunction()
