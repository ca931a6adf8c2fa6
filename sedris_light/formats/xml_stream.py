"""Reading the XML encoding as a stream: libxml2 reads the file through a parser target, units are built as dicts
as their elements come, and each is handed to the checker when its element ends, then forgotten.

The parser is lxml's with a target (no element tree is built) fed from the file through its reading interface, the
same path and the same errors as a parse of the whole file, with the safety switches of :mod:`.xml_format` (no DTD,
no entities, no network). What a target parse does not refuse where a tree parse did (an undeclared prefix, a
text node over libxml2's 10 MB limit) and the documents a stream cannot place exactly (namespaced names, whose
prefixes the target never sees; elements nested deeper than the reader's 200 levels) are read the whole-file way
instead (:class:`WholeFile`): they are rare, and the issues must be the previous release's.

Positions are found as the whole-file reader found them, from the text: a second reader of the same file
(:class:`_Marks`, a :class:`~.text.TextStream` of its own) scans the markup only when an issue needs placing,
forwards, keeping the part of the text around the element being placed. Elements are counted in document order on
both sides (the parser's start events, the scanner's start tags), which ties an issue's object to its text. An
XPath step carries a position (``Point[2]``) only when its parent has more than one child of that name, which a
stream knows only once the parent has ended: steps above the unit are completed when the document has been read
(:meth:`XmlStream.finish_positions`).
"""
from __future__ import annotations

from typing import Any

from lxml import etree

from ..errors import ReadFailure, WholeFile
from ..issues import Issue, make_issue, pointer_tokens
from . import xml_format as whole
from .json_stream import Position, is_container
from .text import Cursor, TextStream

#: libxml2's limit for one text node (without XML_PARSE_HUGE), which a target parse does not apply.
_TEXT_LIMIT = 10_000_000
_FEED = 1 << 16


class _Feed:
    """What lxml reads the file through: the text stream's raw bytes (decoded on the way, so invalid UTF-8 is
    found; the byte-order mark left out), after the prolog bytes already read."""

    def __init__(self, text: TextStream, head: bytes):
        self.text = text
        self.head = head
        self.invalid: ReadFailure | None = None   # invalid UTF-8, kept until lxml has stopped reading

    def read(self, size: int) -> bytes:
        if self.head:
            out, self.head = self.head[:size], self.head[size:]
            return out
        if self.invalid is not None:
            return b""
        try:
            return self.text.read_raw(max(size, _FEED))
        except ReadFailure as failure:
            self.invalid = failure
            return b""


class _Frame:
    """An open element: what it is to the checker and what its children need."""
    __slots__ = ("kind", "tag", "pointer", "depth", "ordinal", "obj", "children", "names", "text", "steps", "span")

    def __init__(self, kind: str, tag: str, pointer: str, depth: int, ordinal: int, obj: Any = None,
                 steps: tuple = ()):
        self.kind = kind                  # "root", "container", "unit" (the element of a unit) or "inner"
        self.tag, self.pointer, self.depth, self.ordinal, self.obj = tag, pointer, depth, ordinal, obj
        self.children = 0                 # elements seen so far
        self.names: dict[str, int] = {}   # children of each name so far (for XPath steps)
        self.text = False                 # non-blank text in it (its own text or its children's tails)
        self.steps = steps                # XPath steps from the root to it (str or _Step)
        self.span = None


class _Step:
    """An XPath step whose position is known once its parent has ended: ``name`` or ``name[k]``."""
    __slots__ = ("names", "name", "number")

    def __init__(self, names: dict[str, int], name: str, number: int):
        self.names, self.name, self.number = names, name, number

    def __str__(self) -> str:
        return self.name if self.names.get(self.name, 0) == 1 else f"{self.name}[{self.number}]"


class _XPath:
    """An XPath to complete once the document has been read (its steps above the unit)."""
    __slots__ = ("steps", "suffix")

    def __init__(self, steps: tuple, suffix: str):
        self.steps, self.suffix = steps, suffix

    def __str__(self) -> str:
        return "/" + "/".join(str(step) for step in self.steps) + self.suffix


