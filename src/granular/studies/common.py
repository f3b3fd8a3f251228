"""What the chapters' studies share.

:class:`ChapterScene` is how a chapter hands one of its models to the work-precision
study (:mod:`granular.studies.numerics`): each chapter whose model is not a plain scene
mapping offers a public ``numerics_scene`` function that builds it exactly as the
chapter's own studies do, so the study times the chapter's model and reads no private
part of it.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from granular.core.settings import Numerics
from granular.core.system import System

__all__ = ["ChapterScene"]


@dataclass
class ChapterScene:
    """A chapter's model of one scene, ready to run.

    Attributes
    ----------
    systems : list of System
        One system, or the members of a batch (then ``parameters`` names what varies).
    duration : float
        Simulated time [s].
    numerics : Numerics
        The chapter's own settings for this model (its production default).
    hash : str
        What the runs integrate (a scene hash, or a digest of the model's inputs).
    contact_links : ndarray of int, optional
        The link of each contact (chapter numbering: contact k between particles k and
        k + 1, 0 the striker's); None: contact k is link k.
    distance : callable, optional
        ``distance(i, j)``: centre distance [m] between contacts i < j, where it does
        not follow from the systems' ``spacing`` (a layer-resolving model, the lantern
        chain); None: from the spacings.
    parameters : dict of str to ndarray
        A batch's swept values, one per member.
    """

    systems: list[System]
    duration: float
    numerics: Numerics
    hash: str
    contact_links: np.ndarray | None = None
    distance: Callable[[int, int], float] | None = None
    parameters: dict = field(default_factory=dict)

    @property
    def n_contacts(self) -> int:
        """Contacts the observables may name (per member)."""
        if self.contact_links is not None:
            return len(self.contact_links)
        return self.systems[0].n_links

    def link(self, contact: int) -> int:
        """Link index of a contact."""
        return int(contact if self.contact_links is None else self.contact_links[contact])
