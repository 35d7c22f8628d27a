# Sourced by compareBuilds.sh and compareWaits.sh: a scene prepared by parallelScaling.py
# (--keep DIR) back to its start before each timed run.
#
#   restorePreparedCase START   in the case folder: remove the times after START (the case's
#                               and processor0/1's), and the 2-rank decomposition again from
#                               its copies np2.processor0/1
restorePreparedCase()
{
    local start=$1 d t
    for d in . processor0 processor1; do
        [ -d "$d" ] || continue
        for t in "$d"/[0-9]*; do
            [[ -d "$t" && ${t##*/} =~ ^[0-9.e+-]+$ ]] || continue
            python3 -c "import sys; sys.exit(0 if float('${t##*/}') > $start + 1e-9 else 1)" \
                && rm -rf "$t"
        done
    done
    rm -rf processor0 processor1
    cp -a np2.processor0 processor0; cp -a np2.processor1 processor1
}
