"""The checker: the JSON-form tree of a transmittal to the model, with every problem as an issue.

One pass over the tree. Each object's fields are validated by its pydantic ``Fields`` model (types, ranges,
enumerants, defaults); structure (which components a class may hold, how many), ids, associations and the rules
of docs/FORMAT.md are checked here. The node models are then constructed from values that are already valid, without a
second validation (``tests/test_model.py`` checks that re-validating what this builds gives the same model).

Pointers follow docs/FORMAT.md's table: a field's mistake at ``…/fields/<field>``, a missing field at ``…/fields``, a
cardinality or cross-component rule at the object that owns the components, a rule across a light's colours at
the Point, an association at ``…/associations/<i>``, a duplicate id at the second object.
"""
from __future__ import annotations

import marshal
from array import array
import math
import typing
from dataclasses import dataclass, field
from typing import Any, Callable, Iterator

from pydantic import BaseModel, TypeAdapter, ValidationError

from . import model as description
from .issues import Issue, IssueSink, make_issue
from .issues import escape_token as _escape
from .model import FIELDS_BY_CLASS, FORMAT, MAX_NAME_LENGTH, NODE_BY_CLASS, SRFS, Transmittal

#: The classes whose subtrees lights usually share, checked once per distinct content (_Builder.memo_child).
MEMOISED = frozenset(("Light_Rendering_Properties", "Colour_Index", "Inline_Colour"))
#: Most distinct subtrees the memo keeps (a regional database has some hundreds of kinds of light).
MEMO_ENTRIES = 4096

#: Associations to objects not seen yet kept until the end of the file (a database whose colour tables come after
#: its lights), in a compact table of some 120 bytes an association (_PendingTable); beyond this many, none is kept
#: and the associations are checked in a second pass instead, against the first pass's ids (reading.check_source):
#: memory stays a small table a light (SPEC 6) however large the file.
FORWARD_KEPT = 2_000_000

#: Deepest object nesting accepted (real transmittals nest about ten levels; DRM aggregates add a few).
MAX_DEPTH = 64
_OBJECT_MEMBERS = frozenset(("class", "id", "fields", "components", "associations"))
#: A Point's location that memo_point checks apart from the rest: a plain one.
_LOCATION_MEMBERS = frozenset(("class", "fields"))
_TRANSMITTAL_MEMBERS = frozenset(("format", "name", "srf", "srf_parameters", "objects"))
_TOP_LEVEL = frozenset(description.TOP_LEVEL)


def _validator(model: Any):
    adapter = model if isinstance(model, type) else TypeAdapter(model)
    core = model.__pydantic_validator__ if isinstance(model, type) else adapter.validator
    return core.validate_python


_VALIDATORS = {name: _validator(model) for name, model in FIELDS_BY_CLASS.items()}

_RANGE_ERRORS = frozenset(("finite_number", "greater_than_equal", "less_than_equal", "greater_than", "less_than"))


# A node is built through BaseModel's own slot descriptors (what object.__setattr__ would look up on every call):
# no model class defines __new__, so object.__new__ is its constructor (see model.construct).
_new = object.__new__
_set_dict = BaseModel.__dict__["__dict__"].__set__
_set_fields_set = BaseModel.__dict__["__pydantic_fields_set__"].__set__
_set_extra = BaseModel.__dict__["__pydantic_extra__"].__set__
_set_private = BaseModel.__dict__["__pydantic_private__"].__set__
_construct = description.construct


@dataclass
class BuildResult:
    transmittal: Transmittal | None
    issues: list[Issue]
    #: Object members (keys) the walk saw, for the JSON reader's duplicate-key check.
    members_seen: int = 0


@dataclass
class _PendingAssociation:
    pointer: str
    associations: list[str]
    model: Any
    fields: Any
    #: Where the object's unit is in the text (to place an issue found once every id is known), or None.
    span: tuple[int, int] | None = None
    unit_pointer: str | None = None


class _PendingTable:
    """The associations waiting for the end of the file, in object order, compactly: a database's million lights
    name a handful of colour tables, so each entry is its pointer and the place of its unit, and what it asks (the
    ids, the class, the fields the rule reads: :meth:`DRMObject.association_key`) is a shared *kind*. At the end a
    kind is resolved once; only the entries of a kind that has an issue are resolved one by one (their issues
    depend on their pointers). Lists of issues found already (an association resolved when it was read) keep their
    place among them."""

    def __init__(self):
        self._kinds: dict = {}
        self._asks: list[tuple] = []                  # kind -> (associations, model, fields)
        self._kind = array("l")                       # per entry: kind, or -1 - index into _found
        self._pointer: list[str] = []
        self._unit_length = array("l")                # len(unit_pointer), or -1 for none
        self._span = array("q")                       # start, end of the unit's text, or -1, -1
        self._found: list[list] = []
        self._units: dict[int, str] = {}              # an entry's unit pointer when it is no prefix of its pointer
        self._spans: dict[int, Any] = {}              # an entry's span when it is no pair of offsets

    def __len__(self) -> int:
        return len(self._kind)

    def append_found(self, found: list) -> None:
        self._found.append(found)
        self._kind.append(-len(self._found))
        self._pointer.append("")
        self._unit_length.append(-1)
        self._span.extend((-1, -1))

    def append(self, pointer: str, associations: list[str], model: Any, fields: Any,
               span: tuple[int, int] | None, unit_pointer: str | None) -> None:
        key = (tuple(associations), model, model.association_key(fields))
        kind = self._kinds.get(key)
        if kind is None:
            kind = self._kinds[key] = len(self._asks)
            self._asks.append((list(associations), model, fields))
        self._kind.append(kind)
        self._pointer.append(pointer)
        if unit_pointer is not None and pointer.startswith(unit_pointer):
            self._unit_length.append(len(unit_pointer))   # the common case: the pointer is inside its unit
        else:
            if unit_pointer is not None:
                self._units[len(self._kind) - 1] = unit_pointer
            self._unit_length.append(-1)
        if span is not None and type(span[0]) is int and type(span[1]) is int and span[0] >= 0:
            self._span.extend(span)              # offsets in a JSON text
        else:
            if span is not None:
                self._spans[len(self._kind) - 1] = span   # an XML reader's place (an element)
            self._span.extend((-1, -1))

    def clear(self) -> None:
        self.__init__()

    def entries(self, clean: Callable[[tuple], bool]) -> Iterator[list | _PendingAssociation]:
        """Every entry in order: a list of issues found already, or the association of an entry whose kind is
        not ``clean`` (``clean(ask)``: whether resolving it reports nothing, whatever its pointer)."""
        verdicts: dict[int, bool] = {}
        for k, kind in enumerate(self._kind):
            if kind < 0:
                yield self._found[-kind - 1]
                continue
            verdict = verdicts.get(kind)
            if verdict is None:
                verdict = verdicts[kind] = clean(self._asks[kind])
            if verdict:
                continue
            associations, model, fields = self._asks[kind]
            pointer, length = self._pointer[k], self._unit_length[k]
            start, end = self._span[2 * k], self._span[2 * k + 1]
            yield _PendingAssociation(pointer, associations, model, fields,
                                      self._spans.get(k) if start < 0 else (start, end),
                                      pointer[:length] if length >= 0 else self._units.get(k))


