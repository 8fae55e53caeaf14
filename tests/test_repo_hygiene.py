"""No machine paths in the repository, and no citation of a notes file it does not hold (issue 11, item 5).

Every tracked text file (``git ls-files``, and new files not ignored) is read. It fails on

- an absolute path of a machine: a path that starts at the root with tmp, work, root, home, Users or mnt
  (not such a folder inside a relative path such as src + ``tmp/``, nor a URL), or a drive path like ``C:\\``;
- a cited document (``*.md``, ``*.rst``, ``*.org``) or notes-like file (``notes``, ``findings``,
  ``scratch``, ``todo``, ... with any text extension) that is neither a tracked file (by its path from
  the repository root or from the citing file's folder) nor one of the shared documents kept beside the
  repository (``../shared/``: the API contract, the theory notes; ``tests/conftest.py`` finds them).

A finding is cited by the test, doc or command that holds it, never by a scratch file. ``.gitignore`` is
exempt: its patterns (a leading slash included) are relative to the repository by definition.
"""

from __future__ import annotations

import posixpath
import re
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
EXEMPT = {".gitignore", ".gitattributes"}

# the documents of ../shared/ that the code and docs cite (bare, as shared/NAME or ../shared/NAME)
SHARED_DOCS = {"API.md", "THEORY.md", "EMPIRICAL.md", "STYLE.md", "GUI.md", "ROLL.md", "SEAWAY.md", "README.md",
               "data/README.md"}

_MACHINE_PATH = re.compile(
    r"(?<![\w.~/\\$-])"                                           # the start of a path, not inside one
    r"(?:/(?:tmp|work|root|home|Users|mnt)(?=[/\s\"'`),.;:\]]|$)"  # POSIX: the folder alone or a path below it
    r"|[A-Za-z]:(?:\\{1,2}|/)(?=[\w.$%~-]))",                       # Windows: a drive, one or two backslashes or /
    flags=re.M)
_CITED = re.compile(r"(?<![\w./\\-])((?:\.{1,2}/)*(?:[\w.-]+/)*[\w-][\w.-]*\.(md|rst|org|txt))(?![\w-])")
_NOTES_LIKE = re.compile(r"notes?|findings?|scratch|todo|journal|worklog|memo|log", flags=re.I)


def machine_paths(text: str) -> list[str]:
    """Absolute machine paths in ``text``, each as the line around it."""
    out = []
    for line in text.splitlines():
        if _MACHINE_PATH.search(line):
            out.append(line.strip()[:160])
    return out


def unresolved_citations(text: str, citing: str, tracked: set[str]) -> list[str]:
    """Documents and notes-like files cited in ``text`` (from the file ``citing``) that do not exist.

    ``tracked`` holds the repository's files as POSIX paths from its root.
    """
    here = posixpath.dirname(citing)
    out = []
    for m in _CITED.finditer(text):
        ref, ext = m.group(1), m.group(2)
        stem = posixpath.basename(ref).rsplit(".", 1)[0]
        if ext == "txt" and not _NOTES_LIKE.search(stem):
            continue  # a data or output file name (``t.txt``), not a citation of notes
        if _resolves(ref, here, tracked):
            continue
        out.append(ref)
    return out


def _resolves(ref: str, here: str, tracked: set[str]) -> bool:
    for base in (here, ""):
        if posixpath.normpath(posixpath.join(base, ref)) in tracked:
            return True
    shared = re.sub(r"^(?:\.\./)*shared/", "", ref)
    if shared != ref:
        return shared in SHARED_DOCS
    return ref in SHARED_DOCS


def _tracked_text_files():
    # tracked files and new ones not yet added (so a check passes before the commit that would fail)
    out = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"], cwd=REPO,
                         capture_output=True, timeout=60)
    if out.returncode != 0:
        pytest.fail(f"git ls-files failed (is this a git checkout?): {out.stderr.decode()[-500:]}")
    names = [n for n in out.stdout.decode().split("\0") if n]
    files = {}
    for name in names:
        path = REPO / name
        if not path.is_file():  # deleted in the work tree, not yet committed
            continue
        data = path.read_bytes()
        if b"\0" in data[:8192]:
            continue  # binary (images, workbooks)
        try:
            files[name] = data.decode("utf-8")
        except UnicodeDecodeError:
            continue
    return set(names), files


