# demCloud coupling: fluid-particle exchange (demPimpleFoam case runs that assert)
set(dir "${CMAKE_CURRENT_SOURCE_DIR}")
foreach(model SchillerNaumann DiFelice)
    add_test(NAME demFluidCoupling.settlingParticle.${model}
        COMMAND bash "${dir}/settlingParticle.sh" ${model})
    set_tests_properties(demFluidCoupling.settlingParticle.${model}
        PROPERTIES LABELS case TIMEOUT 600)
endforeach()
dem_add_gtest(demCouplingTests LABELS case)
