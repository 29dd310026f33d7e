cmake_minimum_required(VERSION 3.22)
# C is needed by Debian's VTK config (it asks for MPI::MPI_C).
project(SoilFabric VERSION 0.1.0 DESCRIPTION "Primary fabric of granular soils" LANGUAGES C CXX)

include(GNUInstallDirs)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SOILFABRIC_BUILD_GUI "Build the Qt 6 desktop application and its tests" ON)
option(SOILFABRIC_BUILD_TESTS "Build the test suite" ON)
option(SOILFABRIC_BUILD_BENCH "Build the benchmarks under bench/" ON)
option(SOILFABRIC_WERROR "Treat compiler warnings as errors" OFF)
option(SOILFABRIC_BUILD_FUZZ "Build the libFuzzer targets under fuzz/ (needs clang)" OFF)

# One place for the warning set; every target links it.
add_library(soilfabric_warnings INTERFACE)
target_compile_options(soilfabric_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual
  $<$<BOOL:${SOILFABRIC_WERROR}>:-Werror>)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(nlohmann_json 3.10 REQUIRED)

# Debian's VTK config needs the MPI C target to exist before it is found.
find_package(MPI COMPONENTS C)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel RenderingCore RenderingOpenGL2 RenderingAnnotation
  RenderingFreeType IOImage InteractionStyle ChartsCore RenderingContext2D
  RenderingContextOpenGL2)

if(SOILFABRIC_BUILD_GUI OR SOILFABRIC_BUILD_TESTS)
  find_package(Qt6 6.2 REQUIRED COMPONENTS Core Gui Widgets OpenGLWidgets Charts Test)
endif()

add_subdirectory(core)
add_subdirectory(ui/render)
if(SOILFABRIC_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
if(SOILFABRIC_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(SOILFABRIC_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

if(SOILFABRIC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Installation and the Debian package (cpack -G DEB in the build directory).
install(FILES
  resources/scenes/default.json resources/scenes/small.json resources/scenes/cylinder.json
  resources/scenes/ng-cu2.0.json resources/scenes/ng-cu2.5.json
  resources/scenes/wg-cu3.0.json resources/scenes/wg-cu3.5.json
  DESTINATION ${CMAKE_INSTALL_DATADIR}/soilfabric/scenes)
install(FILES packaging/soilfabric.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES resources/icons/soilfabric.svg
  DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
# /usr/share/doc/<package>, as Debian policy has it (not the project name).
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/soilfabric)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/soilfabric)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME soilfabric)
set(CPACK_PACKAGE_VENDOR "SoilFabric developers")
set(CPACK_PACKAGE_CONTACT "SoilFabric developers <soilfabric@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Primary fabric of granular soils: packing, DEM oedometer, PF/LP analysis")
set(CPACK_PACKAGE_DESCRIPTION "SoilFabric turns a grain size distribution into a sphere packing, compacts it in a zero-gravity DEM oedometer and separates the load-carrying primary fabric from loose particles by size class, with force chains and headless snapshots. Includes the Qt 6 desktop application (soilfabric) and the headless command (soilfabric-cli).")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# Dependencies from the linked libraries (dpkg-shlibdeps), plus what runs off-screen.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libgl1-mesa-dri")
include(CPack)
