#!/usr/bin/env python3
"""Each method's PMD and torn edges on a generated test set, split by whether a mesh of the
pair faces away.

A pair is "away" when its source's or reference's root is upright (its up axis within ~45°
of +Y) and turned more than 90° from +Z; a lying root's facing is not a yaw, so it counts as
front. Reads the set's manifest (the generator's pose parameters) and `skinpose eval --json`.
Usage: scripts/facing_split.py SET_DIR EVAL.json
"""
import json
import math
import sys

import numpy as np


def root_rotation(axis_angle):
    """The rotation matrix of an axis-angle vector (Rodrigues)."""
    v = np.array(axis_angle, dtype=float)
    angle = np.linalg.norm(v)
    if angle < 1e-9:
        return np.eye(3)
    k = v / angle
    cross = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * cross + (1 - math.cos(angle)) * cross @ cross


def root_yaw_degrees(axis_angle):
    rotation = root_rotation(axis_angle)
    front, up = rotation @ np.array([0, 0, 1.0]), rotation @ np.array([0, 1.0, 0])
    if up[1] < 0.7:
        return 0.0
    return abs(math.degrees(math.atan2(front[0], front[2])))


def main(set_dir, eval_json):
    with open(f"{set_dir}/manifest.json") as f:
        items = json.load(f)["items"]
    away = np.array([max(root_yaw_degrees(i["source_parameters"]["pose"][0]), root_yaw_degrees(i["reference_parameters"]["pose"][0])) > 90
                     for i in items])
    with open(eval_json) as f:
        rows = json.load(f)["rows"]
    print(f"{away.sum()} of {len(away)} pairs have a mesh facing away")
    print(f"{'method':<28} {'all':>8} {'front':>8} {'fr.med':>8} {'away':>8} {'aw.med':>8} {'torn.fr':>8} {'torn.aw':>8}")
    for row in rows:
        pmd = np.array(row["pair_pmd_1e4"][:len(away)])
        a = away[:len(pmd)]
        away_mean, away_median = (pmd[a].mean(), np.median(pmd[a])) if a.any() else (0.0, 0.0)
        torn = np.array(row["pair_torn_percent"][:len(pmd)])
        away_torn = torn[a].mean() if a.any() else 0.0
        print(f"{row['method']:<28} {pmd.mean():8.1f} {pmd[~a].mean():8.1f} {np.median(pmd[~a]):8.1f} {away_mean:8.1f} {away_median:8.1f}"
              f" {torn[~a].mean():8.2f} {away_torn:8.2f}")


if __name__ == "__main__":
    main(*sys.argv[1:3])
