"""One row per run: the spec's fields (seed and parameters, enough to replay the run alone), its
status ("ok" or "failed"), the reason of a failure and the run's results."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import asdict, fields
from typing import TYPE_CHECKING, Any, TypeVar

if TYPE_CHECKING:
    import pandas as pd
    from _typeshed import DataclassInstance

#: One run's row: the spec's fields, status, reason and results (column name -> value).
Row = dict[str, Any]
S = TypeVar("S", bound="DataclassInstance")

OK = "ok"
FAILED = "failed"


def ok_row(spec: DataclassInstance, **results: object) -> Row:
    return {**asdict(spec), "status": OK, "reason": "", **results}


def failed_row(spec: DataclassInstance, reason: object, **results: object) -> Row:
    return {**asdict(spec), "status": FAILED, "reason": str(reason), **results}


def spec_from_row(cls: type[S], row: Mapping[str, Any] | pd.Series) -> S:
    """The spec of type `cls` that made `row` (a mapping, e.g. a pandas Series)."""
    kwargs: dict[str, Any] = {}
    for f in fields(cls):
        value = row[f.name]
        kwargs[f.name] = value.item() if hasattr(value, "item") else value
    return cls(**kwargs)
