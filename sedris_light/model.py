"""The pydantic model of a ``sedris-light/1`` transmittal: the classes of SPEC 3 and the transmittal, no more.

Each modelled DRM class has two models:

* ``<Class>Fields`` — its field values, typed and range-checked (strict: no ``"yes"`` for true, no ``1.0`` for an
  integer, no NaN or infinity), with the DRM defaults where a field may be omitted;
* ``<Class>`` — the object as the file holds it: ``class``, optional ``id``, ``fields``, ordered ``components`` and
  ``associations``.

The reader (:mod:`sedris_light.build`) validates each object's fields with its ``Fields`` model and checks structure
and rules itself, in one pass; it then constructs the node models without validating them a second time. The
JSON Schema in ``schemas/`` is generated from these models (:func:`json_schema`), so the schema and the reader
cannot disagree about names, types, ranges or enumerants.
"""
from __future__ import annotations

import math
from typing import Annotated, Any, ClassVar, Literal, Union

from pydantic import BaseModel, ConfigDict, Discriminator, Field, PrivateAttr, Tag

from .drm import not_modelled_names

FORMAT = "sedris-light/1"
SRFS = ("LOCAL_SPACE_RECTANGULAR_3D", "GEOCENTRIC_3D")
Srf = Literal["LOCAL_SPACE_RECTANGULAR_3D", "GEOCENTRIC_3D"]

_FIELDS_CONFIG = ConfigDict(strict=True, extra="forbid", allow_inf_nan=False, frozen=True)

Real = Annotated[float, Field(allow_inf_nan=False)]
NonNegative = Annotated[float, Field(ge=0.0, allow_inf_nan=False)]
UnitInterval = Annotated[float, Field(ge=0.0, le=1.0, allow_inf_nan=False)]
Width = Annotated[float, Field(ge=0.0, le=2.0 * math.pi, allow_inf_nan=False,
                               description="Full lobe width in radians, [0, 2π] (DRM 4.1)")]
PositiveInt = Annotated[int, Field(ge=1)]
Vector3 = Annotated[list[Real], Field(min_length=3, max_length=3)]

ReferenceVectorType = Literal[
    "SE_REFVEC_CAMERA_FORWARD_AXIS", "SE_REFVEC_CAMERA_UP_AXIS", "SE_REFVEC_EMISSIVITY_AZIMUTH",
    "SE_REFVEC_EMISSIVITY_NORMAL", "SE_REFVEC_FACE_NORMAL", "SE_REFVEC_LIGHT_DIRECTION",
    "SE_REFVEC_LSR_TRANSFORMATION_AXIS", "SE_REFVEC_MAJOR_AXIS", "SE_REFVEC_MINOR_AXIS",
    "SE_REFVEC_MOVEMENT_DIRECTION", "SE_REFVEC_PARALLELEPIPED_EDGE_DIRECTION", "SE_REFVEC_REFLECTIVITY_AZIMUTH",
    "SE_REFVEC_REFLECTIVITY_EMISSIVITY_AZIMUTH", "SE_REFVEC_REFLECTIVITY_EMISSIVITY_NORMAL",
    "SE_REFVEC_REFLECTIVITY_NORMAL", "SE_REFVEC_RENDERING_NORMAL", "SE_REFVEC_VERTICAL_AXIS",
]
ColourMappingMember = Literal[
    "Front_Primary", "Front_Distance_Blend", "Front_Image_Blend", "Back_Primary", "Back_Distance_Blend",
    "Back_Image_Blend", "Primary_Light_Rendering_Behaviour", "Secondary_Light_Rendering_Behaviour",
]
LIGHT_MAPPINGS = ("Primary_Light_Rendering_Behaviour", "Secondary_Light_Rendering_Behaviour")
ColourMapping = Annotated[list[ColourMappingMember], Field(description="A set of SE_Colour_Mapping members")]
DisplayType = Literal["SE_PTLTDISPTYP_RASTER", "SE_PTLTDISPTYP_CALLIGRAPHIC"]


class _Fields(BaseModel):
    model_config = _FIELDS_CONFIG


class NoFields(_Fields):
    """A class without fields: ``fields`` may be omitted or ``{}``."""


class Location3DFields(_Fields):
    coordinates: Vector3


class LightRenderingPropertiesFields(_Fields):
    display_type: DisplayType = "SE_PTLTDISPTYP_RASTER"
    light_diameter: NonNegative = 0.0
    light_extinguishing_range: NonNegative = 0.0
    random_area_light: bool = False
    active_light_value: bool = False
    candela_value: NonNegative = 0.0


