"""The base of every scenario model: unknown keys are refused and defaults are validated too."""

from typing import Any, TypeVar

from pydantic import BaseModel, ConfigDict, ValidationInfo

from impulso.scenario.quantities import plain_inputs


class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", validate_default=True)

    # astropy Quantity and Time inputs become plain numbers first (scenario/quantities.py), on
    # model_validate (Scenario.from_dict, from_yaml, from_file) only: a before-validator or an
    # __init__ of ours would make pydantic validate JSON input (model_validate_json, the
    # server's strict bodies) as Python, where "10" passes for a number.
    @classmethod
    def model_validate(cls, obj: Any, **kwargs: Any):
        return super().model_validate(plain_inputs(obj), **kwargs)


M = TypeVar("M", bound=BaseModel)


def validate_branch(model: type[M], value: Any, info: ValidationInfo | None = None) -> M:
    """A nested model that a before-validator dispatches a union to, validated as its parent
    is: strictly when the parent's input is JSON text (the API's bodies, YAML and JSON files:
    `'20'` is not 20, `true` is not 1), laxly for Python data. Without `info`, laxly."""
    strict = True if info is not None and info.mode == "json" else None
    return model.model_validate(
        value, strict=strict, context=info.context if info is not None else None
    )
