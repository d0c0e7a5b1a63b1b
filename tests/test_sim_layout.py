"""The sim's code layout holds: no import cycles anywhere in cua_bench (type-checking
imports included), one package per app whose oracle solves exactly the app's catalog
templates, and modules small enough to read."""

from __future__ import annotations

import graphlib
from pathlib import Path

import grimp
import pytest

from cua_bench.envs.sim import SUPPORTED_APPS
from cua_bench.envs.sim.apps import AppOracle

SIM = Path(__file__).resolve().parent.parent / "cua_bench" / "envs" / "sim"
MAX_LINES = 650  # "about 600"


@pytest.fixture(scope="module")
def imports():
    graph = grimp.build_graph("cua_bench", cache_dir=None)
    return {
        m: {i for i in graph.find_modules_directly_imported_by(m) if i.startswith("cua_bench")}
        for m in graph.modules
    }


def test_no_import_cycles(imports):
    try:
        tuple(graphlib.TopologicalSorter(imports).static_order())
    except graphlib.CycleError as err:
        pytest.fail("import cycle: " + " -> ".join(err.args[1]))


def test_sim_core_does_not_import_the_apps(imports):
    core = [m for m in imports if m.startswith("cua_bench.envs.sim.") and ".apps" not in m]
    below = {"env", "solve", "judgeability"}  # these run the apps; all else is below them
    for module in core:
        if module.rsplit(".", 1)[-1] in below:
            continue
        assert not any(".sim.apps" in i for i in imports[module]), module


@pytest.mark.parametrize("app_id", sorted(SUPPORTED_APPS))
def test_each_app_is_a_package_with_its_oracle(app_id, catalog):
    app = SUPPORTED_APPS[app_id]
    assert app.__module__ == f"cua_bench.envs.sim.apps.{app_id}.app"
    oracle = app.oracle_class
    assert oracle is not None and issubclass(oracle, AppOracle)
    assert oracle.__module__ == f"cua_bench.envs.sim.apps.{app_id}.oracle"
    templates = sorted(t.id for t in catalog.app(app_id).templates)
    assert oracle.templates() == templates
    assert set(oracle.near_misses) <= {"skip_commit", "wrong_place"}


def test_no_flat_helper_modules_in_apps():
    flat = sorted(
        p.name for p in (SIM / "apps").glob("*.py") if p.name not in {"__init__.py", "base.py"}
    )
    assert not flat, f"app code outside an app package: {flat}"


def test_sim_modules_are_small():
    big = {
        str(p.relative_to(SIM)): n
        for p in SIM.rglob("*.py")
        if (n := len(p.read_text().splitlines())) > MAX_LINES
    }
    assert not big, f"modules over {MAX_LINES} lines: {big}"