class _Target:
    """The parser target: builds each unit's dict, opens containers, and tells the checker (see the module)."""

    def __init__(self, stream: "XmlStream"):
        self.stream = stream
        self.handler = stream.handler
        self.stack: list[_Frame] = []
        self.ordinal = 0
        self.run = 0            # characters of the current text run (libxml2's text node)
        self.skipping = False

    def start(self, tag: str, attrib) -> None:
        self.run = 0
        ordinal = self.ordinal
        self.ordinal += 1
        if self.skipping:
            return
        if tag[0] == "{" or any(key[0] == "{" for key in attrib):
            raise WholeFile  # namespaced: the target never sees the prefix the XPath and the message name
        stack = self.stack
        if not stack:
            self._root(tag, attrib)
            return
        parent = stack[-1]
        index = parent.children
        parent.children += 1
        number = parent.names[tag] = parent.names.get(tag, 0) + 1
        step = _Step(parent.names, tag, number)
        if parent.kind in ("root", "container"):
            depth = parent.depth + 1
            pointer = f"{parent.pointer}/objects/{index}" if parent.kind == "root" else \
                f"{parent.pointer}/components/{index}"
            if depth > whole._MAX_DEPTH:
                raise WholeFile
            if is_container(tag, depth):
                members = self.stream.members(tag, attrib)
                frame = _Frame("container", tag, pointer, depth, ordinal, steps=parent.steps + (step,))
                stack.append(frame)
                self.stream.opening(frame)
                self.handler.open_container(members, pointer, depth)
                return
            obj = self.stream.members(tag, attrib)
            stack.append(_Frame("unit", tag, pointer, depth, ordinal, obj, parent.steps + (step,)))
            return
        depth = parent.depth + 1
        if depth > whole._MAX_DEPTH:
            raise WholeFile
        obj = self.stream.members(tag, attrib)
        parent_obj = parent.obj
        if "components" in parent_obj:
            parent_obj["components"].append(obj)
        else:
            parent_obj["components"] = [obj]
        stack.append(_Frame("inner", tag, f"{parent.pointer}/components/{index}", depth, ordinal, obj))

    def _root(self, tag: str, attrib) -> None:
        stream = self.stream
        frame = _Frame("root", tag, "", 0, 0, steps=(tag,))
        self.stack.append(frame)
        if tag != "Transmittal":
            line, column, xpath = stream.locate("")
            stream.deferred = ReadFailure(make_issue("root-invalid", f"the root element is <{tag}>, not "
                                                     "<Transmittal>", "", line, column,
                                                     None if xpath is None else str(xpath)))
            self.skipping = True
            return
        stream.header(attrib)

    def data(self, text: str) -> None:
        if self.skipping or not self.stack:
            return
        self.run += len(text)
        if self.run > _TEXT_LIMIT:
            raise WholeFile  # a tree parse refuses a text node this long: the whole-file reader says where
        if not text.isspace():
            self.stack[-1].text = True

    def end(self, tag: str) -> None:
        self.run = 0
        if self.skipping:
            return
        frame = self.stack.pop()
        stream = self.stream
        if frame.text:
            unit = frame if frame.kind == "unit" else next((f for f in reversed(self.stack) if f.kind == "unit"),
                                                           None) if frame.kind == "inner" else None
            stream.text_issue(frame, unit)
        if frame.kind == "unit":
            stream.unit(frame)
        elif frame.kind == "container":
            self.handler.close_container(frame.pointer)
            stream.closing(frame)

    def close(self) -> None:
        pass


