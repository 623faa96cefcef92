#!/usr/bin/env python3
"""How far SITL's reported horizontal speed is from the speed it flies (docs/emulator-fidelity.md, "Turns").

Reads an ArduCopter DataFlash log (a `bench fidelity` SITL folder's sitl-N/logs/00000001.BIN) with pymavlink and
prints, for each window of its own clock, the mean of NTUN.VelX/VelY (the EKF velocity, which GLOBAL_POSITION_INT
reports and the phases are cut on) against the EKF position's path length over the window's time (what it flew).

    python3 docs/sitl-speed-estimate.py /tmp/fid-crop/sitl/sitl-1/logs/00000001.BIN [WINDOW_S]
"""
import math
import sys

from pymavlink import mavutil


def main(path, window_s):
    log = mavutil.mavlink_connection(path)
    rows = []
    while (m := log.recv_match(type=['NTUN'])) is not None:
        rows.append((m.TimeUS / 1e6, m.PosX / 100, m.PosY / 100, math.hypot(m.VelX, m.VelY) / 100))
    start = 0
    while start < len(rows):
        end = start
        while end + 1 < len(rows) and rows[end + 1][0] - rows[start][0] <= window_s:
            end += 1
        seg = rows[start:end + 1]
        span = seg[-1][0] - seg[0][0]
        reported = sum(r[3] for r in seg) / len(seg)
        if span > 0 and reported > 1:
            flown = sum(math.hypot(b[1] - a[1], b[2] - a[2]) for a, b in zip(seg, seg[1:])) / span
            print(f"{seg[0][0]:8.1f} s  reported {reported:6.3f} m/s  flown {flown:6.3f} m/s  "
                  f"{100 * (reported / flown - 1):+5.1f} %")
        start = end + 1


if __name__ == '__main__':
    main(sys.argv[1], float(sys.argv[2]) if len(sys.argv) > 2 else 20.0)
