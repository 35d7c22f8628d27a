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
foreach(np 2 4)
    add_test(NAME demParticleFoam.decomposedEqualsSerial.np${np}
        COMMAND bash "${dir}/parallel/decomposedDEM.sh" ${np})
    set_tests_properties(demParticleFoam.decomposedEqualsSerial.np${np}
        PROPERTIES LABELS parallel PROCESSORS 2 TIMEOUT 600)
endforeach()
# np2 in the id order with a Morton-reordered serial run, np4 in the spatial order
set_tests_properties(demParticleFoam.decomposedEqualsSerial.np2 PROPERTIES ENVIRONMENT "DEM_SUM_ORDER=id")
set_tests_properties(demParticleFoam.decomposedEqualsSerial.np4 PROPERTIES ENVIRONMENT "DEM_SUM_ORDER=spatial")
add_test(NAME demParticleFoam.restartContinues COMMAND bash "${dir}/cloud/restart.sh")
set_tests_properties(demParticleFoam.restartContinues PROPERTIES LABELS case TIMEOUT 600)
add_test(NAME demParticleFoam.restartContinues.np2 COMMAND bash "${dir}/cloud/restart.sh" 2)
set_tests_properties(demParticleFoam.restartContinues.np2 PROPERTIES LABELS parallel PROCESSORS 2 TIMEOUT 600)
# the pair sums in the spatial order: the order keys are read back at the restart
add_test(NAME demParticleFoam.spatialSumRestartContinues COMMAND bash "${dir}/cloud/restart.sh")
set_tests_properties(demParticleFoam.spatialSumRestartContinues
    PROPERTIES LABELS case TIMEOUT 600 ENVIRONMENT "DEM_SUM_ORDER=spatial;DEM_ORDER_KEY_INTERVAL=1000")
add_test(NAME demParticleFoam.periodicRestartContinues COMMAND bash "${dir}/cloud/periodicRestart.sh")
set_tests_properties(demParticleFoam.periodicRestartContinues PROPERTIES LABELS case TIMEOUT 600)
add_test(NAME demParticleFoam.periodicRestartContinues.np4 COMMAND bash "${dir}/cloud/periodicRestart.sh" 4)
set_tests_properties(demParticleFoam.periodicRestartContinues.np4 PROPERTIES LABELS parallel PROCESSORS 2 TIMEOUT 600)
# Restart after reconstruction (serial) and after re-decomposition (2 -> 4 ranks)
add_test(NAME demParticleFoam.redecomposedRestartContinues.np4
    COMMAND bash "${dir}/cloud/redecomposedRestart.sh")
set_tests_properties(demParticleFoam.redecomposedRestartContinues.np4
    PROPERTIES LABELS parallel PROCESSORS 2 TIMEOUT 600)
# Migration stress (issue 15): a particle gas crossing the processor patches back and forth,
# closed and z-periodic boxes, 2 and 4 processors (the edge where four meet): a minimum
# migration count, the id set at every write, bitwise equal to serial. The long label:
# 1e6 migrations and more (e = 1, mu = 0: the gas keeps its speed) on 2 processors, the
# ranks this machine's cores carry (4 ranks on 2 cores ran 25 times slower than 2: the
# corners and edges are the default run's np4 variants): 22 s at up to 5 m/s per
# component, 54,000 migrations per simulated second (measured over 0.3 s: 16,174), about
# 40 min on 2 cores. Not faster: at 10 m/s the soft contacts (kn = 5e4 N/m) let a
# particle's centre reach a wall after 6 s, which the kernel now stops with an error
# periodicAxial cuts the periodic direction (z slabs on 2, 2 x 2 in x and z on 4): wrapped
# particles change processor, ghosts and emigrants reach across the cyclic ends
foreach(variant "2;closed" "2;periodic" "4;closed" "4;periodic" "2;periodicAxial" "4;periodicAxial")
    list(GET variant 0 np)
    list(GET variant 1 box)
    add_test(NAME demProcessorExchange.migrationStress.${box}.np${np}
        COMMAND bash "${dir}/parallel/migrationStress.sh" ${np} ${box})
    set_tests_properties(demProcessorExchange.migrationStress.${box}.np${np}
        PROPERTIES LABELS parallel PROCESSORS 2 TIMEOUT 600)
endforeach()
add_test(NAME demProcessorExchange.migrationStressMillion.periodic.np2
    COMMAND bash "${dir}/parallel/migrationStress.sh" 2 periodic 22 5 500)
set_tests_properties(demProcessorExchange.migrationStressMillion.periodic.np2
    PROPERTIES LABELS long PROCESSORS 2 TIMEOUT 14400
    ENVIRONMENT "MIN_MIGRATIONS=1000000;MIGRATION_MU=0;MIGRATION_SKIN=0.002")
