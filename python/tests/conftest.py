import os
import pathlib
import shutil
import subprocess
import sys

import pytest


@pytest.fixture(scope="session")
def cache_dir(tmp_path_factory):
    """One roadmap cache for the session's plans (the JIST roadmap is built once, then read)."""
    env = os.environ.get("JIST_CACHE_DIR")
    return env if env else str(tmp_path_factory.mktemp("jist-cache"))


@pytest.fixture(scope="session")
def jist_command():
    """The `jist` command the package installed beside this interpreter."""
    path = pathlib.Path(sys.executable).parent / "jist"
    if not path.exists():
        path = shutil.which("jist")
    assert path, "the jist command of the package is not installed"
    return str(path)


@pytest.fixture
def run_cli(jist_command, cache_dir):
    def run(*args):
        return subprocess.run([jist_command, *args, "--cache-dir", cache_dir],
                              capture_output=True, text=True)
    return run
