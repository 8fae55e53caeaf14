"""The 3D solver process: ``python -m seasheet.engine.panel3d.worker``, driven by engine.panel3d.run.

Reads one pickled request from stdin — (mesh arrays, G, ω (n_w,), headings (n_h,), ρ, g) — and writes
length-prefixed pickled messages to stdout: ("freq", i, arrays) or ("fail", i, reason) per frequency,
then ("done",). A fresh interpreter (not a fork, not multiprocessing's spawn, which would re-import the
caller's main script): it inherits no Qt or thread state, and the caller needs no ``__main__`` guard.
"""

from __future__ import annotations

import pickle
import struct
import sys


def write_message(stream, msg) -> None:
    """One frame: 8-byte big-endian length, then the pickle."""
    data = pickle.dumps(msg, protocol=pickle.HIGHEST_PROTOCOL)
    stream.write(struct.pack(">Q", len(data)) + data)
    stream.flush()


def read_message(stream):
    """The next frame's object, or None at the end of the stream."""
    head = stream.read(8)
    if len(head) < 8:
        return None
    (n,) = struct.unpack(">Q", head)
    data = stream.read(n)
    if len(data) < n:
        return None
    return pickle.loads(data)


def main() -> int:
    from .run import solve_all

    request = read_message(sys.stdin.buffer)
    if request is None:
        return 2
    out = sys.stdout.buffer
    sys.stdout = sys.stderr  # anything printed by the libraries stays off the message stream
    solve_all(*request, send=lambda m: write_message(out, m))
    return 0


if __name__ == "__main__":
    sys.exit(main())