#: An issue's place: (line, column) or (line, column, xpath); what a reader's ``locate`` returns.
Locate = Callable[[str], tuple]


@dataclass
class _Builder:
    """The checker, as a handler of a streaming reader (:mod:`sedris_light.formats.json_stream` says in what order
    it is told what): the transmittal's members, then each unit whole and each container's members, then
    :meth:`finish`. Each issue is placed (``locate``) the moment it is found, while its text is at hand; the issues
    of associations, checked in :meth:`finish`, by ``locate_later`` from the unit's span."""
    issues: IssueSink = field(default_factory=IssueSink)
    srf: str = "LOCAL_SPACE_RECTANGULAR_3D"
    #: id -> where and what every object with an id is (see _compact); the Colour_Table_Groups' nodes in ``groups``.
    ids: dict[str, int | str] = field(default_factory=dict)
    _class_codes: dict[str, int] = field(default_factory=dict)
    _class_names: list[str] = field(default_factory=list)
    groups: dict[str, Any] = field(default_factory=dict)
    pending: _PendingTable = field(default_factory=_PendingTable)
    warned: set[str] = field(default_factory=set)
    members: int = 0
    top: list[Any] = field(default_factory=list)
    name: Any = ""
    locate: Locate | None = None
    locate_later: Callable[[str, tuple[int, int], str], tuple] | None = None
    #: Called with each node of a top-level class (Point, light source, Colour_Table_Group) that has no error;
    #: by default they are kept in ``top``.
    on_node: Callable[[Any], None] | None = None
    span: tuple[int, int] | None = None
    unit_pointer: str | None = None
    #: Checked subtrees by their content: see :meth:`memo_child`.
    memo: dict = field(default_factory=dict)
    _recording: list = field(default_factory=list)
    _associating: list = field(default_factory=list)
    #: The SRF's parameters as validated (defaults filled in), and the frame of a geographic SRF.
    parameters: dict = field(default_factory=dict)
    frame: Any = None
    #: What a subtree's check depends on beyond its content: the SRF and its parameters (see memo_child).
    _context: Any = "LOCAL_SPACE_RECTANGULAR_3D"
    _impure: int = 0
    #: More than FORWARD_KEPT associations named objects not seen yet: they are left to a second pass.
    forward: bool = False
    _forward_count: int = 0
    #: In that second pass, the first pass's checker, whose ids and colour tables the associations are resolved
    #: against (each as soon as it is read: every id is known).
    resolver: Any = None
    #: A second pass (reading.check_source): only its associations' issues and its nodes count.
    second_pass: bool = False
    #: Whether the nodes of Points are used (else a memoised Point's node is one shared stand-in: validate).
    nodes_wanted: bool = True
    #: In a second pass whose issues count for nothing, the lights wanted (ids, or pointers of lights without one),
    #: when not all are: the others are passed over unchecked (``evaluate --light``).
    wanted: Any = None
    #: Points checked, by their content but id and location: see :meth:`memo_point`.
    point_memo: dict = field(default_factory=dict)
    #: Association issues reported so far (to tell a Point whose associations all resolved cleanly).
    _reported: int = 0
    #: (the node of the last Point the memo gave or kept, the memo's node it was made from): the Points made from one
    #: memo node differ in their id and location only, so a consumer may reuse what it derived from an earlier one
    #: (:mod:`~sedris_light.lightstream` resolves their light once). A consumer checks that the first is its node.
    last_memoised: tuple | None = None

    def add(self, code: str, message: str, pointer: str) -> None:
        if self._recording:
            self._recording[-1].append((code, message, pointer))
        issue = make_issue(code, message, pointer)
        if self.locate is not None and self.issues.wants(code):  # one that is only counted is not placed
            issue = placed(issue, self.locate(pointer))
        self.issues.append(issue)

    # ------------------------------------------------------------------ the transmittal

    def transmittal(self, tree: Any) -> Transmittal | None:
        """Check a whole tree (the reader of a tree in memory): its members, every object in turn, the end."""
        if type(tree) is not dict:
            self.root(tree)
            return None
        self.members += len(tree)
        self.header(tree)
        objects = tree.get("objects", [])
        if type(objects) is list:
            for i, raw in enumerate(objects):
                self.container_item(raw, f"/objects/{i}", 1, at_top=True)
        return self.finish()

    def root(self, tree: Any) -> None:
        self.add("root-invalid", f"the document is a JSON {_json_type(tree)}, not a transmittal object", "")

    def header(self, tree: dict) -> None:
        """The transmittal's members (but its objects): unknown members, format, srf, name, the objects' type."""
        for key in tree:
            if key not in _TRANSMITTAL_MEMBERS:
                self.add("transmittal-invalid", f"unknown member {_short(key)} (a transmittal has format, name, srf, "
                         "objects)", f"/{_escape(key)}")
        fmt = tree.get("format")
        if fmt != FORMAT:
            self.add("format-invalid", "format is missing (it must be \"sedris-light/1\")" if fmt is None
                     else f"format is {_short(fmt)}, not \"sedris-light/1\"", "/format")
        srf = tree.get("srf", "LOCAL_SPACE_RECTANGULAR_3D")
        if srf not in SRFS:
            near = nearest_name(srf, SRFS) if type(srf) is str else None
            self.add("srf-invalid", f"srf is {_short(srf)}; it must be one of {', '.join(SRFS)}" +
                     (f" (did you mean {near}?)" if near else ""), "/srf")
        else:
            self.srf = srf
        self.srf_parameters(srf if srf in SRFS else None, tree)
        self._context = (self.srf, tuple(sorted(self.parameters.items())))
        name = tree.get("name", "")
        if type(name) is not str:
            self.add("transmittal-invalid", f"name must be a string, not a JSON {_json_type(name)}", "/name")
        elif len(name) > MAX_NAME_LENGTH:
            self.add("limit-exceeded", f"name is {len(name)} characters long, over the limit of {MAX_NAME_LENGTH}",
                     "/name")
        self.name = name
        objects = tree.get("objects", [])
        if type(objects) is not list:
            self.add("transmittal-invalid", f"objects must be a list, not a JSON {_json_type(objects)}", "/objects")

    def srf_parameters(self, srf: str | None, tree: dict) -> None:
        """The SRF's parameters (SPEC 2.1), checked against what ``srf`` takes; the frame to convert locations with
        when they are valid. An srf that is itself wrong has its parameters checked only for their shape."""
        given = tree.get("srf_parameters", _EMPTY)
        if type(given) is not dict:
            self.add("transmittal-invalid", f"srf_parameters must be an object, not a JSON {_json_type(given)}",
                     "/srf_parameters")
            return
        if srf is None:
            return
        model = description.SRF_PARAMETERS[srf]
        try:
            # The parameters as given (the frame fills in the defaults): what a stage records and import writes.
            validated = model.model_validate(given)
            self.parameters = {name: getattr(validated, name) for name in given if name != "datum"}
        except ValidationError as exc:
            self.parameter_errors(exc, srf, model, given)
            return
        if srf in description.GEOGRAPHIC_SRFS:
            from .srf import earth_frame
            self.frame = earth_frame(srf, self.parameters)

    def parameter_errors(self, exc: ValidationError, srf: str, model: type, given: dict) -> None:
        names = [n for n in model.model_fields if n != "datum"]
        errors = exc.errors(include_url=False)
        missing = [str(e["loc"][0]) for e in errors if e["type"] == "missing"]
        for error in errors:
            kind = error["type"]
            name = str(error["loc"][0]) if error["loc"] else ""
            where = f"/srf_parameters/{_escape(name)}"
            if kind == "missing":
                self.add("srf-parameter-missing", f"{srf} requires parameter {name!r} (it takes "
                         f"{', '.join(names)})", "/srf_parameters")
            elif kind == "extra_forbidden":
                takes = f"it takes {', '.join(names)}" if names else "it takes none"
                near = nearest_name(name, missing or names) if names else None
                self.add("srf-parameter-unknown", f"{srf} has no parameter {_short(name)} ({takes})" +
                         (f"; did you mean {near}?" if near else ""), where)
            elif name == "datum":
                self.add("datum-unsupported", f"datum is {_short(given.get('datum'))}: sedris-light reads WGS 84 "
                         "only (write WGS_84, or leave the datum out)", where)
            elif kind == "literal_error":
                allowed = typing.get_args(model.model_fields[name].annotation)
                value = given.get(name)
                near = nearest_name(value, allowed) if type(value) is str else None
                self.add("srf-parameter-enum", f"{name}: {_short(value)} is not one of {', '.join(allowed)}" +
                         (f"; did you mean {near}?" if near else ""), where)
            elif kind in _RANGE_ERRORS or (kind == "float_type" and type(error.get("input")) is int):
                info = model.model_fields[name]
                unit = description.unit_text(info)
                self.add("srf-parameter-range", f"{name} must be within {description.range_text(info) or 'binary64'}"
                         f"{' ' + unit if unit else ''}; got {_short(error.get('input'))}", where)
            else:
                self.add("srf-parameter-type", f"{name}: {error['msg']} (got {_short(error.get('input'))})", where)

    def unit(self, raw: Any, pointer: str, depth: int, at_top: bool, span: tuple[int, int] | None = None) -> None:
        """An object at the top level or in a container, whole."""
        self.span, self.unit_pointer = span, pointer
        self.container_item(raw, pointer, depth, at_top)
        self.span = self.unit_pointer = None

    def open_container(self, raw: dict, pointer: str, depth: int) -> bool:
        """A container's members (its components follow, one by one): whether to look through it."""
        cls, _ = self.unusual_object(raw, pointer, depth, None, raw.get("class"), look=False)
        return cls is not None

    def close_container(self, pointer: str) -> None:
        pass

    def members_seen(self) -> int:
        return self.members

    def finish(self) -> Transmittal | None:
        """After the last object: the associations, then the model when there is no error."""
        self.resolve_associations()
        if self.issues.any_error:
            return None
        return _construct(Transmittal, {"format": FORMAT, "name": self.name, "srf": self.srf,
                                        "srf_parameters": self.parameters, "objects": self.top})

    def container_item(self, raw: Any, pointer: str, depth: int, at_top: bool) -> None:
        """An object at the top level or inside a DRM container: keep Points and groups, look through containers."""
        if self.wanted is not None and type(raw) is dict and self._unwanted(raw, pointer):
            return
        cls, node = self.object(raw, pointer, depth, parent=None)
        if cls in _TOP_LEVEL:
            if node is not None:
                if self.on_node is None:
                    self.top.append(node)
                else:
                    self.on_node(node)
        elif cls is not None and description.classify(cls) == "modelled" and at_top:
            self.add("component-unexpected", f"{cls} cannot stand at the top level (only "
                     f"{', '.join(description.TOP_LEVEL)} and DRM containers can)", pointer)

    def _unwanted(self, raw: dict, pointer: str) -> bool:
        cls = raw.get("class")
        spec = _SPECS.get(cls) if type(cls) is str else None
        if spec is None or not (spec.canonical == "Point" or spec.canonical in description.LIGHT_SOURCES):
            return False
        key = raw["id"] if "id" in raw else pointer
        return type(key) is str and key not in self.wanted

    # ------------------------------------------------------------------ one object

    def object(self, raw: Any, pointer: str, depth: int, parent: str | None) -> tuple[str | None, Any]:
        """Check one object and its subtree; return its canonical class name and its node (None on errors)."""
        if type(raw) is not dict:
            self.add("object-invalid", f"a component must be a JSON object, not a JSON {_json_type(raw)}", pointer)
            return None, None
        self.members += len(raw)
        cls = raw.get("class")
        spec = _SPECS.get(cls) if type(cls) is str else None  # a list or object as class is unhashable
        if spec is not None and depth <= MAX_DEPTH and _OBJECT_MEMBERS.issuperset(raw):
            if spec.canonical == "Point":
                return "Point", self.memo_point(raw, pointer, depth, cls, spec)
            return spec.canonical, self.modelled(raw, pointer, depth, cls, spec)
        return self.unusual_object(raw, pointer, depth, parent, cls)

    def memo_point(self, raw: dict, pointer: str, depth: int, cls: str, spec: "_ClassSpec") -> Any:
        """:meth:`modelled` for a Point, through a memo of Points by everything but their id and their location
        (the first component, checked each time): a database's lights differ in little else, so most are an id,
        a location and a lookup. A Point is kept when it was valid and its check pure (as :meth:`memo_child`);
        its associations are asked again at a hit unless they were all resolved, without an issue, when it was
        checked (ids are never taken back, so they resolve the same)."""
        components = raw["components"] if "components" in raw else None
        location = components[0] if type(components) is list and components else None
        loc_cls = location.get("class") if type(location) is dict else None
        loc_spec = _SPECS.get(loc_cls) if type(loc_cls) is str else None
        loc_fields = location.get("fields") if loc_spec is not None else None
        if (loc_spec is None or loc_spec.canonical != "Location_3D" or type(loc_fields) is not dict
                or depth >= MAX_DEPTH
                or not _LOCATION_MEMBERS.issuperset(location) or "fields" in raw or "associations" in raw):
            return self.modelled(raw, pointer, depth, cls, spec)
        try:
            key = (depth, self._context, cls, marshal.dumps(components[1:], 2))
        except ValueError:
            return self.modelled(raw, pointer, depth, cls, spec)
        ident = raw["id"] if "id" in raw else None
        ok = self.register_id(raw, pointer, cls) if "id" in raw else True
        entry = self.point_memo.get(key)
        if entry is not None:
            node, issues, requests, members, plan, root = entry
            self.members += len(location) + members
            location_node = self.modelled(location, pointer + "/components/0", depth + 1, loc_cls, loc_spec)
            for code, message, suffix in issues:
                self.add(code, message, pointer + suffix)
            for suffix, associations, model, fields in requests:
                self.associate(pointer + suffix, associations, model, fields)
            if not ok or location_node is None:
                return None
            if not self.nodes_wanted:
                return node
            again = _repointed(node, plan, root, pointer)
            values = again.__dict__
            values["components"] = [location_node, *values["components"][1:]]
            values["id"] = ident
            self.last_memoised = (again, node)
            return again
        impure, members, pending, reported = self._impure, self.members, len(self.pending), self._reported
        self._recording.append([])
        self._associating.append([])
        try:
            node = self.modelled(raw if ident is None and "id" not in raw else
                                 {k: v for k, v in raw.items() if k != "id"}, pointer, depth, cls, spec)
        finally:
            issues = self._recording.pop()
            requests = self._associating.pop()
        if node is None:
            return None
        node.__dict__["id"] = ident
        if self._impure == impure and len(self.point_memo) < MEMO_ENTRIES:
            cut, where = len(pointer), pointer + "/components/0"
            if len(self.pending) == pending and self._reported == reported:
                requests = []   # every one resolved, no issue: it would resolve so again
            self.point_memo[key] = (
                node,
                tuple((c, m, p[cut:]) for c, m, p in issues if p != where and not p.startswith(where + "/")),
                tuple((p[cut:], a, m, f) for p, a, m, f in requests),
                self.members - members - len(location) - len(loc_fields), _pointer_plan(node), pointer)
            self.last_memoised = (node, node)
        if not ok:
            return None
        return node

    def unusual_object(self, raw: dict, pointer: str, depth: int, parent: str | None,
                       cls: Any, look: bool = True) -> tuple[str | None, Any]:
        """The rare cases, kept off the common path: bad members, no class, deep nesting, unmodelled classes."""
        self._impure += 1  # its result depends on what came before (warned classes, ids): never memoised
        if depth > MAX_DEPTH:
            self.add("nesting-too-deep", f"objects nested deeper than {MAX_DEPTH} levels", pointer)
            return None, None
        if type(cls) is not str:
            self.add("object-invalid", "object has no class" if cls is None else
                     f"class must be a string, not a JSON {_json_type(cls)}", pointer)
            return None, None
        for key in raw:
            if key not in _OBJECT_MEMBERS:
                self.add("object-invalid", f"unknown member {_short(key)} (an object has class, id, fields, "
                         "components, associations)", f"{pointer}/{_escape(key)}")
        kind = description.classify(cls)
        if kind == "unknown":
            hint = description.suggest_class(cls)
            self.add("class-unknown", f"{_short(cls)} is not a DRM 4.1 class" +
                     (f"; did you mean {hint}?" if hint else ""), pointer)
            return None, None
        if kind == "modelled":
            spec = _SPECS[cls]
            return spec.canonical, self.modelled(raw, pointer, depth, cls, spec, members_ok=False)
        self.register_id(raw, pointer, cls)
        if kind == "not-supported" and parent == "Light_Rendering_Properties":
            self.add("class-not-supported", f"{cls} is not modelled yet; skipping it would export a wrong light",
                     pointer)
            return cls, None
        if cls not in self.warned:
            self.warned.add(cls)
            what = "looked through for lights" if parent is None else "skipped with its components"
            self.add("class-not-modelled", f"{cls} is not modelled by sedris-light; {what}", pointer)
        if parent is None and look:
            self.look_through(raw, pointer, depth)
        return cls, None

    def look_through(self, raw: dict, pointer: str, depth: int) -> None:
        components = raw.get("components", [])
        if type(components) is list:
            for i, child in enumerate(components):
                self.container_item(child, f"{pointer}/components/{i}", depth + 1, at_top=False)

    def register_id(self, raw: dict, pointer: str, cls: str) -> bool:
        ident = raw["id"] if "id" in raw else None
        if ident is None and "id" not in raw:
            return True
        self._impure += 1
        if type(ident) is not str or not ident:
            self.add("object-invalid", "id must be a non-empty string", f"{pointer}/id")
            return False
        if len(ident) > MAX_NAME_LENGTH:
            self.add("limit-exceeded", f"id is {len(ident)} characters long, over the limit of {MAX_NAME_LENGTH}",
                     f"{pointer}/id")
            return False
        if self.second_pass:
            return True   # the first pass has every id: this one keeps none
        first = self.ids.get(ident)
        if first is not None:
            self.add("id-duplicate", f"id {_short(ident)} is already used by the object at {self._entry(first)[0]}",
                     pointer)
            return False
        self.ids[ident] = self._compact(pointer, cls)
        return True

    # The ids table is what validating a file keeps of every light: compactly, one int a top-level object (its
    # index and class), a string for the rest.
    def _compact(self, pointer: str, cls: str) -> int | str:
        code = self._class_codes.get(cls)
        if code is None:
            code = self._class_codes[cls] = len(self._class_names)
            self._class_names.append(cls)
        if pointer.startswith("/objects/") and pointer[9:].isdigit():  # the checker's own pointers: canonical
            return int(pointer[9:]) << 16 | code
        return f"{code}:{pointer}"

    def _entry(self, value: int | str) -> tuple[str, str]:
        """(pointer, class) of an ids table entry."""
        if type(value) is int:
            return f"/objects/{value >> 16}", self._class_names[value & 0xFFFF]
        code, _, pointer = value.partition(":")
        return pointer, self._class_names[int(code)]

    def modelled(self, raw: dict, pointer: str, depth: int, cls: str, spec: "_ClassSpec",
                 members_ok: bool = True) -> Any:
        ok = members_ok
        if "id" in raw:
            ok = self.register_id(raw, pointer, cls) and ok
        if spec.srf is not None and spec.srf != self.srf:
            self.add("location-srf-mismatch", f"{cls} belongs in a {spec.srf} transmittal, this one is {self.srf}",
                     pointer)
            ok = False
        values = raw["fields"] if "fields" in raw else _EMPTY
        if type(values) is dict:
            self.members += len(values)
            # No values: the class's defaults, validated once (a frozen model, so one instance serves all).
            fields = spec.defaults if not values else None
            if fields is None:
                try:
                    fields = spec.validate(values)
                except ValidationError as exc:
                    self.field_errors(exc, pointer, cls)
                    fields, ok = None, False
                else:
                    if self.frame is not None and canonical_location(spec) and not self.location(fields, pointer):
                        ok = False
        else:
            self.add("object-invalid", f"fields must be an object, not a JSON {_json_type(values)}",
                     f"{pointer}/fields")
            fields, ok = None, False

        nodes: list[Any] = []
        children: list[tuple[str, Any, str]] = []  # (canonical class, node, pointer)
        components = raw["components"] if "components" in raw else _EMPTY_LIST
        if type(components) is not list:
            self.add("object-invalid", f"components must be a list, not a JSON {_json_type(components)}",
                     f"{pointer}/components")
            components, ok = _EMPTY_LIST, False
        canonical = spec.canonical
        counts: dict[str, int] = {}
        if components:
            allowed = spec.allowed
            child_depth = depth + 1
            for i, child in enumerate(components):
                child_pointer = f"{pointer}/components/{i}"
                # The common case of self.object, inlined (a call per object is a tenth of the walk); anything
                # unusual goes through self.object itself.
                child_spec = None
                if type(child) is dict:
                    child_cls = child.get("class")
                    if type(child_cls) is str:
                        child_spec = _SPECS.get(child_cls)
                if child_spec is not None and child_depth <= MAX_DEPTH and _OBJECT_MEMBERS.issuperset(child):
                    if child_spec.memoised:
                        node = self.memo_child(child, child_pointer, child_depth, child_cls, child_spec)
                    else:
                        self.members += len(child)
                        node = self.modelled(child, child_pointer, child_depth, child_cls, child_spec)
                    child_cls = child_spec.canonical
                else:
                    child_cls, node = self.object(child, child_pointer, child_depth, canonical)
                if child_cls in allowed:
                    if node is None:
                        ok = False
                    else:
                        nodes.append(node)
                    children.append((child_cls, node, child_pointer))
                    counts[child_cls] = counts.get(child_cls, 0) + 1
                elif child_cls is None:
                    ok = False
                elif child_cls in _SPECS:
                    self.add("component-unexpected", f"{cls} cannot hold a {child_cls} (at {child_pointer})",
                             pointer)
                    ok = False
        for child_cls, least, most in (spec.bounds if counts else spec.required):
            n = counts.get(child_cls, 0)
            if n < least or (most is not None and n > most):
                self.add("component-count", f"{cls} must hold {_cardinality(least, most)} {child_cls}, "
                         f"it holds {n}", pointer)
                ok = False

        associations = raw["associations"] if "associations" in raw else _EMPTY_LIST
        if associations is not _EMPTY_LIST:  # not `if associations`: null, false, 0, "" and {} are wrong too
            if type(associations) is not list or any(type(a) is not str or not a for a in associations):
                self.add("object-invalid", "associations must be a list of ids", f"{pointer}/associations")
                associations, ok = _MALFORMED, False
            elif associations and spec.associated_to is None:
                self.add("association-count", f"{cls} takes no associations", pointer)
                ok = False
        if spec.associated_to is not None and associations is not _MALFORMED:
            if len(associations) != 1:
                self.add("association-count", f"a {cls} is associated to exactly 1 {spec.associated_to}, this one "
                         f"to {len(associations)}", pointer)
                ok = False
            self.associate(pointer, associations, spec.model, fields)
        if fields is not None:
            outcome = spec.model.check(self.add, pointer, fields, children)
            if outcome is False:
                ok = False
            elif outcome is not None:
                fields = outcome  # a rule may normalise values (Reference_Vector)
        if not ok:
            return None
        node = _new(spec.model)
        _set_dict(node, {"id": raw.get("id"), "associations": associations, "class_": cls, "fields": fields,
                         "components": nodes})
        _set_fields_set(node, spec.fields_set)
        _set_extra(node, None)
        _set_private(node, {"_pointer": pointer} if spec.has_pointer else None)
        if "id" in raw and canonical == "Colour_Table_Group":
            self.groups[raw["id"]] = node
        return node

    def memo_child(self, child: dict, pointer: str, depth: int, cls: str, spec: "_ClassSpec") -> Any:
        """:meth:`modelled` for a subtree that lights usually share (a Light_Rendering_Properties, a colour),
        through a memo of subtrees by their content (``marshal``, which tells 1 from 1.0 from True and -0.0 from
        0.0): a runway's thousand edge lights are checked once. Only a pure check is kept (no id, nothing unusual,
        whose result depends on what came before); a hit replays its issues, pending associations and member
        count at this pointer, and points the nodes that keep their pointer here."""
        try:
            key = (depth, self._context, marshal.dumps(child, 2))
        except ValueError:  # not marshallable (a value no reader makes): checked as it is
            key = None
        entry = self.memo.get(key) if key is not None else None
        if entry is not None:
            node, issues, pending, members, plan, root = entry
            self.members += members
            for code, message, suffix in issues:
                self.add(code, message, pointer + suffix)
            for suffix, associations, model, fields in pending:
                self.associate(pointer + suffix, associations, model, fields)
            return node if plan is None else _repointed(node, plan, root, pointer)
        impure, members = self._impure, self.members
        self._recording.append([])
        self._associating.append([])
        try:
            self.members += len(child)
            node = self.modelled(child, pointer, depth, cls, spec)
        finally:
            issues = self._recording.pop()
            associations = self._associating.pop()
        if self._recording:
            self._recording[-1].extend(issues)
        if self._associating:
            self._associating[-1].extend(associations)
        if key is not None and self._impure == impure and len(self.memo) < MEMO_ENTRIES:
            cut = len(pointer)
            # Its associations' issues depend on the ids known: not its issues (add_to keeps them apart), but its
            # requests, made again at each hit.
            self.memo[key] = (node, tuple((c, m, p[cut:]) for c, m, p in issues),
                              tuple((p[cut:], a, m, f) for p, a, m, f in associations),
                              self.members - members, None if node is None else _pointer_plan(node), pointer)
        return node

    def location(self, fields: Any, pointer: str) -> bool:
        """A Location_3D's coordinates in a geographic SRF (SPEC 2.1): their ranges (errors), a UTM location far
        outside its zone and a height far from the ground (warnings). False when it has an error."""
        x, y, z = fields.coordinates
        srf = self.srf
        where = f"{pointer}/fields/coordinates"
        for value, (low, high, what, unit) in zip((x, y), description.COORDINATE_RANGES.get(srf, ())):
            if not low <= value <= high:
                self.add("field-range", f"coordinates: the {what} must be within [{low:g}, {high:g}] {unit} in "
                         f"{srf}; got {value!r}", where)
                return False
        height = z
        if srf == "UTM_3D":
            from .srf import UTM_HALF_WIDTH
            far = abs(x - 500_000.0) > UTM_HALF_WIDTH
            north = self.frame.parameters["hemisphere"] == "NORTH"
            # The band's edge lies above a northing of 9.32e6 m (84° N) or below 1.12e6 m (80° S) wherever the
            # easting is: only such a location needs the exact latitude.
            polar = y > 9.3e6 if north else y < 1.2e6
            if far or polar:
                longitude, latitude, _ = self.frame.geodetic([[x, y, z]])
                if not (math.isfinite(latitude[0]) and math.isfinite(longitude[0])):
                    # Not seen within the ranges above (PROJ inverts them all), but never passed on as NaN.
                    self.add("field-range", f"coordinates: easting {x!r}, northing {y!r} is too far from zone "
                             f"{self.frame.parameters['zone']}'s central meridian for the transverse Mercator to "
                             "take it back to latitude and longitude", where)
                    return False
                from .srf import UTM_NORTH_LIMIT, UTM_SOUTH_LIMIT
                if far:
                    self.add("utm-outside-zone", f"easting {x!r} is {abs(x - 500_000.0) / 1000:.1f} km from zone "
                             f"{self.frame.parameters['zone']}'s central meridian, more than 400 km: converted, with "
                             "PROJ's accuracy there", where)
                elif not UTM_SOUTH_LIMIT <= latitude[0] <= UTM_NORTH_LIMIT:
                    self.add("utm-outside-zone", f"the location is at latitude {latitude[0]:.4f}°, beyond the UTM "
                             "band (80° S to 84° N): converted, with PROJ's accuracy there", where)
        elif srf == "LOCAL_TANGENT_SPACE_EUCLIDEAN_3D":
            # Above the ellipsoid by the height offset and z, and by about d²/2R a distance d out (under 7.1 km
            # within 300 km): only a location that may be unusual needs its exact height.
            height = self.frame.parameters["height_offset"] + z
            low, high = description.USUAL_HEIGHTS
            if not (low + 7200.0 < height < high - 100.0 and math.hypot(x, y) < 300_000.0):
                height = float(self.frame.geodetic([[x, y, z]])[2][0])
        low, high = description.USUAL_HEIGHTS
        if not low <= height <= high:
            self.add("height-unusual", f"the location's ellipsoidal height is {height:.1f} m, outside [-12 km, "
                     "100 km]", where)
        return True

    def field_errors(self, exc: ValidationError, pointer: str, cls: str) -> None:
        errors = exc.errors(include_url=False)
        for error in errors:  # a colour's errors are located under its model's tag: drop it
            error["loc"] = [part for part in error["loc"] if part not in description.COLOUR_MODELS]
        names = description.field_names(cls)
        unknown = [str(e["loc"][0]) for e in errors if e["type"] == "extra_forbidden" and e["loc"]]
        missing = {str(e["loc"][0]) for e in errors if e["type"] == "missing" and e["loc"]}
        # A misspelt field is one mistake: the unknown name with a suggestion, not also a missing field.
        suggestions = {}
        for name in unknown:
            near = nearest_name(name, [n for n in names if n in missing] or names)
            if near is not None:
                suggestions[name] = near
                missing.discard(near)
        seen: set[tuple[str, str]] = set()
        for error in errors:
            loc = error["loc"]
            kind = error["type"]
            name = str(loc[0]) if loc else ""
            if kind == "missing" or kind == "union_tag_not_found":
                if kind == "missing" and name not in missing:
                    continue
                code, where, message = "field-missing", f"{pointer}/fields", \
                    f"{cls} requires field {name or description.COLOUR_MODEL_FIELD!r}"
            elif kind == "union_tag_invalid":
                tag, models = description.COLOUR_MODEL_FIELD, description.COLOUR_MODELS
                code, where = "field-enum", f"{pointer}/fields/{tag}"
                given = error["input"].get(tag)
                message = f"{tag}: {_short(given)} is not one of {', '.join(models)}"
                near = nearest_name(given, models) if type(given) is str else None
                if near:
                    message = f"{tag}: {_short(given)} is not one of its names; did you mean {near}?"
            elif kind == "extra_forbidden":
                code, where = "field-unknown", f"{pointer}/fields/{_escape(name)}"
                message = f"{cls} has no field {_short(name)}"
                if name in suggestions:
                    message += f"; did you mean {suggestions[name]}?"
            else:
                overflow = kind == "float_type" and type(error.get("input")) is int  # an integer past float's range
                code = ("field-enum" if kind == "literal_error" else
                        "field-range" if kind in _RANGE_ERRORS or overflow else "field-type")
                where = f"{pointer}/fields/{_escape(name)}"
                message = _value_message(cls, name, kind, error, overflow)
            if (code, where) not in seen:
                seen.add((code, where))
                self.add(code, message, where)

    # ------------------------------------------------------------------ across objects

    def associate(self, pointer: str, associations: list[str], model: type, fields: Any) -> None:
        """An object's associations: resolved now when every id they name is known already (a colour table before
        its lights), else when the file has been read. Either way their issues come after every other issue of
        the checker, in the order of the objects, as the whole-file checker gave them; so an association resolved
        now keeps only its issues, in its place among the pending ones."""
        if self._associating:
            self._associating[-1].append((pointer, associations, model, fields))
        if self.forward:
            return
        if self.resolver is not None:   # the second pass: issues straight to the first's, in object order
            issues = self.resolver.issues
            self._resolve(pointer, associations, model, fields, issues, self.add_to(issues))
        elif all(ref in self.ids for ref in associations):
            found: list[Issue] = []
            self._resolve(pointer, associations, model, fields, found, self.add_to(found))
            if found:
                self.pending.append_found(found)
        elif self._forward_count >= FORWARD_KEPT:
            self.forward = True
            self.pending.clear()
        else:
            self._forward_count += 1
            self.pending.append(pointer, associations, model, fields, self.span, self.unit_pointer)

    def add_to(self, found: list) -> Callable[[str, str, str], None]:
        """A ``report`` that places issues now (those an IssueSink keeps) and puts them in ``found``."""
        wants = getattr(found, "wants", None)

        def report(code: str, message: str, pointer: str) -> None:
            self._reported += 1
            issue = make_issue(code, message, pointer)
            if self.locate is not None and (wants is None or wants(code)):
                issue = placed(issue, self.locate(pointer))
            found.append(issue)
        return report

    def resolve_associations(self) -> None:
        if self.forward:
            return   # the second pass's (see FORWARD_KEPT)
        for pending in self.pending.entries(self._resolves_cleanly):
            if type(pending) is list:
                self.issues.extend(pending)
                continue
            # Found once every id is known: placed from the unit's text, read again.
            self.span, self.unit_pointer = pending.span, pending.unit_pointer
            self._resolve(pending.pointer, pending.associations, pending.model, pending.fields, self.issues,
                          self.add_later)
        self.span = self.unit_pointer = None
        self.pending.clear()

    def _resolves_cleanly(self, ask: tuple) -> bool:
        """Whether an association (ids, class, fields) resolves without an issue now that every id is known."""
        reported: list = []
        associations, model, fields = ask
        self._resolve("", associations, model, fields, reported, lambda *issue: reported.append(issue))
        return not reported

    def _resolve(self, pointer: str, associations: list[str], model: type, fields: Any, issues: list,
                 report: Callable[[str, str, str], None]) -> None:
        wanted = model.ASSOCIATED_TO
        table = self.resolver if self.resolver is not None else self
        for j, ref in enumerate(associations):
            target = table.ids.get(ref)
            where = f"{pointer}/associations/{j}"
            if target is None:
                report("association-unresolved", f"no object has id {_short(ref)}", where)
                continue
            target_class = table._entry(target)[1]
            if target_class != wanted:
                report("association-class", f"{_short(ref)} is a {target_class}; a {model.drm_class} is "
                       f"associated to a {wanted}", where)
            else:
                model.check_association(report, pointer, fields, table.groups.get(ref), ref)

    def add_later(self, code: str, message: str, pointer: str) -> None:
        """An issue found after its unit was read: placed from the unit's text, read again."""
        issue = make_issue(code, message, pointer)
        if not self.issues.wants(code):
            pass
        elif self.locate_later is not None and self.span is not None:
            issue = placed(issue, self.locate_later(self.unit_pointer, self.span, pointer))
        elif self.locate is not None:
            issue = placed(issue, self.locate(pointer))
        self.issues.append(issue)