class XmlStream:
    """Reads one XML transmittal into ``handler`` (the interface of :class:`~.json_stream.Handler`)."""

    def __init__(self, text: TextStream, handler, facts=None):
        self.text = text
        self.handler = handler
        self.source = text.source
        self.start = text.source.tell()
        self.deferred: ReadFailure | None = None
        self.root_text: Issue | None = None
        self.content: list[Issue] = []
        self.marks = _Marks(self.source, self.start, text.chunk_size)
        self.unit_now: _Frame | None = None
        self.open: list[_Frame] = []
        self.pending_xpaths: list[Issue] = []

    # -- reading

    def run(self) -> None:
        head = self._prolog()
        feed = _Feed(self.text, head)
        target = _Target(self)
        parser = etree.XMLParser(target=target, **whole._PARSER_OPTIONS)
        try:
            etree.parse(feed, parser)
        except WholeFile:
            raise
        except etree.XMLSyntaxError as exc:
            if feed.invalid is not None:
                raise feed.invalid from None
            self._check_rest()
            issue = whole._syntax_issue(exc)
            if "depth" in issue.message or issue.code == "limit-exceeded":
                raise WholeFile from None  # positions a target parse gives differently
            raise ReadFailure(issue) from None
        if feed.invalid is not None:
            raise feed.invalid
        if len(parser.error_log):
            raise WholeFile  # what a tree parse refuses and a target parse only logs
        if self.deferred is not None:
            raise self.deferred

    def _prolog(self) -> bytes:
        """The bytes up to the first element, checked as the whole-file reader checked the document's start:
        no DOCTYPE or entity declaration, no encoding but UTF-8 declared."""
        head = b""
        while True:
            piece = self.text.read_raw(_FEED)
            head += piece
            if not piece or whole._FIRST_ELEMENT.search(head):
                break
        try:
            whole._checked_prolog(head)
        except ReadFailure:
            self._check_rest()
            raise
        return head

    def _check_rest(self) -> None:
        while self.text.read_raw(1 << 20):   # invalid UTF-8 anywhere is the one issue of a file
            pass

    # -- what the target found

    def header(self, attrib) -> None:
        # An attribute named objects was overwritten by the objects themselves in the whole-file reader's tree.
        members = whole.root_members((key, _value(value)) for key, value in attrib.items() if key != "objects")
        self.handler.header(members)

    def members(self, tag: str, attrib) -> dict:
        """An element's object: its class, id, associations and typed fields, as the whole-file reader made it."""
        obj: dict[str, Any] = {"class": tag}
        if attrib:
            kinds = whole.field_kinds(tag)
            fields: dict[str, Any] = {}
            for key, value in attrib.items():
                value = _value(value)
                if key == "id":
                    obj["id"] = value
                elif key == "associations":
                    obj["associations"] = value.split(" ") if value else []
                else:
                    fields[key] = whole._convert(value, kinds.get(key))
            if fields:
                obj["fields"] = fields
        return obj

    def unit(self, frame: _Frame) -> None:
        self.unit_now = frame
        frame.span = (frame.ordinal, frame.steps)
        self.handler.unit(frame.obj, frame.pointer, frame.depth, frame.depth == 1, frame.span)
        self.unit_now = None

    def opening(self, frame: _Frame) -> None:
        self.open.append(frame)

    def closing(self, frame: _Frame) -> None:
        self.open.pop()

    def text_issue(self, frame: _Frame, unit: _Frame | None) -> None:
        issue = make_issue("xml-content", f"<{frame.tag}> holds text; values are attributes", frame.pointer)
        if unit is not None:   # an element of a unit still being read: the scanner reads ahead to its end
            position = self._in_unit(unit.ordinal, unit.steps, unit.pointer, frame.pointer)
        else:
            position = self.locate(frame.pointer, frame)
        issue = _placed(issue, position)
        if frame.kind == "root":
            self.root_text = issue  # the whole-file reader checked the root's text before any element
        else:
            self.content.append(issue)

    # -- issues in order

    def first_issues(self) -> list[Issue]:
        return ([self.root_text] if self.root_text is not None else []) + self.content

    def last_issues(self) -> list[Issue]:
        return []

    def finish_positions(self, issues: list[Issue]) -> list[Issue]:
        """The issues with their XPaths completed (the document has been read: every step's siblings are known)."""
        out = []
        for issue in issues:
            if isinstance(issue.xpath, _XPath):
                issue = Issue(issue.code, issue.severity, issue.message, issue.pointer, issue.line, issue.column,
                              str(issue.xpath))
            out.append(issue)
        return out

    # -- positions

    def locate(self, pointer: str, frame: _Frame | None = None) -> tuple:
        """Line, column and XPath of a pointer in the unit, container or root being read."""
        unit = self.unit_now
        if unit is not None and (pointer == unit.pointer or pointer.startswith(unit.pointer + "/")):
            return self._in_unit(unit.ordinal, unit.steps, unit.pointer, pointer)
        head = whole._OBJECT_STEPS.match(pointer).end()
        target = frame
        if target is None:
            for open_frame in self.open:
                if open_frame.pointer == pointer[:head]:
                    target = open_frame
            if pointer[:head] == "":
                target = _Frame("root", "", "", 0, 0, steps=None)
        if target is None:
            return None, None, None
        ordinal = target.ordinal
        steps = target.steps
        offset = self.marks.offset_of(ordinal)
        if offset is None:
            return None, None, None
        name = self.marks.name_at(offset)
        if steps is None:
            steps = (name,)
        xpath = _XPath(steps, "")
        if head < len(pointer):
            attribute = whole._attribute_named(pointer_tokens(pointer[head:]), top_level=ordinal == 0)
            at = self.marks.attribute(offset, attribute) if attribute is not None else None
            if at is not None:
                offset = at
                xpath = _XPath(steps, "/@" + attribute)
        line, column = self.marks.line_column(offset)
        return line, column, xpath

    def locate_later(self, unit_pointer: str, span, pointer: str) -> tuple:
        ordinal, steps = span
        return self._in_unit(ordinal, steps, unit_pointer, pointer)

    def _in_unit(self, ordinal: int, steps: tuple, unit_pointer: str, pointer: str) -> tuple:
        found = self.marks.unit_map(ordinal)
        if found is None:
            return None, None, None
        source, base = found
        rest = pointer[len(unit_pointer):]
        head = whole._OBJECT_STEPS.match(rest).end()
        element, path, complete = _walk_unit(source, rest[:head])
        offset = source.starts[element]
        suffix = path
        if complete and head < len(rest):
            attribute = whole._attribute_named(pointer_tokens(rest[head:]), top_level=False)
            at = source.attribute(element, attribute) if attribute is not None else None
            if at is not None:
                offset = at
                suffix += "/@" + attribute
        line, column = self.marks.line_column(base + offset)
        return line, column, _XPath(steps, suffix)


