"""The CLI as the reference: the Python module must give the numbers `plate-impact run` gives.

The binary is built once per session with `cargo build --release` of the main crate (a no-op
when `.ci/run` has built it already); set PLATE_IMPACT_CLI to use another binary.
"""

import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _build_cli():
    given = os.environ.get("PLATE_IMPACT_CLI")
    if given:
        return given
    out = subprocess.run(
        ["cargo", "build", "--release", "--quiet", "--bin", "plate-impact",
         "--message-format=json", "--manifest-path", str(ROOT / "Cargo.toml")],
        check=True, capture_output=True, text=True,
    ).stdout
    for line in out.splitlines():
        msg = json.loads(line)
        if msg.get("reason") == "compiler-artifact" and msg.get("executable"):
            return msg["executable"]
    raise RuntimeError("cargo build printed no executable for plate-impact")


class Cli:
    """Runs `plate-impact run FLAGS --json F --csv G` in a temporary directory."""

    def __init__(self, exe, tmp):
        self.exe = exe
        self.tmp = tmp
        self.n = 0

    def run(self, *flags):
        """(json text, csv text) of `run` with these flags; fails the test on a non-zero exit."""
        self.n += 1
        j, c = self.tmp / f"run{self.n}.json", self.tmp / f"run{self.n}.csv"
        p = subprocess.run([self.exe, "run", *flags, "--json", str(j), "--csv", str(c)],
                           capture_output=True, text=True)
        assert p.returncode == 0, p.stderr
        return j.read_text(), c.read_text()

    def sweep(self, spec, *flags):
        """The directory `sweep SPEC FLAGS --out-dir D --quiet` wrote into (a fresh one)."""
        self.n += 1
        out = self.tmp / f"sweep{self.n}"
        p = subprocess.run([self.exe, "sweep", str(spec), *flags, "--out-dir", str(out), "--quiet"],
                           capture_output=True, text=True)
        assert p.returncode == 0, p.stderr
        return out

    def sweep_error(self, spec):
        """The message of `sweep` of a bad spec, which must exit 2."""
        p = subprocess.run([self.exe, "sweep", str(spec), "--out-dir", str(self.tmp / "bad")],
                           capture_output=True, text=True)
        assert p.returncode == 2, (p.returncode, p.stdout, p.stderr)
        return p.stderr.strip()

    def error(self, *flags):
        """The message of `run` with bad flags, which must exit 2: "error: --flag = v: ..."."""
        p = subprocess.run([self.exe, "run", *flags], capture_output=True, text=True)
        assert p.returncode == 2, (p.returncode, p.stdout, p.stderr)
        return p.stderr.strip()


@pytest.fixture(scope="session")
def cli(tmp_path_factory):
    return Cli(_build_cli(), tmp_path_factory.mktemp("cli"))


@pytest.fixture(scope="session")
def paper_cli(cli):
    """The CLI's run JSON of the paper's case (all defaults), as text."""
    return cli.run()[0]


@pytest.fixture(scope="session")
def paper():
    import plate_impact

    return plate_impact.run()
