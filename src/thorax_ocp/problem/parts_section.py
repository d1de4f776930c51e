"""The `parts` section of a co-design (docs/model.md §13): the spring forms, envelopes and materials the
tuned mechanism's parts are sized in, the fatigue factor they must meet, the pterostigma tube."""
from __future__ import annotations

from typing import Literal, Optional

from pydantic import Field, model_validator

from thorax_ocp.parts.build import PartsOptions, SpringOptions
from thorax_ocp.parts.materials import MATERIALS, SPRING_MATERIALS
from thorax_ocp.parts.springs import Envelope
from thorax_ocp.problem.fields import Num, PosNum, _problem, _Spec

MaterialName = Literal[tuple(MATERIALS)]          # type: ignore[valid-type]


class RotationSpringPart(_Spec):
    """The rotation spring's form and envelope."""

    form: Literal["cantilever_rod", "torsion_bar"] = Field("cantilever_rod", description=(
        "cantilever_rod: the paper's rod in the wing base, parallel to the leading edge; torsion_bar"))
    offset_m: PosNum = Field(1.5e-3, description="cantilever_rod: the rod's distance from the leading edge (m)")
    max_length_m: PosNum = Field(0.035, description="the largest free length (m)")
    min_length_m: Num = Field(0.0, ge=0, description="the smallest free length (m)")


class FlapSpringPart(_Spec):
    """The flap spring's form and envelope."""

    form: Literal["helical_torsion_pair", "torsion_bar", "elastic_band"] = Field("helical_torsion_pair", description=(
        "helical_torsion_pair: two torsion springs, each wound up by one direction; torsion_bar; elastic_band "
        "(the paper's; not sized)"))
    max_length_m: PosNum = Field(0.025, description="the largest coil body or bar length (m)")
    min_length_m: Num = Field(0.0, ge=0, description="the smallest bar length (m)")
    max_outside_diameter_m: PosNum = Field(8e-3, description="helical_torsion_pair: the largest coil outside diameter (m)")


class PterostigmaPart(_Spec):
    """The pterostigma as a tube pressed on the leading edge."""

    material: MaterialName = Field("brass", description="the tube's material (the catalog's)")
    outside_diameter_m: PosNum = Field(1.5e-3, description="outside diameter (m)")
    inside_diameter_m: Num = Field(1.0e-3, ge=0, description="inside diameter (m): the leading-edge rod's")

    @model_validator(mode="after")
    def _wall(self) -> "PterostigmaPart":
        if self.inside_diameter_m >= self.outside_diameter_m:
            raise _problem(("inside_diameter_m",), self.inside_diameter_m,
                           f"a diameter below the outside one ({self.outside_diameter_m:g} m)")
        return self


class PartsSpec(_Spec):
    """Parts of the tuned mechanism, sized in the catalog's materials and preferred diameters: the
    lightest that fits its envelope and meets the static allowable and the fatigue factor (docs/model.md §13)."""

    fatigue_safety_factor: Num = Field(1.0, ge=1, description=(
        "the Goodman factor every spring must have over the orbit's stress history"))
    constrain: bool = Field(True, description=(
        "where the co-design's optimum has a spring no part can make with the fatigue factor, solve again with each "
        "sized spring held to one part (the largest fatigue factor there first): its fatigue factor, static allowable, "
        "envelope and law as NLP constraints (docs/model.md §13); false: only check the optimum's parts"))
    cycles: Num = Field(1e7, gt=0, description="flap cycles of the fatigue check")
    materials: list[MaterialName] = Field(default_factory=lambda: list(SPRING_MATERIALS), description=(
        "spring materials to choose from: " + ", ".join(SPRING_MATERIALS)))
    stiffness_tolerance_pct: PosNum = Field(5.0, description=(
        "the stiffness band of each spring's acceptance table (%); its dimensions' tolerances follow"))
    rotation_spring: RotationSpringPart = RotationSpringPart()
    flap_spring: FlapSpringPart = FlapSpringPart()
    pterostigma: Optional[PterostigmaPart] = Field(None, description=(
        "the pterostigma as a tube (with model.wing.pterostigma): its length for its mass, its own inertia"))

    def options(self) -> PartsOptions:
        """The sizing options of `parts.build`."""
        r, f, tube = self.rotation_spring, self.flap_spring, self.pterostigma
        return PartsOptions(
            rotation_spring=SpringOptions(r.form, Envelope(r.max_length_m, r.min_length_m, offset=r.offset_m)),
            flap_spring=SpringOptions(f.form, Envelope(f.max_length_m, f.min_length_m, f.max_outside_diameter_m)),
            materials=tuple(self.materials), fatigue_safety_factor=self.fatigue_safety_factor, cycles=self.cycles,
            stiffness_tolerance_pct=self.stiffness_tolerance_pct, tube_material=tube.material if tube else "brass",
            tube_diameters=(tube.outside_diameter_m, tube.inside_diameter_m) if tube else None)


__all__ = ["PartsSpec", "RotationSpringPart", "FlapSpringPart", "PterostigmaPart"]