# Soak (issue 15): 1e7 DEM steps of an elastic gas of 300 particles on 2 processors, the
# inventory checked at every step, the VmRSS of both ranks sampled and asserted flat after the
# warm-up, the particle count kept, migrations all along (SOAK_STEPS=1e6 for a shorter look).
# Estimated 10-15 min on 2 free cores (docs/performance.md: a 300-particle step ~50 us on 2
# ranks); measured 851 steps/s with one core taken by another job (1e6 steps in 1175 s,
# 1e7 about 3.3 h): the timeout allows that
add_test(NAME demProcessorExchange.soak.np2 COMMAND bash "${dir}/parallel/soak.sh")
set_tests_properties(demProcessorExchange.soak.np2
    PROPERTIES LABELS long PROCESSORS 2 TIMEOUT 14400)
# Every detector of the processor exchange fires on its injected fault
add_test(NAME demProcessorExchange.faultsAreDetected.np2
    COMMAND bash "${dir}/parallel/faultInjection.sh")
set_tests_properties(demProcessorExchange.faultsAreDetected.np2
    PROPERTIES LABELS parallel PROCESSORS 2 TIMEOUT 600)
# Rolling resistance (EPSD springs migrate with their particles) and the per-contact output
add_test(NAME demParticleFoam.rollingDecomposedEqualsSerial.np4
    COMMAND bash "${dir}/parallel/decomposedDEM.sh" 4)
set_tests_properties(demParticleFoam.rollingDecomposedEqualsSerial.np4
    PROPERTIES LABELS parallel PROCESSORS 2 TIMEOUT 600 ENVIRONMENT "DEM_ROLLING=epsd;END=0.3;END2=0.3;DEM_SUM_ORDER=spatial")
add_test(NAME demParticleFoam.rollingRestartContinues.np2 COMMAND bash "${dir}/cloud/restart.sh" 2)
set_tests_properties(demParticleFoam.rollingRestartContinues.np2
    PROPERTIES LABELS parallel PROCESSORS 2 TIMEOUT 600 ENVIRONMENT "DEM_ROLLING=epsd;END=0.3;END2=0.3;DEM_SUM_ORDER=spatial")
# The skin, the halo and the spatial order's cells follow the species in use (a listed species
# without particles or injection is left out), serially and on 2 processors
add_test(NAME demParticleFoam.speciesInUse COMMAND bash "${dir}/cloud/speciesInUse.sh")
set_tests_properties(demParticleFoam.speciesInUse PROPERTIES LABELS case TIMEOUT 600)
add_test(NAME demParticleFoam.speciesInUse.np2 COMMAND bash "${dir}/cloud/speciesInUse.sh" 2)
set_tests_properties(demParticleFoam.speciesInUse.np2 PROPERTIES LABELS parallel PROCESSORS 2 TIMEOUT 600)
# The progress table of the solver log (one aligned row per write), serial and on 2 processors
add_test(NAME demParticleFoam.progressTable COMMAND bash "${dir}/cloud/progressTable.sh")
set_tests_properties(demParticleFoam.progressTable PROPERTIES LABELS case TIMEOUT 300)
add_test(NAME demParticleFoam.progressTable.np2 COMMAND bash "${dir}/cloud/progressTable.sh" 2)
set_tests_properties(demParticleFoam.progressTable.np2 PROPERTIES LABELS parallel PROCESSORS 2 TIMEOUT 300)
# Binary output (issue 16): restarts bitwise in binary, serial and on 2 processors; ASCII and
# binary runs equal, decomposePar/reconstructPar, foamToVTK, demMixingAnalysis, demPathlines
add_test(NAME demParticleFoam.restartContinues.binary COMMAND bash "${dir}/cloud/restart.sh")
set_tests_properties(demParticleFoam.restartContinues.binary
    PROPERTIES LABELS case TIMEOUT 600 ENVIRONMENT "DEM_WRITE_FORMAT=binary")
add_test(NAME demParticleFoam.restartContinues.binary.np2 COMMAND bash "${dir}/cloud/restart.sh" 2)
set_tests_properties(demParticleFoam.restartContinues.binary.np2
    PROPERTIES LABELS parallel PROCESSORS 2 TIMEOUT 600 ENVIRONMENT "DEM_WRITE_FORMAT=binary")
add_test(NAME demCloudIO.binaryOutput COMMAND bash "${dir}/io/binaryOutput.sh")
set_tests_properties(demCloudIO.binaryOutput PROPERTIES LABELS case TIMEOUT 300)
# Insertion from a CSV file, a List file and another case's cloud; the refusals (issue 16)
add_test(NAME demInsertParticles.fromFilesAndCases COMMAND bash "${dir}/insertion/fileInsertion.sh")
set_tests_properties(demInsertParticles.fromFilesAndCases PROPERTIES LABELS case TIMEOUT 300)
# Rate-based injection during the run (issue 16): counts, overlaps, free fall, restart and the
# refusals; serial and on 2 and 4 processors (bitwise equal to the serial run)
add_test(NAME demParticleFoam.rateInjection COMMAND bash "${dir}/insertion/rateInjection.sh")
set_tests_properties(demParticleFoam.rateInjection PROPERTIES LABELS case TIMEOUT 600)
foreach(np 2 4)
    add_test(NAME demParticleFoam.rateInjection.np${np}
        COMMAND bash "${dir}/insertion/rateInjection.sh" ${np})
    set_tests_properties(demParticleFoam.rateInjection.np${np}
        PROPERTIES LABELS parallel PROCESSORS 2 TIMEOUT 600)
endforeach()
