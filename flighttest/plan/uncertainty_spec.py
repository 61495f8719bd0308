"""The ``uncertainty:`` section as written (pydantic): its format is :mod:`flighttest.plan.uncertainty`.

Values stay as written here: each is read with the units of its key when the section is expanded.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, StrictInt

__all__ = ["DistributionSpec", "UncertaintySpec", "MAX_SAMPLES"]

#: Largest number of samples per base point.
MAX_SAMPLES = 100_000


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class DistributionSpec(_Model):
    """One uncertain input as written (values with the key's units, read by the key's spec)."""

    distribution: Literal["normal", "uniform", "triangular"]
    low: Any  #: lower bound
    high: Any  #: upper bound
    mean: Any = None  #: normal
    sd: Any = None  #: normal: standard deviation (before truncation)
    mode: Any = None  #: triangular


class UncertaintySpec(_Model):
    """The ``uncertainty:`` section as written."""

    # strict: YAML's true is not the seed 1, nor 2.0 a count
    samples: StrictInt = Field(ge=1, le=MAX_SAMPLES)
    seed: StrictInt = Field(ge=0)
    points: list[str] | None = None  #: base points by label; None: every V_MCG point
    inputs: dict[str, DistributionSpec] = Field(min_length=1)
