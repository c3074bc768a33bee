"""The base of every scenario model: unknown keys are refused and defaults are validated too."""

from typing import Any

from pydantic import BaseModel, ConfigDict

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
