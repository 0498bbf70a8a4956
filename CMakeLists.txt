cmake_minimum_required(VERSION 3.22)
project(sedsph VERSION 0.1.0 LANGUAGES CXX)

# Release by default: SPH and Delaunay run ~10x slower in Debug.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SEDSPH_NATIVE "Optimise for the build machine (-march=native)" ON)
option(SEDSPH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SEDSPH_BUILD_EXTRACT "Build extract/ (needs CGAL)" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
# sqrt() need not set errno (nothing here reads it): without this the pair loops cannot be vectorised.
add_compile_options(-fno-math-errno)
if(SEDSPH_NATIVE AND CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-march=native)
endif()

# VTK: the copy inside ParaView on Debian 12 (libvtk9-dev conflicts with python3-paraview),
# or any VTK >= 9.1 found elsewhere (VTK_DIR or CMAKE_PREFIX_PATH).
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML
  HINTS /usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk)
message(STATUS "sedsph: VTK ${VTK_VERSION} from ${VTK_DIR}")
find_package(OpenMP REQUIRED)
find_package(tomlplusplus CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
# MPI (OpenMPI from Debian, libopenmpi-dev) for runs on several ranks (docs/parallel.md); without it the
# program is the same but runs on one machine only.
option(SEDSPH_MPI "Build distributed runs with MPI when it is found" ON)
set(SEDSPH_HAVE_MPI OFF)
if(SEDSPH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
  if(MPI_CXX_FOUND)
    set(SEDSPH_HAVE_MPI ON)
    message(STATUS "sedsph: MPI ${MPI_CXX_VERSION} found: distributed runs on (mpirun -np N sph-solve ...)")
  else()
    message(STATUS "sedsph: MPI not found (install libopenmpi-dev): distributed runs are off")
  endif()
else()
  message(STATUS "sedsph: SEDSPH_MPI=OFF: distributed runs are off")
endif()

add_subdirectory(common)    # what solver and extract share without extract including solver code
add_subdirectory(solver)
if(SEDSPH_BUILD_EXTRACT AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/extract/CMakeLists.txt)
  add_subdirectory(extract)
endif()
if(SEDSPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
