"""Kirchhoff: geometric tracking control on Lie groups, from Python."""

from kirchhoff._kirchhoff import (
    SE2,
    SE3,
    SO2,
    SO3,
    SE2Cotangent,
    SE3Cotangent,
    SO2Cotangent,
    SO3Cotangent,
    __version__,
)

__all__ = [
    "SO2",
    "SE2",
    "SO3",
    "SE3",
    "SO2Cotangent",
    "SE2Cotangent",
    "SO3Cotangent",
    "SE3Cotangent",
    "__version__",
]
