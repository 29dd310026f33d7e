# The two small mains: soilfabric (GUI) and soilfabric-cli (headless).
add_library(soilfabric_cli_commands STATIC
  cli/arguments.cpp
  cli/commands.cpp
  cli/scene_source.cpp
  cli/command_analyse.cpp
  cli/command_compact.cpp
  cli/command_export.cpp
  cli/command_gsd.cpp
  cli/command_import.cpp
  cli/command_pack.cpp
  cli/command_simulate.cpp
  cli/progress.cpp
  cli/stages.cpp
  cli/command_run.cpp
  cli/command_snapshot.cpp
  cli/snapshots.cpp
  cli/command_study.cpp
  cli/study_figures.cpp
)
target_include_directories(soilfabric_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(soilfabric_cli_commands PUBLIC soilfabric_core soilfabric_render_offscreen
                      PRIVATE soilfabric_warnings)

# Headless: pictures through OSMesa, so it must never open a window (see ui/render).
add_executable(soilfabric-cli cli_main.cpp)
soilfabric_use_osmesa(soilfabric-cli)
target_link_libraries(soilfabric-cli PRIVATE soilfabric_cli_commands soilfabric_warnings)

if(SOILFABRIC_BUILD_GUI)
  add_executable(soilfabric gui_main.cpp)
  target_link_libraries(soilfabric PRIVATE soilfabric_ui soilfabric_warnings)
endif()

install(TARGETS soilfabric-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(SOILFABRIC_BUILD_GUI)
  install(TARGETS soilfabric RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
