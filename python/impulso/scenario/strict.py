"""The base of every scenario model: unknown keys are refused and defaults are validated too."""

from pydantic import BaseModel, ConfigDict, model_validator

from impulso.scenario.quantities import plain_inputs


class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", validate_default=True)

    # astropy Quantity and Time inputs become plain numbers first (scenario/quantities.py).
    @model_validator(mode="before")
    @classmethod
    def _astropy_inputs(cls, data):
        return plain_inputs(data)
