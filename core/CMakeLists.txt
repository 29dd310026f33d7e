# soilfabric_core: the method, with no Qt and no VTK (Eigen, OpenMP, HDF5, JSON only).
configure_file(common/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/common/version.hpp @ONLY)
# Embed the default scene; re-run configure when it changes.
set(SOILFABRIC_DEFAULT_SCENE_FILE ${PROJECT_SOURCE_DIR}/resources/scenes/default.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SOILFABRIC_DEFAULT_SCENE_FILE})
file(READ ${SOILFABRIC_DEFAULT_SCENE_FILE} SOILFABRIC_DEFAULT_SCENE)
configure_file(scene/default_scene.hpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/scene/default_scene.hpp @ONLY)
# The study's grading presets, embedded the same way.
foreach(preset IN ITEMS NG20:ng-cu2.0 NG25:ng-cu2.5 WG30:wg-cu3.0 WG35:wg-cu3.5)
  string(REPLACE ":" ";" parts ${preset})
  list(GET parts 0 key)
  list(GET parts 1 name)
  set(file ${PROJECT_SOURCE_DIR}/resources/scenes/${name}.json)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  file(READ ${file} SOILFABRIC_PRESET_${key})
endforeach()
configure_file(scene/study_presets.hpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/scene/study_presets.hpp @ONLY)

add_library(soilfabric_core STATIC
  common/error.cpp
  common/eta_estimate.cpp
  common/number_format.cpp
  analysis/fabric_analysis.cpp
  analysis/fabric_report.cpp
  analysis/internal_stability.cpp
  dem/contact_parameters.cpp
  dem/scene_settings.cpp
  dem/container_walls.cpp
  dem/simulation.cpp
  dem/simulation_forces.cpp
  dem/simulation_lists.cpp
  dem/simulation_relaxation.cpp
  dem/equilibrium.cpp
  dem/simulation_frame.cpp
  dem/time_step.cpp
  geometry/container.cpp
  gsd/grading_curve.cpp
  gsd/equal_mass_intervals.cpp
  gsd/particle_list.cpp
  gsd/gsd_report.cpp
  io/atomic_file.cpp
  io/checkpoint_file.cpp
  io/hdf5_file.cpp
  io/result_file.cpp
  io/result_groups.cpp
  io/result_frame.cpp
  io/xdmf_file.cpp
  io/csv_export.cpp
  io/gsd_json.cpp
  io/fabric_report_json.cpp
  io/packing_json.cpp
  io/lammps_deck.cpp
  io/lammps_dump.cpp
  io/lammps_import.cpp
  model/contact_set.cpp
  model/particle_set.cpp
  model/recorded_frame.cpp
  oedometer/compaction.cpp
  packing/column_densification.cpp
  packing/packing_measures.cpp
  pipeline/pipeline_stages.cpp
  packing/packing_report.cpp
  packing/sequential_packing.cpp
  packing/specimen_fit.cpp
  packing/sphere_grid.cpp
  packing/tangent_sphere.cpp
  packing/trilateration.cpp
  scene/scene.cpp
  study/study.cpp
  scene/json_fields.cpp
  scene/scene_reader.cpp
  scene/scene_writer.cpp
)
# The pair kernel runs only where the processor has AVX-512 (checked at run time); no
# fused multiply-adds, so its lanes give the scalar law's bits. GCC 12's AVX-512 headers
# trip its own maybe-uninitialized warning.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  target_sources(soilfabric_core PRIVATE dem/pair_kernel_avx512.cpp)
  set_source_files_properties(dem/pair_kernel_avx512.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx512f;-mavx512dq;-mavx512vl;-ffp-contract=off;$<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>")
else()
  target_sources(soilfabric_core PRIVATE dem/pair_kernel_none.cpp)
endif()
target_include_directories(soilfabric_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(soilfabric_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
  PRIVATE soilfabric_warnings)
# HDF5 is an implementation detail of core/io, but its header is in hdf5_file.hpp.
target_include_directories(soilfabric_core PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(soilfabric_core PUBLIC ${HDF5_C_LIBRARIES})
target_compile_definitions(soilfabric_core PUBLIC ${HDF5_DEFINITIONS})
set_target_properties(soilfabric_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
