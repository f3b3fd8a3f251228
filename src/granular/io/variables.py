"""Units and long names of every run variable, declared once.

:func:`granular.io.dataset.to_dataset` (one run) and
:func:`granular.io.dataset.batch_dataset` (a batch, with a ``member`` dimension) take
their CF attributes from here, so a variable means the same thing in every dataset.
"""

from __future__ import annotations

__all__ = ["VARIABLES", "attrs"]

#: name -> (units, long_name); units "" for dimensionless or labels
VARIABLES: dict[str, tuple[str, str]] = {
    # coordinates
    "time": ("s", "time"),
    "contact": ("", "contact index (k joins bodies k, k+1)"),
    "particle": ("", "body index (0 striker/piston)"),
    "contact_label": ("", "bodies joined by the contact"),
    "contact_kind": ("", "link law kind (granular.laws.registry)"),
    "particle_label": ("", "body name"),
    "energy_time": ("s", "energy sample time"),
    "member": ("", "batch member index"),
    # per contact / particle
    "peak_contact_force": ("N", "maximum contact force"),
    "peak_time": ("s", "time of maximum contact force"),
    "peak_velocity": ("m s-1", "maximum particle velocity"),
    "peak_velocity_time": ("s", "time of maximum particle velocity"),
    "max_overlap": ("m", "largest approach of the contact"),
    "mass": ("kg", "body mass"),
    "spacing": ("m", "centre distance of the bodies at touch"),
    # energy balance
    "kinetic_energy": ("J", "kinetic energy"),
    "potential_energy": ("J", "potential energy"),
    "dissipated_energy": ("J", "energy removed by dissipation"),
    "input_work": ("J", "work of driven boundaries"),
    # time series
    "contact_force": ("N", "contact force (compression > 0)"),
    "velocity": ("m s-1", "particle velocity"),
    "displacement": ("m", "particle displacement"),
    # per batch member
    "energy_error": ("1", "relative energy error of the member"),
    "stability_margin": ("1", "a-posteriori stability margin dt_crit/dt of the member"),
    "dt": ("s", "time step of the member's kernel call"),
}


def attrs(name: str) -> dict[str, str]:
    """CF attributes ``{units, long_name}`` of a declared variable (no ``units`` key for
    index and label coordinates)."""
    units, long_name = VARIABLES[name]
    out = {"long_name": long_name}
    if units:
        out["units"] = units
    return out
