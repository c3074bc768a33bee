"""The scenario's YAML loader runs on libyaml when PyYAML has it, with the pure-Python loader's
strictness and messages (line numbers, duplicate keys) unchanged."""

from __future__ import annotations

import pytest
import yaml

from impulso import presets
from impulso.errors import ScenarioError
from impulso.scenario import io

BAD = [
    "name: x\nfirings: [\n",  # unclosed flow sequence
    "name: a\nname: b\n",  # duplicate key
    "spacecraft:\n  mass_kg: 5\n  mass_kg: 6\n",  # duplicate nested key
    "a: {b: 1, b: 2}\n",  # duplicate key in a flow mapping
    "name: 'unterminated\n",
    "a: b: c\n",
    "a:\n  - 1\n - 2\n",  # bad indentation
    "name: x\n\tduration_s: 3\n",  # a tab
    "key: [1, 2\nother: 3\n",
    "&a [*b]\n",  # undefined alias
    "!!python/object:os.system {}\n",  # not a safe tag
]


def message(text: str) -> str:
    with pytest.raises(ScenarioError) as e:
        io.load_yaml(text, source="s.yaml")
    return str(e.value)


def test_the_fast_loader_is_libyamls_when_available():
    if not hasattr(yaml, "CSafeLoader"):
        pytest.skip("PyYAML built without libyaml: the pure-Python loader is the only one")
    assert issubclass(io._FastLoader, yaml.CSafeLoader)


@pytest.mark.parametrize("text", BAD)
def test_messages_are_the_pure_loaders(text, monkeypatch):
    fast = message(text)
    monkeypatch.setattr(io, "_FastLoader", io._UniqueKeyLoader)
    assert fast == message(text)
    assert fast.startswith("s.yaml: not valid YAML")


def test_duplicate_keys_name_the_key_and_line():
    assert message("name: a\nduration_s: 1\nname: b\n") == (
        "s.yaml: not valid YAML at line 3, column 1: key 'name' is given twice"
    )


@pytest.mark.parametrize("name", presets.names())
def test_both_loaders_read_presets_alike(name):
    text = presets.text(name)
    assert yaml.load(text, Loader=io._FastLoader) == yaml.load(text, Loader=io._UniqueKeyLoader)
