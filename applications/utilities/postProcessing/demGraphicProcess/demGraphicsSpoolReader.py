"""Reading the solver's graphics spool (src/demCloud/foam/graphics).

The solver's processors write one piece per frame (frame_<index>.p<rank>.bin,
layout in demGraphicsFrame.H), a case description (demGraphics.json) and, at
the end of the run, one end marker per processor (end.p<rank>). A frame is
complete when all nRanks pieces of its index exist; its particles are then
checked against the solver's count (nGlobal, in every piece).
"""
import json
import os
import re

import numpy as np

MAGIC = b"DEMFRM01"
_HEADER = np.dtype([("magic", "S8"), ("rank", "<i4"), ("nRanks", "<i4"),
                    ("index", "<i8"), ("step", "<i8"), ("time", "<f8"),
                    ("n", "<i8"), ("nGlobal", "<i8"), ("nSlice", "<i8")])
_PIECE = re.compile(r"^frame_(\d+)\.p(\d+)\.bin$")
_END = re.compile(r"^end\.p(\d+)$")


class Piece:
    """One processor's piece of a frame, as numpy arrays."""

    def __init__(self, path):
        raw = np.fromfile(path, dtype=np.uint8)
        if raw.size < _HEADER.itemsize:
            raise ValueError("%s: shorter than a frame header" % path)
        h = np.frombuffer(raw[:_HEADER.itemsize].tobytes(), dtype=_HEADER)[0]
        if h["magic"] != MAGIC:
            raise ValueError("%s: not a demGraphics frame" % path)
        self.rank, self.nRanks = int(h["rank"]), int(h["nRanks"])
        self.index, self.step = int(h["index"]), int(h["step"])
        self.time, self.nGlobal = float(h["time"]), int(h["nGlobal"])
        n, m = int(h["n"]), int(h["nSlice"])
        layout = [("position", "<f8", 3 * n), ("d", "<f8", n), ("U", "<f8", 3 * n),
                  ("omega", "<f8", 3 * n), ("speciesId", "<i4", n),
                  ("origProcId", "<i4", n), ("origId", "<i4", n),
                  ("sliceCentre", "<f8", 3 * m), ("sliceU", "<f8", 3 * m),
                  ("sliceAlpha", "<f8", m)]
        offset = _HEADER.itemsize
        for name, dtype, count in layout:
            size = np.dtype(dtype).itemsize * count
            if offset + size > raw.size:
                raise ValueError("%s: truncated at %s" % (path, name))
            a = np.frombuffer(raw[offset:offset + size].tobytes(), dtype=dtype)
            setattr(self, name, a.reshape(-1, 3) if name in (
                "position", "U", "omega", "sliceCentre", "sliceU") else a)
            offset += size


class Frame:
    """All pieces of one frame index, joined."""

    FIELDS = ("position", "d", "U", "omega", "speciesId", "origProcId", "origId",
              "sliceCentre", "sliceU", "sliceAlpha")

    def __init__(self, pieces):
        first = pieces[0]
        self.index, self.step, self.time = first.index, first.step, first.time
        self.nGlobal, self.nPieces = first.nGlobal, len(pieces)
        for p in pieces:
            if (p.index, p.step, p.nGlobal) != (first.index, first.step, first.nGlobal):
                raise ValueError("frame %d: its pieces disagree (step %d/%d, count %d/%d)"
                                 % (first.index, first.step, p.step, first.nGlobal, p.nGlobal))
        for f in self.FIELDS:
            setattr(self, f, np.concatenate([getattr(p, f) for p in pieces]))

    @property
    def nParticles(self):
        return len(self.d)

    def complete(self):
        """Every particle of the solver's count is here, each once."""
        ids = self.origProcId.astype(np.int64) << 32 | self.origId.astype(np.int64)
        return self.nParticles == self.nGlobal and len(np.unique(ids)) == self.nParticles


class Spool:
    """The spool folder: the case description, pending pieces, end markers."""

    def __init__(self, folder):
        self.folder = folder

    def description(self):
        path = os.path.join(self.folder, "demGraphics.json")
        if not os.path.isfile(path):
            return None
        with open(path) as f:
            return json.load(f)

    def scan(self):
        """{index: {rank: path}} of the pieces present (temporary files skipped)."""
        frames = {}
        try:
            names = os.listdir(self.folder)
        except FileNotFoundError:
            return frames
        for name in names:
            m = _PIECE.match(name)
            if m:
                frames.setdefault(int(m.group(1)), {})[int(m.group(2))] = \
                    os.path.join(self.folder, name)
        return frames

    def ranksOf(self, pieces):
        """The number of processors that wrote this frame (from a piece's header)."""
        path = next(iter(pieces.values()))
        with open(path, "rb") as f:
            h = np.frombuffer(f.read(_HEADER.itemsize), dtype=_HEADER)
        return int(h[0]["nRanks"]) if len(h) else 0

    def endMarkers(self):
        """{rank: counts} of the end markers present."""
        ends = {}
        for name in os.listdir(self.folder) if os.path.isdir(self.folder) else []:
            m = _END.match(name)
            if m:
                with open(os.path.join(self.folder, name)) as f:
                    ends[int(m.group(1))] = json.load(f)
        return ends

    def ended(self):
        """The run has ended: the end markers of all its processors exist."""
        ends = self.endMarkers()
        if not ends:
            return None
        n = next(iter(ends.values()))["nRanks"]
        return ends if sorted(ends) == list(range(n)) else None
