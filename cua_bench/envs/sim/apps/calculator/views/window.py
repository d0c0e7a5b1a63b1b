"""The calculator's window, built from state: the display, the keypad of the look and
mode, Windows' ☰ button, flyouts and History / Memory pane, macOS's history list, and
each programmer mode's base and bit controls."""

from __future__ import annotations

from decimal import Decimal

from cua_bench.envs.sim.apps.calculator.arithmetic import group_int, to_base
from cua_bench.envs.sim.apps.calculator.data import (
    BASE_NAMES,
    DISPLAY_BG,
    DISPLAY_FG,
    INVERSE,
    KEY_COLORS,
    LABELS,
    LAYOUTS,
    LOOK_LABELS,
    MODE_NAMES,
    WINDOWS_ANGLE,
    WINDOWS_BASES,
    WINDOWS_PROGRAMMER_LABELS,
)
from cua_bench.envs.sim.apps.calculator.views.commands import CalculatorCommands
from cua_bench.envs.sim.apps.calculator.views.menus import nav_menu
from cua_bench.envs.sim.apps.calculator.widgets import (
    BaseRow,
    Chip,
    Key,
    Keypad,
    PassiveDropdown,
    PassiveList,
    PassiveTabs,
    passive_button,
)
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.text import line_height, text_width
from cua_bench.envs.sim.widgets import Label, Panel, Row, Widget
from cua_bench.envs.sim.window import Window


def _fit_size(text: str, width: int, size: int, minimum: int = 14) -> int:
    while size > minimum and text_width(text, size) > width:
        size -= 2
    return size


def build(cmd: CalculatorCommands, win: Window) -> Widget:
    """The calculator window: display and keypad, with the look's side pane (Windows'
    History / Memory, macOS's history when shown)."""
    c = win.content()
    look = cmd.theme_name
    if win.focus_id is None:
        win.focus_id = "calc.keypad"
    children: list[Widget] = []
    body = c
    if look == "windows":
        side = Rect(c.right - 260, c.y, 260, c.h)
        children += _windows_side(cmd, win, side)
        body = Rect(c.x, c.y, c.w - 260, c.h)
    if look == "macos" and cmd.show_history:
        side = Rect(c.right - 220, c.y, 220, c.h)
        children.append(_history_list(cmd, Rect(side.x + 6, side.y + 30, side.w - 12, side.h - 40)))
        children.append(
            Label(
                "calc.history_title",
                Rect(side.x + 10, side.y + 6, 200, 22),
                "History",
                bold=True,
            )
        )
        body = Rect(c.x, c.y, c.w - 220, c.h)
    children += _main_area(cmd, win, body)
    color = {"macos": (30, 30, 32), "windows": (243, 243, 243), "linux": (246, 245, 244)}[look]
    return Keypad("calc.keypad", c, children, cmd, color=color)


def _main_area(cmd: CalculatorCommands, win: Window, r: Rect) -> list[Widget]:
    look, mode = cmd.theme_name, cmd.mode
    out: list[Widget] = []
    y = r.y
    if look == "windows":
        out.append(
            passive_button(
                "calc.nav", Rect(r.x + 8, y + 6, 36, 30), "☰", lambda: nav_menu(cmd, win)
            )
        )
        out.append(
            Label(
                "calc.mode_title",
                Rect(r.x + 52, y + 6, 200, 30),
                MODE_NAMES["windows"][mode],
                bold=True,
                size=17,
            )
        )
        y += 40
    disp_h = {"macos": 96, "windows": 110, "linux": 130}[look]
    out.append(_display(cmd, Rect(r.x + 6, y + 4, r.w - 12, disp_h)))
    y += disp_h + 8
    if mode == "programmer":
        y = _programmer_controls(cmd, win, r, y, out)
    if look == "windows":
        y = _windows_extras(cmd, win, r, y, out)
    keys = Rect(r.x + 6, y, r.w - 12, r.bottom - y - 6)
    out.append(_keypad(cmd, keys))
    return out


