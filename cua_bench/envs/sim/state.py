"""What checkers read and setups write on the simulated desktop.

``SimState`` implements :class:`cua_bench.checkers.CheckState` over the desktop: files
(and the members of the archives among them) from its file system, dotted paths from the apps' state dicts (``notes.notes``) and the
system state (``system.clipboard``).
"""

from __future__ import annotations

import copy
from typing import Any

from cua_bench.envs.sim.desktop import Desktop
from cua_bench.envs.sim.fs import archive_members


class SimState:
    def __init__(self, desktop: Desktop) -> None:
        self.desktop = desktop

    def _root(self, namespace: str) -> dict[str, Any]:
        if namespace == "system":
            return self.desktop.system
        app = self.desktop.apps.get(namespace)
        if app is None:
            raise KeyError(namespace)
        return app.state

    def file_text(self, path: str) -> str | None:
        return self.desktop.fs.read(path)

    def file_exists(self, path: str) -> bool:
        return self.desktop.fs.exists(path)

    def archive_entries(self, path: str) -> list[str] | None:
        return archive_members(self.desktop.fs.read(path))

    def get(self, path: str) -> Any:
        namespace, *parts = path.split(".")
        node: Any = self._root(namespace)
        for part in parts:
            if isinstance(node, dict) and part in node:
                node = node[part]
            elif isinstance(node, list) and part.isdigit() and int(part) < len(node):
                node = node[int(part)]
            else:
                raise KeyError(path)
        return node

    def apply_setup(self, ops: list[dict[str, Any]]) -> None:
        """Create the files and state a task presupposes."""
        fs = self.desktop.fs
        for op in ops:
            kind = op["op"]
            if kind == "file":
                fs.write(op["path"], op.get("content", ""))
            elif kind == "folder":
                fs.mkdir(op["path"])
            else:
                namespace, *parents = (op["path"] if kind == "state" else op["collection"]).split(
                    "."
                )
                leaf = parents.pop()
                node = self._root(namespace)
                for part in parents:
                    node = node.setdefault(part, {})
                # Copies: apps change their state in place, the task's setup must not change.
                if kind == "state":
                    node[leaf] = copy.deepcopy(op["value"])
                else:
                    node.setdefault(leaf, []).append(copy.deepcopy(op["value"]))
        for app in self.desktop.apps.values():
            app.sync()
            app.touch()
