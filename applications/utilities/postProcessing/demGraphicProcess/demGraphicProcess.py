"""demGraphicProcess: the graphic process of a demFoam run, as its own job.

Runs beside the solver (or after it) and never talks to it: it watches the
spool folder the solver's processors write (postProcessing/demGraphics/frames,
see src/demCloud/foam/graphics/demGraphicsFeed.H), and for every complete frame,
in index (time) order:
  - checks that every particle is there (sum over the pieces = the solver's count,
    no id twice); an incomplete frame is reported and not drawn;
  - writes it to the binary VTK series (vtk/<cloud>_<index>.vtp + <cloud>.pvd);
  - draws it (png/frame_<index>.png: end view and side view, species colours,
    time stamp);
  - logs it and adds a line to frames.csv; removes its pieces from the spool.
When all the solver's processors have written their end markers and every frame
is done, it logs the counts (the solver's coalesced pieces and its own dropped
frames) and makes movie.mp4 from the PNGs with ffmpeg.

Frames a processor coalesced (its writer thread was busy) never complete: they
are dropped as soon as a later frame is complete, and counted. With
--max-backlog N the process also drops the oldest frames when more than N
complete frames wait (to stay live on a slow machine); by default it draws every
frame and catches up after the run.
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys
import time

from demGraphicsSpoolReader import Frame, Piece, Spool


def log(msg):
    print("[demGraphicProcess %s] %s" % (time.strftime("%H:%M:%S"), msg), flush=True)


def alive(pid):
    try:
        os.kill(pid, 0)
        return True
    except ProcessLookupError:
        return False
    except PermissionError:
        return True


class FrameTable:
    """frames.csv: one row per frame drawn, kept over restarts of the run."""

    COLUMNS = ["index", "step", "time", "nParticles", "nSolver", "nPieces", "png", "vtp"]

    def __init__(self, path, species):
        self.path, self.species = path, species
        self.rows = {}
        if os.path.isfile(path):
            with open(path) as f:
                for r in csv.DictReader(f):
                    self.rows[int(r["index"])] = r

    def add(self, frame, png, vtp, counts):
        r = {"index": frame.index, "step": frame.step, "time": "%.12g" % frame.time,
             "nParticles": frame.nParticles, "nSolver": frame.nGlobal,
             "nPieces": frame.nPieces, "png": png, "vtp": vtp}
        for name, c in zip(self.species, counts):
            r["n_" + name] = int(c)
        self.rows[frame.index] = r

    def write(self):
        cols = self.COLUMNS + ["n_" + s for s in self.species]
        with open(self.path + ".tmp", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore")
            w.writeheader()
            for k in sorted(self.rows):
                w.writerow(self.rows[k])
        os.replace(self.path + ".tmp", self.path)


def makeMovie(pngDir, movie, fps):
    ffmpeg = shutil.which("ffmpeg")
    if not ffmpeg:
        log("no ffmpeg on PATH (apt-get install ffmpeg): no movie")
        return False
    tmp = movie + ".tmp.mp4"
    cmd = [ffmpeg, "-y", "-loglevel", "error", "-threads", "1", "-framerate", str(fps),
           "-pattern_type", "glob", "-i", os.path.join(pngDir, "frame_*.png"),
           "-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2", "-pix_fmt", "yuv420p"]
    for codec in (["-c:v", "libx264", "-crf", "23"], ["-c:v", "mpeg4", "-q:v", "4"]):
        if subprocess.call(cmd + codec + [tmp]) == 0:
            os.replace(tmp, movie)
            return True
    log("ffmpeg failed: no movie")
    return False


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--case", default=".", help="the case folder (default: .)")
    ap.add_argument("--poll", type=float, default=0.25, help="seconds between spool scans")
    ap.add_argument("--idle-timeout", type=float, default=0,
                    help="finish after this many seconds without a new piece and without "
                         "end markers (a crashed solver); 0: wait for the end markers")
    ap.add_argument("--parent", type=int, default=0,
                    help="finish (drawing what is there) when the process with this id, the "
                         "script that started the solver, has ended without end markers")
    ap.add_argument("--max-backlog", type=int, default=0,
                    help="drop the oldest frames when more complete frames wait (0: never)")
    ap.add_argument("--width", type=int, default=1280)
    ap.add_argument("--height", type=int, default=560)
    ap.add_argument("--fps", type=int, default=25, help="frames per second of the movie")
    ap.add_argument("--no-movie", action="store_true")
    ap.add_argument("--no-png", action="store_true", help="the VTK series only")
    ap.add_argument("--title", default=None, help="case title in the frames")
    args = ap.parse_args()

    out = os.path.join(os.path.abspath(args.case), "postProcessing", "demGraphics")
    spool = Spool(os.path.join(out, "frames"))
    pngDir, vtkDir = os.path.join(out, "png"), os.path.join(out, "vtk")
    os.makedirs(pngDir, exist_ok=True)

    log("watching %s" % spool.folder)
    started = last = time.time()
    desc = None
    while desc is None:
        desc = spool.description()
        if desc is None:
            if args.parent and not alive(args.parent):
                log("ERROR: the launching process %d has ended before the solver wrote"
                    " demGraphics.json" % args.parent)
                return 1
            if args.idle_timeout and time.time() - started > args.idle_timeout:
                log("ERROR: no case description (demGraphics.json) after %g s" % args.idle_timeout)
                return 1
            time.sleep(args.poll)

    # VTK only now: a run without graphics never loads it
    from demGraphicsRender import Renderer
    from demGraphicsSeries import Series

    species = [s["name"] for s in desc["species"]]
    renderer = None if args.no_png else Renderer(desc, args.width, args.height, args.title)
    series = Series(vtkDir, desc["cloud"])
    table = FrameTable(os.path.join(out, "frames.csv"), species)
    for k, r in table.rows.items():
        series.entries[k] = (float(r["time"]), r["vtp"])
    log("case %s: cloud %s, species %s, frames every %s; %d frames from earlier runs"
        % (desc["case"], desc["cloud"], " ".join(species),
           "%d DEM steps" % desc["interval"] if desc["interval"] else "%g s" % desc["timeInterval"],
           len(table.rows)))

    drawn = droppedBehind = incomplete = mismatched = 0
    first = True
    ends = None
    while True:
        ends = spool.ended()         # before the scan: a run's last pieces precede its end
        pending = spool.scan()
        complete = sorted(k for k, p in pending.items() if len(p) >= spool.ranksOf(p))
        if not complete:
            if ends is not None:
                for k in sorted(pending):
                    log("frame %d: only %d pieces at the end of the run: dropped (a processor"
                        " coalesced it)" % (k, len(pending[k])))
                    incomplete += 1
                    for path in pending[k].values():
                        os.remove(path)
                break
            if args.parent and not alive(args.parent):
                log("the launching process %d has ended without the solver's end markers:"
                    " finishing" % args.parent)
                break
            if args.idle_timeout and time.time() - last > args.idle_timeout:
                log("no new piece for %g s and no end markers: finishing (did the solver stop?)"
                    % args.idle_timeout)
                break
            time.sleep(args.poll)
            continue
        last = time.time()

        # a processor writes its pieces in order: frames before a complete one that
        # still miss pieces were coalesced on that processor and never complete
        for k in sorted(pending):
            if k < complete[0]:
                log("frame %d: %d of %d pieces (a processor coalesced it): dropped"
                    % (k, len(pending[k]), spool.ranksOf(pending[k])))
                incomplete += 1
                for path in pending[k].values():
                    os.remove(path)
        if args.max_backlog and len(complete) > args.max_backlog:
            behind = complete[:len(complete) - args.max_backlog]
            log("behind by %d frames: dropped frames %d..%d (%d)"
                % (len(complete), behind[0], behind[-1], len(behind)))
            droppedBehind += len(behind)
            for k in behind:
                for path in pending[k].values():
                    os.remove(path)
            complete = complete[len(behind):]

        k = complete[0]
        t0 = time.time()
        frame = Frame([Piece(p) for _, p in sorted(pending[k].items())])
        if first:
            # a restart from an earlier time replaces the frames after it
            later = [j for j in table.rows if j >= k]
            if later:
                log("restart at frame %d: replacing %d frames of an earlier run from it on"
                    % (k, len(later)))
            for j in later:
                series.forget(j)
                table.rows.pop(j)
                png = os.path.join(pngDir, "frame_%08d.png" % j)
                if os.path.exists(png):
                    os.remove(png)
            first = False
        counts = [int((frame.speciesId == i).sum()) for i in range(len(species))]
        if not frame.complete():
            mismatched += 1
            log("ERROR: frame %d: %d particles (%d distinct) in %d pieces, the solver counted %d:"
                " not drawn" % (k, frame.nParticles, len(set(zip(frame.origProcId, frame.origId))),
                                frame.nPieces, frame.nGlobal))
        else:
            series.add(frame)
            png = ""
            if renderer:
                png = "frame_%08d.png" % k
                renderer.render(frame, os.path.join(pngDir, png))
            table.add(frame, png, series.fileOf(k), counts)
            table.write()
            drawn += 1
            log("frame %d: t = %.6g s, step %d, %d particles (solver %d; %s) from %d pieces,"
                " %.3f s, %d waiting"
                % (k, frame.time, frame.step, frame.nParticles, frame.nGlobal,
                   " ".join("%s %d" % sc for sc in zip(species, counts)), frame.nPieces,
                   time.time() - t0, len(complete) - 1))
        for path in pending[k].values():
            os.remove(path)

    if ends:
        s = {key: sum(e[key] for e in ends.values())
             for key in ("submitted", "written", "coalesced", "failed")}
        log("the solver (%d processors) handed over %d pieces, wrote %d, coalesced %d"
            " (its writer was busy), failed %d"
            % (len(ends), s["submitted"], s["written"], s["coalesced"], s["failed"]))
    log("frames drawn %d, dropped: behind %d, incomplete %d, count mismatch %d; series %s"
        % (drawn, droppedBehind, incomplete, mismatched,
           os.path.join(vtkDir, desc["cloud"] + ".pvd")))
    if renderer and not args.no_movie and table.rows:
        movie = os.path.join(out, "movie.mp4")
        if makeMovie(pngDir, movie, args.fps):
            log("movie %s: %d frames at %d fps" % (movie, len(table.rows), args.fps))
    if table.rows:
        state = subprocess.run([sys.executable, os.path.join(os.path.dirname(__file__),
                                "demGraphicsParaViewState.py"), out],
                               capture_output=True, text=True)
        log("ParaView state: paraview --state=%s" % state.stdout.strip() if state.returncode == 0
            else "no ParaView state (paraview.simple: %s)" % state.stderr.strip()[-200:])
    log("End (%.1f s)" % (time.time() - started))
    return 2 if mismatched else 0


if __name__ == "__main__":
    sys.exit(main())