# ------------------------------------------------------------------------------------ the checker itself

def _p(*parts):
    """An absolute POSIX path built at run time, so this file does not hold one literally."""
    return "/" + "/".join(parts)


@pytest.mark.parametrize("text", [
    f"see {_p('tmp', 'findings')}.md 09:15",
    f"### {_p('tmp', 'b_green.txt')}",
    f"extracted into {_p('tmp')} and put first",
    f"cd {_p('work', 'main')} && make",
    f"cache in {_p('root', '.cache', 'numba')}",
    f"'{_p('home', 'user', 'seasheet')}'",
    f"`{_p('Users', 'me', 'x.csv')}`",
    f"({_p('mnt', 'data')})",
    "C:" + "\\" + "Users" + "\\" + "me",
    "path = 'C:" + "\\\\" + "data'",
    "C:" + "/" + "Program Files/x",
])
def test_checker_flags_machine_paths(text):
    assert machine_paths(text), text


@pytest.mark.parametrize("text", [
    'out = tmp_path / "r.xlsx"  # pytest\'s temporary directory',
    '>>> engine.save_project(tmp_path / "p.json", hull)',
    "tmp_path_factory.mktemp('wheel')",
    # relative folders and URL paths of the same names: joined at run time, so no line of this file
    # reads like a machine path to a plain text search either
    "a relative src" + "/" + "tmp/x or build" + "/" + "work/y",
    "https://example.org" + "/" + "home/page and http://host" + "/" + "tmp/x",
    "../shared/API.md and shared/data/README.md",
    "old=$(mktemp --suffix .py) && git show x > \"$old\"",
    "$TMPDIR/x",
    "speed in km/h, and/or, 1/root of unity",
    "ratio a:b, the key 'x:/' and http://x",
])
def test_checker_passes_legitimate_text(text):
    assert machine_paths(text) == [], text


def test_checker_resolves_citations():
    green = "green" + ".md"  # joined at run time: this file is checked too, and has no such neighbour
    tracked = {"docs/farfield.md", "README.md", f"benchmarks/{green}", "benchmarks/RESULTS.md"}
    ok = (f"docs/farfield.md, section 'Batch independence'; the topic files beside this one ({green}); "
          "../shared/API.md, shared/THEORY.md trap 5, API.md; data/README.md; written to t.txt; "
          "entry_points.txt; [link](docs/farfield.md#tests)")
    assert unresolved_citations(ok, "benchmarks/RESULTS.md", tracked) == []
    # joined at run time, so this file does not cite them itself
    missing = ["findings" + ".md", "notes" + ".md", "docs/nothere" + ".md", "my_notes" + ".txt",
               "../shared/NOTES" + ".md", "scratch" + ".org"]
    bad = f"{missing[0]} 09:15; " + "; ".join(missing[1:])
    assert unresolved_citations(bad, "tests/test_x.py", tracked) == missing
    # a bare name resolves from the citing file's folder only
    assert unresolved_citations(green, "docs/x" + ".md", tracked) == [green]


def test_shared_documents_exist_beside_the_repository(shared_dir):
    missing = [name for name in SHARED_DOCS if not (shared_dir / name).is_file()]
    assert missing == [], f"SHARED_DOCS names documents that ../shared does not hold: {missing}"


# ------------------------------------------------------------------------------------------ the repository

def test_no_machine_paths_in_tracked_files():
    _, files = _tracked_text_files()
    assert len(files) > 50  # the check reads the repository, not nothing
    found = {name: hits for name, text in files.items() if name not in EXEMPT and (hits := machine_paths(text))}
    assert found == {}, "absolute machine paths (cite a test, doc or command instead):\n" + "\n".join(
        f"{name}: {hit}" for name, hits in found.items() for hit in hits)


def test_every_cited_document_is_in_the_repository():
    tracked, files = _tracked_text_files()
    found = {name: refs for name, text in files.items()
             if name not in EXEMPT and (refs := unresolved_citations(text, name, tracked))}
    assert found == {}, "cited files that the repository does not hold:\n" + "\n".join(
        f"{name}: {', '.join(refs)}" for name, refs in found.items())
