"""The real environment's parts of the scenario (docs/environment.md): the gravity field, the
third bodies, drag, solar radiation pressure, the magnetic field, and the surfaces they act on.

`models.Environment` holds them; each model here is one field of it, validated on its own, with
the bounds a physical input can have. The cross-field rules (a faceted shape needs the attitude,
space weather must cover the run) are in `models.Scenario`.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import Field, PrivateAttr, ValidationInfo, field_validator, model_validator

from impulso.environment.space_weather import SpaceWeatherError, read_space_weather
from impulso.scenario.issues import Rule
from impulso.scenario.strict import Strict, validate_branch

# The degrees shipped with the core (crates/impulso-core/data/README.md).
MAX_FIELD_DEGREE = 120
# A plate of 100 m² is already a large solar array for a small satellite.
MAX_AREA_M2 = 100.0
MAX_FACETS = 32

Finite = Annotated[float, Field(allow_inf_nan=False)]
Vec3 = Annotated[list[Finite], Field(min_length=3, max_length=3)]
Area = Annotated[float, Field(gt=0.0, le=MAX_AREA_M2, allow_inf_nan=False)]
Fraction = Annotated[float, Field(ge=0.0, le=1.0, allow_inf_nan=False)]
# Free-molecular drag coefficients of flat plates and spheres lie near 2 to 3 (Vallado §8.6.2).
DragCoefficient = Annotated[float, Field(ge=0.5, le=5.0, allow_inf_nan=False)]
# Cr = 1 + reflectivity: 1 absorbs everything, 2 reflects everything back.
RadiationCoefficient = Annotated[float, Field(ge=1.0, le=2.0, allow_inf_nan=False)]


class GravityField(Strict):
    field: Literal["egm2008"] = Field(
        "egm2008", description="EGM2008 (NGA), fully normalised, tide-free."
    )
    degree: int = Field(ge=2, le=MAX_FIELD_DEGREE, description="Highest degree, 2 to 120.")
    order: int | None = Field(
        None,
        ge=0,
        le=MAX_FIELD_DEGREE,
        description="Highest order, 0 to degree (null: the degree).",
    )

    @model_validator(mode="after")
    def _order(self) -> GravityField:
        if self.order is None:
            self.order = self.degree
        elif self.order > self.degree:
            raise Rule(
                f"must be at most the degree ({self.degree})",
                "order",
                code="order_above_degree",
                params={"degree": self.degree},
            )
        return self


class DragBall(Strict):
    area_m2: Area = Field(description="Cross-section, m².")
    cd: DragCoefficient = Field(2.2, description="Drag coefficient, 0.5 to 5.")


class SrpBall(Strict):
    area_m2: Area = Field(description="Cross-section, m².")
    cr: RadiationCoefficient = Field(
        1.5, description="Radiation-pressure coefficient, 1 (black) to 2 (mirror)."
    )


class DragCannonball(Strict):
    cannonball: DragBall


class SrpCannonball(Strict):
    cannonball: SrpBall


def _shape_of(v: Any, ball: type, info: ValidationInfo) -> Any:
    """'facets', or a {cannonball: {...}} validated as such."""
    if v == "facets" or isinstance(v, ball):
        return v
    if isinstance(v, dict):
        if set(v) != {"cannonball"}:
            raise Rule("must be facets or {cannonball: {area_m2, ...}}", code="shape_choice")
        return validate_branch(ball, v, info)
    raise Rule("must be facets or {cannonball: {area_m2, ...}}", code="shape_choice")


class SpaceWeatherConstant(Strict):
    f107: Annotated[float, Field(ge=50.0, le=400.0, allow_inf_nan=False)] = Field(
        150.0, description="The previous day's 10.7 cm solar flux, sfu (50 to 400)."
    )
    f107a: Annotated[float, Field(ge=50.0, le=400.0, allow_inf_nan=False)] = Field(
        150.0, description="Its 81-day centred average, sfu (50 to 400)."
    )
    ap: Annotated[float, Field(ge=0.0, le=400.0, allow_inf_nan=False)] = Field(
        15.0, description="Daily geomagnetic Ap index (0 to 400)."
    )


class SpaceWeatherFile(Strict):
    file: Annotated[str, Field(min_length=1, max_length=4096)] = Field(
        description="A CelesTrak CSSI space-weather file (SpaceWeather-All-v1.2.txt; at most 16 MB). A relative "
        "path is taken from the scenario file's folder."
    )
    _table: Any = PrivateAttr(None)

    @field_validator("file")
    @classmethod
    def _readable(cls, v: str, info: ValidationInfo) -> str:
        p = Path(v).expanduser()
        base = (info.context or {}).get("base_dir")
        if not p.is_absolute() and base is not None:
            p = Path(base) / p

        try:
            read_space_weather(p)
        except SpaceWeatherError as e:
            raise Rule(f"{v}: {e}", code="file_unreadable") from None
        return str(p.resolve())

    def table(self):
        if self._table is None:
            self._table = read_space_weather(self.file)
        return self._table


class Drag(Strict):
    atmosphere: Literal["exponential", "harris_priester", "nrlmsise00"] = Field(
        "nrlmsise00",
        description="exponential: Vallado's piecewise table; harris_priester: Montenbruck & Gill's, with the "
        "diurnal bulge; nrlmsise00: the NRL empirical model with space weather.",
    )
    space_weather: SpaceWeatherConstant | SpaceWeatherFile = Field(
        default_factory=SpaceWeatherConstant,
        description="{f107, f107a, ap} constants or {file: CSSI file} (nrlmsise00).",
    )
    shape: Literal["facets"] | DragCannonball = Field(
        "facets",
        description="facets: the box of spacecraft.size_m and spacecraft.facets; or {cannonball: {area_m2, cd}}.",
    )
    harris_priester_n: int | None = Field(
        None,
        ge=2,
        le=6,
        description="Harris-Priester's cosine exponent: 2 low inclination to 6 polar (null: from the inclination).",
    )

    # Each union is dispatched on its keys here, so that a message names the branch given (a
    # list of both branches' complaints helps nobody).
    @field_validator("space_weather", mode="before")
    @classmethod
    def _weather(cls, v: Any, info: ValidationInfo) -> Any:
        if isinstance(v, dict):
            kind = SpaceWeatherFile if "file" in v else SpaceWeatherConstant
            return validate_branch(kind, v, info)
        return v

    @field_validator("shape", mode="before")
    @classmethod
    def _shape(cls, v: Any, info: ValidationInfo) -> Any:
        return _shape_of(v, DragCannonball, info)


class Srp(Strict):
    shape: Literal["facets"] | SrpCannonball = Field(
        "facets",
        description="facets: the box and the panels, each with its reflection; or {cannonball: {area_m2, cr}}.",
    )
    shadow: Literal["conical", "cylindrical", "none"] = Field(
        "conical",
        description="The Earth's shadow: umbra and penumbra (conical), umbra only (cylindrical), or none.",
    )

    @field_validator("shape", mode="before")
    @classmethod
    def _shape(cls, v: Any, info: ValidationInfo) -> Any:
        return _shape_of(v, SrpCannonball, info)


# The years IGRF-14 covers, its last by the secular variation (the core's data/IGRF14.shc).
IGRF_YEARS = (1900.0, 2030.0)


class Magnetic(Strict):
    model: Literal["igrf"] = Field("igrf", description="IGRF-14 to degree 13.")
    residual_dipole_A_m2: Vec3 = Field(
        default_factory=lambda: [0.0, 0.0, 0.0],
        description="The vehicle's residual magnetic dipole, body axes, A·m² (each at most 100).",
    )

    @field_validator("residual_dipole_A_m2")
    @classmethod
    def _dipole(cls, v: list[float]) -> list[float]:
        if any(abs(x) > 100.0 for x in v):
            raise Rule(
                "each component must be at most 100 A·m² in size",
                code="component_too_large",
                params={"limit": 100},
            )
        return v


class Surface(Strict):
    """How the box's faces meet the flow and the light (the panels carry their own)."""

    cd: DragCoefficient = Field(2.2, description="Drag coefficient of each face.")
    specular: Fraction = Field(0.1, description="Fraction of light reflected specularly.")
    diffuse: Fraction = Field(
        0.2, description="Fraction reflected diffusely (the rest is absorbed)."
    )

    @model_validator(mode="after")
    def _sum(self) -> Surface:
        if self.specular + self.diffuse > 1.0:
            raise Rule("specular + diffuse must be at most 1", "diffuse", code="fractions_sum")
        return self


class Facet(Surface):
    """A flat plate (a deployed panel) besides the box's faces."""

    area_m2: Area = Field(description="Area, m².")
    normal_b: Vec3 = Field(description="Outward normal, body axes (any length; normalised).")
    centre_m: Vec3 = Field(description="Centre of pressure, body axes, m.")

    @field_validator("normal_b")
    @classmethod
    def _normal(cls, v: list[float]) -> list[float]:
        if sum(x * x for x in v) < 1e-24:
            raise Rule("must not be the zero vector", code="zero_vector")
        return v

    @field_validator("centre_m")
    @classmethod
    def _centre(cls, v: list[float]) -> list[float]:
        if any(abs(x) > 100.0 for x in v):
            raise Rule(
                "each component must be at most 100 m in size",
                code="component_too_large",
                params={"limit": 100},
            )
        return v

    def unit_normal(self) -> list[float]:
        n = sum(x * x for x in self.normal_b) ** 0.5
        return [x / n for x in self.normal_b]


class Output(Strict):
    forces: bool = Field(
        False,
        description="Add one acceleration column triple per force and one torque triple per torque.",
    )
