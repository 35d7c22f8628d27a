# demCloud on an OpenFOAM mesh: lagrangian I/O, species dictionaries, insertion
dem_add_gtest(demCloudFoamTests LABELS case)
set(dir "${CMAKE_CURRENT_SOURCE_DIR}")
add_test(NAME demInsertParticles.decomposedEqualsSerial.np4
    COMMAND bash "${dir}/insertion/decomposedInsertion.sh" 4)
set_tests_properties(demInsertParticles.decomposedEqualsSerial.np4
    PROPERTIES LABELS parallel PROCESSORS 2 TIMEOUT 600)
add_test(NAME demInsertParticles.decomposedEqualsSerial.np2
    COMMAND bash "${dir}/insertion/decomposedInsertion.sh" 2)
set_tests_properties(demInsertParticles.decomposedEqualsSerial.np2
    PROPERTIES LABELS parallel PROCESSORS 2 TIMEOUT 600)
