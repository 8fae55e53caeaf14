"""``python3 -m seasheet ...``: the ``seasheet`` command (the GUI, or a headless subcommand)."""

from seasheet.gui.launcher import main

if __name__ == "__main__":
    raise SystemExit(main())
