"""The ``seasheet`` command: the GUI by default, headless subcommands without touching Qt."""

from __future__ import annotations

import os
import sys

HEADLESS = ("run", "hydrostatics", "examples", "study")


def _has_display() -> bool:
    if sys.platform.startswith(("win", "darwin")):
        return True
    if os.environ.get("QT_QPA_PLATFORM", "").startswith(("offscreen", "minimal", "vnc")):
        return True
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and (argv[0] in HEADLESS or argv[0] in ("-h", "--help", "--version")):
        from seasheet.gui import bridge  # the engine's command line; no Qt is imported

        return bridge.cli_main(argv)
    if argv and not argv[0].startswith("-") and not os.path.exists(argv[0]) and "." not in os.path.basename(argv[0]):
        print(f"seasheet: unknown subcommand '{argv[0]}': choose one of {', '.join(HEADLESS)}, or give a "
              "project file to open in the window (seasheet --help)", file=sys.stderr)
        return 2
    if not _has_display():
        print(
            "seasheet: no display found (DISPLAY and WAYLAND_DISPLAY are unset), so the window cannot "
            "open.\nRun a headless command instead, for example:\n"
            "  seasheet hydrostatics --example modified-wigley\n"
            "  seasheet run --example modified-wigley --xlsx report.xlsx\n"
            "or start the GUI under a virtual display: xvfb-run seasheet",
            file=sys.stderr,
        )
        return 2
    from seasheet.gui import xcb_check  # before Qt: a missing xcb library aborts the process inside Qt

    if xcb_check.uses_xcb():
        missing = xcb_check.missing_libraries()
        if missing:
            print(xcb_check.message(missing), file=sys.stderr)
            return 2
    from seasheet.gui.app import run_gui

    return run_gui(argv)


if __name__ == "__main__":
    raise SystemExit(main())
