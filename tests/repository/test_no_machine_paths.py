"""The repository names its sources by what they are, never by where a copy lay on a machine.

Every tracked text file (Markdown, Python, shell, XML, TOML, CSV, text) is searched for
absolute paths of a development machine: the work tree root and a virtual environment in
/tmp.  A clone on any other machine has neither, so such a path is always a broken
reference.
"""

import re
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
TEXT_SUFFIXES = {".md", ".py", ".sh", ".xml", ".toml", ".txt", ".csv", ".cfg", ".ini", ".json"}
# Spelt in pieces so that this file does not match itself.
MACHINE_PATH = re.compile("(?<![\\w.])/" + "work/|/" + "tmp/venv")


def tracked_text_files() -> list[Path]:
    try:
        listed = subprocess.run(["git", "ls-files", "-z"], cwd=REPO, check=True,
                                capture_output=True).stdout.decode().split("\0")
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout: the tracked files are unknown")
    names = [REPO / name for name in listed if name]
    # .ci/run is a shell script without a suffix
    return [p for p in names if p.suffix in TEXT_SUFFIXES or p.parent.name == ".ci"]


def machine_paths(path: Path, root: Path = REPO) -> list[str]:
    """'file:line: text' for each line of `path` that holds a machine path."""
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except (FileNotFoundError, IsADirectoryError):
        return []
    return [f"{path.relative_to(root)}:{n}: {line.strip()[:120]}"
            for n, line in enumerate(text.splitlines(), 1) if MACHINE_PATH.search(line)]


def test_no_tracked_text_file_names_a_machine_path():
    files = tracked_text_files()
    assert files, "no tracked text files found"
    found = [hit for path in files for hit in machine_paths(path)]
    assert not found, "absolute paths of a development machine:\n" + "\n".join(found)


def test_the_pattern_catches_what_it_must(tmp_path):
    sample = tmp_path / "x.md"
    sample.write_text("from `/" + "work/shared/reference/a.xml`\nPython: /" + "tmp/venv/bin/python\n"
                      "fine: ./work/a, network/work/, https://host/x\n")
    assert [hit.split(":")[1] for hit in machine_paths(sample, tmp_path)] == ["1", "2"]
