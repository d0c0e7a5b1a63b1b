"""The app model: state as plain data, a view built from it, and an oracle.

An app owns one namespace of the checker state (``text_editor.*``): ``state`` is a
plain dict that checkers read and setups write, exactly as the app's catalog file
documents it. Windows are built from that state on every change (``build``); the
app's :class:`AppOracle` yields the actions that solve a task through the GUI, looking
at the live desktop before each one (BrowserGym calls this ``cheat``).

Each app is a package (``apps/mail/``): ``app.py`` (the :class:`App`: state and what
the UI does to it), ``views.py`` (widgets built from state), ``oracle.py`` (the
:class:`AppOracle`) and ``data.py`` (seeded content). The registry in
``apps/__init__`` binds each package's app to its oracle.
"""

from __future__ import annotations

import random
from collections.abc import Iterator
from typing import Any, ClassVar, Generic, TypeVar

from cua_bench.envs.sim.desktop import Desktop
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.oracle import Driver, OracleError
from cua_bench.envs.sim.widgets import Menu, MenuItem, Widget
from cua_bench.envs.sim.window import Window
from cua_bench.schema import Action, Task


class App:
    """Base class of the simulated apps."""

    app_id = "app"
    icon_color: tuple[int, int, int] = (120, 120, 130)
    icon_glyph = "A"
    launchable = True
    default_size = (760, 520)

    def __init__(self, desktop: Desktop, name: str) -> None:
        self.desktop = desktop
        self.name = name
        self.state: dict[str, Any] = self.initial_state()

    # ---------------------------------------------------------------- state

    def initial_state(self) -> dict[str, Any]:
        """The app's state before seeding and task setup."""
        return {}

    def seed(self, rng: random.Random) -> None:
        """Add seeded, task-independent content (distractor items)."""

    def sync(self) -> None:
        """Reconcile windows with state after every action (open / close documents)."""

    def advance(self, seconds: float) -> None:
        """Simulated time passes: every action takes ``STEP_S``, a wait its duration.
        Apps with clocks (stopwatch, timers) count here; the default ignores time."""

    def touch(self) -> None:
        for win in self.desktop.windows_of(self.app_id):
            win.invalidate()

    # ---------------------------------------------------------------- windows

    @property
    def theme_name(self) -> str:
        return self.desktop.theme.name

    def main_windows(self) -> list[Window]:
        return [w for w in self.desktop.windows_of(self.app_id) if not w.is_dialog]

    def place(self, size: tuple[int, int] | None = None, rng: random.Random | None = None) -> Rect:
        w, h = size or self.default_size
        area = self.desktop.work_area
        w, h = min(w, area.w - 20), min(h, area.h - 20)
        if rng is None:
            n = len(self.desktop.windows)
            x, y = area.x + 80 + 30 * (n % 5), area.y + 30 + 26 * (n % 5)
        else:
            x = area.x + rng.randrange(10, max(11, area.w - w - 10))
            y = area.y + rng.randrange(6, max(7, area.h - h - 6))
        # Keep the whole window inside the work area (above the Dock / taskbar).
        x = max(area.x, min(x, area.right - w))
        y = max(area.y, min(y, area.bottom - h))
        return Rect(x, y, w, h)

    def open_window(
        self,
        title: str,
        *,
        rng: random.Random | None = None,
        size: tuple[int, int] | None = None,
        data: dict[str, Any] | None = None,
    ) -> Window:
        win = Window(
            self.desktop,
            self,
            self.desktop.new_id(f"{self.app_id}-"),
            title,
            self.place(size, rng),
            data=data,
        )
        return self.desktop.add_window(win)

    def open_main(self, rng: random.Random | None = None) -> Window:
        """Open the app's main window (apps override for their own title and data)."""
        return self.open_window(self.name, rng=rng)

    def activate(self) -> None:
        """Dock / taskbar / launcher click: bring the app forward, opening it if needed."""
        wins = self.main_windows()
        if wins:
            self.desktop.raise_window(wins[-1])
        else:
            self.open_main()

    def request_close(self, win: Window) -> None:
        """The close button or Command/Ctrl+W on a window."""
        if win.is_dialog:
            self.dialog_cancel(win)
        else:
            self.desktop.close_window(win)

    def quit(self) -> None:
        for win in list(self.main_windows()):
            self.request_close(win)

    def dialog_cancel(self, win: Window) -> None:
        cancel = win.data.get("cancel")
        if cancel:
            cancel()
        else:
            self.desktop.close_window(win)

    def drop_on_trash(self, win: Window, payload: Any) -> None:
        """Something dragged from ``win`` onto the Dock's Trash."""

    # ---------------------------------------------------------------- view

    def build(self, win: Window) -> Widget:
        raise NotImplementedError

    def menus(self, win: Window) -> list[Menu]:
        return []

    def app_menu_items(self, win: Window) -> list[MenuItem]:
        """macOS: items of the app-name menu above Quit (Settings…, About)."""
        return []

    # ---------------------------------------------------------------- oracle

    oracle_class: ClassVar[type[AppOracle[Any]] | None] = None
    """The app's oracle, bound by the registry (``apps/__init__``) from its package."""

    @property
    def near_misses(self) -> tuple[str, ...]:
        """The mistakes this app's oracle can make on purpose (``AppOracle.near_misses``)."""
        return self.oracle_class.near_misses if self.oracle_class else ()

    def oracle(self, task: Task, d: Driver) -> Iterator[Action]:
        """Yield the actions that solve ``task`` through the GUI, ending with
        ``d.finish()``; honour ``d.mistake`` (see ``near_misses``)."""
        if self.oracle_class is None:
            raise OracleError(f"{self.app_id} has no oracle")
        return self.oracle_class(self, task, d).run()