def canonical_location(spec: "_ClassSpec") -> bool:
    return spec.canonical == "Location_3D"


def _pointer_plan(node: Any) -> tuple | None:
    """Where below ``node`` the nodes that keep their JSON pointer are (a directional light does): None when
    nowhere, else (whether ``node`` itself keeps one, ((index, plan of that component), ...))."""
    below = tuple((i, plan) for i, plan in enumerate(_pointer_plan(c) for c in node.__dict__["components"])
                  if plan is not None)
    own = bool(node.__pydantic_private__)
    return (own, below) if own or below else None


def _repointed(node: Any, plan: tuple, old: str, new: str) -> Any:
    """A copy of a memoised ``node`` checked at pointer ``old`` whose nodes that keep a pointer (``plan``) point
    under ``new``: only the path to them is copied, the rest shared (the models are immutable)."""
    own, below = plan
    values = dict(node.__dict__)
    if below:
        components = list(values["components"])
        for index, child_plan in below:
            components[index] = _repointed(components[index], child_plan, old, new)
        values["components"] = components
    clone = _new(type(node))
    _set_dict(clone, values)
    _set_fields_set(clone, node.__pydantic_fields_set__)
    _set_extra(clone, None)
    _set_private(clone, {"_pointer": new + node.__pydantic_private__["_pointer"][len(old):]} if own else None)
    return clone


