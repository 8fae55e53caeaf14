"""Before Qt loads its xcb platform plugin: which X11 libraries are missing, by Debian package.

Qt's xcb plugin aborts the process (rc 134) when a library it links against is absent, and its message
names only the first one it tried (often libxcb-cursor0 while libxcb-icccm4 and libxcb-keysyms1 are the
missing ones). This module asks the dynamic linker (``ldd``) about the plugin and its support library
and names every missing one with the Debian package that provides it. No Qt is imported here.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys

# shared object -> Debian package (bookworm), for the libraries Qt 6's xcb platform plugin links
DEBIAN_PACKAGES = {
    "libxcb-icccm.so.4": "libxcb-icccm4", "libxcb-keysyms.so.1": "libxcb-keysyms1",
    "libxcb-cursor.so.0": "libxcb-cursor0", "libxcb-image.so.0": "libxcb-image0",
    "libxcb-render-util.so.0": "libxcb-render-util0", "libxkbcommon-x11.so.0": "libxkbcommon-x11-0",
    "libxkbcommon.so.0": "libxkbcommon0", "libxcb-xkb.so.1": "libxcb-xkb1", "libxcb-shape.so.0": "libxcb-shape0",
    "libxcb-randr.so.0": "libxcb-randr0", "libxcb-xinerama.so.0": "libxcb-xinerama0",
    "libxcb-sync.so.1": "libxcb-sync1", "libxcb-xfixes.so.0": "libxcb-xfixes0", "libxcb-shm.so.0": "libxcb-shm0",
    "libxcb-util.so.1": "libxcb-util1", "libxcb-render.so.0": "libxcb-render0", "libxcb-glx.so.0": "libxcb-glx0",
    "libX11-xcb.so.1": "libx11-xcb1", "libX11.so.6": "libx11-6", "libxcb.so.1": "libxcb1",
    "libEGL.so.1": "libegl1", "libGL.so.1": "libgl1", "libOpenGL.so.0": "libopengl0",
    "libfontconfig.so.1": "libfontconfig1", "libfreetype.so.6": "libfreetype6", "libdbus-1.so.3": "libdbus-1-3",
    "libSM.so.6": "libsm6", "libICE.so.6": "libice6",
}
"""The window's full list for a Debian machine is in README.md ("On a fresh machine")."""

_NOT_FOUND = re.compile(r"^\s*(\S+)\s+=>\s+not found", re.M)


def plugin_files() -> list[str]:
    """The xcb platform plugin and Qt's xcb support library of the installed PySide6 (absent ones left out)."""
    import importlib.util

    spec = importlib.util.find_spec("PySide6")
    if spec is None or not spec.submodule_search_locations:
        return []
    qt = os.path.join(list(spec.submodule_search_locations)[0], "Qt")
    files = [os.path.join(qt, "plugins", "platforms", "libqxcb.so"), os.path.join(qt, "lib", "libQt6XcbQpa.so.6")]
    return [f for f in files if os.path.exists(f)]


def missing_libraries(files=None, run=subprocess.run) -> list[str]:
    """Shared objects that ``ldd`` reports 'not found' for the plugin files, in order, each once."""
    out = []
    for f in plugin_files() if files is None else files:
        try:
            text = run(["ldd", f], capture_output=True, text=True, timeout=20).stdout
        except (OSError, subprocess.SubprocessError):
            return []  # no ldd (not glibc Linux): let Qt speak for itself
        out += [m for m in _NOT_FOUND.findall(text) if m not in out]
    return out


def packages(sonames) -> list[str]:
    """The Debian packages that provide ``sonames`` (the shared object's name where none is known)."""
    return list(dict.fromkeys(DEBIAN_PACKAGES.get(s, s) for s in sonames))


def uses_xcb(environ=None) -> bool:
    """True when Qt will take its xcb platform: Linux with an X display and no other platform asked for."""
    env = os.environ if environ is None else environ
    if not sys.platform.startswith("linux"):
        return False
    platform = env.get("QT_QPA_PLATFORM", "")
    return (platform == "" and bool(env.get("DISPLAY")) and not env.get("WAYLAND_DISPLAY")) or platform.startswith("xcb")


def message(sonames) -> str:
    """What the launcher prints when libraries are missing: each one, and the one command that installs them."""
    pk = packages(sonames)
    return ("seasheet: the window cannot start: Qt's X11 (xcb) platform needs libraries this machine lacks: "
            + ", ".join(f"{s} (Debian package {p})" for s, p in zip(sonames, packages(sonames), strict=False))
            + ".\nInstall them with:\n  apt-get install -y " + " ".join(pk)
            + "\nor run a headless command (seasheet run --help).")
