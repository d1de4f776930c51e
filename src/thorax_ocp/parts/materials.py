"""The catalog of spring and part materials (docs/model.md §13), every value with its source, and the
preferred wire and rod diameters parts are sized from.

Spring wire's ultimate strength falls with its diameter, S_ut = A / d^m (d in mm; Shigley's
Mechanical Engineering Design, 10th ed., §10-5, Table 10-4). Its fatigue strength at 10^7 cycles is
Zimmerli's, the same for every spring steel under 10 mm (unpeened: S_sa = 241 MPa at S_sm = 379 MPa in
shear; Shigley §10-9). Other metals have a fully reversed endurance limit at 10^7 cycles, and
carbon-fibre rod a documented allowable instead of a Goodman line. Each material lists the spring
forms it can be made into (a carbon rod is neither coiled nor twisted).
"""
from __future__ import annotations

from dataclasses import dataclass

MPA = 1e6
GPA = 1e9

#: preferred diameters (m): the R20 series of ISO 3, 0.1 to 3.15 mm, as spring wire and rod are drawn
PREFERRED_DIAMETERS = tuple(v * 1e-3 for v in (
    0.100, 0.112, 0.125, 0.140, 0.160, 0.180, 0.200, 0.224, 0.250, 0.280, 0.315, 0.355, 0.400, 0.450, 0.500,
    0.560, 0.630, 0.710, 0.800, 0.900, 1.000, 1.120, 1.250, 1.400, 1.600, 1.800, 2.000, 2.240, 2.500, 2.800,
    3.150))
ZIMMERLI_UNPEENED = (241 * MPA, 379 * MPA)      # (S_sa, S_sm), Shigley §10-9


@dataclass(frozen=True)
class Material:
    """A part material (SI units). `strength_A`, `strength_m`: S_ut = A / d_mm^m (spring wire), else
    `ultimate` S_ut; `fatigue`: zimmerli | endurance (fully reversed `endurance` at 10^7) | allowable
    (composite: `fatigue_allowable` of S_ut, no Goodman line)."""

    name: str
    label: str
    E: float
    G: float
    density: float
    fatigue: str
    bending_static: float               # allowable static bending stress / S_ut (or S_y / S_ut)
    shear_static: float                 # allowable static shear stress / S_ut
    strength_A: float = 0.0             # Pa mm^m
    strength_m: float = 0.0
    diameter_range: tuple[float, float] = (0.0, float("inf"))    # m, where A and m hold
    ultimate: float = 0.0
    endurance: float = 0.0
    fatigue_allowable: float = 0.0
    forms: tuple[str, ...] = ("cantilever_rod", "torsion_bar", "helical_torsion_pair")
    source: str = ""

    def ultimate_strength(self, d: float) -> float:
        """S_ut (Pa) at diameter d (m)."""
        return self.strength_A / (d * 1e3) ** self.strength_m if self.strength_A else self.ultimate


MATERIALS: dict[str, Material] = {m.name: m for m in (
    Material("music_wire", "music wire, ASTM A228", E=203.4 * GPA, G=82.7 * GPA, density=7850.0, fatigue="zimmerli",
             bending_static=0.78, shear_static=0.45, strength_A=2211 * MPA, strength_m=0.145,
             diameter_range=(0.10e-3, 6.5e-3),
             source="Shigley 10th ed.: A, m Table 10-4; E, G Table 10-5 (d < 0.8 mm); allowables §10-4 (shear 45 % "
                    "of S_ut) and §10-12 (bending 78 %); density of carbon steel"),
    Material("stainless_302", "stainless steel 302, ASTM A313", E=193.0 * GPA, G=69.0 * GPA, density=7920.0,
             fatigue="zimmerli", bending_static=0.61, shear_static=0.35, strength_A=1867 * MPA, strength_m=0.146,
             diameter_range=(0.3e-3, 2.5e-3),
             source="Shigley 10th ed.: A, m Table 10-4 (0.3-2.5 mm); E, G Table 10-5; allowables §10-4 (shear 35 %) "
                    "and §10-12 (bending 61 %); density of AISI 302"),
    Material("titanium_6al4v", "titanium Ti-6Al-4V, annealed", E=113.8 * GPA, G=44.0 * GPA, density=4430.0,
             fatigue="endurance", bending_static=880 / 950, shear_static=0.577 * 880 / 950, ultimate=950 * MPA,
             endurance=510 * MPA,
             source="ASM Aerospace Specification Metals, Ti-6Al-4V (Grade 5) annealed: S_ut 950 MPa, S_y 880 MPa, "
                    "E 113.8 GPa, G 44 GPa, 4430 kg/m^3, unnotched fatigue strength 510 MPa at 10^7 cycles; "
                    "static allowables S_y and 0.577 S_y"),
    Material("carbon_rod", "pultruded carbon-fibre rod, unidirectional", E=125.0 * GPA, G=4.5 * GPA, density=1550.0,
             fatigue="allowable", bending_static=0.6, shear_static=0.03, ultimate=1400 * MPA, fatigue_allowable=0.4,
             forms=("cantilever_rod",),
             source="typical unidirectional carbon/epoxy pultruded rod (about 60 % fibre): E 125 GPa, flexural "
                    "strength 1400 MPa, G12 4.5 GPa, 1550 kg/m^3; check the supplier's data sheet. Design limits "
                    "adopted here: static bending 60 % and, at 10^7 reversed cycles, 40 % of the flexural strength "
                    "(no Goodman line: a composite's fatigue depends on its lay-up; test the rod)"),
    Material("brass", "cartridge brass C26000, half hard", E=110.0 * GPA, G=41.0 * GPA, density=8530.0,
             fatigue="endurance", bending_static=0.5, shear_static=0.29, ultimate=420 * MPA, endurance=130 * MPA, forms=(),
             source="Copper Development Association, C26000 half hard: S_ut 420 MPa, E 110 GPa, 8530 kg/m^3, "
                    "fatigue strength about 130 MPa at 10^8 cycles; used for the pterostigma tube"),
)}
SPRING_MATERIALS = ("music_wire", "stainless_302", "titanium_6al4v", "carbon_rod")


def material(name: str) -> Material:
    """The catalog's material `name` (a KeyError names the choices)."""
    try:
        return MATERIALS[name]
    except KeyError:
        raise KeyError(f"material {name!r}: one of {', '.join(MATERIALS)}") from None


__all__ = ["MATERIALS", "PREFERRED_DIAMETERS", "SPRING_MATERIALS", "ZIMMERLI_UNPEENED", "Material", "material"]
