"""Thermal-choking margin of the combustor from FMU outputs.

The combustor (src/model/propulsion/combustor.rs) puts the exit on the Rayleigh line through the
entry at the effective total-temperature ratio tau = (T03/T02) (1 + f)^2 (f the fuel/air mass
ratio); it chokes when tau reaches tau* = T0*/T02, the Rayleigh limit at the entry Mach number M2:

    T0/T0* = (gamma + 1) M^2 (2 + (gamma - 1) M^2) / (1 + gamma M^2)^2.

From the outputs combustor_inlet_mach (M2), combustor_inlet_total_temperature (T02),
combustor_exit_total_temperature (T03), fuel_mass_flow and captured_mass_flow (f), the margin is

    margin = 1 - (tau - 1) / (tau* - 1),

the fraction of the heat addition the stream could still take before it chokes: 1 with no fuel,
0 at the choking limit (where the FMU sets combustor_choked and limits the heat release). With
the dynamic duct (dynamic_propulsion) the combustor's air flow is the duct's, not the captured
flow, and f here is approximate.
"""

from collections.abc import Mapping

GAMMA_AIR = 1.4  # the combustor's gamma (constants.rs GAMMA_AIR)

OUTPUTS = [
    "combustor_inlet_mach",
    "combustor_inlet_total_temperature",
    "combustor_exit_total_temperature",
    "fuel_mass_flow",
    "captured_mass_flow",
    "combustor_exit_mach",
]


def rayleigh_t0_ratio(mach: float, gamma: float = GAMMA_AIR) -> float:
    """T0/T0* of Rayleigh flow at `mach`."""
    m2 = mach * mach
    return (gamma + 1.0) * m2 * (2.0 + (gamma - 1.0) * m2) / (1.0 + gamma * m2) ** 2


def margin(y: Mapping[str, float]) -> float:
    """Heat-addition margin to thermal choking from a dict of the OUTPUTS."""
    f = y["fuel_mass_flow"] / y["captured_mass_flow"]
    tau = y["combustor_exit_total_temperature"] / y["combustor_inlet_total_temperature"] * (1 + f) ** 2
    tau_star = 1.0 / rayleigh_t0_ratio(y["combustor_inlet_mach"])
    return 1.0 - (tau - 1.0) / (tau_star - 1.0)
