"""The base of every scenario model: unknown keys are refused and defaults are validated too."""

from pydantic import BaseModel, ConfigDict


class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", validate_default=True)
