#!/usr/bin/env python3
"""Each method's PMD on a generated test set, split by whether the source's or the
reference's body is tilted (lying on its side, rearing, sitting up): its root's up axis more
than 30° from +Y. Reads the set's manifest (the generator's pose parameters) and
`skinpose eval --json`.
Usage: scripts/tilt_split.py SET_DIR EVAL.json
"""
import json
import math
import sys

import numpy as np

from facing_split import root_rotation


def root_tilt_degrees(axis_angle):
    up = root_rotation(axis_angle) @ np.array([0, 1.0, 0])
    return math.degrees(math.acos(max(-1.0, min(1.0, up[1]))))


def main(set_dir, eval_json):
    with open(f"{set_dir}/manifest.json") as f:
        items = json.load(f)["items"]
    source = np.array([root_tilt_degrees(i["source_parameters"]["pose"][0]) > 30 for i in items])
    reference = np.array([root_tilt_degrees(i["reference_parameters"]["pose"][0]) > 30 for i in items])
    groups = [("upright", ~source & ~reference), ("source tilted", source & ~reference),
              ("ref. tilted", ~source & reference), ("both tilted", source & reference)]
    with open(eval_json) as f:
        rows = json.load(f)["rows"]
    print(f"{'method':<28} {'all':>8}" + "".join(f" {f'{name} ({g.sum()})':>18}" for name, g in groups))
    for row in rows:
        pmd = np.array(row["pair_pmd_1e4"][:len(items)])
        cells = "".join(f" {pmd[g[:len(pmd)]].mean() if g[:len(pmd)].any() else 0.0:18.1f}" for _, g in groups)
        print(f"{row['method']:<28} {pmd.mean():8.1f}{cells}")


if __name__ == "__main__":
    main(*sys.argv[1:3])