def placed(issue: Issue, position: tuple) -> Issue:
    """``issue`` at ``position`` ((line, column) or (line, column, xpath)), unless it has a line already."""
    if issue.line is not None or not position or position[0] is None:
        return issue
    return Issue(issue.code, issue.severity, issue.message, issue.pointer, *position)


@dataclass(frozen=True)
class _ClassSpec:
    """What the walk needs to know of one modelled class, computed once."""
    canonical: str
    model: type
    validate: Any
    allowed: frozenset[str]
    bounds: tuple[tuple[str, int, int | None], ...]
    associated_to: str | None
    has_pointer: bool          # the node keeps its JSON pointer (Points, behaviours, sources: for later rules)
    srf: str | None            # the only SRF this class may appear in (the concrete locations)
    fields_set: set[str]
    required: tuple[tuple[str, int, int | None], ...]   # the bounds a leaf (no components) can fail
    defaults: Any              # the fields of an object that gives none (None when some field is required)
    memoised: bool = False     # checked through the memo of shared subtrees (see _Builder.memo_child)


def _defaults(validate) -> Any:
    try:
        return validate({})
    except ValidationError:
        return None


def _spec(name: str) -> _ClassSpec:
    model = NODE_BY_CLASS[name]
    children = model.COMPONENTS
    # A Light_Rendering_Properties counts the behaviours not modelled yet too: they are errors there.
    allowed = frozenset(children) | (frozenset(description.NOT_SUPPORTED)
                                     if model is description.LightRenderingProperties else frozenset())
    return _ClassSpec(model.drm_class, model, _VALIDATORS[name], allowed,
                      tuple((c, least, most) for c, (least, most) in children.items()
                            if least > 0 or most is not None),
                      model.ASSOCIATED_TO, "_pointer" in model.__private_attributes__,
                      description.LOCATION_SRF.get(name),
                      {"id", "associations", "class_", "fields", "components"},
                      tuple((c, least, most) for c, (least, most) in children.items() if least > 0),
                      _defaults(_VALIDATORS[name]), model.drm_class in MEMOISED)


