# demCloud coupling: fluid-particle exchange (demPimpleFoam case runs that assert)
set(dir "${CMAKE_CURRENT_SOURCE_DIR}")
foreach(model SchillerNaumann DiFelice)
    add_test(NAME demFluidCoupling.settlingParticle.${model}
        COMMAND bash "${dir}/settlingParticle.sh" ${model})
    set_tests_properties(demFluidCoupling.settlingParticle.${model}
        PROPERTIES LABELS case TIMEOUT 600)
endforeach()
dem_add_gtest(demCouplingTests LABELS case)

# Stiff and extreme coupling cases: each must stay bounded or be refused with its
# message (stability/couplingStability.py; the table of docs/stability.md)
execute_process(
    COMMAND "$ENV{DEM_PYTHON}" "${dir}/stability/couplingStability.py" --list
    OUTPUT_VARIABLE scenarios RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "couplingStability.py --list failed (${rc})")
endif()
string(REPLACE "\n" ";" scenarios "${scenarios}")
foreach(s IN LISTS scenarios)
    if(s)
        add_test(NAME demFluidCoupling.stability.${s}
            COMMAND "$ENV{DEM_PYTHON}" "${dir}/stability/couplingStability.py" ${s})
        set_tests_properties(demFluidCoupling.stability.${s} PROPERTIES LABELS case TIMEOUT 300)
    endif()
endforeach()

# Two-way coupled runs, serial against decomposed (particles migrating within fluid steps,
# kernels cut by processor boundaries and completed through the ghosts)
foreach(variant "2;divided" "4;divided" "2;gaussian" "2;centre")
    list(GET variant 0 np)
    list(GET variant 1 kernel)
    add_test(NAME demFluidCoupling.decomposedEqualsSerial.${kernel}.np${np}
        COMMAND bash "${dir}/coupledParallel.sh" ${np} ${kernel})
    set_tests_properties(demFluidCoupling.decomposedEqualsSerial.${kernel}.np${np}
        PROPERTIES LABELS parallel PROCESSORS 2 TIMEOUT 600)
endforeach()
add_test(NAME demFluidCoupling.restartContinues COMMAND bash "${dir}/coupledParallel.sh" restart)
set_tests_properties(demFluidCoupling.restartContinues PROPERTIES LABELS case TIMEOUT 600)
# Two-way coupled restarts on 2 and 4 processors, bit for bit against the uninterrupted
# decomposed run (issue 15)
foreach(np 2 4)
    add_test(NAME demFluidCoupling.restartContinues.np${np}
        COMMAND bash "${dir}/coupledParallel.sh" restart${np})
    set_tests_properties(demFluidCoupling.restartContinues.np${np}
        PROPERTIES LABELS parallel PROCESSORS 2 TIMEOUT 900)
endforeach()
