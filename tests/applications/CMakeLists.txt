# Applications: scripted case runs that assert on their results
set(dir "${CMAKE_CURRENT_SOURCE_DIR}/demPimpleFoam")
dem_add_script_test(demPimpleFoam.planeChannel.serial "${dir}/planeChannel.sh" LABELS case)
add_test(NAME demPimpleFoam.planeChannel.np2 COMMAND bash "${dir}/planeChannel.sh" 2)
set_tests_properties(demPimpleFoam.planeChannel.np2 PROPERTIES LABELS parallel PROCESSORS 2 TIMEOUT 600)
add_test(NAME demPimpleFoam.planeChannel.np4 COMMAND bash "${dir}/planeChannel.sh" 4)
set_tests_properties(demPimpleFoam.planeChannel.np4 PROPERTIES LABELS parallel PROCESSORS 2 TIMEOUT 600)
add_test(NAME demPimpleFoam.planeChannel.uniformAlphac COMMAND bash "${dir}/planeChannel.sh" 1 0.5)
set_tests_properties(demPimpleFoam.planeChannel.uniformAlphac PROPERTIES LABELS case TIMEOUT 600)
# tutorials/oscillatingPipe, shortened: particles through the cyclic ends, liquid-fraction
# volume, drive reversal; serial and on the 4 bfcMesh sub-blocks
dem_add_script_test(demPimpleFoam.oscillatingPipe.serial "${dir}/oscillatingPipe.sh" LABELS case TIMEOUT 300)
# 2: axial slabs, cut across the cyclic ends (the tutorial's 2-rank decomposition), and
# against a serial run to round-off over the first 10 fluid steps
add_test(NAME demPimpleFoam.oscillatingPipe.np2 COMMAND bash "${dir}/oscillatingPipe.sh" 2)
set_tests_properties(demPimpleFoam.oscillatingPipe.np2 PROPERTIES LABELS parallel PROCESSORS 2 TIMEOUT 300)
add_test(NAME demPimpleFoam.oscillatingPipe.np4 COMMAND bash "${dir}/oscillatingPipe.sh" 4)
set_tests_properties(demPimpleFoam.oscillatingPipe.np4 PROPERTIES LABELS parallel PROCESSORS 2 TIMEOUT 300)
# bin/foamRun: serial, -case, mpirun -np 2 foamRun -parallel, 'solver' over 'application',
# the plain parser, refusals
add_test(NAME foamRun.serialAndNp2 COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/foamRun/foamRun.sh")
set_tests_properties(foamRun.serialAndNp2 PROPERTIES LABELS "case;parallel" PROCESSORS 2 TIMEOUT 300)
# tutorials/rotatingCylinder, shortened (issue 15): the rotation starting inside the run, the
# exact cylinder wall, the end plates, tilted gravity; serial against 4 processors bit for
# bit (the 4 bfcMesh sub-blocks meeting at the axis; axial slabs), the bed lifted by the wall
foreach(variant "H-N3A3;blocks" "I-N3A3;slabs")
    list(GET variant 0 drum)
    list(GET variant 1 how)
    add_test(NAME demParticleFoam.rotatingDrum.${drum}.${how}.np4
        COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/demParticleFoam/rotatingDrum.sh" ${drum} 4 ${how})
    set_tests_properties(demParticleFoam.rotatingDrum.${drum}.${how}.np4
        PROPERTIES LABELS parallel PROCESSORS 2 TIMEOUT 900)
endforeach()
# etc/scripts/demDecomposition.sh: the tutorials' default rank counts and mpirun flags
# (oversubscribed ranks yield their core, ranks with a core each poll)
dem_add_script_test(tutorials.demDecomposition "${CMAKE_CURRENT_SOURCE_DIR}/tutorials/demDecomposition.sh" LABELS case)