class PyramidDirectionalLightFields(_Fields):
    use_full_intensity: bool = False
    minimum_colour_intensity: UnitInterval = 0.0
    invisible_behind: bool = False


class LobeDataFields(_Fields):
    horizontal_width: Width
    vertical_width: Width


class ReferenceVectorFields(_Fields):
    vector_type: ReferenceVectorType
    unit_vector: Vector3


class ColourIndexFields(_Fields):
    colour_mapping: ColourMapping
    index: PositiveInt
    intensity_level: UnitInterval


class InlineColourFields(_Fields):
    colour_mapping: ColourMapping


class RGBColourFields(_Fields):
    colour_model: Literal["SE_COLRMOD_RGB"]
    red: UnitInterval
    green: UnitInterval
    blue: UnitInterval


class CMYColourFields(_Fields):
    colour_model: Literal["SE_COLRMOD_CMY"]
    cyan: UnitInterval
    magenta: UnitInterval
    yellow: UnitInterval


class HSVColourFields(_Fields):
    colour_model: Literal["SE_COLRMOD_HSV"]
    hue: Annotated[float, Field(ge=0.0, le=360.0, allow_inf_nan=False, description="Degrees; 360 is 0")]
    saturation: UnitInterval
    value: UnitInterval


ColourDataFields = Annotated[Union[RGBColourFields, CMYColourFields, HSVColourFields],
                             Field(discriminator="colour_model")]


class ColourTableGroupFields(_Fields):
    primary_table_index: PositiveInt
    table_size: PositiveInt


# ---------------------------------------------------------------------------------------------------- objects

_NODE_CONFIG = ConfigDict(extra="forbid", frozen=True, populate_by_name=True, strict=True)
#: Longest id or name accepted (the checker reports longer ones as limit-exceeded).
MAX_NAME_LENGTH = 4096
Id = Annotated[str, Field(min_length=1, max_length=MAX_NAME_LENGTH)]


class DRMObject(BaseModel):
    """Members every object may have. ``class`` is declared by each subclass as a literal."""
    model_config = _NODE_CONFIG
    drm_class: ClassVar[str]
    id: Id | None = None
    associations: list[Id] = []


def _class_literal(name: str):
    return Field(alias="class", json_schema_extra={"const": name})


class NotModelledObject(BaseModel):
    """A DRM object that sedris-light does not model: passed over (looked through for lights at the top)."""
    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True)
    class_: Literal[not_modelled_names()] = Field(alias="class")  # type: ignore[valid-type]
    id: Id | None = None
    fields: dict[str, Any] = {}
    components: list[Any] = []
    associations: list[Id] = []


def _components(*models: type[BaseModel]):
    """A list of components of the given classes, told apart by ``class``; any other DRM class is allowed too."""
    def tag(value: Any) -> str:
        name = value.get("class") if isinstance(value, dict) else getattr(value, "drm_class", None)
        return name if name in by_name else "other"
    by_name: dict[str, type[BaseModel]] = {}
    members = []
    for model in models:
        for name in getattr(model, "drm_names", (model.drm_class,)):
            by_name[name] = model
            members.append(Annotated[model, Tag(name)])
    members.append(Annotated[NotModelledObject, Tag("other")])
    return list[Annotated[Union[tuple(members)], Discriminator(tag)]]


class Location3D(DRMObject):
    drm_class: ClassVar[str] = "Location_3D"
    drm_names: ClassVar[tuple[str, ...]] = ("Location_3D", "LSR_3D_Location", "CC_3D_Location")
    class_: Literal["Location_3D", "LSR_3D_Location", "CC_3D_Location"] = Field("Location_3D", alias="class")
    fields: Location3DFields


class _ColourData(DRMObject):
    fields: ColourDataFields


class AmbientColour(_ColourData):
    drm_class: ClassVar[str] = "Ambient_Colour"
    class_: Literal["Ambient_Colour"] = _class_literal("Ambient_Colour")


class DiffuseColour(_ColourData):
    drm_class: ClassVar[str] = "Diffuse_Colour"
    class_: Literal["Diffuse_Colour"] = _class_literal("Diffuse_Colour")


class EmissiveColour(_ColourData):
    drm_class: ClassVar[str] = "Emissive_Colour"
    class_: Literal["Emissive_Colour"] = _class_literal("Emissive_Colour")


class SpecularColour(_ColourData):
    drm_class: ClassVar[str] = "Specular_Colour"
    class_: Literal["Specular_Colour"] = _class_literal("Specular_Colour")


