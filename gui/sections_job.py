"""The Sections tab's job: every live section's 2D coefficients at one encounter frequency, off the GUI thread.
"""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import QTimer

from . import bridge, curves
from .worker import RunController


class SectionsJob:
    """Mixin of the window: the Sections tab's job (2D coefficients along the length at one frequency),
    run in its own worker (:class:`gui.worker.RunController`) and restarted when its inputs change."""

    def _init_sections(self):
        self._sec_run = RunController(self)
        self._sec_key = None       # (hull id, ω, n_panels) of the sections shown
        self._sec_pending = False
        self._sections_timer = QTimer(self)
        self._sections_timer.setSingleShot(True)
        self._sections_timer.setInterval(150)
        self._sections_timer.timeout.connect(self.update_sections)

    def _connect_sections(self):
        self._sec_run.finished.connect(self._on_sections_done)
        self._sec_run.failed.connect(lambda m: self.sections_tab.info.setText(f"sections failed: {m}"))
        self._sec_run.stopped.connect(self._on_sections_stopped)
        self.sections_tab.wavelength.currentIndexChanged.connect(lambda _i: self._schedule_sections())
        self.speed.currentIndexChanged.connect(lambda _i: self._schedule_sections())
        self.heading.currentIndexChanged.connect(lambda _i: self._schedule_sections())

    def _schedule_sections(self):
        if self.plot_tabs.currentWidget() is self.sections_tab:
            self._sections_timer.start()

    def sections_request(self):
        """(key, hull, ω, n_panels) for the Sections tab, or None with the reason shown."""
        if self.hull is None:
            self.sections_tab.info.setText("no hull geometry")
            return None
        record, _problems = self.inputs()
        if record is None:
            self.sections_tab.info.setText("sections wait for valid inputs (red cells)")
            return None
        fn, beta = self.selected()
        part = record.particulars
        ctx = curves.Context(L=part.L, B=part.B, rho=record.rho, g=bridge.constants.G, froude=fn, heading_deg=beta)
        lam = self.sections_tab.lam()
        omega = float(curves.omegas(ctx, [lam])[1][0])
        n = record.options.n_panels
        if not (omega > 1e-6):
            self.sections_tab.set_data(None, None, None, f"λ/L {lam:g}: encounter frequency ω = 0 at Fn {fn:g}, β {beta:g}°")
            return None
        return (id(self.hull), round(omega, 12), n, record.rho), self.hull, omega, n, record.rho

    def update_sections(self):
        req = self.sections_request()
        if req is None:
            return
        key, hull, omega, n, rho = req
        if key == self._sec_key:
            return
        if self._sec_run.running():
            self._sec_pending = True
            self._sec_run.cancel()
            return
        if not bridge.available("solve_section"):
            self.sections_tab.info.setText("the 2D section solver is not available in this installation")
            return
        self._sec_key = key
        self.sections_tab.info.setText(f"computing the sections at ω = {omega:.4g} rad/s …")
        self._sec_run.start([lambda: self._sections_job(hull, omega, n, rho)])

    @staticmethod
    def _sections_job(hull, omega, n, rho):
        """Worker thread: every live section's 2D coefficients at ω (engine.solve_section)."""
        ps = hull.panels(n)
        live = [i for i in range(ps.n_sections) if not ps.degenerate[i]]
        A = np.full((len(live), 3, 3), np.nan)
        B = np.full((len(live), 3, 3), np.nan)
        for k, i in enumerate(live):
            A[k], B[k] = bridge.section_coefficients(ps.y[i], ps.z[i], omega, rho=rho)
            if k % 8 == 7:
                yield bridge.Progress(k + 1, len(live), "2D sections")
        return np.asarray(ps.x)[live], A, B, omega

    def _on_sections_done(self, results):
        x, A, B, omega = results[0]
        self.sections_tab.set_data(x, A, B, f"ω = {omega:.4g} rad/s (encounter), {len(x)} sections, "
                                            f"coefficients per unit length about each section's O")

    def _on_sections_stopped(self):
        if self._sec_pending:
            self._sec_pending = False
            self._sec_key = None
            self.update_sections()
