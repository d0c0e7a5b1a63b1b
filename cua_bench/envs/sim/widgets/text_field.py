"""Text entry: one line or many, with caret, selection, clipboard and undo."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from PIL import Image, ImageDraw

from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.text import caret_x, draw_text, fit_text, index_at, line_height, text_width
from cua_bench.envs.sim.widgets.base import Callback, Host, Widget, rounded_rect


class TextField(Widget):
    """Single- or multi-line text entry: caret, selection, clipboard, undo.

    The text itself is the app's (``value`` in, ``on_change`` out); caret, selection
    anchor, scroll and the undo history are kept in the window's ``ui`` store.
    """

    focusable = True

    def __init__(
        self,
        id: str,
        rect: Rect,
        value: str,
        on_change: Callable[[str], None],
        *,
        on_submit: Callback | None = None,
        placeholder: str = "",
        multiline: bool = False,
        wrap: bool = False,
        size: int | None = None,
        font_family: str | None = None,
        **kw: Any,
    ):
        super().__init__(id, rect, **kw)
        self.value, self.on_change, self.on_submit = value, on_change, on_submit
        self.placeholder, self.multiline, self.wrap = placeholder, multiline, wrap
        self.size = size
        self.font_family = font_family

    # -- ui state
    def _st(self, win: Host) -> dict[str, Any]:
        st = win.ui.setdefault(self.id, {})
        st.setdefault("caret", len(self.value))
        st.setdefault("anchor", None)
        st.setdefault("undo", [])
        st.setdefault("redo", [])
        st["caret"] = min(st["caret"], len(self.value))
        if st["anchor"] is not None:
            st["anchor"] = min(st["anchor"], len(self.value))
        return st

    def selection(self, win: Host) -> tuple[int, int] | None:
        st = self._st(win)
        if st["anchor"] is None or st["anchor"] == st["caret"]:
            return None
        return min(st["anchor"], st["caret"]), max(st["anchor"], st["caret"])

    def _set(self, win: Host, text: str, caret: int, *, record: bool = True) -> None:
        st = self._st(win)
        if record and text != self.value:
            st["undo"].append((self.value, st["caret"]))
            st["redo"].clear()
        st["caret"], st["anchor"] = caret, None
        if text != self.value:
            self.value = text
            self.on_change(text)

    def _replace_selection(self, win: Host, insert: str) -> None:
        st = self._st(win)
        sel = self.selection(win)
        a, b = sel if sel else (st["caret"], st["caret"])
        self._set(win, self.value[:a] + insert + self.value[b:], a + len(insert))

    # -- layout of lines (wrapping)
    def _size(self, win: Host) -> int:
        return self.size or win.theme.font_size

    def lines(self, win: Host) -> list[tuple[int, str]]:
        """(start index, text) of each displayed line."""
        size = self._size(win)
        out: list[tuple[int, str]] = []
        start = 0
        for para in self.value.split("\n") if self.multiline else [self.value]:
            if self.wrap and self.multiline:
                width = self.rect.w - 16
                pos = 0
                while True:
                    rest = para[pos:]
                    if text_width(rest, size) <= width or not rest:
                        out.append((start + pos, rest))
                        break
                    cut = len(rest)
                    while cut > 1 and text_width(rest[:cut], size) > width:
                        cut -= 1
                    space = rest.rfind(" ", 0, cut)
                    cut = space + 1 if space > 0 else cut
                    out.append((start + pos, rest[:cut]))
                    pos += cut
            else:
                out.append((start, para))
            start += len(para) + 1
        return out

    def _line_of(self, win: Host, index: int) -> int:
        lines = self.lines(win)
        for i in range(len(lines) - 1, -1, -1):
            if lines[i][0] <= index:
                return i
        return 0

    def _scroll(self, win: Host) -> int:
        return int(self._st(win).get("scroll", 0))

    def _visible_lines(self, win: Host) -> int:
        return max(1, (self.rect.h - 8) // line_height(self._size(win)))

    def _keep_caret_visible(self, win: Host) -> None:
        st = self._st(win)
        line = self._line_of(win, st["caret"])
        top = self._scroll(win)
        if line < top:
            st["scroll"] = line
        elif line >= top + self._visible_lines(win):
            st["scroll"] = line - self._visible_lines(win) + 1

    def index_at(self, x: float, y: float, win: Host) -> int:
        size = self._size(win)
        lines = self.lines(win)
        row = (
            self._scroll(win) + int((y - self.rect.y - 4) // line_height(size))
            if self.multiline
            else 0
        )
        row = min(max(0, row), len(lines) - 1)
        start, text = lines[row]
        return start + index_at(text, int(x - self.rect.x - 8), size)

    # -- drawing
    def draw_self(self, img: Image.Image, win: Host) -> None:
        t = win.theme
        d = ImageDraw.Draw(img)
        focused = win.focus_id == self.id and win.desktop.focused_window is win
        border = t.color("accent") if focused else t.color("field_border")
        if self.multiline:
            d.rectangle(self.rect.box(), fill=t.color("field"))
        else:
            rounded_rect(d, self.rect, t.color("field"), border, radius=5)
        size = self._size(win)
        lh = line_height(size)
        st = self._st(win)
        if not self.value and self.placeholder:
            draw_text(
                img,
                (self.rect.x + 8, self.rect.y + (4 if self.multiline else (self.rect.h - lh) // 2)),
                self.placeholder,
                t.color("muted"),
                size,
            )
        sel = self.selection(win)
        top = self._scroll(win)
        lines = self.lines(win)
        for row, (start, text) in enumerate(lines[top : top + self._visible_lines(win)]):
            y = self.rect.y + (4 + row * lh if self.multiline else (self.rect.h - lh) // 2)
            if sel:
                a, b = max(sel[0], start), min(sel[1], start + len(text))
                if a < b:
                    x0 = self.rect.x + 8 + caret_x(text, a - start, size)
                    x1 = self.rect.x + 8 + caret_x(text, b - start, size)
                    d.rectangle((x0, y, x1, y + lh - 1), fill=t.color("selection"))
            shown = text if self.multiline else fit_text(text, self.rect.w - 16, size)
            draw_text(img, (self.rect.x + 8, y), shown, t.color("text"), size)
            if (
                focused
                and start <= st["caret"] <= start + len(text)
                and self._line_of(win, st["caret"]) == top + row
            ):
                cx = self.rect.x + 8 + caret_x(text, st["caret"] - start, size)
                d.line((cx, y + 1, cx, y + lh - 2), fill=t.color("text"), width=1)

    # -- events
    def on_click(self, x: float, y: float, win: Host) -> bool:
        st = self._st(win)
        st["caret"], st["anchor"] = self.index_at(x, y, win), None
        return True

    def on_double_click(self, x: float, y: float, win: Host) -> bool:
        i = self.index_at(x, y, win)
        a = i
        while a > 0 and not self.value[a - 1].isspace():
            a -= 1
        b = i
        while b < len(self.value) and not self.value[b].isspace():
            b += 1
        st = self._st(win)
        st["anchor"], st["caret"] = a, b
        return True

    def on_triple_click(self, x: float, y: float, win: Host) -> bool:
        st = self._st(win)
        st["anchor"], st["caret"] = 0, len(self.value)
        return True

    def on_drag_select(self, x0: float, y0: float, x1: float, y1: float, win: Host) -> bool:
        st = self._st(win)
        st["anchor"], st["caret"] = self.index_at(x0, y0, win), self.index_at(x1, y1, win)
        return True

    def drag_payload(self, x: float, y: float, win: Host) -> Any:
        return ("text-select", self.id)

    def on_type(self, text: str, win: Host) -> bool:
        if not self.enabled:
            return False
        for i, part in enumerate(text.split("\n")):
            if i:
                if self.multiline:
                    self._replace_selection(win, "\n")
                elif self.on_submit:
                    self.on_submit()
                    return True
            if part:
                self._replace_selection(win, part)
        self._keep_caret_visible(win)
        return True

    def on_scroll(self, direction: str, amount: int, win: Host) -> bool:
        if not self.multiline:
            return False
        st = self._st(win)
        limit = max(0, len(self.lines(win)) - self._visible_lines(win))
        delta = amount if direction == "down" else -amount if direction == "up" else 0
        st["scroll"] = min(limit, max(0, self._scroll(win) + delta))
        return True

    def on_key(self, key: str, mods: frozenset[str], win: Host) -> bool:
        st = self._st(win)
        mod = "mod" in mods
        shift = "shift" in mods
        caret = st["caret"]
        if mod and key == "a":
            st["anchor"], st["caret"] = 0, len(self.value)
            return True
        if mod and key in ("c", "x"):
            sel = self.selection(win)
            if sel:
                win.desktop.clipboard = self.value[sel[0] : sel[1]]
                if key == "x":
                    self._replace_selection(win, "")
            return True
        if mod and key == "v":
            return self.on_type(win.desktop.clipboard or "", win)
        if mod and key == "z" and not shift:
            if st["undo"]:
                text, c = st["undo"].pop()
                st["redo"].append((self.value, caret))
                self._set(win, text, c, record=False)
            return True
        if (mod and key == "z" and shift) or (mod and key == "y"):
            if st["redo"]:
                text, c = st["redo"].pop()
                st["undo"].append((self.value, caret))
                self._set(win, text, c, record=False)
            return True
        doc_jump = (key in ("home", "end") and (mod or "ctrl" in mods)) or (
            key in ("up", "down") and mod
        )
        if doc_jump and self.multiline:  # Ctrl+Home/End, Command-Up/Down: start or end of text
            new = 0 if key in ("home", "up") else len(self.value)
            if shift:
                if st["anchor"] is None:
                    st["anchor"] = caret
                st["caret"] = new
            else:
                st["caret"], st["anchor"] = new, None
            self._keep_caret_visible(win)
            return True
        moves = {"left": caret - 1, "right": caret + 1, "home": 0, "end": len(self.value)}
        if self.multiline and key in ("home", "end"):
            line = self.lines(win)[self._line_of(win, caret)]
            moves[key] = line[0] if key == "home" else line[0] + len(line[1])
        if self.multiline and key in ("up", "down"):
            lines = self.lines(win)
            row = self._line_of(win, caret)
            target = row - 1 if key == "up" else row + 1
            if 0 <= target < len(lines):
                col = caret - lines[row][0]
                moves[key] = lines[target][0] + min(col, len(lines[target][1]))
            else:
                moves[key] = 0 if key == "up" else len(self.value)
        if key in moves and not mod:
            sel = self.selection(win)
            new = min(len(self.value), max(0, moves[key]))
            if shift:
                if st["anchor"] is None:
                    st["anchor"] = caret
                st["caret"] = new
            else:
                if sel and key in ("left", "right"):
                    new = sel[0] if key == "left" else sel[1]
                st["caret"], st["anchor"] = new, None
            self._keep_caret_visible(win)
            return True
        if key in ("backspace", "delete"):
            sel = self.selection(win)
            if sel:
                self._replace_selection(win, "")
            elif key == "backspace" and caret > 0:
                self._set(win, self.value[: caret - 1] + self.value[caret:], caret - 1)
            elif key == "delete" and caret < len(self.value):
                self._set(win, self.value[:caret] + self.value[caret + 1 :], caret)
            return True
        if key == "enter" and not mods:
            if self.multiline:
                return self.on_type("\n", win)
            if self.on_submit:
                self.on_submit()
            return True
        if key == "space" and not mod:
            return self.on_type(" ", win)
        if key == "tab" and self.multiline and not mods:
            return self.on_type("\t", win)
        return False
