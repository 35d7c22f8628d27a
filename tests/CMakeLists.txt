# demFoam's test suite: registered here, built by ./Allwmake, run by ./Alltest.
# Labels: unit (no mesh, seconds), case (small OpenFOAM runs), parallel (mpirun -np 2/4),
#         long (excluded from the default run: ./Alltest -L long runs them).
cmake_minimum_required(VERSION 3.16)
project(demFoamTests NONE)
enable_testing()
include(cmake/demTests.cmake)

set(DEM_TESTS_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# Each area registers its own tests; folders mirror the source tree.
foreach(area harness demCloud/kernel demCloud/foam demCloud/coupling demFluid bfcMesh applications applications/postProcessing applications/graphics verification)
    if(EXISTS "${DEM_TESTS_DIR}/${area}/CMakeLists.txt")
        add_subdirectory(${area})
    endif()
endforeach()
