# Helpers that register demFoam's tests with CTest. The binaries are built by wmake
# (./Allwmake) into $DEM_TESTBIN; CMake only registers them, one CTest entry per GoogleTest
# test, so `ctest -R` and `ctest -L` select single tests.
#
#   dem_add_gtest(<binary> LABELS <label>... [NP <ranks>] [TIMEOUT <s>])
#       NP n runs the binary under mpirun -np n --oversubscribe (the test name gets ".npN");
#       tests of a suite whose name ends in "Long" get the label long instead
#   dem_add_script_test(<name> <script> LABELS <label>... [TIMEOUT <s>])
#       a shell script (a case run that asserts on its results); exit 0 means pass

set(DEM_TESTBIN "$ENV{DEM_TESTBIN}")
if(NOT DEM_TESTBIN)
    message(FATAL_ERROR "DEM_TESTBIN is not set: source etc/bashrc (./Alltest does it)")
endif()
find_program(DEM_MPIRUN mpirun)

function(dem_add_gtest binary)
    cmake_parse_arguments(T "" "NP;TIMEOUT" "LABELS" ${ARGN})
    set(exe "${DEM_TESTBIN}/${binary}")
    if(NOT EXISTS "${exe}")
        message(FATAL_ERROR "test binary ${exe} is missing: run ./Allwmake")
    endif()
    if(NOT T_TIMEOUT)
        set(T_TIMEOUT 300)
    endif()
    execute_process(COMMAND "${exe}" --gtest_list_tests
        OUTPUT_VARIABLE listing RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "${exe} --gtest_list_tests failed (${rc})")
    endif()
    string(REPLACE "\n" ";" lines "${listing}")
    set(suite "")
    foreach(line IN LISTS lines)
        if(line MATCHES "^([A-Za-z0-9_/]+)\\.")
            set(suite "${CMAKE_MATCH_1}")
        elseif(line MATCHES "^  ([A-Za-z0-9_/]+)")
            set(name "${suite}.${CMAKE_MATCH_1}")
            if(T_NP)
                add_test(NAME "${binary}.${name}.np${T_NP}"
                    COMMAND ${DEM_MPIRUN} -np ${T_NP} --oversubscribe
                            "${exe}" --gtest_filter=${name})
                set(tname "${binary}.${name}.np${T_NP}")
                set(procs ${T_NP})
            else()
                add_test(NAME "${binary}.${name}" COMMAND "${exe}" --gtest_filter=${name})
                set(tname "${binary}.${name}")
                set(procs 1)
            endif()
            # suites named *Long (e.g. DemKernelLong) are the long physics runs
            set(labels "${T_LABELS}")
            if(suite MATCHES "Long$")
                set(labels long)
            endif()
            set_tests_properties("${tname}" PROPERTIES
                LABELS "${labels}" TIMEOUT ${T_TIMEOUT} PROCESSORS ${procs})
        endif()
    endforeach()
endfunction()

function(dem_add_script_test name script)
    cmake_parse_arguments(T "" "TIMEOUT;NP" "LABELS" ${ARGN})
    if(NOT T_TIMEOUT)
        set(T_TIMEOUT 600)
    endif()
    if(NOT T_NP)
        set(T_NP 1)
    endif()
    add_test(NAME "${name}" COMMAND bash "${script}")
    set_tests_properties("${name}" PROPERTIES
        LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT} PROCESSORS ${T_NP})
endfunction()
