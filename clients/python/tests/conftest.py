"""Starts the real cspace-server for the client tests.

CSPACE_SERVER_BIN names the binary (ctest sets it; default build/bin/cspace-server);
CSPACE_FAULT_SHIM the LD_PRELOAD library that fails writes on demand.
"""

import os
import pathlib
import subprocess
import sys
import tempfile

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT / "clients" / "python"))

SERVER = os.environ.get("CSPACE_SERVER_BIN", str(ROOT / "build" / "bin" / "cspace-server"))


class Server:
    """A cspace-server process on a free port with its own data directory."""

    def __init__(self, *flags, env=None):
        self.dir = tempfile.mkdtemp(prefix="cspace-py-")
        self.proc = subprocess.Popen(
            [SERVER, "--port", "0", "--data-dir", self.dir + "/data", "--no-demo-scene",
             "--no-access-log", *flags],
            stdout=subprocess.PIPE, text=True, env={**os.environ, **(env or {})})
        line = self.proc.stdout.readline()
        if "listening on" not in line:
            self.proc.kill()
            raise RuntimeError(f"server did not start: {line!r}")
        self.port = int(line.rsplit(":", 1)[1])
        self.url = f"http://127.0.0.1:{self.port}"

    def stop(self):
        self.proc.terminate()
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()


@pytest.fixture(scope="session")
def server():
    s = Server()
    yield s
    s.stop()


@pytest.fixture
def start_server():
    """Starts servers with extra flags; stops them after the test."""
    started = []

    def start(*flags, env=None):
        s = Server(*flags, env=env)
        started.append(s)
        return s

    yield start
    for s in started:
        s.stop()
