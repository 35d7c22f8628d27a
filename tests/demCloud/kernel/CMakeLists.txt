# DEM kernel unit tests (no mesh); the long physics runs are the gtest names
# starting with DemKernelLong, registered with LABELS long.
dem_add_gtest(demKernelTests LABELS unit)
# the benchmark driver's shared start (demThroughput -save/-start: bench/demThroughput)
dem_add_script_test(demThroughput.startState "${CMAKE_CURRENT_SOURCE_DIR}/bench/demThroughputState.sh" LABELS unit TIMEOUT 120)
