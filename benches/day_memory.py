"""Peak memory of a day at a 0.5 s output step through the command line (not a test).

    python benches/day_memory.py

Runs `impulso run` on the `cubesat-3u` preset stretched to 86 400 s at a 0.5 s output step (172 801 rows, within
the scenario's limit of 200 000 output rows: docs/scenario.md) in a child
process, without the report (whose figure is not the table), and prints the child's peak
resident memory beside the table's own size (28 columns x 8 bytes a row) and the memory of a
Python that has only imported impulso, its plots and pyarrow; then the bytes a row costs in
memory and in the Parquet file.
"""

from __future__ import annotations

import resource
import subprocess
import sys
import tempfile
from pathlib import Path

import impulso

ROWS = 172_801
ROW_BYTES = 28 * 8


def peak_mb(args: list[str]) -> float:
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL)
    after = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    return max(before, after) / 1e3  # ru_maxrss is in KiB on Linux; the max over children so far


def main() -> None:
    base = peak_mb(
        [sys.executable, "-c", "import impulso, impulso.cli, pyarrow.parquet, matplotlib.pyplot"]
    )
    with tempfile.TemporaryDirectory() as tmp:
        scn = Path(tmp) / "day.yaml"
        text = (
            impulso.presets.text("cubesat-3u")
            .replace("duration_s: 300.0", "duration_s: 86400.0")
            .replace("output_step_s: 0.1", "output_step_s: 0.5")
        )
        if "duration_s: 86400.0" not in text or "output_step_s: 0.5" not in text:
            sys.exit(
                "the cubesat-3u preset no longer lasts 300 s at a 0.1 s step: update this benchmark"
            )
        scn.write_text(text)
        out = Path(tmp) / "out"
        peak = peak_mb(
            [sys.executable, "-m", "impulso", "run", str(scn), "--out", str(out), "--no-report"]
        )
        parquet = (out / "timeseries.parquet").stat().st_size
    table = ROWS * ROW_BYTES / 1e6
    print(f"day at a 0.5 s output step ({ROWS} rows), impulso run --no-report")
    print(f"  peak resident memory        {peak:7.1f} MB")
    print(f"  of which the Python runtime {base:7.1f} MB (imports only)")
    print(f"  the table itself            {table:7.1f} MB ({ROW_BYTES} bytes a row)")
    print(
        f"  peak less the runtime       {peak - base:7.1f} MB ({(peak - base) / table:.2f}x the table)"
    )
    print(
        f"  timeseries.parquet          {parquet / 1e6:7.1f} MB ({parquet / ROWS:.0f} bytes a row)"
    )


if __name__ == "__main__":
    main()
