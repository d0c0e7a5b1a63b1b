"""TextEdit / Notepad / GNOME Text Editor: ``app`` (documents, preferences, what the menus
do), ``views`` (the document window, menus and dialog forms), ``oracle`` (every template
of ``tasks/templates/text_editor.yaml``), ``data`` (fonts, wording, seeded files)."""

from cua_bench.envs.sim.apps.text_editor.app import TextEditorApp
from cua_bench.envs.sim.apps.text_editor.oracle import TextEditorOracle

__all__ = ["TextEditorApp", "TextEditorOracle"]
