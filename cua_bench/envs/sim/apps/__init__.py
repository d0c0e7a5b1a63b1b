"""App models of the simulated desktop, by app id (the catalog's row ids).

Every package here (``apps/mail/``) is one app: its ``__init__`` exports one
:class:`App` subclass and the :class:`AppOracle` subclass that solves its templates,
and this registry finds both and binds the oracle to the app: adding an app is adding
a package (CONTRIBUTING, "How to add a sim app").
"""

from __future__ import annotations

import importlib
import pkgutil
from types import ModuleType

from cua_bench.envs.sim.apps.base import App, AppOracle


def _exported(module: ModuleType, kind: type) -> list[type]:
    """Subclasses of ``kind`` the app's package (or module) defines and exports."""
    return [
        obj
        for obj in vars(module).values()
        if isinstance(obj, type)
        and issubclass(obj, kind)
        and obj is not kind
        and (obj.__module__ == module.__name__ or obj.__module__.startswith(module.__name__ + "."))
    ]


def _discover() -> dict[str, type[App]]:
    found: dict[str, type[App]] = {}
    for info in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
        if info.name.startswith("_") or info.name == "base":
            continue
        module = importlib.import_module(f"{__name__}.{info.name}")
        apps = [a for a in _exported(module, App) if "app_id" in vars(a)]
        oracles = _exported(module, AppOracle)
        if len(apps) != 1 or len(oracles) != 1:
            raise RuntimeError(
                f"sim app package {module.__name__} must export one App subclass and its "
                f"AppOracle (found apps {[a.__name__ for a in apps]}, "
                f"oracles {[o.__name__ for o in oracles]})"
            )
        app = apps[0]
        if app.app_id in found:
            raise RuntimeError(f"two sim apps claim {app.app_id!r}")
        app.oracle_class = oracles[0]
        found[app.app_id] = app
    return found


SUPPORTED_APPS: dict[str, type[App]] = _discover()

__all__ = ["SUPPORTED_APPS", "App", "AppOracle"]
