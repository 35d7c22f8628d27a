# Shared set-up of the scripted DEM case tests (sourced): the demBox fixture, shaken
# (random velocities of up to 1 m/s per component, restitution as in Table 1), run for
# 'endTime' with writes every 'writeInterval'. Usage: demBoxCase <dir> <endTime> <writeInterval>
# (DEM_WRITE_FORMAT=binary|ascii overrides the fixture's writeFormat ascii)
. "$DEM_TEST_TOP/etc/bashrc"

demBoxCase()
{
    local dir=$1 endTime=$2 writeInterval=$3
    cp -r "$DEM_PROJECT_DIR/tests/cases/demBox" "$dir"
    sed -i "s/^endTime .*/endTime         $endTime;/; s/^deltaT .*/deltaT          1e-3;/;
            s/^writeControl .*/writeControl    runTime;/; s/^writeInterval .*/writeInterval   $writeInterval;/" \
        "$dir/system/controlDict"
    sed -i 's/^    seed        2021;/    seed        2021;\n    UFluctuation 1.0;/' "$dir/constant/demCloudProperties"
    # DEM_WRITE_FORMAT=binary: the same case written in binary (default: the fixture's ascii)
    if [ -n "${DEM_WRITE_FORMAT:-}" ]; then
        sed -i "s/^writeFormat .*/writeFormat     $DEM_WRITE_FORMAT;/" "$dir/system/controlDict"
    fi
    # DEM_ROLLING=epsd|constantTorque: the same box with rolling resistance (muR 0.2 for
    # every species and wall) and the per-contact output at each write time
    if [ -n "${DEM_ROLLING:-}" ]; then
        sed -i "s/^timeStep /rollingModel    $DEM_ROLLING;\ncontactOutput   { particles all; }\ntimeStep /;
                s/^\( *\)mu          0.4;/\1mu          0.4;\n\1muR         0.2;/" "$dir/constant/demCloudProperties"
    fi
}

runIn()
{
    local d=$1; shift
    ( cd "$d" && "$@" > "log.$1" 2>&1 ) || { echo "FAIL: $* in $d"; tail -25 "$d/log.$1"; exit 1; }
}

runParallel()
{
    local d=$1 np=$2; shift 2
    ( cd "$d" && mpirun -np "$np" --oversubscribe "$@" -parallel > "log.$1" 2>&1 ) \
        || { echo "FAIL: mpirun -np $np $* in $d"; tail -25 "$d/log.$1"; exit 1; }
}

# Run an application in <dir> serially (np 1) or on np processors
runOn()
{
    local d=$1 np=$2; shift 2
    if [ "$np" -gt 1 ]; then runParallel "$d" "$np" "$@"; else runIn "$d" "$@"; fi
}
