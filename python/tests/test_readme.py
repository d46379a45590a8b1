"""The READMEs' Python examples run as written: python/README.md and the repository's
README.md ("From Python": the example and the process-pool recipe over run())."""

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
READMES = [ROOT / "python" / "README.md", ROOT / "README.md"]


@pytest.mark.parametrize("readme", READMES, ids=lambda p: str(p.relative_to(ROOT)))
def test_readme_python_blocks_run(readme):
    blocks = re.findall(r"```python\n(.*?)```", readme.read_text(), re.S)
    assert blocks, f"no ```python block in {readme}"
    try:
        import matplotlib
        matplotlib.use("Agg")                            # plot_map without a display
    except ImportError:
        # The rest still runs: only the lines that draw are left out.
        blocks = ["\n".join(x for x in b.splitlines() if "plot_map" not in x) for b in blocks]
    for code in blocks:
        exec(compile(code, str(readme), "exec"), {"__name__": "readme"})
