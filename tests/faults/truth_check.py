#!/usr/bin/env python3
"""Reads `pogo topic echo pogo/emulator/truth` output (one JSON sample a line) for the fault suite.

  truth_check.py hover FILE Z           exit 0 when the last second hovers within 5 cm of Z; prints z
  truth_check.py after FILE T_NS        what happened after T_NS (graph clock): when the motors first
                                        stopped (ms after T_NS), the highest point, and where it ended
                                        (height, tilt), as one line of JSON
"""
import json
import math
import sys


def samples(path):
    out = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            try:
                out.append(json.loads(line))
            except json.JSONDecodeError:
                pass  # a line cut when the echo was stopped
    return out


def tilt_deg(q):
    # Angle of the body z axis from up: its world z component is 1 - 2 (qx^2 + qy^2).
    up = 1.0 - 2.0 * (q[0] * q[0] + q[1] * q[1])
    return math.degrees(math.acos(max(-1.0, min(1.0, up))))


def hover(path, z):
    d = samples(path)
    if not d:
        print("no truth")
        return 1
    end = d[-1]["stamp_ns"]
    last = [x for x in d if x["stamp_ns"] > end - 1e9]
    worst = max(abs(x["position_m"][2] - z) for x in last)
    print("z %.3f m (worst %.1f mm off in the last second)" % (last[-1]["position_m"][2], 1000 * worst))
    return 0 if worst < 0.05 and len(last) > 30 else 1


def after(path, t_ns):
    d = [x for x in samples(path) if x["stamp_ns"] > t_ns]
    if not d:
        print(json.dumps({"samples": 0}))
        return 1
    off = next((x for x in d if sum(x["rotor_force_n"]) == 0.0), None)
    end = d[-1]
    print(json.dumps({
        "samples": len(d),
        "motors_off_ms": None if off is None else round((off["stamp_ns"] - t_ns) * 1e-6, 1),
        "z_at_motors_off_m": None if off is None else round(off["position_m"][2], 3),
        "max_z_m": round(max(x["position_m"][2] for x in d), 3),
        "end_z_m": round(end["position_m"][2], 3),
        "end_tilt_deg": round(tilt_deg(end["attitude"]), 1),
        "end_rotor_sum_n": round(sum(end["rotor_force_n"]), 4),
    }))
    return 0


if __name__ == "__main__":
    verb = sys.argv[1]
    if verb == "hover":
        sys.exit(hover(sys.argv[2], float(sys.argv[3])))
    if verb == "after":
        sys.exit(after(sys.argv[2], int(sys.argv[3])))
    sys.exit(2)