_SPECS: dict[str, _ClassSpec] = {name: _spec(name) for name in NODE_BY_CLASS}
assert all(spec.model.__new__ is object.__new__ for spec in _SPECS.values())
_EMPTY: dict = {}
_EMPTY_LIST: list = []
_MALFORMED: list = []  # stands for associations that are not a list of ids (reported once, as object-invalid)


def _value_message(cls: str, name: str, kind: str, error: dict, overflow: bool) -> str:
    """A bad value in the product's words: the range as the DRM states it, the nearest enumerant."""
    got = _short(error.get("input"))
    if kind in _RANGE_ERRORS or overflow:
        info = description.field_info(cls, name)
        text = description.range_text(info) if info is not None else ""
        unit = description.unit_text(info) if info is not None else ""
        if text:
            within = f"within {text}" if text.startswith(("[", "(")) else text
            return f"{name} must be {within}{' ' + unit if unit else ''}; got {got}"
        return f"{name} must be a finite number; got {got}"
    if kind == "literal_error":
        allowed = description.enumerants(cls, name)
        given = error.get("input")
        near = nearest_name(given, allowed) if type(given) is str else None
        if near:
            return f"{name}: {got} is not one of its names; did you mean {near}?"
        if len(allowed) <= 4:
            return f"{name}: {got} is not one of {', '.join(allowed)}"
        return f"{name}: {got} is not one of its {len(allowed)} names"
    return f"{name}: {error['msg']} (got {got})"


