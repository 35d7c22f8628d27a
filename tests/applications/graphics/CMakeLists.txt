# The graphic process: the H-N3A3 drum with demGraphicProcess beside the solver, serial (with
# a restart and a late start that must drop frames) and on 2 processors
set(dir "${CMAKE_CURRENT_SOURCE_DIR}")
dem_add_script_test(demGraphicProcess.drum.serial "${dir}/drumGraphicProcess.sh" LABELS case TIMEOUT 900)
add_test(NAME demGraphicProcess.drum.np2 COMMAND bash "${dir}/drumGraphicProcess.sh" 2)
set_tests_properties(demGraphicProcess.drum.np2 PROPERTIES LABELS parallel PROCESSORS 2 TIMEOUT 900)
