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