_SUGGEST_MAX_LENGTH = 200


def nearest_name(name: str, candidates) -> str | None:
    """The candidate nearest to a misspelt ``name`` (difflib's ratio, case-insensitively), or None."""
    import difflib
    if len(name) > _SUGGEST_MAX_LENGTH:   # difflib is quadratic: a name this long is no misspelling anyway
        return None
    lowered = {c.lower(): c for c in candidates}
    found = difflib.get_close_matches(name.lower(), list(lowered), n=1, cutoff=0.75)
    return lowered[found[0]] if found else None


def _cardinality(least: int, most: int | None) -> str:
    if most is None:
        return f"at least {least}"
    if least == most:
        return f"exactly {least}"
    return f"at most {most}" if least == 0 else f"{least} to {most}"


def _json_type(value: Any) -> str:
    return {dict: "object", list: "array", str: "string", bool: "boolean", int: "number", float: "number",
            type(None): "null"}.get(type(value), type(value).__name__)


def _short(value: Any, limit: int = 60) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[:limit - 1] + "…"



def build(tree: Any) -> BuildResult:
    """Check a JSON-form tree; the model when it has no errors, and every issue found."""
    builder = _Builder()
    transmittal = builder.transmittal(tree)
    return BuildResult(transmittal, builder.issues, builder.members)
