# Post-processing: demMixingAnalysis, demPathlines, demCloudSnapshots and demSnapshotWriter
# (GoogleTest binary; its case tests also run the utilities on 2 and 4 processors), and the
# ParaView readability of the written cloud and snapshots (skipped without pvpython/xvfb-run).
dem_add_gtest(demPostProcessingTests LABELS case parallel TIMEOUT 300)
set(dir "${CMAKE_CURRENT_SOURCE_DIR}")
dem_add_script_test(paraview.readsCloudAndSnapshots.np2 "${dir}/paraviewReadsCloud.sh"
    LABELS case parallel TIMEOUT 300 NP 2)
set_tests_properties(paraview.readsCloudAndSnapshots.np2 PROPERTIES SKIP_RETURN_CODE 77)
# demMixingAnalysis as a run-time functionObject: its tables equal the utility's (issue 16)
dem_add_script_test(demMixingAnalysis.functionObjectEqualsUtility
    "${dir}/mixingFunctionObject.sh" LABELS case TIMEOUT 300)
add_test(NAME demMixingAnalysis.functionObjectEqualsUtility.np2 COMMAND bash "${dir}/mixingFunctionObject.sh" 2)
set_tests_properties(demMixingAnalysis.functionObjectEqualsUtility.np2
    PROPERTIES LABELS parallel PROCESSORS 2 TIMEOUT 300)