def _walk_unit(source, steps: str) -> tuple[int, str, bool]:
    """:func:`xml_format._walk` inside one unit's source map (its element is 0): the element, the XPath below the
    unit, and whether every step was found."""
    element = 0
    path: list[str] = []
    tokens = steps.split("/")
    for i in range(2, len(tokens), 2):
        children = source.children(element)
        index = int(tokens[i])
        if index >= len(children):
            return element, "".join("/" + p for p in path), False
        path.append(source.steps(element)[index])
        element = children[index]
    return element, "".join("/" + p for p in path), True


def _placed(issue: Issue, position: tuple) -> Issue:
    if not position or position[0] is None:
        return issue
    return Issue(issue.code, issue.severity, issue.message, issue.pointer, *position)


def _value(text: str) -> str:
    # A target is handed "&#38;" for each "&" of an attribute value (a tree holds "&"); nothing else is escaped.
    return text.replace("&#38;", "&") if "&" in text else text


_MARKUP = whole._MARKUP


class _Marks:
    """The markup of the document, scanned from its text by a reader of its own, forwards, when an issue needs a
    place: where the n-th element starts, its name and attributes, and the text of a unit's element."""

    def __init__(self, source, start: int, chunk_size: int):
        self.source, self.start, self.chunk_size = source, start, chunk_size
        self._reset()

    def _reset(self) -> None:
        self.text = TextStream(Cursor(self.source, self.start), self.chunk_size)
        self.at = 0               # offset the scan has reached (absolute, in characters)
        self.ordinal = 0          # elements found before ``at``
        self.found: dict[int, int] = {}   # ordinal -> offset, of the elements found in the kept text
        self._attributes: dict[int, dict[str, int]] = {}
        self._unit = None

    def _scan_to(self, ordinal: int) -> int | None:
        """The offset of element ``ordinal``, scanning forwards (from the start again if it was passed)."""
        if ordinal in self.found:
            return self.found[ordinal]
        if ordinal < self.ordinal:
            self._reset()
        text = self.text
        while True:
            window = text.window
            local = self.at - text.base
            for match in _MARKUP.finditer(window, local):
                if not text.eof and (match.end() >= len(window) - 1 or
                                     (match.lastindex is None and window[match.start() + 1] in "!?")):
                    break  # markup the window's end may cut (a comment cut before its end reads as a tag)
                self.at = text.base + match.end()
                if match.lastindex is None or match.lastindex == 3:  # a start tag, or an empty-element tag
                    offset = text.base + match.start()
                    self.found[self.ordinal] = offset
                    self.ordinal += 1
                    if self.ordinal > ordinal:
                        return self.found[ordinal]
            if text.eof:
                return None
            text.more()   # at the end of the text too: the scan then runs once more, with nothing cut
            self._trim()

    def _trim(self) -> None:
        """Forget text and marks before the earliest offset still asked for (kept: the last few thousand marks)."""
        if len(self.found) > 4096:
            keep = sorted(self.found)[-1024:]
            self.found = {k: self.found[k] for k in keep}
        floor = min(self.found.values()) if self.found else self.at
        self.text.drop(min(floor, self.at))

    def offset_of(self, ordinal: int) -> int | None:
        try:
            return self._scan_to(ordinal)
        except (ReadFailure, ValueError, IndexError):
            return None

    def name_at(self, offset: int) -> str:
        window, base = self._through(offset, 256)
        match = whole._TAG_NAME.match(window, offset - base + 1)
        return match.group() if match else ""

    def attribute(self, offset: int, name: str) -> int | None:
        """The offset of attribute ``name`` in the start tag at ``offset``, or None (the tag's attributes found
        once, for the many issues one element can have)."""
        found = self._attributes.get(offset)
        if found is None:
            found = {}
            window, base = self._through(offset, 1 << 16)
            tag = whole._TAG_NAME.match(window, offset - base + 1)
            if tag is not None:
                position = tag.end()
                while True:
                    match = whole._ATTRIBUTE.match(window, position)
                    if match is None:
                        if window.find(">", position) < 0 and base + len(window) < offset + (1 << 30):
                            window, base = self._through(offset, 2 * (len(window) - (offset - base)))
                            continue   # a start tag longer than the window held
                        break
                    found.setdefault(match.group(1), base + match.start(1))
                    position = match.end()
            self._attributes = {offset: found}
        return found.get(name)

    def _through(self, offset: int, size: int) -> tuple[str, int]:
        """The window holding at least ``size`` characters from ``offset`` (or to the end)."""
        text = self.text
        while text.base + len(text.window) < offset + size and text.more():
            pass
        if offset < text.base:
            return text.text(offset, offset + size), offset
        return text.window, text.base

    def unit_map(self, ordinal: int):
        """A source map of the unit whose element is element ``ordinal``, and the offset its text starts at (made
        once for the issues of one unit)."""
        if self._unit is not None and self._unit[0] == ordinal:
            return self._unit[1]
        found = self._unit_map(ordinal)
        self._unit = (ordinal, found)
        return found

    def _unit_map(self, ordinal: int):
        try:
            offset = self._scan_to(ordinal)
            if offset is None:
                return None
            text = self.text
            depth = 0
            position = offset
            while True:
                window = text.window
                end = None
                for match in _MARKUP.finditer(window, position - text.base):
                    if not text.eof and (match.end() >= len(window) - 1 or
                                         (match.lastindex is None and window[match.start() + 1] in "!?")):
                        break
                    position = text.base + match.end()
                    kind = match.lastindex
                    if kind is None:
                        depth += 1
                    elif kind == 2:
                        depth -= 1
                    if depth == 0 and kind in (None, 2, 3):
                        end = position
                        break
                if end is not None:
                    return whole._SourceMap(text.text(offset, end)), offset
                if text.eof:
                    return None
                text.more()
        except (ReadFailure, ValueError, IndexError):
            return None

    def line_column(self, offset: int) -> Position:
        return self.text.position_of(offset)
