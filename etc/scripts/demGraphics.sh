# Helpers for the tutorials' Allrun scripts (sourced, after etc/bashrc): run demGraphicProcess
# beside a solver run. It draws the frames the solver hands over while the run goes and ends
# (movie included) after the solver has written its end markers.
#   startGraphicProcess [options]     in the case folder, before the solver; log.demGraphicProcess
#   waitGraphicProcess                after the solver; fails if the graphic process failed

startGraphicProcess()
{
    # a previous run's end markers would end the new graphic process at once
    rm -f postProcessing/demGraphics/frames/end.p*
    echo "Running demGraphicProcess in the background (log.demGraphicProcess)"
    # --parent: it finishes early if this script stops (a failed solver writes no end markers)
    # niced: where the solver's ranks take every core, the drawing waits for idle time
    # (and catches up at the end) instead of stalling the ranks at each DEM step
    nice -n "${DEM_GRAPHICS_NICE:-19}" demGraphicProcess --parent $$ "$@" > log.demGraphicProcess 2>&1 &
    DEM_GRAPHICS_PID=$!
}

waitGraphicProcess()
{
    [ -n "${DEM_GRAPHICS_PID:-}" ] || return 0
    echo "Waiting for demGraphicProcess to draw the last frames and make the movie"
    if ! wait "$DEM_GRAPHICS_PID"; then
        tail -5 log.demGraphicProcess
        echo "demGraphicProcess failed (log.demGraphicProcess)" >&2
        return 1
    fi
    grep -E "handed over|frames drawn|movie|ParaView state" log.demGraphicProcess || true
    DEM_GRAPHICS_PID=
}
