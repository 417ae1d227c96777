"""Write a fakenect dump directory (what libfreenect's fakenect plays back when FAKENECT_PATH names it).

fakenect's format: INDEX.txt lists the frame files in playback order, one name a line; depth frames are
``d-<seconds>-<timestamp>.pgm`` holding the header line ``P5 640 480 65535`` and the raw 11-bit disparities as
native little-endian uint16; RGB frames are ``r-<seconds>-<timestamp>.ppm`` with ``P6 640 480 255`` and packed
RGB bytes. fakenect waits between frames as the seconds in the names say.
"""
import os
from typing import Iterable, Optional, Tuple

import numpy as np

from jaco_hand_teleop.camera.disparity import mm_to_disparity

TIMESTAMP_HZ = 60e6   # [Hz] clock of the frame timestamps in the file names (the Kinect counts at 60 MHz)


def write_fakenect_dump(directory: str, frames: Iterable[Tuple[float, np.ndarray, Optional[np.ndarray]]]) -> int:
    """Write ``frames`` (time [s], depth [mm] uint16 HxW with 0 = no reading, RGB uint8 HxWx3 or None) into
    ``directory`` (created if missing) as a fakenect dump; returns the number of files written."""
    os.makedirs(directory, exist_ok=True)
    names = []
    for t, depth_mm, rgb in frames:
        stamp = int(round(t * TIMESTAMP_HZ)) % 2 ** 32
        raw = mm_to_disparity(depth_mm).astype("<u2")
        name = f"d-{t:.6f}-{stamp}.pgm"
        with open(os.path.join(directory, name), "wb") as out:
            out.write(f"P5 {raw.shape[1]} {raw.shape[0]} 65535\n".encode("ascii"))
            out.write(raw.tobytes())
        names.append(name)
        if rgb is not None:
            name = f"r-{t:.6f}-{stamp}.ppm"
            with open(os.path.join(directory, name), "wb") as out:
                out.write(f"P6 {rgb.shape[1]} {rgb.shape[0]} 255\n".encode("ascii"))
                out.write(np.ascontiguousarray(rgb, np.uint8).tobytes())
            names.append(name)
    with open(os.path.join(directory, "INDEX.txt"), "w", encoding="ascii") as index:
        index.writelines(name + "\n" for name in names)
    return len(names)
