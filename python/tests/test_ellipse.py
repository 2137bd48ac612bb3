"""The 3-sigma ellipse: known covariance recovered, 98.89 % inside, the same as statistics.json's."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from openpost.ellipse import CONTAINED_FRACTION, error_ellipse
from openpost.result import load

N = 20000
COVARIANCE = np.array([[4.0, 1.2], [1.2, 1.0]])  # eigenvalues 4.421 and 0.579


@pytest.fixture(scope="module")
def gaussian() -> np.ndarray:
    """N points of a Gaussian of known mean and covariance."""
    return np.random.default_rng(7).multivariate_normal([10.0, -3.0], COVARIANCE, size=N)


def test_semi_axes_and_angle_of_a_known_covariance(gaussian: np.ndarray) -> None:
    ellipse = error_ellipse(gaussian[:, 0], gaussian[:, 1])
    eigenvalues, eigenvectors = np.linalg.eigh(COVARIANCE)
    # A sample sigma's relative standard error is 1/sqrt(2N) = 0.5 %: 2.5 % is 5 of them.
    assert ellipse.semi_major == pytest.approx(3.0 * math.sqrt(eigenvalues[1]), rel=0.025)
    assert ellipse.semi_minor == pytest.approx(3.0 * math.sqrt(eigenvalues[0]), rel=0.025)
    # The major axis' angle has a standard error sqrt(l1 l2 / N) / (l1 - l2) = 0.17 deg: 1 deg is 6.
    angle = math.degrees(math.atan2(eigenvectors[1, 1], eigenvectors[0, 1])) % 180.0
    assert ellipse.angle_deg == pytest.approx(angle, abs=1.0)
    # The centre's standard error is sigma / sqrt(N) = 0.014 in x: 0.07 is 5 of them.
    assert ellipse.center == pytest.approx((10.0, -3.0), abs=0.07)


def test_holds_98_9_percent(gaussian: np.ndarray) -> None:
    ellipse = error_ellipse(gaussian[:, 0], gaussian[:, 1])
    d = gaussian - np.array(ellipse.center)
    c, s = math.cos(math.radians(ellipse.angle_deg)), math.sin(math.radians(ellipse.angle_deg))
    along, across = d @ np.array([c, s]), d @ np.array([-s, c])
    inside = np.mean((along / ellipse.semi_major) ** 2 + (across / ellipse.semi_minor) ** 2 <= 1.0)
    assert CONTAINED_FRACTION == pytest.approx(0.98889, abs=1e-5)
    # binomial standard error sqrt(p (1 - p) / N) = 0.074 %: 0.4 % is 5 of them
    assert inside == pytest.approx(CONTAINED_FRACTION, abs=0.004)


def test_outline_is_on_the_ellipse() -> None:
    ellipse = error_ellipse(np.array([0.0, 2.0, -2.0, 0.0]), np.array([1.0, 0.0, 0.0, -1.0]))
    x, y = ellipse.outline(73)
    assert len(x) == 73 and (x[0], y[0]) == pytest.approx((x[-1], y[-1]))
    c, s = math.cos(math.radians(ellipse.angle_deg)), math.sin(math.radians(ellipse.angle_deg))
    dx, dy = x - ellipse.center[0], y - ellipse.center[1]
    radius = ((dx * c + dy * s) / ellipse.semi_major) ** 2 + ((-dx * s + dy * c) / ellipse.semi_minor) ** 2
    assert radius == pytest.approx(np.ones(73))


def test_too_few_points() -> None:
    with pytest.raises(ValueError, match="at least 3 points"):
        error_ellipse(np.array([1.0, np.nan, 2.0]), np.array([1.0, 2.0, 3.0]))


def test_same_as_the_program_s_footprint_ellipse(monte_dir: Path) -> None:
    """statistics.json's ellipse of the north and east distances on the WGS-84 equatorial sphere."""
    result = load(monte_dir)
    samples = result.samples[result.samples["STATUS"] == "done"]
    (stated,) = result.statistics["ellipses_3sigma"]
    radius = 6378137.0
    lat, lon = samples["GDLAT@2"].to_numpy(), samples["LONG@2"].to_numpy()
    north = np.radians(lat - lat.mean()) * radius
    east = np.radians(lon - lon.mean()) * radius * math.cos(math.radians(lat.mean()))
    ellipse = error_ellipse(north, east)
    assert ellipse.semi_major == pytest.approx(stated["semi_major[m]"], rel=1e-9)
    assert ellipse.semi_minor == pytest.approx(stated["semi_minor[m]"], rel=1e-9)
    assert ellipse.angle_deg == pytest.approx(stated["major_axis_azimuth[deg]"], abs=1e-6)  # from north toward east
    assert stated["center[deg]"] == pytest.approx([lat.mean(), lon.mean()], rel=1e-12)