def _display(cmd: CalculatorCommands, r: Rect) -> Widget:
    look = cmd.theme_name
    bg, fg = DISPLAY_BG[look], DISPLAY_FG[look]
    muted = (150, 150, 156) if look == "macos" else (110, 110, 118)
    text = cmd.state.get("display", "")
    widgets: list[Widget] = []
    if look == "linux":
        history = cmd.state.get("history", [])[-3:]
        for i, item in enumerate(history):
            yy = r.y + 6 + i * 22
            widgets.append(
                Label(
                    f"calc.past.{i}",
                    Rect(r.x + 10, yy, r.w - 20, 20),
                    item["expression"],
                    color=muted,
                    size=13,
                )
            )
            widgets.append(
                Label(
                    f"calc.past_result.{i}",
                    Rect(r.x + 10, yy, r.w - 20, 20),
                    cmd.format(Decimal(repr(item["result"]))),
                    color=muted,
                    size=13,
                    align="right",
                )
            )
        status = cmd.equation.error or ""
        if status:
            widgets.append(
                Label(
                    "calc.status",
                    Rect(r.x + 10, r.bottom - 22, r.w - 20, 18),
                    status,
                    color=(192, 28, 40),
                    size=12,
                )
            )
    else:
        widgets.append(
            Label(
                "calc.expr",
                Rect(r.x + 10, r.y + 6, r.w - 20, 20),
                cmd.engine.pending(),
                color=muted,
                size=13,
                align="right",
            )
        )
    flags = []
    if cmd.mode == "scientific" and look == "macos" and cmd.unit == "radians":
        flags.append("Rad")
    if cmd.state.get("memory") and look != "linux":
        flags.append("M")
    if cmd.mode == "programmer" and cmd.base != 10 and look != "windows":
        flags.append(BASE_NAMES[cmd.base][:3].upper())
    if flags:
        widgets.append(
            Label(
                "calc.flags",
                Rect(r.x + 10, r.bottom - 26, 120, 20),
                "  ".join(flags),
                color=muted,
                size=12,
            )
        )
    size = _fit_size(text, r.w - 24, 40 if look != "linux" else 30)
    value_y = r.bottom - line_height(size) - (30 if look == "linux" else 8)
    widgets.append(
        Label(
            "calc.display",
            Rect(r.x + 10, value_y, r.w - 20, line_height(size)),
            text,
            color=fg,
            size=size,
            align="right",
        )
    )
    return Panel(
        "calc.screen",
        r,
        widgets,
        color=bg,
        border=(200, 200, 204) if look == "linux" else None,
        radius=6,
    )


def _key(cmd: CalculatorCommands, code: str, r: Rect) -> Key:
    look = cmd.theme_name
    label = LOOK_LABELS.get(look, {}).get(code, LABELS.get(code, code))
    if look == "windows" and cmd.mode == "programmer":
        label = WINDOWS_PROGRAMMER_LABELS.get(code, label)
    if code == "clear" and look == "macos":
        label = "C" if cmd.engine.entry not in (None, "0") else "AC"
    if code == "angle":
        label = (
            WINDOWS_ANGLE[cmd.unit]
            if look == "windows"
            else ("Deg" if cmd.unit == "radians" else "Rad")
        )
    if cmd.second and code in INVERSE:
        label += "⁻¹"
    is_digit = len(code) == 1 and code in "0123456789ABCDEF"
    kind = "digit" if is_digit or code in ("dot", "00", "FF") else "fn"
    if code in ("add", "sub", "mul", "div", "eq"):
        kind = "op"
    if code == "eq" and look != "macos":
        kind = "eq"
    if code == "clear" and look == "linux":
        kind = "clear"
    if code == "2nd" and cmd.second:
        kind = "on"
    colors = KEY_COLORS[look][kind]
    enabled = True
    if len(code) == 1 and code in "ABCDEF":
        enabled = cmd.base == 16
    elif len(code) == 1 and code.isdigit():
        enabled = int(code) < cmd.base
    elif code == "dot":
        enabled = cmd.base == 10 and cmd.mode != "programmer"
    elif code in ("mc", "mr") and look == "windows":
        enabled = bool(cmd.state.get("memory"))
    return Key(
        f"key.{code}",
        r,
        label,
        lambda: cmd.press(code),
        colors,
        round_=look == "macos" and cmd.mode == "basic",
        enabled=enabled,
        size=18 if cmd.mode == "basic" else 14,
    )


def _keypad(cmd: CalculatorCommands, r: Rect) -> Widget:
    rows = LAYOUTS[(cmd.theme_name, cmd.mode)]
    if cmd.theme_name == "windows":
        rows = [_windows_memory_row(cmd), *rows]
    cols = max(sum(k[1] if isinstance(k, tuple) else 1 for k in row) for row in rows)
    kw, kh = r.w // cols, r.h // len(rows)
    keys: list[Widget] = []
    for i, row in enumerate(rows):
        x = r.x
        for k in row:
            code, span = (k, 1) if isinstance(k, str) else k
            width = (
                r.w // len(row)
                if len(row) < cols and all(isinstance(q, str) for q in row)
                else kw * span
            )
            keys.append(_key(cmd, code, Rect(x, r.y + i * kh, width, kh)))
            x += width
    pad = Panel("calc.keys", r, keys)
    # The keys draw only from their own fields: reuse their pixels while these hold.
    pad.cache_key = tuple(
        (k.id, k.label, k.colors, k.round_, k.size, k.enabled, k.rect) for k in keys
    )
    return pad


def _windows_memory_row(cmd: CalculatorCommands) -> list[str]:
    return ["ms"] if cmd.mode == "programmer" else ["mc", "mr", "mplus", "mminus", "ms"]


