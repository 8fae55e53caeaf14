"""Issue 12 item 1: the launcher names the missing X11 libraries, by Debian package, before Qt aborts.

Reference: on this project's Debian 12 machine, `ldd` of PySide6's libqxcb.so reported libxcb-icccm.so.4
and libxcb-keysyms.so.1 'not found' while Qt's own abort message blamed libxcb-cursor0 (issue 12).
"""

import subprocess
import types

from seasheet.gui import launcher, xcb_check

LDD = """\tlinux-vdso.so.1 (0x00007ffd)
\tlibxcb-icccm.so.4 => not found
\tlibxcb-cursor.so.0 => /lib/x86_64-linux-gnu/libxcb-cursor.so.0 (0x00007f)
\tlibxcb-keysyms.so.1 => not found
"""


def fake_run(text):
    return lambda *a, **k: types.SimpleNamespace(stdout=text, returncode=0)


def test_missing_libraries_are_read_from_ldd_and_named_by_package():
    missing = xcb_check.missing_libraries(["libqxcb.so", "libQt6XcbQpa.so.6"], run=fake_run(LDD))
    assert missing == ["libxcb-icccm.so.4", "libxcb-keysyms.so.1"]  # each once, over both files
    assert xcb_check.packages(missing) == ["libxcb-icccm4", "libxcb-keysyms1"]
    assert "apt-get install -y libxcb-icccm4 libxcb-keysyms1" in xcb_check.message(missing)
    assert xcb_check.packages(["libfoo.so.3"]) == ["libfoo.so.3"]  # unknown: its own name
    assert xcb_check.missing_libraries(["x"], run=fake_run("\tlibxcb.so.1 => /lib/libxcb.so.1\n")) == []


def test_no_ldd_means_no_verdict():
    def boom(*a, **k):
        raise FileNotFoundError("ldd")

    assert xcb_check.missing_libraries(["libqxcb.so"], run=boom) == []


def test_which_platform_qt_will_take(monkeypatch):
    monkeypatch.setattr(xcb_check.sys, "platform", "linux")
    assert xcb_check.uses_xcb({"DISPLAY": ":0"})
    assert xcb_check.uses_xcb({"QT_QPA_PLATFORM": "xcb"})
    assert not xcb_check.uses_xcb({"DISPLAY": ":0", "QT_QPA_PLATFORM": "offscreen"})
    assert not xcb_check.uses_xcb({"WAYLAND_DISPLAY": "wayland-0", "DISPLAY": ":0"})
    monkeypatch.setattr(xcb_check.sys, "platform", "darwin")
    assert not xcb_check.uses_xcb({"DISPLAY": ":0"})


def test_launcher_refuses_with_the_packages_before_qt(monkeypatch, capsys):
    monkeypatch.setattr(xcb_check, "uses_xcb", lambda environ=None: True)
    monkeypatch.setattr(xcb_check, "missing_libraries", lambda files=None, run=subprocess.run: [
        "libxcb-icccm.so.4", "libxcb-keysyms.so.1"])
    monkeypatch.setenv("DISPLAY", ":99")
    monkeypatch.delenv("QT_QPA_PLATFORM", raising=False)
    assert launcher.main([]) == 2
    err = capsys.readouterr().err
    assert "libxcb-icccm4" in err and "libxcb-keysyms1" in err and "apt-get install -y" in err
