"""Shared fixtures: the shipped catalog, tiny catalogs built per test, the real CLI."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from cua_bench.resources import default_catalog_dir
from cua_bench.tasks import load_catalog

REPO = Path(__file__).resolve().parent.parent
SHIPPED = default_catalog_dir()

# A shell that starts pytest in the background without job control (`nohup ... &`)
# makes it ignore SIGINT, and every command a test starts would inherit that and never
# see the Ctrl-C the interrupt tests send. A handler (unlike SIG_IGN) is reset to the
# default on exec, so the commands get Python's usual KeyboardInterrupt.
if signal.getsignal(signal.SIGINT) == signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)


@pytest.fixture(scope="session")
def catalog():
    return load_catalog(SHIPPED)


@pytest.fixture(scope="session")
def generated(catalog):
    from cua_bench.tasks import generate_detailed

    return generate_detailed(catalog, seed=0)


def make_catalog(root: Path, templates: dict[str, str], *, apps_yaml: str | None = None) -> Path:
    """A catalog directory with the shipped terms, lint and pools, and the given
    template files ({app_id: yaml text}); apps.yaml defaults to the shipped one."""
    root.mkdir(parents=True, exist_ok=True)
    for name in ("os_terms.yaml", "wording_lint.yaml"):
        shutil.copy(SHIPPED / name, root / name)
    shutil.copytree(SHIPPED / "pools", root / "pools")
    if apps_yaml is None:
        shutil.copy(SHIPPED / "apps.yaml", root / "apps.yaml")
    else:
        (root / "apps.yaml").write_text(textwrap.dedent(apps_yaml))
    (root / "templates").mkdir()
    for app, text in templates.items():
        (root / "templates" / f"{app}.yaml").write_text(textwrap.dedent(text))
    return root


def copy_shipped(root: Path) -> Path:
    shutil.copytree(SHIPPED, root)
    return root


def run_cli(
    *args: str, cwd: Path | None = None, env: dict[str, str] | None = None
) -> subprocess.CompletedProcess[str]:
    """Run the real ``cua-bench`` entry point in a subprocess."""
    full_env = {**os.environ, **(env or {})}
    script = Path(sys.executable).parent / "cua-bench"
    command = [str(script)] if script.exists() else [sys.executable, "-m", "cua_bench.cli"]
    return subprocess.run(
        [*command, *args],
        cwd=cwd or REPO,
        env=full_env,
        capture_output=True,
        text=True,
        timeout=300,
    )
