# Cheap versions of the verification scripts of docs/verification: each runs its
# case with --test (a coarse mesh or one point), asserts error bounds and writes no table.
set(DEM_VERIF_PYTHON "$ENV{DEM_PYTHON}")
if(NOT DEM_VERIF_PYTHON)
    set(DEM_VERIF_PYTHON /usr/bin/python3)
endif()
get_filename_component(dir "${DEM_TESTS_DIR}/../docs/verification" ABSOLUTE)
foreach(name hagenPoiseuille ergunBed settlingSuspension)
    add_test(NAME verification.${name} COMMAND "${DEM_VERIF_PYTHON}" "${dir}/${name}.py" --test)
    set_tests_properties(verification.${name} PROPERTIES LABELS case TIMEOUT 300)
endforeach()

# The long label: each sweep of the docs in full, written into a temporary folder (never over
# the committed docs/verification files), its tables compared with the committed ones that the
# docs cite (publishedTables.py: every numeric cell as published, to its last printed digit
# (and 1e-6 relative), counts exact, unless its column has a tolerance below; timings are not
# compared), and the bounds the docs state in words asserted on the fresh tables.
#   dem_published_sweep(<name> TIMEOUT <s> TABLES <x.md>... [CHECK <option>...] COMMAND <cmd>...)
set(DEM_PUBLISHED "${CMAKE_CURRENT_SOURCE_DIR}/publishedTables.py")
function(dem_published_sweep name)
    cmake_parse_arguments(S "" "TIMEOUT" "TABLES;CHECK;COMMAND" ${ARGN})
    add_test(NAME verification.${name}.published
        COMMAND "${DEM_VERIF_PYTHON}" "${DEM_PUBLISHED}" ${S_CHECK} ${S_TABLES} -- ${S_COMMAND})
    set_tests_properties(verification.${name}.published PROPERTIES LABELS long TIMEOUT ${S_TIMEOUT})
endfunction()

# "second order in the mesh size for every measure"; 'bfcMesh [s]' is the mesher's run time
dem_published_sweep(hagenPoiseuille TIMEOUT 1800 TABLES hagenPoiseuille.md
    CHECK --bound order=1.9:2.1 --skip "bfcMesh [s]"
    COMMAND "${DEM_VERIF_PYTHON}" "${dir}/hagenPoiseuille.py")
# "first order in the time step" (the profile error, the third order column)
dem_published_sweep(womersley TIMEOUT 1800 TABLES womersley.md
    CHECK --bound "order#3=0.8:1.2"
    COMMAND "${DEM_VERIF_PYTHON}" "${dir}/womersley.py")
dem_published_sweep(ergunBed TIMEOUT 3600 TABLES ergunBed.md
    COMMAND "${DEM_VERIF_PYTHON}" "${dir}/ergunBed.py")
# "terminal velocity to 9e-09 in every run"
dem_published_sweep(settlingParticle TIMEOUT 1800 TABLES settlingParticle.md
    CHECK --bound "terminal error=0:9e-9"
    COMMAND "${DEM_VERIF_PYTHON}" "${dir}/settlingParticle.py")
# "in every 10 ms interval ... to 2.7e-03 W" (2.6e-03 before the tables were regenerated
# on 2026-12-17; docs/coupling.md rounds it to 3e-3 W), "the liquid fraction holds the particles'
# volume to 5e-16" (both bounds to the half unit of the digit printed); the volume error is
# round-off: compared to 5e-16
dem_published_sweep(settlingSuspension TIMEOUT 1800 TABLES settlingSuspension.md
    CHECK --bound balance=-2.75e-3:2.75e-3 --bound "volume error=-5.5e-16:5.5e-16"
          --atol "volume error=5e-16"
    COMMAND "${DEM_VERIF_PYTHON}" "${dir}/settlingSuspension.py")
dem_published_sweep(bfcMeshVolume TIMEOUT 900 TABLES bfcMeshVolume.md
    COMMAND "${DEM_VERIF_PYTHON}" "${dir}/bfcMeshVolume.py")
dem_published_sweep(bfcMeshQuality TIMEOUT 900 TABLES bfcMeshQuality.md
    COMMAND "${DEM_VERIF_PYTHON}" "${dir}/bfcMeshQuality.py")
# The DEM kernel's dt sweep and the contact-law benchmark set (demKernelVerify); one run per
# point (-r 1): the seconds are timings and not compared
get_filename_component(kernelVerif "${DEM_TESTS_DIR}/demCloud/kernel/verification" ABSOLUTE)
dem_published_sweep(demKernelVerification TIMEOUT 1800 TABLES demKernelVerification.md
    COMMAND "${DEM_VERIF_PYTHON}" "${kernelVerif}/demKernelVerification.py" -r 1)
dem_published_sweep(contactLawsVerification TIMEOUT 1800 TABLES contactLawsVerification.md
    COMMAND "${DEM_VERIF_PYTHON}" "${kernelVerif}/demKernelVerification.py" -r 1 --laws)