def _windows_extras(
    cmd: CalculatorCommands, win: Window, r: Rect, y: int, out: list[Widget]
) -> int:
    if cmd.mode != "scientific":
        if cmd.mode == "programmer":
            out.append(
                PassiveDropdown(
                    "calc.bitwise",
                    Rect(r.x + 8, y, 150, 28),
                    ["AND", "OR", "NOT", "NAND", "NOR", "XOR"],
                    "Bitwise",
                    cmd.bitwise,
                )
            )
            return y + 34
        return y
    out.append(
        passive_button(
            "key.angle",
            Rect(r.x + 8, y, 70, 28),
            WINDOWS_ANGLE[cmd.unit],
            lambda: cmd.press("angle"),
        )
    )
    out.append(
        PassiveDropdown(
            "calc.trig",
            Rect(r.x + 86, y, 150, 28),
            ["sin", "cos", "tan", "sin⁻¹", "cos⁻¹", "tan⁻¹"],
            "Trigonometry",
            cmd.trig_flyout,
        )
    )
    out.append(
        PassiveDropdown(
            "calc.func",
            Rect(r.x + 244, y, 120, 28),
            ["|x|", "⌊x⌋", "⌈x⌉", "rand"],
            "Function",
            cmd.func_flyout,
        )
    )
    return y + 34


def _programmer_controls(
    cmd: CalculatorCommands, win: Window, r: Rect, y: int, out: list[Widget]
) -> int:
    look = cmd.theme_name
    if look == "windows":
        value = cmd.engine.current(cmd.base) if cmd.engine.error is None else Decimal(0)
        for i, (base, name) in enumerate(WINDOWS_BASES):
            rr = Rect(r.x + 6, y + i * 26, r.w - 12, 26)
            sel = cmd.base == base
            text = to_base(int(value), base)
            if base == 10:
                text = group_int(text)
            out.append(
                BaseRow(
                    f"base.{name.lower()}",
                    rr,
                    [
                        Label(
                            f"base.{name.lower()}.name",
                            Rect(rr.x + 12, rr.y, 50, rr.h),
                            name,
                            bold=sel,
                            color=(0, 95, 184) if sel else None,
                        ),
                        Label(
                            f"base.{name.lower()}.value",
                            Rect(rr.x + 70, rr.y, rr.w - 80, rr.h),
                            text,
                            size=12,
                        ),
                    ],
                    lambda b=base: cmd.set_base(b),
                    color=(229, 241, 251) if sel else None,
                )
            )
        return y + 4 * 26 + 6
    if look == "macos":
        for i, base in enumerate((8, 10, 16)):
            out.append(
                Chip(
                    f"base.{base}",
                    Rect(r.x + 10 + i * 50, y, 46, 24),
                    str(base),
                    cmd.base == base,
                    lambda b=base: cmd.set_base(b),
                )
            )
        value = 0 if cmd.engine.error else int(cmd.engine.current(cmd.base))
        for bit in range(32):
            row, col = divmod(31 - bit, 16)
            bx = r.x + 170 + col * 25 + (col // 4) * 6
            out.append(
                Chip(
                    f"bit.{bit}",
                    Rect(bx, y + row * 22 - 2, 22, 20),
                    "1" if value >> bit & 1 else "0",
                    False,
                    lambda b=bit: cmd.toggle_bit(b),
                    size=11,
                )
            )
        return y + 48
    out.append(Label("calc.base_label", Rect(r.x + 10, y, 60, 28), "Base"))
    out.append(
        PassiveDropdown(
            "calc.base",
            Rect(r.x + 60, y, 170, 28),
            list(BASE_NAMES.values()),
            BASE_NAMES[cmd.base],
            lambda name: cmd.set_base(next(b for b, n in BASE_NAMES.items() if n == name)),
        )
    )
    return y + 36


def _windows_side(cmd: CalculatorCommands, win: Window, side: Rect) -> list[Widget]:
    tab = win.data.get("side", "History")
    tabs = PassiveTabs(
        "calc.side",
        Rect(side.x, side.y + 6, side.w, 30),
        ["History", "Memory"],
        tab,
        lambda t: (win.data.__setitem__("side", t), cmd.touch()),
    )
    body = Rect(side.x + 6, side.y + 44, side.w - 12, side.h - 52)
    if tab == "Memory":
        memory = cmd.state.get("memory") or 0.0
        rows = [Row("m", [cmd.format(cmd.memory)])] if memory else []
        lst = PassiveList(
            "calc.memory",
            body,
            rows,
            row_height=40,
            empty_text="There's nothing saved in memory",
            on_activate=lambda k: cmd.press("mr"),
        )
    else:
        lst = _history_list(cmd, body)
    return [
        Panel("calc.side_panel", side, [tabs, lst], color=(238, 238, 238)),
    ]


def _history_list(cmd: CalculatorCommands, r: Rect) -> Widget:
    history = cmd.state.get("history", [])
    rows = [
        Row(str(i), [f"{h['expression']} = {cmd.format(Decimal(repr(h['result'])))}"])
        for i, h in reversed(list(enumerate(history)))
    ]

    def recall(key: str) -> None:
        item = history[int(key)]
        cmd.recall(Decimal(repr(item["result"])))

    return PassiveList(
        "calc.history",
        r,
        rows,
        row_height=30,
        on_select=recall,
        empty_text="There's no history yet",
    )
