# Qt Test suites, one executable per topic, registered with CTest and labelled
# (unit, validation, regression, render, ui, stress, threads). See docs/TESTING.md.

# soilfabric_add_qtest(NAME [OSMESA] SOURCES ... LIBS ... LABELS ... [ENVIRONMENT ...])
# OSMESA: the test renders off-screen through OSMesa (linked first, see ui/render).
function(soilfabric_add_qtest name)
  cmake_parse_arguments(T "OSMESA" "" "SOURCES;LIBS;LABELS;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  if(T_OSMESA)
    soilfabric_use_osmesa(${name})
  endif()
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE Qt6::Test ${T_LIBS} soilfabric_warnings)
  target_compile_definitions(${name} PRIVATE
    SOILFABRIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SOILFABRIC_CLI_PATH="$<TARGET_FILE:soilfabric-cli>")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT 600
    ENVIRONMENT "${T_ENVIRONMENT}")
endfunction()

soilfabric_add_qtest(test_grading_curve SOURCES core/test_grading_curve.cpp
  LIBS soilfabric_core LABELS unit)
soilfabric_add_qtest(test_particle_list SOURCES core/test_particle_list.cpp
  LIBS soilfabric_core LABELS unit validation)
soilfabric_add_qtest(test_presets SOURCES core/test_presets.cpp
  LIBS soilfabric_core LABELS regression)
soilfabric_add_qtest(test_scene_reader SOURCES core/test_scene_reader.cpp
  LIBS soilfabric_core LABELS unit)
soilfabric_add_qtest(test_result_file SOURCES core/test_result_file.cpp
  LIBS soilfabric_core LABELS unit)
soilfabric_add_qtest(test_lammps_io SOURCES core/test_lammps_io.cpp
  LIBS soilfabric_core LABELS unit)
soilfabric_add_qtest(test_trilateration SOURCES core/test_trilateration.cpp
  LIBS soilfabric_core LABELS unit validation)
soilfabric_add_qtest(test_face_set SOURCES core/test_face_set.cpp
  LIBS soilfabric_core LABELS unit)
soilfabric_add_qtest(test_sphere_grid SOURCES core/test_sphere_grid.cpp
  LIBS soilfabric_core LABELS unit)
soilfabric_add_qtest(test_front_queue SOURCES core/test_front_queue.cpp
  LIBS soilfabric_core LABELS unit)
soilfabric_add_qtest(test_huge_page_allocator SOURCES core/test_huge_page_allocator.cpp
  LIBS soilfabric_core LABELS unit)
soilfabric_add_qtest(test_sequential_packing SOURCES core/test_sequential_packing.cpp
  LIBS soilfabric_core LABELS unit regression)
soilfabric_add_qtest(test_fabric_analysis SOURCES core/test_fabric_analysis.cpp
  LIBS soilfabric_core LABELS unit validation)
soilfabric_add_qtest(test_thread_shares SOURCES core/test_thread_shares.cpp
  LIBS soilfabric_core LABELS unit threads)
soilfabric_add_qtest(test_ordered_parts SOURCES core/test_ordered_parts.cpp
  LIBS soilfabric_core LABELS unit threads)
soilfabric_add_qtest(test_study SOURCES core/test_study.cpp
  LIBS soilfabric_core LABELS unit)
soilfabric_add_qtest(test_eta_estimate SOURCES core/test_eta_estimate.cpp
  LIBS soilfabric_core LABELS unit)
soilfabric_add_qtest(test_recorded_frame SOURCES core/test_recorded_frame.cpp
  LIBS soilfabric_core LABELS unit)
soilfabric_add_qtest(test_compaction SOURCES validation/test_compaction.cpp
  LIBS soilfabric_core LABELS validation threads)
soilfabric_add_qtest(test_equilibrium SOURCES validation/test_equilibrium.cpp
  LIBS soilfabric_core LABELS unit validation)
soilfabric_add_qtest(test_cylinder_cell SOURCES validation/test_cylinder_cell.cpp
  LIBS soilfabric_core LABELS validation)
soilfabric_add_qtest(test_restart SOURCES validation/test_restart.cpp
  LIBS soilfabric_core LABELS validation regression)
