"""Strict checks of the HIERARCHY section, one line at a time.

Blocks and braces (``{`` and ``}`` alone on their lines, nothing left open), keywords and their
case, joint names (pattern, spaces, duplicates), OFFSET (three numbers, ROOT at 0 0 0,
zero-length bones), CHANNELS (count, names and their case, ROOT with 6 channels positions
first, every other joint 3 rotations in the required order), an End Site on every leaf, tab
indentation, and one rotation order for all joints. The motion section needs one thing from
here: :attr:`HierarchyCheck.rotation_columns`, per motion column whether it is a rotation.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from actorsh.bvh.document import POSITION_CHANNELS, ROTATION_CHANNELS, root_channels, rotation_channels
from actorsh.bvh.issues import IssueLog, shown
from actorsh.bvh.syntax import CANONICAL_CHANNEL, NAME_PATTERN


@dataclass
class OpenBlock:
    """A ROOT/JOINT/End Site block being read by the validator."""

    kind: Literal["root", "joint", "end"]
    name: str
    line: int
    opened: bool = False
    offset_line: int = 0
    channels_line: int = 0
    children: int = 0
    end_sites: int = 0


class HierarchyCheck:
    """The lines from ``HIERARCHY`` to ``MOTION``; what is wrong goes to ``log``."""

    def __init__(self, log: IssueLog, rotation_order: str) -> None:
        self.log = log
        self.order = rotation_order
        self.started = False  # the first line was read
        self.done = False  # the MOTION line was read
        self.stack: list[OpenBlock] = []
        self.pending: OpenBlock | None = None
        self.roots = 0
        self.names: dict[str, int] = {}
        self.rotation_columns: list[bool] = []  # per motion column: is it a rotation?
        self.orders: list[tuple[int, str]] = []

    def line(self, number: int, line: str, tokens: list[str]) -> None:
        """Check one non-blank line of the hierarchy; ``tokens`` are its whitespace-separated items."""
        self.check_indent(number, line, tokens)
        self.hierarchy_line(number, tokens)

    def check_name(self, line: int, name: str) -> None:
        if " " in name:
            self.log.error(line, "name-space", f"関節名「{shown(name)}」に空白があります（three.js は最初の語だけ、Blender は _ でつなぎます）", f"joint name '{shown(name)}' contains a space (three.js keeps the first word, Blender joins with _)")
        elif not NAME_PATTERN.fullmatch(name):
            self.log.error(line, "name-invalid", f"関節名「{shown(name)}」は [A-Za-z][A-Za-z0-9_]* に合いません", f"joint name '{shown(name)}' does not match [A-Za-z][A-Za-z0-9_]*")
        if name in self.names:
            self.log.error(line, "duplicate-name", f"関節名「{shown(name)}」は {self.names[name]} 行目と重複しています", f"joint name '{shown(name)}' already used on line {self.names[name]}")
        else:
            self.names[name] = line

    def check_indent(self, number: int, line: str, tokens: list[str]) -> None:
        leading = line[: len(line) - len(line.lstrip())]
        depth = len(self.stack) - (1 if tokens[0] == "}" else 0)
        if tokens[0] in ("HIERARCHY", "MOTION"):
            depth = 0
        if " " in leading:
            self.log.warn(number, "indent-spaces", "字下げにはタブを使ってください", "indent with tabs, not spaces")
        elif len(leading) != max(depth, 0):
            self.log.warn(number, "indent-depth", f"字下げはタブ {max(depth, 0)} 個のはずです", f"expected an indent of {max(depth, 0)} tabs")

    def keyword(self, number: int, token: str, exact: str) -> bool:
        """Whether ``token`` is ``exact`` in any case; report a case mismatch."""
        if token.upper() != exact.upper():
            return False
        if token != exact:
            self.log.error(number, "keyword-case", f"キーワード「{shown(token)}」は「{exact}」と書いてください（three.js は大文字小文字を区別します）", f"keyword '{shown(token)}' must be spelled '{exact}' (three.js is case-sensitive)")
        return True

    def hierarchy_line(self, number: int, tokens: list[str]) -> None:
        first = tokens[0]
        if not self.started:
            self.started = True
            is_header = self.keyword(number, first, "HIERARCHY")
            if not is_header or len(tokens) != 1:
                self.log.error(number, "missing-hierarchy", "1 行目は HIERARCHY だけの行でなければなりません", "the first line must be just HIERARCHY")
            if is_header:
                return
        if self.pending is not None and first != "{":
            self.log.error(number, "missing-brace", f"{self.pending.line} 行目の後に「{{」だけの行が必要です", f"expected a line with only '{{' after line {self.pending.line}")
            self.open_pending()
        brace = len(tokens) > 1 and tokens[-1] == "{"
        if brace:
            self.log.error(number, "brace-same-line", "「{」は次の行に単独で書いてください（Blender も three.js も読めません）", "put '{' on its own line (Blender and three.js both fail on this)")
            tokens = tokens[:-1]
        if first == "{":
            self.brace_open(number, tokens)
        elif first == "}":
            self.brace_close(number, tokens)
        elif self.keyword(number, first, "ROOT"):
            self.root(number, tokens)
        elif self.keyword(number, first, "JOINT"):
            self.joint(number, tokens)
        elif self.keyword(number, first, "End"):
            self.end_site(number, tokens)
        elif self.keyword(number, first, "OFFSET"):
            self.offset(number, tokens)
        elif self.keyword(number, first, "CHANNELS"):
            self.channels(number, tokens)
        elif self.keyword(number, first, "MOTION"):
            self.motion(number, tokens)
        else:
            self.log.error(number, "unexpected", f"予期しない行「{shown(' '.join(tokens))}」", f"unexpected line '{shown(' '.join(tokens))}'")
        if brace and self.pending is not None:
            self.open_pending()

    def open_pending(self) -> None:
        assert self.pending is not None
        self.pending.opened = True
        self.stack.append(self.pending)
        self.pending = None

    def brace_open(self, number: int, tokens: list[str]) -> None:
        if len(tokens) > 1:
            self.log.error(number, "one-item-per-line", "「{」の行には他に何も書かないでください", "nothing else may follow '{' on its line")
        if self.pending is None:
            self.log.error(number, "unexpected", "対応する ROOT/JOINT/End Site のない「{」です", "'{' without a ROOT, JOINT or End Site before it")
            return
        self.open_pending()

    def brace_close(self, number: int, tokens: list[str]) -> None:
        if len(tokens) > 1:
            self.log.error(number, "one-item-per-line", "「}」の行には他に何も書かないでください", "nothing else may follow '}' on its line")
        if not self.stack:
            self.log.error(number, "unexpected", "対応する「{」のない「}」です", "'}' without a matching '{'")
            return
        block = self.stack.pop()
        if not block.offset_line:
            self.log.error(block.line, "missing-offset", f"{block.name} に OFFSET がありません", f"{block.name} has no OFFSET")
        if block.kind != "end" and not block.channels_line:
            self.log.error(block.line, "missing-channels", f"{block.name} に CHANNELS がありません", f"{block.name} has no CHANNELS")
        if block.kind != "end" and block.children == 0 and block.end_sites == 0:
            self.log.error(block.line, "missing-end-site", f"末端の関節 {block.name} に End Site がありません", f"leaf joint {block.name} has no End Site")

    def root(self, number: int, tokens: list[str]) -> None:
        self.roots += 1
        if self.roots > 1:
            self.log.error(number, "multiple-roots", "ROOT が 2 つ以上あります（three.js は 1 つしか読みません）", "more than one ROOT (three.js reads only one)")
        if self.stack:
            self.log.error(number, "unexpected", "ROOT が他の関節の中にあります", "ROOT inside another joint")
        self.new_block(number, tokens, "root")

    def joint(self, number: int, tokens: list[str]) -> None:
        parent = self.stack[-1] if self.stack else None
        if parent is None or parent.kind == "end":
            self.log.error(number, "unexpected", "JOINT は ROOT か JOINT の中に書いてください", "JOINT must be inside a ROOT or JOINT")
        else:
            parent.children += 1
        self.new_block(number, tokens, "joint")

    def new_block(self, number: int, tokens: list[str], kind: Literal["root", "joint"]) -> None:
        name = " ".join(tokens[1:])
        if not name:
            self.log.error(number, "name-missing", "関節名がありません", "joint name missing")
        else:
            self.check_name(number, name)
        self.pending = OpenBlock(kind, name or "?", number)

    def end_site(self, number: int, tokens: list[str]) -> None:
        if len(tokens) != 2 or tokens[1].upper() != "SITE":
            self.log.error(number, "unexpected", "「End Site」と書いてください", "expected 'End Site'")
        elif tokens[1] != "Site":
            self.keyword(number, tokens[1], "Site")
        parent = self.stack[-1] if self.stack else None
        if parent is None or parent.kind == "end":
            self.log.error(number, "unexpected", "End Site は関節の中に書いてください", "End Site must be inside a joint")
        else:
            parent.end_sites += 1
            if parent.end_sites > 1:
                self.log.error(number, "multiple-end-sites", f"{parent.name} に End Site が 2 つ以上あります", f"{parent.name} has more than one End Site")
        self.pending = OpenBlock("end", f"{parent.name if parent else '?'}/End Site", number)

    def current(self, number: int, keyword: str) -> OpenBlock | None:
        if not self.stack:
            self.log.error(number, "unexpected", f"{keyword} が関節の外にあります", f"{keyword} outside any joint")
            return None
        return self.stack[-1]

    def offset(self, number: int, tokens: list[str]) -> None:
        block = self.current(number, "OFFSET")
        if block is None:
            return
        if block.offset_line:
            self.log.error(number, "duplicate-offset", f"{block.name} に OFFSET が 2 つあります", f"{block.name} has two OFFSETs")
        elif block.channels_line or block.children or block.end_sites:
            self.log.error(number, "item-order", "OFFSET は「{」の直後に書いてください", "OFFSET must come right after '{'")
        block.offset_line = number
        if len(tokens) != 4:
            self.log.error(number, "offset-count", f"OFFSET には数が 3 つ必要です（{len(tokens) - 1} 個）", f"OFFSET needs 3 numbers, found {len(tokens) - 1}")
            return
        values = [self.log.number(number, token) for token in tokens[1:]]
        if any(value is None for value in values):
            return
        if block.kind == "root" and any(values):
            self.log.error(number, "root-offset", "ROOT の OFFSET は 0 0 0 にしてください（three.js は OFFSET を位置チャンネルに足します）", "ROOT OFFSET must be 0 0 0 (three.js adds it to the position channels)")
        elif block.kind != "root" and not any(values):
            self.log.warn(number, "zero-length-bone", f"{block.name} の OFFSET が 0 です（長さ 0 の骨）", f"{block.name} has a zero OFFSET (zero-length bone)")

    def channels(self, number: int, tokens: list[str]) -> None:
        block = self.current(number, "CHANNELS")
        if block is None:
            return
        if block.kind == "end":
            self.log.error(number, "end-site-channels", "End Site に CHANNELS は書けません", "End Site cannot have CHANNELS")
            return
        if block.channels_line:
            self.log.error(number, "duplicate-channels", f"{block.name} に CHANNELS が 2 つあります", f"{block.name} has two CHANNELS lines")
            return
        if not block.offset_line or block.children or block.end_sites:
            self.log.error(number, "item-order", "CHANNELS は OFFSET の直後に書いてください", "CHANNELS must come right after OFFSET")
        block.channels_line = number
        names = tokens[2:]
        if len(tokens) < 2 or not tokens[1].isdigit() or int(tokens[1]) != len(names):
            self.log.error(number, "channel-count", f"CHANNELS の数が名前の数（{len(names)}）と合いません", f"the CHANNELS count does not match the {len(names)} names listed")
        canonical = []
        for name in names:
            exact = CANONICAL_CHANNEL.get(name.lower())
            if exact is None:
                self.log.error(number, "channel-name", f"チャンネル名「{shown(name)}」は不正です", f"invalid channel name '{shown(name)}'")
                exact = name
            elif exact != name:
                self.log.error(number, "channel-case", f"チャンネル名「{shown(name)}」は「{exact}」と書いてください（three.js は値を捨て、以降の列がずれます）", f"channel '{shown(name)}' must be spelled '{exact}' (three.js drops it and misreads every later column)")
            if exact in canonical:
                self.log.error(number, "channel-duplicate", f"チャンネル {exact} が重複しています", f"channel {exact} listed twice")
            canonical.append(exact)
        self.rotation_columns += [name in ROTATION_CHANNELS for name in canonical]
        rotations = "".join(name[0] for name in canonical if name in ROTATION_CHANNELS)
        expected = " ".join(rotation_channels(self.order))
        if block.kind == "root":
            if tuple(canonical) != root_channels(self.order) and (len(canonical) != 6 or tuple(canonical[:3]) != POSITION_CHANNELS):
                self.log.error(number, "root-channels", "ROOT は 6 チャンネル（Xposition Yposition Zposition の後に回転 3 つ）にしてください", "ROOT must have 6 channels: Xposition Yposition Zposition, then 3 rotations")
        else:
            if any(name in POSITION_CHANNELS for name in canonical):
                self.log.error(number, "joint-position-channels", "ROOT 以外の関節に位置チャンネルがあります（three.js では骨の長さが 2 倍になります）", "position channels on a non-root joint (three.js doubles the bone length)")
            if len(rotations) != 3 or len(canonical) != 3:
                self.log.error(number, "joint-channels", f"ROOT 以外の関節は回転 3 チャンネル（{expected}）にしてください", f"non-root joints must have exactly 3 rotation channels ({expected})")
        if len(rotations) == 3:
            self.orders.append((number, rotations))
            if rotations != self.order:
                self.log.error(number, "rotation-order", f"回転の順序は {expected} にしてください（{rotations} になっています）", f"rotation order must be {expected} (found {rotations})")

    def motion(self, number: int, tokens: list[str]) -> None:
        if len(tokens) != 1:
            self.log.error(number, "one-item-per-line", "MOTION の行には他に何も書かないでください", "nothing else may follow MOTION on its line")
        if self.pending is not None or self.stack:
            self.log.error(number, "unclosed", "MOTION の前に閉じていない「{」があります", "unclosed '{' before MOTION")
            self.stack.clear()
            self.pending = None
        if self.roots == 0:
            self.log.error(number, "missing-root", "ROOT がありません", "no ROOT in the HIERARCHY")
        self.done = True

    def finish(self, last_line: int) -> None:
        """The text ended before MOTION: report what is still open and the missing section."""
        if self.pending is not None or self.stack:
            self.log.error(last_line, "unclosed", "閉じていない「{」があります", "unclosed '{'")
        self.log.error(last_line, "missing-motion", "MOTION がありません", "no MOTION section")

    def check_orders(self) -> None:
        """One warning, at the first joint that differs, when the joints use several rotation orders."""
        distinct = {order for _, order in self.orders}
        if len(distinct) > 1:
            first = self.orders[0][1]
            line = next(number for number, order in self.orders if order != first)
            self.log.warn(line, "mixed-rotation-order", f"回転の順序が関節ごとに違います（{', '.join(sorted(distinct))}）", f"rotation orders differ between joints ({', '.join(sorted(distinct))})")
