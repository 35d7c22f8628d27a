# demFoam: how many processors a tutorial runs on, and how its mesh is cut (sourced by the
# tutorials' Allrun scripts).
#
#   demDefaultProcs MAX     the number of ranks to use when the user gives none: the cores
#                           this machine has (nproc), at most MAX; 1 on a 1-core machine.
#                           Never more ranks than cores by default: a rank that waits for
#                           a core stalls every neighbour at each DEM step.
#   demDefaultProcsBeside MAX
#                           the same with one core left to a process that runs beside the
#                           solver (the graphic process): cores - 1, at least 1, at most MAX
#   demMpirunFlags NP       "--oversubscribe" when NP exceeds the cores (an explicit
#                           request, e.g. the 4 sub-blocks on 2 cores: a waiting rank
#                           yields its core, etc/bashrc's default); else
#                           "--mca mpi_yield_when_idle 0": with a core per rank a waiting
#                           rank polls for its neighbour's message instead of yielding
#                           (docs/performance.md, "Waiting ranks that poll"). On one
#                           host (no hostfile, no batch allocation, no transport chosen
#                           in OMPI_MCA_pml/OMPI_MCA_btl) also "--mca pml ob1 --mca btl
#                           self,vader": the shared-memory transport Open MPI picks there
#                           anyway, without probing the network ones first (0.2 s of
#                           every start, docs/performance.md)
#   demWriteSimpleDecomposition NX NY NZ
#                           system/decomposeParDict: method simple, n (NX NY NZ)
#                           (e.g. axial slabs of a drum: 1 1 N)
#   demDecomposeIfNeeded NP [decomposePar options]
#                           run decomposePar unless processor0..NP-1 exist already from a
#                           decomposition into NP; a different count is re-decomposed
demCores() { nproc 2>/dev/null || getconf _NPROCESSORS_ONLN 2>/dev/null || echo 1; }

demDefaultProcs()
{
    local max=$1 cores
    cores=$(demCores)
    [ "$cores" -lt "$max" ] && echo "$cores" || echo "$max"
}

demDefaultProcsBeside()
{
    local max=$1 cores
    cores=$(( $(demCores) - 1 ))
    [ "$cores" -ge 1 ] || cores=1
    [ "$cores" -lt "$max" ] && echo "$cores" || echo "$max"
}

demMpirunFlags()
{
    local flags
    if [ "$1" -gt "$(demCores)" ]; then
        flags="--oversubscribe"
    else
        flags="--mca mpi_yield_when_idle 0"
    fi
    if demSingleHost; then
        flags="$flags --mca pml ob1 --mca btl self,vader"
    fi
    echo "$flags"
}

# true when mpirun will start every rank on this host and the user chose no transport
demSingleHost()
{
    [ -z "${OMPI_MCA_orte_default_hostfile:-}${OMPI_MCA_pml:-}${OMPI_MCA_btl:-}" ] \
        && [ -z "${SLURM_JOB_ID:-}${PBS_JOBID:-}${LSB_JOBID:-}${PE_HOSTFILE:-}" ]
}

demWriteSimpleDecomposition()
{
    local n=$(( $1 * $2 * $3 ))
    cat > system/decomposeParDict <<DICT
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
// written by the tutorial's Allrun (etc/scripts/demDecomposition.sh)
numberOfSubdomains $n;
method          simple;
coeffs          { n ($1 $2 $3); delta 0.001; }
DICT
}

demDecomposeIfNeeded()
{
    local np=$1; shift
    if [ -d processor0 ] && [ -d "processor$((np - 1))" ] && [ ! -d "processor$np" ]; then
        return 0
    fi
    echo "Running decomposePar -force $* (log.decomposePar)"
    decomposePar -force "$@" > log.decomposePar 2>&1 || { tail -25 log.decomposePar; exit 1; }
}