add_dependencies(test_restart soilfabric-cli)
soilfabric_add_qtest(test_dem_contact SOURCES validation/test_dem_contact.cpp
  LIBS soilfabric_core LABELS validation threads)
soilfabric_add_qtest(test_stability SOURCES stress/test_stability.cpp
  LIBS soilfabric_core LABELS stress threads)
soilfabric_add_qtest(test_crash_safety SOURCES app/test_crash_safety.cpp
  LIBS soilfabric_core LABELS stress)
add_dependencies(test_crash_safety soilfabric-cli)
soilfabric_add_qtest(test_cli SOURCES app/test_cli.cpp
  LIBS soilfabric_core LABELS unit regression)
add_dependencies(test_cli soilfabric-cli)
# Runs Debian's lmp (package lammps, installed by packaging/run-tests.sh); exit 77 = skipped.
soilfabric_add_qtest(test_lammps_round_trip SOURCES app/test_lammps_round_trip.cpp
  LIBS soilfabric_core LABELS validation)
add_dependencies(test_lammps_round_trip soilfabric-cli)
set_tests_properties(test_lammps_round_trip PROPERTIES SKIP_RETURN_CODE 77)
# The engine against LAMMPS step for step on small collision scenes (lmp, as above).
soilfabric_add_qtest(test_lammps_peer SOURCES validation/test_lammps_peer.cpp
  LIBS soilfabric_core LABELS validation)
set_tests_properties(test_lammps_peer PROPERTIES SKIP_RETURN_CODE 77)
# The Xdmf 3 library (libxdmf-dev), its serial build (the HDF5 core links): the XDMF reader
# the .xdmf companions are opened with. Debian's VTK 9.1 has no XDMF module.
find_path(XDMF_INCLUDE_DIR XdmfReader.hpp)
find_library(XDMF_LIBRARY Xdmf PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/xdmf/serial
  NO_DEFAULT_PATH)
find_library(XDMF_CORE_LIBRARY XdmfCore PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/xdmf/serial
  NO_DEFAULT_PATH)
find_package(LibXml2)
if(NOT XDMF_INCLUDE_DIR OR NOT XDMF_LIBRARY OR NOT XDMF_CORE_LIBRARY OR NOT LibXml2_FOUND)
  message(FATAL_ERROR "The tests need the Xdmf 3 library and libxml2: apt-get install "
    "libxdmf-dev libxml2-dev (packaging/install-deps.sh installs every dependency)")
endif()
soilfabric_add_qtest(test_xdmf_reader SOURCES app/test_xdmf_reader.cpp
  LIBS soilfabric_core ${XDMF_LIBRARY} ${XDMF_CORE_LIBRARY} LibXml2::LibXml2 LABELS validation)
target_include_directories(test_xdmf_reader SYSTEM PRIVATE ${XDMF_INCLUDE_DIR})
add_dependencies(test_xdmf_reader soilfabric-cli)
soilfabric_add_qtest(test_render_info SOURCES render/test_render_info.cpp
  LIBS soilfabric_render LABELS render)
soilfabric_add_qtest(test_scene_content SOURCES render/test_scene_content.cpp
  LIBS soilfabric_render LABELS unit render)
# Off-screen through OSMesa, with no display at all: the headless path must not need one.
soilfabric_add_qtest(test_snapshot OSMESA SOURCES render/test_snapshot.cpp
  LABELS render ENVIRONMENT "DISPLAY=")

if(SOILFABRIC_BUILD_GUI)
  # The desktop application answers --version with no display at all.
  add_test(NAME gui_version_without_display COMMAND soilfabric --version)
  set_tests_properties(gui_version_without_display PROPERTIES LABELS "unit"
    ENVIRONMENT "DISPLAY=;WAYLAND_DISPLAY=;QT_QPA_PLATFORM=" PASS_REGULAR_EXPRESSION "^soilfabric [0-9]+\\.[0-9]+")
  soilfabric_add_qtest(test_main_window SOURCES ui/test_main_window.cpp
    LIBS soilfabric_ui LABELS ui threads)
endif()
