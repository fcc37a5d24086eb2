# Shared by the command-line tests: the binary under test, the source tree,
# the fixtures, and a runner that returns what the command printed.
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[3]
FIXTURES = pathlib.Path(__file__).resolve().parent / "fixtures"
FLAT_WALL = "scenes/flat_wall.json"
FLAT_SURFACE = "scenes/paper/flat_surface.json"


class Result:
    def __init__(self, completed):
        self.rc = completed.returncode
        self.out = completed.stdout
        self.err = completed.stderr

    def lines(self):
        return self.err.strip().split("\n") if self.err.strip() else []


def cli_path():
    """The binary under test: $HAPTIC_CLI (relative to where pytest started) or the source tree's build."""
    return os.path.abspath(os.environ.get("HAPTIC_CLI", str(SOURCE_DIR / "build" / "bin" / "haptic")))


@pytest.fixture(scope="session")
def haptic():
    """haptic(ARGS...) -> Result, run from the source tree with the build's plugins."""
    binary = cli_path()
    if not os.path.exists(binary):
        pytest.fail(f"the haptic CLI is not at {binary} (set HAPTIC_CLI)")
    env = dict(os.environ, HAPTIC_PLUGIN_PATH="")

    def run(*args, timeout=240):
        return Result(subprocess.run([binary, *map(str, args)], cwd=SOURCE_DIR, capture_output=True, text=True,
                                     env=env, timeout=timeout))

    return run


def build_dir():
    """The build tree of the binary under test (its bin/haptic's parent's parent)."""
    return pathlib.Path(cli_path()).parents[1]


def fixture(name):
    """A fixture scene, as the tests name it on the command line (relative to the source tree)."""
    return str((FIXTURES / name).relative_to(SOURCE_DIR))
