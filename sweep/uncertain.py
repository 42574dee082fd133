"""Uncertain vehicle parameters as edits of resources/vehicle.json (the FMU's configuration).

Each factor names the keys it changes and why (keys as in resources/vehicle.json):

* ``mass_scale`` (dry mass): multiplies ``structure.airframe.line_mass_slug_per_ft2`` (the
  airframe line mass), every ``structure.payloads[].mass_slug_per_ft`` and
  ``structure.off_axis_pitch_inertia_slug_ft2_per_ft``, so the dry mass and its pitch inertia
  scale together (same radius of gyration). The fuel is left alone: its load is the FMI parameter
  ``initial_fuel_fraction``. The section stiffness is unchanged, so the bending frequencies move
  with the mass, as they would.
* ``cg_shift_ft`` (aft positive): the model computes the cg from the mass distribution (the
  ``cg_station`` output; ``geometry.cg_station_ft`` is only the outline's reference), so the cg
  is moved by moving the payload bay, ``structure.payloads[name="payload bay"].start_ft/end_ft``,
  by ``cg_shift * M_total / M_payload`` (the fully fuelled mass at this mass scale and the
  configured fuel fraction). The cg the FMU then reports is in the results (``cg_station_m``).
* ``k_insulation`` and ``k_outer_skin``: multiply the conductivity tables
  ``thermal.materials[name].conductivity.w_m_k`` of ``sio2_fibrous_insulation`` (uncertain by a
  factor 2 in the material data) and ``pm2000_honeycomb`` (the outer honeycomb panel).
  The titanium structure's conductivity is data-sheet material and is not perturbed.
* ``elevator_effectiveness``: multiplies ``geometry.elevator.chord_ft``. The elevator is a flat
  plate hinged at mid-chord whose force per unit span is proportional to its chord at a given
  deflection and local flow, and whose centre of pressure (mid-chord in linear supersonic
  theory) stays at the hinge, so the chord scales the control force and moment at an unchanged
  moment arm: a control-effectiveness scale. The trim re-solves with it (a less effective
  elevator trims at a larger deflection); the autopilot gains stay, so the closed loop sees it.
"""

import copy
from typing import Any

#: Name of the payload block that is moved to shift the cg.
PAYLOAD_BAY = "payload bay"
#: The FMU's initial_fuel_fraction start value (modelDescription.xml): full tanks.
FUEL_FRACTION_DEFAULT = 1.0


def _by_name(items: list[dict[str, Any]], name: str) -> dict[str, Any]:
    for item in items:
        if item.get("name") == name:
            return item
    raise KeyError(f"vehicle.json has no entry named {name!r}")


def _dry_and_fuel_mass(structure: dict[str, Any], fuel_fraction: float) -> tuple[float, float]:
    """Dry and fuel mass (slug per ft of span) of the configuration's line masses and blocks."""
    st = structure["airframe"]["station_ft"]
    m = structure["airframe"]["line_mass_slug_per_ft2"]
    airframe = sum(0.5 * (m[i] + m[i + 1]) * (st[i + 1] - st[i]) for i in range(len(st) - 1))
    payload = sum(p["mass_slug_per_ft"] for p in structure["payloads"])
    fuel = fuel_fraction * sum(t["capacity_slug_per_ft"] for t in structure["fuel_tanks"])
    return airframe + payload, fuel


def perturbed(
    base: dict[str, Any],
    mass_scale: float = 1.0,
    cg_shift_ft: float = 0.0,
    k_insulation: float = 1.0,
    k_outer_skin: float = 1.0,
    elevator_effectiveness: float = 1.0,
    fuel_fraction: float = FUEL_FRACTION_DEFAULT,
) -> dict[str, Any]:
    """A deep copy of the configuration `base` (parsed vehicle.json) with the factors applied."""
    cfg = copy.deepcopy(base)
    s = cfg["structure"]
    s["airframe"]["line_mass_slug_per_ft2"] = [mass_scale * m for m in s["airframe"]["line_mass_slug_per_ft2"]]
    for p in s["payloads"]:
        p["mass_slug_per_ft"] *= mass_scale
    s["off_axis_pitch_inertia_slug_ft2_per_ft"] *= mass_scale
    if cg_shift_ft != 0.0:
        bay = _by_name(s["payloads"], PAYLOAD_BAY)
        dry, fuel = _dry_and_fuel_mass(s, fuel_fraction)
        move = cg_shift_ft * (dry + fuel) / bay["mass_slug_per_ft"]
        if not (0.0 <= bay["start_ft"] + move and bay["end_ft"] + move <= s["length_ft"]):
            raise ValueError(f"cg shift {cg_shift_ft} ft moves the payload bay off the body")
        bay["start_ft"] += move
        bay["end_ft"] += move
    materials = cfg["thermal"]["materials"]
    for name, k in (("sio2_fibrous_insulation", k_insulation), ("pm2000_honeycomb", k_outer_skin)):
        table = _by_name(materials, name)["conductivity"]
        table["w_m_k"] = [k * v for v in table["w_m_k"]]
    cfg["geometry"]["elevator"]["chord_ft"] *= elevator_effectiveness
    return cfg
