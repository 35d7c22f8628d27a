# bfcMesh: unit tests (GoogleTest) and case tests (scripts that assert)
dem_add_gtest(bfcMeshTests LABELS unit)

dem_add_script_test(bfcMesh.tutorialMeshes
    ${CMAKE_CURRENT_SOURCE_DIR}/bfcTutorialMeshes.sh LABELS case TIMEOUT 300)

dem_add_script_test(bfcMesh.pipeSerialVsParallel.np4
    ${CMAKE_CURRENT_SOURCE_DIR}/bfcPipeSerialVsParallel.sh LABELS parallel TIMEOUT 600 NP 4)
