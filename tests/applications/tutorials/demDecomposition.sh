#!/usr/bin/env bash
# etc/scripts/demDecomposition.sh, the tutorials' rank choice and mpirun flags:
#   - by default never more ranks than cores (less one beside the graphic process);
#   - more ranks than cores (an explicit request) get --oversubscribe, and their waiting
#     ranks yield the core (etc/bashrc's OMPI_MCA_mpi_yield_when_idle=1);
#   - with a core per rank the flags turn that off, and the ranks see it (they poll);
#   - on one host the shared-memory transport is named (pml ob1, btl self,vader), and the
#     ranks get it; a batch allocation, a hostfile or the user's own transport leaves it out.
set -euo pipefail
. "$DEM_PROJECT_DIR/etc/scripts/demDecomposition.sh"
fail() { echo "FAIL: $*"; exit 1; }
for c in 1 2 4 16; do
    demCores() { echo "$c"; }
    exp=$(( c < 4 ? c : 4 ));                      [ "$(demDefaultProcs 4)" = "$exp" ] \
        || fail "demDefaultProcs 4 on $c cores: $(demDefaultProcs 4), expected $exp"
    exp=$(( c - 1 < 1 ? 1 : (c - 1 < 4 ? c - 1 : 4) ))
    [ "$(demDefaultProcsBeside 4)" = "$exp" ] \
        || fail "demDefaultProcsBeside 4 on $c cores: $(demDefaultProcsBeside 4), expected $exp"
done
demCores() { echo 2; }
local_=" --mca pml ob1 --mca btl self,vader"
[ "$(demMpirunFlags 4)" = "--oversubscribe$local_" ] || fail "4 ranks on 2 cores: '$(demMpirunFlags 4)'"
[ "$(demMpirunFlags 2)" = "--mca mpi_yield_when_idle 0$local_" ] \
    || fail "2 ranks on 2 cores: '$(demMpirunFlags 2)'"
for v in SLURM_JOB_ID PBS_JOBID OMPI_MCA_orte_default_hostfile OMPI_MCA_btl OMPI_MCA_pml; do
    got=$(env "$v=x" bash -c '. "$DEM_PROJECT_DIR/etc/scripts/demDecomposition.sh"; demCores() { echo 2; }; demMpirunFlags 2')
    [ "$got" = "--mca mpi_yield_when_idle 0" ] || fail "with $v set: '$got' (no transport expected)"
done
# what the ranks get: the flag over etc/bashrc's environment
[ "${OMPI_MCA_mpi_yield_when_idle:-}" = 1 ] || fail "etc/bashrc no longer sets yield_when_idle 1"
. "$DEM_PROJECT_DIR/etc/scripts/demDecomposition.sh"   # the real demCores again
got=$(mpirun -np 1 $(demMpirunFlags 1) sh -c 'echo "$OMPI_MCA_mpi_yield_when_idle"')
[ "$got" = 0 ] || fail "a rank with a core of its own sees mpi_yield_when_idle '$got', not 0"
got=$(mpirun -np 1 sh -c 'echo "$OMPI_MCA_mpi_yield_when_idle"')
[ "$got" = 1 ] || fail "without the flags a rank sees mpi_yield_when_idle '$got', not 1"
got=$(mpirun -np 1 $(demMpirunFlags 1) sh -c 'echo "$OMPI_MCA_pml $OMPI_MCA_btl"')
[ "$got" = "ob1 self,vader" ] || fail "a rank on this host sees pml/btl '$got', not 'ob1 self,vader'"
echo "demDecomposition.sh: rank counts and mpirun flags as documented"
