"""Calculator / Calculator / GNOME Calculator: ``app`` (state, what keys, menus and
dialogs do), ``views`` (the window, menus and dialog forms), ``widgets`` (keys, the
keypad, chips), ``oracle`` (every template of ``tasks/templates/calculator.yaml``),
``data`` (keypads, labels, sizes, seeded history); the arithmetic is ``arithmetic`` with
the two engines ``keypress`` (macOS, Windows) and ``equation`` (GNOME)."""

from cua_bench.envs.sim.apps.calculator.app import CalculatorApp
from cua_bench.envs.sim.apps.calculator.oracle import CalculatorOracle

__all__ = ["CalculatorApp", "CalculatorOracle"]
