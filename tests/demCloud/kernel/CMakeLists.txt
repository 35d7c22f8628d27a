# DEM kernel unit tests (no mesh); the long physics runs are the gtest names
# starting with DemKernelLong, registered with LABELS long.
dem_add_gtest(demKernelTests LABELS unit)