AppT = TypeVar("AppT", bound=App)


class AppOracle(Generic[AppT]):
    """How a person solves each template of one app through its public UI.

    One generator method per template, ``solve_<template_id>(p)`` with ``p`` the task's
    slot values; :meth:`run` picks it and ends the episode with ``d.finish()``. Solvers
    read the app (``self.app``) and the live screen (``self.d``, a
    :class:`~cua_bench.envs.sim.oracle.Driver`) before every action they yield, and
    honour the near miss the Driver names (:attr:`skip_commit`, :attr:`wrong_place`).
    """

    near_misses: ClassVar[tuple[str, ...]] = ("skip_commit",)
    """Mistakes this oracle can make on purpose when ``Driver.mistake`` names one:
    'skip_commit' leaves out the final confirming step (Save, OK, Send, Done);
    'wrong_place' puts the right value in the wrong place (another field, pane, folder
    or list). A wrong value needs no support here: the near-miss policy changes a slot
    value before calling the oracle."""

    instead_of_wrong_place: ClassVar[str | None] = None
    """What an oracle does when asked for 'wrong_place' on a task that has no wrong
    place (:meth:`has_wrong_place` is False): None solves it right, 'skip_commit'
    leaves it unconfirmed instead."""

    def __init__(self, app: AppT, task: Task, d: Driver) -> None:
        self.app = app
        self.task = task
        self.d = d

    @property
    def skip_commit(self) -> bool:
        """The near miss that leaves out the final confirming step."""
        return self.d.mistake == "skip_commit"

    @property
    def wrong_place(self) -> bool:
        """The near miss that puts the right value in the wrong place."""
        return self.d.mistake == "wrong_place"

    def has_wrong_place(self) -> bool:
        """Whether this task has a plausible 'right value, wrong place' ending."""
        return True

    @classmethod
    def templates(cls) -> list[str]:
        """The template ids this oracle solves."""
        return sorted(n[len("solve_") :] for n in dir(cls) if n.startswith("solve_"))

    def run(self) -> Iterator[Action]:
        tid = self.task.template_id
        solve = getattr(self, f"solve_{tid}", None)
        if solve is None:
            raise OracleError(f"{self.app.app_id} has no oracle for template {tid!r}")
        if self.wrong_place and self.instead_of_wrong_place and not self.has_wrong_place():
            self.d.mistake = self.instead_of_wrong_place
        yield from solve(self.task.params)
        yield self.d.finish()
