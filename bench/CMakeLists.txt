# Benchmarks: small harnesses with warm-up and medians; not tests. Figures and commands in
# docs/benchmarks.md.
add_executable(bench_particle_list bench_particle_list.cpp)
target_link_libraries(bench_particle_list PRIVATE soilfabric_core soilfabric_warnings)
target_compile_definitions(bench_particle_list PRIVATE SOILFABRIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_packing bench_packing.cpp)
target_link_libraries(bench_packing PRIVATE soilfabric_core soilfabric_warnings)

add_executable(bench_dem bench_dem.cpp)
target_link_libraries(bench_dem PRIVATE soilfabric_core soilfabric_warnings)

add_executable(bench_render bench_render.cpp)
soilfabric_use_osmesa(bench_render)
target_link_libraries(bench_render PRIVATE soilfabric_cli_commands soilfabric_warnings)

if(SOILFABRIC_BUILD_GUI)
  add_executable(bench_gui bench_gui.cpp)
  set_target_properties(bench_gui PROPERTIES AUTOMOC ON)
  target_link_libraries(bench_gui PRIVATE soilfabric_ui Qt6::Test soilfabric_warnings)
endif()

add_executable(bench_accuracy bench_accuracy.cpp)
soilfabric_use_osmesa(bench_accuracy)
target_link_libraries(bench_accuracy PRIVATE soilfabric_cli_commands soilfabric_warnings)

add_executable(bench_lammps_import bench_lammps_import.cpp)
target_link_libraries(bench_lammps_import PRIVATE soilfabric_core soilfabric_warnings)
