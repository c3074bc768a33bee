"""Flight software in the loop (docs/sil.md): the wire format, a client that flight software
written in Python plugs its law into, and a mirror of the built-in PD law to check the path."""

from impulso.sil.client import Hello, Sensors, run
from impulso.sil.laws import PdMirror

__all__ = ["Hello", "PdMirror", "Sensors", "run"]
