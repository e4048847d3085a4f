"""The FMU cache: processes (and threads) that want the same FMUs at once build them once."""

from __future__ import annotations

import sys
import threading
import time
from pathlib import Path

import pytest

from cosim.fmucache import _publish


@pytest.mark.skipif(sys.platform == "win32", reason="the lock is fcntl's (POSIX)")
def test_two_builders_of_the_same_fmus_build_them_once_and_both_get_them(tmp_path):
    target, builds = tmp_path / "fmus-x", []

    def fill(staging: Path) -> None:
        builds.append(threading.get_ident())
        time.sleep(0.5)  # long enough for the other builder to arrive while this one builds
        (staging / "Plant.fmu").write_text("built")

    workers = [threading.Thread(target=_publish, args=(target, fill)) for _ in range(2)]
    for w in workers:
        w.start()
    for w in workers:
        w.join()
    assert len(builds) == 1
    assert (target / "Plant.fmu").read_text() == "built"
    assert not [p for p in tmp_path.iterdir() if p.is_dir() and p.name.startswith(".fmus-")]  # no staging left behind
