"""Shared fixtures; the small chains come from :func:`granular.scene.chains.sphere_chain`."""

from __future__ import annotations

from pathlib import Path

import pytest

from granular.base.materials import load_materials

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def materials():
    return load_materials(REPO / "config" / "materials.yaml")


@pytest.fixture(scope="session")
def steel(materials):
    """Table-2 stainless steel (Zhang), the material of the sphere-chain tests."""
    return materials["steel_t2"]
