"""map_server maps (YAML + PGM/PNG, the format of config/buildings and map_publisher's
saved maps) as pixel arrays with their extent in metres, and the comparison of a fused map
with the building it was made of."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np


@dataclass
class Map:
    path: Path
    pixels: np.ndarray  # rows top to bottom (image order), 0..255
    resolution_m: float
    origin: tuple[float, float]  # world position of the lower-left pixel's corner
    free_thresh: float
    occupied_thresh: float
    negate: bool

    @property
    def extent(self) -> tuple[float, float, float, float]:
        """left, right, bottom, top in metres (matplotlib's imshow extent)."""
        h, w = self.pixels.shape
        x0, y0 = self.origin
        return (x0, x0 + w * self.resolution_m, y0, y0 + h * self.resolution_m)

    def occupancy(self) -> np.ndarray:
        """Occupancy probability per pixel, map_server's rule: p = (255 - v) / 255 (negate: v / 255)."""
        v = self.pixels.astype(np.float64)
        return v / 255.0 if self.negate else (255.0 - v) / 255.0

    def classes(self) -> np.ndarray:
        """0 free, 1 occupied, 2 unknown, per map_server's trinary thresholds."""
        p = self.occupancy()
        out = np.full(p.shape, 2, dtype=np.uint8)
        out[p < self.free_thresh] = 0
        out[p > self.occupied_thresh] = 1
        return out


def load(yaml_path: Path) -> Map:
    """Reads a map_server YAML and its image; raises ValueError naming the file when either is bad."""
    import yaml
    from PIL import Image
    yaml_path = Path(yaml_path)
    try:
        meta = yaml.safe_load(yaml_path.read_text())
    except (OSError, yaml.YAMLError) as e:
        raise ValueError(f"{yaml_path}: {e}") from e
    if not isinstance(meta, dict):
        raise ValueError(f"{yaml_path}: not a map_server YAML")
    for key in ("image", "resolution", "origin"):
        if key not in meta:
            raise ValueError(f"{yaml_path}: no '{key}'")
    image = yaml_path.parent / str(meta["image"])
    try:
        with Image.open(image) as im:
            pixels = np.array(im.convert("L"))
    except OSError as e:
        raise ValueError(f"{image}: {e}") from e
    return Map(yaml_path, pixels, float(meta["resolution"]), (float(meta["origin"][0]), float(meta["origin"][1])),
               float(meta.get("free_thresh", 0.196)), float(meta.get("occupied_thresh", 0.65)),
               bool(meta.get("negate", 0)))


def compare(fused: Map, truth: Map) -> dict:
    """How much of the building the fused map knows: of the truth's free cells, the fraction
    the fused map knows (free or occupied) and the fraction it calls free; and the fraction of
    the fused map's free cells that are walls in truth (wrong). Needs the same grid."""
    if fused.pixels.shape != truth.pixels.shape or abs(fused.resolution_m - truth.resolution_m) > 1e-9 or \
            max(abs(a - b) for a, b in zip(fused.origin, truth.origin)) > 1e-6:
        raise ValueError(f"{fused.path} and {truth.path} are not on the same grid "
                         f"({fused.pixels.shape} at {fused.resolution_m} m from {fused.origin} against "
                         f"{truth.pixels.shape} at {truth.resolution_m} m from {truth.origin})")
    f, t = fused.classes(), truth.classes()
    truth_free = t == 0
    fused_free = f == 0
    n_free = int(truth_free.sum())
    return {"truth_free_cells": n_free,
            "known_of_free": float(((f != 2) & truth_free).sum() / max(n_free, 1)),
            "free_of_free": float((fused_free & truth_free).sum() / max(n_free, 1)),
            "wrong_free": float((fused_free & (t == 1)).sum() / max(int(fused_free.sum()), 1))}


def draw(ax, m: Map, alpha: float = 1.0) -> None:
    """The map as a grey image in world metres (free white, walls black, unknown grey)."""
    grey = {0: 255, 1: 0, 2: 190}
    c = m.classes()
    img = np.zeros(c.shape, dtype=np.uint8)
    for k, v in grey.items():
        img[c == k] = v
    ax.imshow(img, cmap="gray", vmin=0, vmax=255, extent=m.extent, origin="upper", alpha=alpha,
              interpolation="nearest")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal")
