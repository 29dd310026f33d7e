cmake_minimum_required(VERSION 3.22)
# C is needed by Debian's VTK config (it asks for MPI::MPI_C).
project(SoilFabric VERSION 0.1.0 DESCRIPTION "Primary fabric of granular soils" LANGUAGES C CXX)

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

if(SOILFABRIC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