#: The order in which a light's RGB is taken from a Primitive_Colour (SPEC 3).
COLOUR_PREFERENCE = ("Emissive_Colour", "Diffuse_Colour", "Ambient_Colour", "Specular_Colour")


class PrimitiveColour(DRMObject):
    drm_class: ClassVar[str] = "Primitive_Colour"
    class_: Literal["Primitive_Colour"] = _class_literal("Primitive_Colour")
    fields: NoFields = NoFields()
    components: _components(AmbientColour, DiffuseColour, EmissiveColour, SpecularColour) = []

    def light_colour_data(self) -> _ColourData:
        """Emissive, else Diffuse, else Ambient, else Specular (a valid Primitive_Colour has at least one)."""
        found = {c.drm_class: c for c in self.components if isinstance(c, _ColourData)}
        return next(found[name] for name in COLOUR_PREFERENCE if name in found)


class ReferenceVector(DRMObject):
    drm_class: ClassVar[str] = "Reference_Vector"
    class_: Literal["Reference_Vector"] = _class_literal("Reference_Vector")
    fields: ReferenceVectorFields
    components: _components(Location3D) = []


class LobeData(DRMObject):
    drm_class: ClassVar[str] = "Lobe_Data"
    class_: Literal["Lobe_Data"] = _class_literal("Lobe_Data")
    fields: LobeDataFields
    components: _components(ReferenceVector) = []

    def vector(self, vector_type: str) -> list[float]:
        return next(c.fields.unit_vector for c in self.components
                    if isinstance(c, ReferenceVector) and c.fields.vector_type == vector_type)


class PyramidDirectionalLight(DRMObject):
    drm_class: ClassVar[str] = "Pyramid_Directional_Light"
    class_: Literal["Pyramid_Directional_Light"] = _class_literal("Pyramid_Directional_Light")
    fields: PyramidDirectionalLightFields = PyramidDirectionalLightFields()
    components: _components(LobeData, Location3D) = []

    @property
    def lobe(self) -> LobeData:
        return next(c for c in self.components if isinstance(c, LobeData))


class LightRenderingProperties(DRMObject):
    drm_class: ClassVar[str] = "Light_Rendering_Properties"
    class_: Literal["Light_Rendering_Properties"] = _class_literal("Light_Rendering_Properties")
    fields: LightRenderingPropertiesFields = LightRenderingPropertiesFields()
    components: _components(PyramidDirectionalLight) = []

    @property
    def pyramid(self) -> PyramidDirectionalLight | None:
        return next((c for c in self.components if isinstance(c, PyramidDirectionalLight)), None)


class ColourIndex(DRMObject):
    drm_class: ClassVar[str] = "Colour_Index"
    class_: Literal["Colour_Index"] = _class_literal("Colour_Index")
    fields: ColourIndexFields
    components: list[NotModelledObject] = []


class InlineColour(DRMObject):
    drm_class: ClassVar[str] = "Inline_Colour"
    class_: Literal["Inline_Colour"] = _class_literal("Inline_Colour")
    fields: InlineColourFields
    components: _components(PrimitiveColour) = []

    @property
    def primitive_colour(self) -> PrimitiveColour:
        return next(c for c in self.components if isinstance(c, PrimitiveColour))


class Point(DRMObject):
    drm_class: ClassVar[str] = "Point"
    class_: Literal["Point"] = _class_literal("Point")
    fields: NoFields = NoFields()
    components: _components(Location3D, LightRenderingProperties, ColourIndex, InlineColour) = []
    #: Where the Point sits in its file (a JSON pointer); not part of the file format.
    _pointer: str = PrivateAttr("")

    @property
    def pointer(self) -> str:
        return self._pointer

    @property
    def location(self) -> Location3D:
        return next(c for c in self.components if isinstance(c, Location3D))

    @property
    def light_rendering_properties(self) -> LightRenderingProperties | None:
        return next((c for c in self.components if isinstance(c, LightRenderingProperties)), None)

    @property
    def colours(self) -> list[ColourIndex | InlineColour]:
        return [c for c in self.components if isinstance(c, (ColourIndex, InlineColour))]


class ColourTable(DRMObject):
    drm_class: ClassVar[str] = "Colour_Table"
    class_: Literal["Colour_Table"] = _class_literal("Colour_Table")
    fields: NoFields = NoFields()
    components: _components(PrimitiveColour) = []

    @property
    def entries(self) -> list[PrimitiveColour]:
        return [c for c in self.components if isinstance(c, PrimitiveColour)]


