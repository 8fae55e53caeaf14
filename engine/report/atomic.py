"""Atomic file writes: a temporary file in the target folder, fsync, then ``os.replace``.

A reader never sees a half-written report, and a failed write leaves the target as it was (absent or
the previous version), with no temporary file behind. Paths that cannot work are refused before
anything is written, with an :class:`engine.InputError` naming the path and what is wrong.

Atomic replacement is for regular files (and new names) only. A symbolic link is written through:
its final target is replaced atomically (a temporary file in the target's folder) and the link
stays. A device, a named pipe or a socket is not a file to replace: it is opened and written
directly (``/dev/stdout``, a FIFO read by another program), so it is never turned into a regular file.
"""

from __future__ import annotations

import contextlib
import os
import stat
import tempfile
from pathlib import Path

from ..errors import InputError


def is_special(path) -> bool:
    """True when ``path`` (links followed) exists and is not a regular file: a device, pipe or socket."""
    try:
        mode = os.stat(path).st_mode
    except OSError:
        return False
    return not stat.S_ISREG(mode) and not stat.S_ISDIR(mode)


def check_target(path, field: str = "path") -> Path:
    """Return ``path`` as an absolute :class:`Path` if a file can be written there.

    Raises :class:`engine.InputError` (field ``field``) when the path is empty, names an existing
    directory, sits in a folder that does not exist, or sits under something that is a file. A
    symbolic link is checked where it points (its target is what is written).
    """
    if path is None or str(path).strip() == "":
        raise InputError.single(field, path, "a file name to write")
    given = Path(os.path.expanduser(str(path))).absolute()
    if is_special(given):
        return given
    target = Path(os.path.realpath(given)) if given.is_symlink() else given
    if target.is_dir():
        raise InputError.single(field, str(path), "a file name, not an existing folder")
    parent = target.parent
    if not parent.exists():
        # Walk up: is some ancestor a file (a target "inside a file"), or is the folder just missing?
        for anc in parent.parents:
            if anc.exists():
                if not anc.is_dir():
                    raise InputError.single(field, str(path), f"a path in a folder; {anc} is a file, not a folder")
                break
        raise InputError.single(field, str(path), f"a path in an existing folder; {parent} does not exist")
    if not parent.is_dir():
        raise InputError.single(field, str(path), f"a path in a folder; {parent} is a file, not a folder")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise InputError.single(field, str(path), f"a path in a folder you may write to; {parent} is not writable")
    return given


@contextlib.contextmanager
def atomic_open(path, mode: str = "wb", field: str = "path", encoding: str | None = None, newline: str | None = None):
    """Open a temporary file beside ``path`` for writing; on success it replaces ``path`` atomically.

    ``mode`` is ``"wb"`` or ``"w"`` (text; ``encoding`` defaults to UTF-8). If the body raises, the
    temporary file is removed and ``path`` is untouched. An OSError from the system is re-raised
    with the target's name in its message.
    """
    if mode not in ("wb", "w"):
        raise InputError.single("mode", mode, "'wb' or 'w'")
    given = check_target(path, field)
    if is_special(given):
        with _direct(given, mode, encoding, newline) as fh:
            yield fh
        return
    target = Path(os.path.realpath(given))  # a symbolic link is written through to its target
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    try:
        if mode == "w":
            fh = os.fdopen(fd, "w", encoding=encoding or "utf-8", newline=newline)
        else:
            fh = os.fdopen(fd, "wb")
        with fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())
        _keep_mode(tmp, target)
        os.replace(tmp, target)
    except BaseException as exc:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        if isinstance(exc, OSError) and not isinstance(exc, InputError):
            raise OSError(exc.errno, f"could not write {target}: {exc.strerror or exc}") from exc
        raise
    _fsync_dir(target.parent)


@contextlib.contextmanager
def _direct(target: Path, mode: str, encoding, newline):
    """Write a device or named pipe in place (there is nothing to replace atomically)."""
    try:
        with open(target, mode, encoding=(encoding or "utf-8") if mode == "w" else None,
                  newline=newline if mode == "w" else None) as fh:
            yield fh
            fh.flush()
    except OSError as exc:
        raise OSError(exc.errno, f"could not write {target}: {exc.strerror or exc}") from exc


def atomic_write_bytes(path, data: bytes, field: str = "path") -> Path:
    """Write ``data`` to ``path`` atomically; return the absolute path."""
    with atomic_open(path, "wb", field) as fh:
        fh.write(data)
    return check_target(path, field)


def atomic_write_text(path, text: str, field: str = "path", newline: str | None = None) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically; return the absolute path."""
    with atomic_open(path, "w", field, newline=newline) as fh:
        fh.write(text)
    return check_target(path, field)


def _keep_mode(tmp: str, target: Path) -> None:
    """mkstemp creates 0600; give the new file the old file's mode, or the usual umask default."""
    try:
        mode = target.stat().st_mode & 0o777
    except FileNotFoundError:
        umask = os.umask(0)
        os.umask(umask)
        mode = 0o666 & ~umask
    os.chmod(tmp, mode)


def _fsync_dir(folder: Path) -> None:
    """Make the rename durable where the platform allows it (POSIX)."""
    if os.name != "posix":
        return
    with contextlib.suppress(OSError):
        dfd = os.open(folder, os.O_RDONLY)
        try:
            os.fsync(dfd)
        finally:
            os.close(dfd)
