"""The thesis's linear attitude model against impulso's nonlinear reference, as the thesis's
section 4.5.2 compared its model with Simulink's Spacecraft Dynamics block.

    python examples/compare_thesis_model.py [OUT_DIR]

For each of the thesis's three experiments, print the largest difference in roll, pitch and
yaw, and write the results and `compare.png` into OUT_DIR/<preset>/ when given.
"""

from __future__ import annotations

import sys
from pathlib import Path

import impulso


def main(out_dir: Path | None) -> None:
    print(
        f"{'experiment':18} {'|Δroll| deg':>12} {'|Δpitch| deg':>13} {'|Δyaw| deg':>11} {'|Δr| m':>10}"
    )
    for name in ("thesis-single", "thesis-opposite", "thesis-collinear"):
        c = impulso.compare(impulso.presets.get(name), "thesis_linear")
        m = c.max_abs()
        print(
            f"{name:18} {m['roll_deg']:12.4g} {m['pitch_deg']:13.4g} {m['yaw_deg']:11.4g} {m['radius_m']:10.3g}"
        )
        # The linear model takes Euler-angle rates for body rates: the roll error appears only
        # when pitch and yaw turn together (docs/models.md, the thesis's model, deviation 1).
        if name == "thesis-single":
            assert m["roll_deg"] > 1.0
        if out_dir is not None:
            c.save(out_dir / name)


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else None)
