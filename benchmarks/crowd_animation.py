"""One crowded online run, animated with what the robot predicted at each step (issue 11).

    python benchmarks/crowd_animation.py --out docs/crowds_online.gif [--stills DIR]

The run is a students03 pair at t0 87.475 s (drawn by benchmarks/crowds.py's generator for
an earlier run): 118 people in the recording, about 50 predicted at a step, predictor
`smooth`; on 2026-12-19 it arrives after 32.3 s with no collision (its closest gap 0.22 m,
ped-121 at 4.66 s). The same with the command line:

    bitangent import-crowd /work/shared/data/ucy/students03.obsmat.txt --t0 87.475 \\
        --duration 40 --start 2.995 2.368 --goal -1.593 6.598 --out s.json
    bitangent simulate s.json --online --gif run.gif

`--stills DIR` also writes a few frames as PNG, to look at.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import bitangent
from bitangent.run import execute_online
from bitangent.scenario.crowd import crowd_scenario_dict, read_recording

DATA = Path("/work/shared/data/ucy/students03.obsmat.txt")
T0, START, GOAL, DURATION = 87.475, (2.995, 2.368), (-1.593, 6.598), 40.0
FPS, FRAMES, DPI, WIDTH = 8, 96, 80, 6.4  # about 2.2x real time; keeps the GIF under 3 MB
AROUND = 2.5  # metres shown about the robot's motion


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="docs/crowds_online.gif")
    parser.add_argument("--stills", metavar="DIR", help="also write a few frames as PNG")
    args = parser.parse_args()
    from bitangent.viz import animate, draw_run  # the plot extra

    doc = crowd_scenario_dict(read_recording(DATA), START, GOAL, T0, duration=DURATION,
                              name="students03")
    result = execute_online(bitangent.Scenario.from_dict(doc), "smooth",
                            record_predictions=True)
    print(result.summary())
    print(animate(result, args.out, fps=FPS, max_frames=FRAMES, width=WIDTH, dpi=DPI,
                  labels=False, around=AROUND))
    if args.stills:
        Path(args.stills).mkdir(parents=True, exist_ok=True)
        for t in (2.0, 6.6, 8.0, 14.0, 20.0):
            ax = draw_run(result, t, labels=False, around=AROUND)
            ax.figure.savefig(Path(args.stills) / f"t{t:04.1f}.png", dpi=100)


if __name__ == "__main__":
    main()