class ColourTableGroup(DRMObject):
    drm_class: ClassVar[str] = "Colour_Table_Group"
    class_: Literal["Colour_Table_Group"] = _class_literal("Colour_Table_Group")
    fields: ColourTableGroupFields
    components: _components(ColourTable) = []

    @property
    def tables(self) -> list[ColourTable]:
        return [c for c in self.components if isinstance(c, ColourTable)]

    def primary_entry(self, index: int) -> PrimitiveColour:
        """The 1-based ``index``-th entry of the primary table."""
        return self.tables[self.fields.primary_table_index - 1].entries[index - 1]


class Transmittal(BaseModel):
    """A whole transmittal. As read, ``objects`` holds the Points and Colour_Table_Groups found at the top level
    and inside DRM containers (in document order); the containers themselves are not kept."""
    model_config = ConfigDict(extra="forbid", frozen=True, strict=True)
    format: Literal["sedris-light/1"]
    name: Annotated[str, Field(max_length=MAX_NAME_LENGTH)] = ""
    srf: Srf = "LOCAL_SPACE_RECTANGULAR_3D"
    objects: _components(Point, ColourTableGroup) = []

    @property
    def points(self) -> list[Point]:
        return [o for o in self.objects if isinstance(o, Point)]

    @property
    def colour_table_groups(self) -> dict[str, ColourTableGroup]:
        return {o.id: o for o in self.objects if isinstance(o, ColourTableGroup) and o.id is not None}


#: Field models by class name, for the reader.
FIELDS_BY_CLASS: dict[str, type[BaseModel] | Any] = {
    "Point": NoFields, "Location_3D": Location3DFields, "LSR_3D_Location": Location3DFields,
    "CC_3D_Location": Location3DFields, "Light_Rendering_Properties": LightRenderingPropertiesFields,
    "Pyramid_Directional_Light": PyramidDirectionalLightFields, "Lobe_Data": LobeDataFields,
    "Reference_Vector": ReferenceVectorFields, "Colour_Index": ColourIndexFields,
    "Inline_Colour": InlineColourFields, "Primitive_Colour": NoFields, "Ambient_Colour": ColourDataFields,
    "Diffuse_Colour": ColourDataFields, "Emissive_Colour": ColourDataFields, "Specular_Colour": ColourDataFields,
    "Colour_Table_Group": ColourTableGroupFields, "Colour_Table": NoFields,
}

#: Node models by class name.
NODE_BY_CLASS: dict[str, type[DRMObject]] = {
    "Point": Point, "Location_3D": Location3D, "LSR_3D_Location": Location3D, "CC_3D_Location": Location3D,
    "Light_Rendering_Properties": LightRenderingProperties, "Pyramid_Directional_Light": PyramidDirectionalLight,
    "Lobe_Data": LobeData, "Reference_Vector": ReferenceVector, "Colour_Index": ColourIndex,
    "Inline_Colour": InlineColour, "Primitive_Colour": PrimitiveColour, "Ambient_Colour": AmbientColour,
    "Diffuse_Colour": DiffuseColour, "Emissive_Colour": EmissiveColour, "Specular_Colour": SpecularColour,
    "Colour_Table_Group": ColourTableGroup, "Colour_Table": ColourTable,
}


def json_schema() -> dict:
    """The JSON Schema of the JSON encoding, generated from the models (``schemas/transmittal.schema.json``)."""
    schema = _drop_null_alternatives(Transmittal.model_json_schema(by_alias=True, mode="validation"))
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["$id"] = "https://sedris-light.invalid/schemas/transmittal.schema.json"
    schema["title"] = "sedris-light/1 transmittal (JSON encoding)"
    return schema


def _drop_null_alternatives(node: Any) -> Any:
    """An optional member is omitted, never ``null``: pydantic writes ``X | None`` as ``anyOf [X, null]``."""
    if isinstance(node, dict):
        alternatives = node.get("anyOf")
        if alternatives and {"type": "null"} in alternatives and node.get("default", 0) is None:
            rest = [a for a in alternatives if a != {"type": "null"}]
            node = {k: v for k, v in node.items() if k not in ("anyOf", "default")}
            node.update(rest[0] if len(rest) == 1 else {"anyOf": rest})
        return {k: _drop_null_alternatives(v) for k, v in node.items()}
    if isinstance(node, list):
        return [_drop_null_alternatives(v) for v in node]
    return node
