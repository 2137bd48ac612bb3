"""The 3-sigma error ellipse of a 2-D sample, from its covariance.

Convention (the same as `ellipses_3sigma` in statistics.json): the 1-sigma ellipse of the sample
covariance C (the points d with d^T C^-1 d = 1, semi-axes the square roots of C's eigenvalues)
scaled by 3. It is the chi-square contour d^T C^-1 d = 9 of two degrees of freedom, which holds
1 - exp(-9/2) = 98.89 % of a 2-D Gaussian (not the 99.73 % of the 1-D 3 sigma, which would take
a scale of 3.44). The covariance divides by n - 1.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

SIGMA_SCALE = 3.0
CONTAINED_FRACTION = 1.0 - math.exp(-SIGMA_SCALE**2 / 2.0)  # 0.9889


@dataclass(frozen=True)
class Ellipse:
    """An ellipse in the plane of (x, y): centre, semi-axes, and the major axis' angle from +x (deg)."""

    center: tuple[float, float]
    semi_major: float
    semi_minor: float
    angle_deg: float

    def outline(self, points: int = 181) -> tuple[np.ndarray, np.ndarray]:
        """x and y of `points` points around the ellipse, the first repeated last."""
        t = np.linspace(0.0, 2.0 * math.pi, points)
        a, b = self.semi_major * np.cos(t), self.semi_minor * np.sin(t)
        c, s = math.cos(math.radians(self.angle_deg)), math.sin(math.radians(self.angle_deg))
        return self.center[0] + a * c - b * s, self.center[1] + a * s + b * c


def error_ellipse(x: np.ndarray, y: np.ndarray, scale: float = SIGMA_SCALE) -> Ellipse:
    """The `scale`-sigma ellipse of the points (x, y) (NaNs dropped; at least 3 points)."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    keep = np.isfinite(x) & np.isfinite(y)
    x, y = x[keep], y[keep]
    if x.size < 3:
        raise ValueError(f"an error ellipse needs at least 3 points, not {x.size}")
    eigenvalues, eigenvectors = np.linalg.eigh(np.cov(x, y))  # ascending
    major = eigenvectors[:, 1]
    angle = math.degrees(math.atan2(major[1], major[0])) % 180.0
    return Ellipse(
        center=(float(x.mean()), float(y.mean())),
        semi_major=scale * math.sqrt(max(eigenvalues[1], 0.0)),
        semi_minor=scale * math.sqrt(max(eigenvalues[0], 0.0)),
        angle_deg=angle,
    )
