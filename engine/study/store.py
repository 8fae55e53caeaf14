"""Partial results on disk, so a killed study resumes where it stopped.

The folder holds ``study.json`` (the spec and its fingerprint) and ``variants/NNNNNN.json``, one file
per finished variant, each written atomically (temporary file, fsync, rename: engine/report/atomic.py)
as soon as the variant is done. A kill therefore loses at most the variants still running; a file is
either whole or absent, and a leftover temporary file is ignored. On resume the saved variants are
read back (floats exactly: JSON keeps Python's round-trip repr) and only the others are computed.
Failures caused by the executor rather than the variant (a worker process that died, a cancelled
future) are not saved, so a resume tries those variants again.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

from ..errors import InputError
from ..report.atomic import atomic_write_text
from .run_one import VariantResult

_NAME = re.compile(r"^(\d{6})\.json$")


class Store:
    """The partial results of one study in ``folder`` (created if absent)."""

    def __init__(self, folder, spec):
        self.folder = Path(folder)
        self.spec = spec
        self.variants_dir = self.folder / "variants"
        self.skipped: list[str] = []
        """Files found but not usable (unreadable or of another variant count), for the study's notes."""

    def open(self) -> dict[int, VariantResult]:
        """Create the folder, check it belongs to this study, and return the variants already saved."""
        if self.folder.exists() and not self.folder.is_dir():
            raise InputError.single("out", str(self.folder), "a folder for the study's results (this is a file)")
        self.variants_dir.mkdir(parents=True, exist_ok=True)
        head = self.folder / "study.json"
        fp = self.spec.fingerprint()
        if head.exists():
            try:
                saved = json.loads(head.read_text(encoding="utf-8")).get("fingerprint")
            except (OSError, ValueError):
                saved = None
            if saved != fp:
                raise InputError.single("out", str(self.folder), "a folder of this same study to resume, or a new "
                                        "folder: it holds the partial results of another spec (study.json)")
        else:
            atomic_write_text(head, json.dumps({"fingerprint": fp, "spec": self.spec.to_dict()}, indent=2,
                                               ensure_ascii=False), "out")
        return self.load()

    def load(self) -> dict[int, VariantResult]:
        """{index: result} of every whole variant file."""
        out = {}
        n = self.spec.n_variants
        for path in sorted(self.variants_dir.iterdir()):
            m = _NAME.match(path.name)
            if not m:
                continue  # a temporary file left by a kill
            try:
                r = VariantResult.from_dict(json.loads(path.read_text(encoding="utf-8")))
            except (OSError, ValueError, KeyError, TypeError) as exc:
                self.skipped.append(f"{path.name}: {exc}")
                continue
            if r.index != int(m.group(1)) or not 0 <= r.index < n:
                self.skipped.append(f"{path.name}: holds variant {r.index}")
                continue
            out[r.index] = r
        return out

    def save(self, result: VariantResult) -> None:
        """Write one variant's file atomically."""
        atomic_write_text(self.variants_dir / f"{result.index:06d}.json", json.dumps(result.to_dict()), "out")
